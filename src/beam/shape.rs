use std::f64::consts::FRAC_PI_2;

use super::error::ShapeError;
use super::model::BeamModel;
use super::quadrature::{self, Rule};

/// Largest length or deflection the integrals handle without overflow.
const MAX_SCALE: f64 = 1e100;
/// Smallest length they handle without underflow.
const MIN_SCALE: f64 = 1e-100;
/// Where the one-panel rule hands over to the accurate one.
const COARSE_STEP: f64 = 1e-6;
const MAX_ITERATIONS: usize = 200;

/// An elastic object as the planner sees it: a shape model, a length, and whether the
/// length is the arc length (inextensible, the default) or the span `L` (extensible).
///
/// # Example
/// ```
/// use beamplan::beam::{Beam, BeamModel};
/// let beam = Beam::new(BeamModel::KohLiu, 1.0, false).unwrap();
/// let shape = beam.shape(0.3, 0.5).unwrap();
/// assert!((shape.arc_length() - 1.0).abs() < 1e-12);
/// assert!(shape.span() < 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Beam {
    model: BeamModel,
    length: f64,
    extensible: bool,
}

impl Beam {
    /// Behavior: the first inextensible beam of a model in a process builds that model's
    /// table of starting spans (about 7 ms).
    ///
    /// # Errors
    /// [`ShapeError::NonFinite`], [`ShapeError::NonPositiveLength`] or
    /// [`ShapeError::OutOfScale`] (outside `[1e-100, 1e100]`) for an unusable `length`.
    pub fn new(model: BeamModel, length: f64, extensible: bool) -> Result<Beam, ShapeError> {
        finite("length", length)?;
        if length <= 0.0 {
            return Err(ShapeError::NonPositiveLength(length));
        }
        if !(MIN_SCALE..=MAX_SCALE).contains(&length) {
            return Err(ShapeError::OutOfScale { size: length });
        }
        if !extensible {
            // Built here, with the object (about 7 ms, once per process and model), rather
            // than by the first shape a search asks for.
            span_table(model);
        }
        Ok(Beam {
            model,
            length,
            extensible,
        })
    }

    pub fn model(&self) -> BeamModel {
        self.model
    }
    /// Arc length (inextensible) or span (extensible).
    pub fn length(&self) -> f64 {
        self.length
    }
    pub fn extensible(&self) -> bool {
        self.extensible
    }

    /// The shape with free-end deflection `delta` and end tangent angle `phi` (radians).
    ///
    /// Behavior: extensible objects take `L = length`. Inextensible objects solve
    /// `arc_length(L) = length` (Eq. 19-20) by Newton's method safeguarded by bisection on
    /// the bracket `(0, length]`. The arc length is a convex function of `L` (an integral
    /// of norms of functions affine in `L`) equal to `|delta|` at `L = 0` and at least
    /// `L` everywhere, so there is exactly one root whenever `|delta| < length`.
    ///
    /// # Errors
    /// Non-finite inputs, `|phi| >= pi/2`, `|delta| >= length` when inextensible, sizes
    /// beyond 1e100, or (never observed) a span solve that fails to converge.
    pub fn shape(&self, delta: f64, phi: f64) -> Result<Shape, ShapeError> {
        finite("delta", delta)?;
        finite("phi", phi)?;
        if phi.abs() >= FRAC_PI_2 {
            return Err(ShapeError::SlopeOutOfRange { phi });
        }
        let slope = phi.tan();
        let size = delta.abs().max(self.length * slope.abs());
        if size > MAX_SCALE {
            return Err(ShapeError::OutOfScale { size });
        }
        let (span, level) = if self.extensible {
            let span = self.length;
            (
                span,
                quadrature::arc_length_level(slope_rate(self.model, delta, slope, span)),
            )
        } else {
            if delta.abs() >= self.length {
                return Err(ShapeError::DeflectionUnreachable {
                    delta,
                    length: self.length,
                });
            }
            solve_span(self.model, self.length, delta, phi, slope)?
        };
        Ok(Shape {
            model: self.model,
            span,
            delta,
            phi,
            slope,
            level,
        })
    }
}

fn finite(name: &'static str, value: f64) -> Result<(), ShapeError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ShapeError::NonFinite { name, value })
    }
}

/// `max |w'(u)|`, where `w = v'` is the slope as a function of `u = x / L`.
fn slope_rate(model: BeamModel, delta: f64, slope: f64, span: f64) -> f64 {
    model.max_slope_rate(delta / span, slope)
}

/// The arc length `F + length` and `dF/dL`, `d2F/dL2`, `d3F/dL3` at the span `L`, by the
/// rule: the span solve's hot loop (a square root and a division per node are its cost;
/// the Chebyshev step from a close guess uses all four, the safeguarded solve the first
/// two). With `p = delta f1' + s L f2'` and
/// `r = sqrt(L^2 + p^2)`: `dr/dL = (L + p s f2') / r`, `d2r/dL2 = (delta f1')^2 / r^3` (the
/// `s f2'` terms cancel: the arc length is convex in `L`) and `d3r/dL3 = -3 (delta f1')^2
/// (dr/dL) / r^4`. On x86-64 two nodes at a time in SSE2, with
/// [`arc_length_derivatives_scalar`]'s operations and summation order (the same sums, bit
/// for bit).
#[inline]
fn arc_length_derivatives(rule: &Rule, delta: f64, slope: f64, span: f64) -> [f64; 4] {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is part of every x86-64 processor (the target's baseline).
    return unsafe { arc_length_derivatives_sse2(rule, delta, slope, span) };
    #[cfg(not(target_arch = "x86_64"))]
    arc_length_derivatives_scalar(rule, delta, slope, span)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn arc_length_derivatives_sse2(rule: &Rule, delta: f64, slope: f64, span: f64) -> [f64; 4] {
    use std::arch::x86_64::{
        __m128d, _mm_add_pd, _mm_cvtsd_f64, _mm_div_pd, _mm_mul_pd, _mm_set_pd, _mm_set1_pd,
        _mm_setzero_pd, _mm_sqrt_pd, _mm_unpackhi_pd,
    };
    let (l2, sl) = (_mm_set1_pd(span * span), _mm_set1_pd(slope * span));
    let (vd, vs, vl) = (_mm_set1_pd(delta), _mm_set1_pd(slope), _mm_set1_pd(span));
    let (one, minus_three) = (_mm_set1_pd(1.0), _mm_set1_pd(-3.0));
    // Partial sums of nodes 4k, 4k + 1 ([0]) and 4k + 2, 4k + 3 ([1]), per output.
    let mut sums = [[_mm_setzero_pd(); 2]; 4];
    let lanes = rule
        .weights
        .chunks_exact(4)
        .zip(rule.d1.chunks_exact(4))
        .zip(rule.d2.chunks_exact(4));
    for ((w, d1), d2) in lanes {
        for half in 0..2 {
            let i = 2 * half;
            let w = _mm_set_pd(w[i + 1], w[i]);
            let d1 = _mm_set_pd(d1[i + 1], d1[i]);
            let d2 = _mm_set_pd(d2[i + 1], d2[i]);
            let q = _mm_mul_pd(vd, d1);
            let p = _mm_add_pd(q, _mm_mul_pd(sl, d2));
            let r = _mm_sqrt_pd(_mm_add_pd(l2, _mm_mul_pd(p, p)));
            let inv = _mm_div_pd(one, r);
            let rate = _mm_mul_pd(_mm_add_pd(vl, _mm_mul_pd(_mm_mul_pd(p, vs), d2)), inv);
            let curve = _mm_mul_pd(_mm_mul_pd(q, q), _mm_mul_pd(inv, _mm_mul_pd(inv, inv)));
            let third = _mm_mul_pd(_mm_mul_pd(minus_three, curve), _mm_mul_pd(rate, inv));
            for (sum, value) in sums.iter_mut().zip([r, rate, curve, third]) {
                sum[half] = _mm_add_pd(sum[half], _mm_mul_pd(w, value));
            }
        }
    }
    // (a0 + a1) + (a2 + a3), as the scalar sum.
    let total = |[low, high]: [__m128d; 2]| {
        let low = _mm_cvtsd_f64(low) + _mm_cvtsd_f64(_mm_unpackhi_pd(low, low));
        let high = _mm_cvtsd_f64(high) + _mm_cvtsd_f64(_mm_unpackhi_pd(high, high));
        low + high
    };
    sums.map(total)
}

/// [`arc_length_derivatives`] one node at a time (on x86-64, the reference its test holds
/// the SIMD loop to).
#[cfg(any(test, not(target_arch = "x86_64")))]
fn arc_length_derivatives_scalar(rule: &Rule, delta: f64, slope: f64, span: f64) -> [f64; 4] {
    let (l2, sl) = (span * span, slope * span);
    let mut sums = [[0.0; 4]; 4];
    for (k, ((w, d1), d2)) in rule.weights.iter().zip(&rule.d1).zip(&rule.d2).enumerate() {
        let q = delta * d1;
        let p = q + sl * d2;
        let r = (l2 + p * p).sqrt();
        let inv = 1.0 / r;
        let rate = (span + p * slope * d2) * inv;
        let curve = q * q * (inv * (inv * inv));
        let third = -3.0 * curve * (rate * inv);
        for (sum, value) in sums.iter_mut().zip([r, rate, curve, third]) {
            sum[k % 4] += w * value;
        }
    }
    sums.map(|a| (a[0] + a[1]) + (a[2] + a[3]))
}

/// The span from a guess within about 1e-4 of it (the table's): Chebyshev steps on the
/// rule the shape needs, each from one evaluation of the arc length and its first three
/// derivatives, so that a guess within 1e-6 needs one. Chebyshev's error after a step from
/// error `e` is about `(2 A^2 - B) e^3` (`A = F2 / (2 F1)`, `B = F3 / (6 F1)`, `Fk` the
/// k-th derivative at the step's start); a step is final when four times that is below
/// 1e-16 of the span, or when the Newton step is as small as [`final_step`] allows (the
/// safeguarded solve's own rule). `None` when three steps do not get there (the
/// safeguarded solve takes over).
fn polish_span(
    model: BeamModel,
    length: f64,
    delta: f64,
    slope: f64,
    guess: f64,
) -> Option<(f64, usize)> {
    let in_range =
        |(span, level): (f64, usize)| (span > 0.0 && span <= length).then_some((span, level));
    let mut span = guess;
    for _ in 0..3 {
        in_range((span, 0))?;
        let level = quadrature::arc_length_level(slope_rate(model, delta, slope, span));
        let [arc, rate, curve, third] =
            arc_length_derivatives(quadrature::rule(model, level), delta, slope, span);
        let residual = arc - length;
        if residual.abs() <= 4.0 * f64::EPSILON * length {
            return Some((span, level));
        }
        let newton = -residual / rate;
        if newton.abs() <= final_step(model, length, delta, span) * span {
            return in_range((span + newton, level));
        }
        let (a, b) = (curve / (2.0 * rate), third / (6.0 * rate));
        let error = (2.0 * a * a - b).abs() * newton.abs().powi(3);
        span += newton - a * newton * newton;
        if 4.0 * error <= 1e-16 * span {
            return in_range((span, level));
        }
    }
    None
}

/// The arc length alone.
#[inline]
fn arc_length(rule: &Rule, delta: f64, slope: f64, span: f64) -> f64 {
    let (l2, sl) = (span * span, slope * span);
    rule.integrate(|n| {
        let p = delta * n.d1 + sl * n.d2;
        (l2 + p * p).sqrt()
    })
}

/// The span from the small-slope expansion `sqrt(1 + w^2) ~ 1 + w^2 / 2`, a quadratic in
/// `L`; `None` when the expansion has no root (large deflections).
fn small_slope_span(model: BeamModel, length: f64, delta: f64, slope: f64) -> Option<f64> {
    let [g11, g12, g22] = quadrature::slope_gram(model);
    let a = 1.0 + 0.5 * slope * slope * g22;
    let b = delta * slope * g12 - length;
    let c = 0.5 * delta * delta * g11;
    let discriminant = b * b - 4.0 * a * c;
    (discriminant >= 0.0).then(|| (-b + discriminant.sqrt()) / (2.0 * a))
}

/// The largest relative Newton step after which the span is exact to about 1e-16.
///
/// Newton's error after a step `h` is about `F'' h^2 / (2 F')` for `F(L) = arc(L) - length`.
/// Here `F'' = integral of delta^2 f1'^2 / r^3 <= delta^2 M / L^3` (`M = max f1'^2`,
/// `r >= L`) and, by convexity with `F(0) = |delta| - length`, `F' >= (length - |delta|) / L`
/// at the root, so the relative error is at most `C (h / L)^2` with
/// `C = delta^2 M / (2 L (length - |delta|))`.
fn final_step(model: BeamModel, length: f64, delta: f64, span: f64) -> f64 {
    let c = delta * delta * model.max_deflection_basis_slope().powi(2)
        / (2.0 * span * (length - delta.abs()));
    (1e-8 / c.sqrt()).min(COARSE_STEP)
}

/// Newton's method safeguarded by bisection, first on the one-panel rule (cheap, to get
/// within `COARSE_STEP`), then on the rule the shape needs (one or two steps finish, as
/// convergence is quadratic). Returns the span and the rule level it is accurate for.
fn solve_span(
    model: BeamModel,
    length: f64,
    delta: f64,
    phi: f64,
    slope: f64,
) -> Result<(f64, usize), ShapeError> {
    let tabulated = span_table(model)
        .guess(delta / length, phi)
        .map(|s| s * length);
    if let Some(solved) =
        tabulated.and_then(|guess| polish_span(model, length, delta, slope, guess))
    {
        return Ok(solved);
    }
    solve_span_from(model, length, delta, phi, slope, tabulated)
}

/// [`solve_span`] from `guess`, if any, else from the small-slope span.
fn solve_span_from(
    model: BeamModel,
    length: f64,
    delta: f64,
    phi: f64,
    slope: f64,
    guess: Option<f64>,
) -> Result<(f64, usize), ShapeError> {
    let mut span = guess
        .or_else(|| small_slope_span(model, length, delta, slope))
        .filter(|&s| s > 0.0 && s <= length)
        .unwrap_or(length);
    let mut residual = f64::INFINITY;
    let mut level = 0;
    let mut iterations = 0;
    for final_stage in [false, true] {
        let tolerance = if final_stage {
            final_step(model, length, delta, span)
        } else {
            COARSE_STEP
        };
        let (mut low, mut high) = (0.0, length);
        loop {
            iterations += 1;
            if iterations > MAX_ITERATIONS {
                return Err(ShapeError::SpanSolveFailed {
                    delta,
                    phi,
                    iterations: MAX_ITERATIONS,
                    residual,
                });
            }
            if final_stage {
                level = quadrature::arc_length_level(slope_rate(model, delta, slope, span));
            }
            let [arc, rate, ..] =
                arc_length_derivatives(quadrature::rule(model, level), delta, slope, span);
            residual = arc - length;
            // At the rounding level of the arc length the span is as exact as the
            // problem's conditioning allows (near |delta| = length the root is steep).
            if residual.abs() <= 4.0 * f64::EPSILON * length {
                break;
            }
            if residual > 0.0 {
                high = span;
            } else {
                low = span;
            }
            let newton = span - residual / rate;
            let next = if newton >= low && newton <= high {
                newton
            } else {
                0.5 * (low + high)
            };
            let step = (next - span).abs();
            span = next;
            if step <= tolerance * span || high - low <= 4.0 * f64::EPSILON * high {
                break;
            }
        }
    }
    Ok((span, level))
}

/// Spans of the object of unit length (the span scales with the length) on a grid of
/// `(delta, phi)`, so that the span solve starts within about 1e-6 of the root (where
/// planners work): the one-panel rule then needs one Newton step instead of two, before
/// the rule the shape needs finishes as before.
struct SpanTable {
    /// `spans[i * PHI_NODES + j]` at `delta = -DELTA_EDGE + i h`, `phi = -PHI_EDGE + j h`.
    spans: Vec<f64>,
}

/// Grid spacing of [`SpanTable`] in `delta / length` and in `phi` (radians).
const TABLE_STEP: f64 = 0.02;
/// The table's guess is used for `|delta| <= 0.9 length` (45 steps) and `|phi| <= 1.3`
/// (65 steps); its grid reaches two steps beyond, for the interpolation's neighbours.
const DELTA_STEPS: usize = 45;
const PHI_STEPS: usize = 65;
const TABLE_DELTA: f64 = DELTA_STEPS as f64 * TABLE_STEP;
const TABLE_PHI: f64 = PHI_STEPS as f64 * TABLE_STEP;
const DELTA_EDGE: f64 = (DELTA_STEPS + 2) as f64 * TABLE_STEP;
const PHI_EDGE: f64 = (PHI_STEPS + 2) as f64 * TABLE_STEP;
const DELTA_NODES: usize = 2 * DELTA_STEPS + 5;
const PHI_NODES: usize = 2 * PHI_STEPS + 5;

impl SpanTable {
    fn new(model: BeamModel) -> SpanTable {
        let spans = (0..DELTA_NODES * PHI_NODES)
            .map(|k| {
                let delta = -DELTA_EDGE + (k / PHI_NODES) as f64 * TABLE_STEP;
                let phi = -PHI_EDGE + (k % PHI_NODES) as f64 * TABLE_STEP;
                solve_span_from(model, 1.0, delta, phi, phi.tan(), None)
                    .map_or(f64::NAN, |(span, _)| span)
            })
            .collect();
        SpanTable { spans }
    }

    /// The span of the unit-length object at `(delta, phi)` by cubic interpolation in
    /// both (relative error below 5e-7 for `|delta| <= 0.6`, `|phi| <= 1.1`, 3e-5 at the
    /// table's corners); `None` outside the table.
    fn guess(&self, delta: f64, phi: f64) -> Option<f64> {
        if !(delta.abs() <= TABLE_DELTA && phi.abs() <= TABLE_PHI) {
            return None;
        }
        let (u, v) = (
            (delta + DELTA_EDGE) / TABLE_STEP,
            (phi + PHI_EDGE) / TABLE_STEP,
        );
        // `u` and `v` are positive here: truncation is their floor (without the libm call
        // that `floor` is on x86-64's baseline, which has no rounding instruction).
        let (i, j) = (u as usize, v as usize);
        let (wu, wv) = (cubic_weights(u - i as f64), cubic_weights(v - j as f64));
        let mut span = 0.0;
        for (a, wa) in wu.iter().enumerate() {
            let row = &self.spans[(i + a - 1) * PHI_NODES + j - 1..][..4];
            span += wa * (row[0] * wv[0] + row[1] * wv[1] + row[2] * wv[2] + row[3] * wv[3]);
        }
        Some(span).filter(|s| s.is_finite())
    }
}

/// Lagrange weights of the nodes at -1, 0, 1, 2 for the point `t` (in `[0, 1]`).
fn cubic_weights(t: f64) -> [f64; 4] {
    let (a, b, c, d) = (t + 1.0, t, t - 1.0, t - 2.0);
    [
        -b * c * d / 6.0,
        a * c * d / 2.0,
        -a * b * d / 2.0,
        a * b * c / 6.0,
    ]
}

/// The model's span table, built at first use (about 12 800 span solves, 7 ms: the first
/// inextensible [`Beam`] of the model builds it).
fn span_table(model: BeamModel) -> &'static SpanTable {
    static KOH_LIU: std::sync::LazyLock<SpanTable> =
        std::sync::LazyLock::new(|| SpanTable::new(BeamModel::KohLiu));
    static CUBIC: std::sync::LazyLock<SpanTable> =
        std::sync::LazyLock::new(|| SpanTable::new(BeamModel::Cubic));
    match model {
        BeamModel::KohLiu => &KOH_LIU,
        BeamModel::Cubic => &CUBIC,
    }
}

/// One shape: the graph `y = v(x)` on `[0, span]` in the local frame.
///
/// `v(x) = delta f1(x/L) + tan(phi) L f2(x/L)` with the model's basis (see
/// [`BeamModel::basis`]). All quantities are exact for the model except the integrals
/// (arc length, energies), which use composite Gauss-Legendre rules fine enough for
/// near machine precision (`tests/beam_models.rs` checks them against adaptive quadrature).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    model: BeamModel,
    span: f64,
    delta: f64,
    phi: f64,
    slope: f64,
    level: usize,
}

impl Shape {
    pub fn model(&self) -> BeamModel {
        self.model
    }
    /// `L`: the local x of the free end.
    pub fn span(&self) -> f64 {
        self.span
    }
    pub fn delta(&self) -> f64 {
        self.delta
    }
    pub fn phi(&self) -> f64 {
        self.phi
    }
    /// `tan(phi) = v'(L)`.
    pub fn end_slope(&self) -> f64 {
        self.slope
    }

    /// `[v, v', v'']` at local `x` (any `x`; the curve is meant for `0 <= x <= L`).
    #[inline]
    pub fn derivatives(&self, x: f64) -> [f64; 3] {
        let l = self.span;
        let b = self.model.basis(x / l);
        let (d, s) = (self.delta, self.slope);
        [
            d * b.deflection[0] + s * l * b.slope[0],
            (d * b.deflection[1] + s * l * b.slope[1]) / l,
            (d * b.deflection[2] + s * l * b.slope[2]) / (l * l),
        ]
    }

    /// `v'''` at local `x`.
    pub fn third_derivative(&self, x: f64) -> f64 {
        let l = self.span;
        let [t1, t2] = self.model.third_derivatives(x / l);
        (self.delta * t1 + self.slope * l * t2) / (l * l * l)
    }

    /// `max |v''|` over the curve, in closed form: an upper bound of `|kappa|` and what
    /// bounds the gap between the curve and the chord of two samples (`dx^2 / 8 max|v''|`).
    pub fn max_second_derivative(&self) -> f64 {
        slope_rate(self.model, self.delta, self.slope, self.span) / self.span
    }

    /// `v(x)`.
    pub fn deflection(&self, x: f64) -> f64 {
        self.derivatives(x)[0]
    }

    /// Exact signed curvature `v'' / (1 + v'^2)^(3/2)` at local `x`.
    pub fn curvature(&self, x: f64) -> f64 {
        let [_, d1, d2] = self.derivatives(x);
        d2 / (1.0 + d1 * d1).powf(1.5)
    }

    /// Exact curvature at arc length `s` from the clamped end (`0 <= s <= arc_length()`).
    pub fn curvature_at_arc_length(&self, s: f64) -> f64 {
        self.curvature(self.x_at_arc_length(s))
    }

    /// Arc length `integral_0^L sqrt(1 + v'^2) dx` (Eq. 19).
    pub fn arc_length(&self) -> f64 {
        arc_length(
            quadrature::rule(self.model, self.level),
            self.delta,
            self.slope,
            self.span,
        )
    }

    /// Arc length from `x = a` to `x = b`, with panels as fine as the whole-curve rule.
    pub fn arc_length_between(&self, a: f64, b: f64) -> f64 {
        let (xi, w) = quadrature::panel_rule();
        let panels = (((b - a).abs() / self.span) * (1u64 << self.level) as f64)
            .ceil()
            .max(1.0);
        let h = (b - a) / panels;
        let mut total = 0.0;
        for p in 0..panels as usize {
            let start = a + h * p as f64;
            for (&xi, &w) in xi.iter().zip(w) {
                let slope = self.derivatives(start + 0.5 * h * (1.0 + xi))[1];
                total += 0.5 * h * w * (1.0 + slope * slope).sqrt();
            }
        }
        total
    }

    /// The local x at which the arc length from the clamped end is `s` (clamped to the
    /// curve), by Newton's method on `s(x)`, whose derivative `sqrt(1 + v'^2) >= 1`.
    pub fn x_at_arc_length(&self, s: f64) -> f64 {
        self.x_at_arc_length_from(0.0, 0.0, s)
    }

    /// As [`Shape::x_at_arc_length`], starting from a known point `(x0, s0)` before `s`.
    pub(crate) fn x_at_arc_length_from(&self, x0: f64, s0: f64, s: f64) -> f64 {
        let mut x = x0 + (s - s0);
        for _ in 0..60 {
            x = x.clamp(x0, self.span);
            let slope = self.derivatives(x)[1];
            let step = (s0 + self.arc_length_between(x0, x) - s) / (1.0 + slope * slope).sqrt();
            x -= step;
            if step.abs() <= 1e-15 * self.span {
                break;
            }
        }
        x.clamp(x0, self.span)
    }

    /// Curvature energy `CE = integral of kappa(s)^2 ds` (Eq. 1) with the exact
    /// curvature: `integral_0^L v''^2 / (1 + v'^2)^(5/2) dx`.
    ///
    /// Evaluated scale-free: with `rho = delta / L`, `CE = (1 / L) integral_0^1 w'^2 /
    /// (1 + w^2)^(5/2) du` for the slope `w = rho f1' + tan(phi) f2'`, so that no power of
    /// `L` can overflow or underflow.
    pub fn curvature_energy(&self) -> f64 {
        let rate = slope_rate(self.model, self.delta, self.slope, self.span);
        let rule = quadrature::rule(self.model, quadrature::energy_level(rate));
        let (rho, s) = (self.delta / self.span, self.slope);
        let sum = rule.integrate(|n| {
            let w = rho * n.d1 + s * n.d2;
            let dw = rho * n.dd1 + s * n.dd2;
            let r2 = 1.0 + w * w;
            dw * dw / (r2 * r2 * r2.sqrt())
        });
        sum / self.span
    }

    /// Strain energy `EI / 2 * CE` for flexural rigidity `ei`.
    pub fn strain_energy(&self, ei: f64) -> f64 {
        0.5 * ei * self.curvature_energy()
    }

    /// The small-slope bending energy `integral_0^L v''^2 dx` (Eq. 14 without `EI/2`), the
    /// quantity both models minimise (the cubic exactly, Koh-Liu within its family).
    pub fn small_slope_energy(&self) -> f64 {
        let (l, d, sl) = (self.span, self.delta, self.slope * self.span);
        let sum = quadrature::rule(self.model, 0).integrate(|n| {
            let q = d * n.dd1 + sl * n.dd2;
            q * q
        });
        sum / (l * l * l)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The table's guess is within 1e-6 of the span (relative) where planners work, 1e-4
    /// over its whole domain, and the span solved from it is the span solved without it,
    /// to rounding (the arc length at its rounding floor leaves the span
    /// `1 / (d arc / dL) <= L / (length - |delta|)` times as uncertain).
    #[test]
    fn the_span_table_guesses_within_1e_6_and_changes_no_span() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for (model, (most_delta, most_phi, bound)) in [BeamModel::KohLiu, BeamModel::Cubic]
            .into_iter()
            .flat_map(|m| [(m, (0.6, 1.1, 1e-6)), (m, (TABLE_DELTA, TABLE_PHI, 1e-4))])
        {
            let (mut worst, mut worst_at) = (0.0_f64, (0.0, 0.0));
            let mut polished = 0;
            for _ in 0..20_000 {
                let delta = rng.random_range(-most_delta..=most_delta);
                let phi = rng.random_range(-most_phi..=most_phi);
                let (exact, _) = solve_span_from(model, 1.0, delta, phi, phi.tan(), None).unwrap();
                let guess = span_table(model).guess(delta, phi).unwrap();
                let error = (guess - exact).abs() / exact;
                if error > worst {
                    (worst, worst_at) = (error, (delta, phi));
                }
                let (solved, _) = solve_span(model, 1.0, delta, phi, phi.tan()).unwrap();
                polished += usize::from(polish_span(model, 1.0, delta, phi.tan(), guess).is_some());
                assert!(
                    (solved - exact).abs() <= 16.0 * f64::EPSILON * exact / (1.0 - delta.abs()),
                    "{model}: {delta} {phi}: {solved} against {exact}"
                );
            }
            assert!(
                worst < bound,
                "{model}: guess off by {worst:e} at {worst_at:?}"
            );
            // The Chebyshev steps finish nearly every solve from the table's guess.
            assert!(polished >= 19_800, "{model}: {polished} of 20 000 polished");
            println!(
                "{model}: the guess is off by at most {worst:e} (at {worst_at:?}); {polished} polished"
            );
        }
        assert!(span_table(BeamModel::KohLiu).guess(0.95, 0.0).is_none());
        assert!(span_table(BeamModel::KohLiu).guess(0.0, -1.4).is_none());
    }

    /// The SIMD span-solve loop gives the scalar loop's sums bit for bit, on every rule.
    #[test]
    fn the_arc_length_loop_is_the_scalar_loop_bit_for_bit() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for model in [BeamModel::KohLiu, BeamModel::Cubic] {
            for level in 0..=quadrature::MAX_LEVEL {
                let rule = quadrature::rule(model, level);
                for _ in 0..200 {
                    let span = rng.random_range(1e-3..10.0);
                    let delta = rng.random_range(-span..span);
                    let slope = rng.random_range(-30.0..30.0);
                    let fast = arc_length_derivatives(rule, delta, slope, span);
                    let scalar = arc_length_derivatives_scalar(rule, delta, slope, span);
                    assert_eq!(fast.map(f64::to_bits), scalar.map(f64::to_bits));
                }
            }
        }
    }
}
