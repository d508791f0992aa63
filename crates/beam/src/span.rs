//! The inextensible span solve: the span `L` at which the analytic beam's arc length
//! (Eq. 19) equals the object's length (Eq. 20), for given `delta` and `phi`.
//!
//! The arc length `arc(L) = integral_0^1 sqrt(L^2 + p^2) du`, `p = delta f1' + s L f2'`,
//! is a convex function of `L` (an integral of norms of functions affine in `L`) equal to
//! `|delta|` at `L = 0` and at least `L` everywhere, so there is exactly one root in
//! `(0, length]` whenever `|delta| < length`. The solve:
//!
//! 1. a table of the unit object's spans on a `(delta, phi)` grid ([`SpanTable`], shipped
//!    with the crate: the solved table's bits, so that no process spends 7 ms building
//!    it) gives a guess within about 1e-6 where planners work;
//! 2. Chebyshev steps from it ([`polish_span`]) on the rule the shape needs, each from one
//!    evaluation of the arc length and its first three derivatives, usually finish in one;
//! 3. otherwise (outside the table, or three steps not enough) Newton's method safeguarded
//!    by bisection ([`solve_span_from`]).
//!
//! The evaluation loop runs two nodes at a time in SSE2 on x86-64, with the scalar loop's
//! operations and summation order (a test holds the two to the same bits).

use crate::error::BeamError;
use crate::model::BeamModel;
use crate::quadrature::{self, Rule};
use crate::root::{self, Tolerances};

/// Where the one-panel rule hands over to the accurate one.
const COARSE_STEP: f64 = 1e-6;
/// Evaluations of the safeguarded solve, both stages together.
const MAX_ITERATIONS: usize = 200;

/// `max |w'(u)|`, where `w = v'` is the slope as a function of `u = x / L`.
pub(crate) fn slope_rate(model: BeamModel, delta: f64, slope: f64, span: f64) -> f64 {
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

/// The span of the object of length `length` whose shape ends at `delta` with end angle
/// `phi` (`slope = tan(phi)`, or the slope a caller chose for it): the table's guess
/// polished by Chebyshev steps, else [`solve_span_from`] (Newton's method safeguarded by
/// bisection, first on the one-panel rule, cheap, to get within `COARSE_STEP`, then on
/// the rule the shape needs: one or two steps finish, as convergence is quadratic).
/// Returns the span and the rule level it is accurate for.
pub(crate) fn solve_span(
    model: BeamModel,
    length: f64,
    delta: f64,
    phi: f64,
    slope: f64,
) -> Result<(f64, usize), BeamError> {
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

/// [`solve_span`] from `guess`, if any, else from the small-slope span: Newton's method
/// safeguarded by bisection ([`root::newton_bisect`]) on the bracket `(0, length]`, first
/// on the one-panel rule to a step of [`COARSE_STEP`], then on the rule the shape needs
/// to [`final_step`], both stopping at the arc length's rounding level (4 eps of the
/// length: near `|delta| = length` the root is steep, and the span is then as exact as
/// the problem's conditioning allows) or at a bracket of 4 eps; 200 evaluations in all.
fn solve_span_from(
    model: BeamModel,
    length: f64,
    delta: f64,
    phi: f64,
    slope: f64,
    guess: Option<f64>,
) -> Result<(f64, usize), BeamError> {
    let mut span = guess
        .or_else(|| small_slope_span(model, length, delta, slope))
        .filter(|&s| s > 0.0 && s <= length)
        .unwrap_or(length);
    let mut residual = f64::INFINITY;
    let mut level = 0;
    let mut iterations = 0;
    for final_stage in [false, true] {
        let tolerances = Tolerances {
            residual: 4.0 * f64::EPSILON * length,
            step: if final_stage {
                final_step(model, length, delta, span)
            } else {
                COARSE_STEP
            },
            width: 4.0 * f64::EPSILON,
        };
        let stage = root::newton_bisect(
            |span| {
                if final_stage {
                    level = quadrature::arc_length_level(slope_rate(model, delta, slope, span));
                }
                let [arc, rate, ..] =
                    arc_length_derivatives(quadrature::rule(model, level), delta, slope, span);
                (arc - length, rate)
            },
            span,
            (0.0, length),
            tolerances,
            MAX_ITERATIONS - iterations,
        );
        iterations += stage.iterations;
        if stage.iterations > 0 {
            residual = stage.residual;
        }
        if !stage.converged {
            return Err(BeamError::SpanSolveFailed {
                delta,
                phi,
                iterations: MAX_ITERATIONS,
                residual,
            });
        }
        span = stage.x;
    }
    Ok((span, level))
}

/// Spans of the object of unit length (the span scales with the length) on a grid of
/// `(delta, phi)`, so that the span solve starts within about 1e-6 of the root (where
/// planners work): the one-panel rule then needs one Newton step instead of two, before
/// the rule the shape needs finishes as before.
pub(crate) struct SpanTable {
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
    /// The table solved afresh: about 12 800 span solves (7 ms). The shipped tables hold
    /// its bits.
    #[cfg(test)]
    fn computed(model: BeamModel) -> SpanTable {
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

    /// The shipped table of `model`: the solved table's values, bit for bit, as
    /// little-endian `f64`s in `span_tables/` (a test holds the two equal; it rewrites the
    /// files when run with `BEAM_WRITE_SPAN_TABLES=1`, after a change to the solve).
    fn shipped(model: BeamModel) -> SpanTable {
        let bytes: &[u8] = match model {
            BeamModel::KohLiu => include_bytes!("span_tables/koh-liu.f64"),
            BeamModel::Cubic => include_bytes!("span_tables/cubic.f64"),
        };
        let spans = bytes
            .chunks_exact(8)
            .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
            .collect::<Vec<f64>>();
        assert_eq!(
            spans.len(),
            DELTA_NODES * PHI_NODES,
            "a shipped span table's size"
        );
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

/// The model's span table, read from the shipped bytes at first use (microseconds).
pub(crate) fn span_table(model: BeamModel) -> &'static SpanTable {
    static KOH_LIU: std::sync::LazyLock<SpanTable> =
        std::sync::LazyLock::new(|| SpanTable::shipped(BeamModel::KohLiu));
    static CUBIC: std::sync::LazyLock<SpanTable> =
        std::sync::LazyLock::new(|| SpanTable::shipped(BeamModel::Cubic));
    match model {
        BeamModel::KohLiu => &KOH_LIU,
        BeamModel::Cubic => &CUBIC,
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

    /// The shipped tables are the solved ones, bit for bit (NaN where a node has no span
    /// included). With `BEAM_WRITE_SPAN_TABLES=1` it writes the solved tables instead.
    #[test]
    fn the_shipped_span_tables_are_the_solved_ones_bit_for_bit() {
        for (model, file) in [
            (BeamModel::KohLiu, "koh-liu.f64"),
            (BeamModel::Cubic, "cubic.f64"),
        ] {
            let solved = SpanTable::computed(model);
            if std::env::var_os("BEAM_WRITE_SPAN_TABLES").is_some() {
                let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("src/span_tables")
                    .join(file);
                let bytes: Vec<u8> = solved.spans.iter().flat_map(|v| v.to_le_bytes()).collect();
                std::fs::write(&path, bytes).unwrap();
                continue;
            }
            let shipped = SpanTable::shipped(model);
            let differ = solved
                .spans
                .iter()
                .zip(&shipped.spans)
                .filter(|(a, b)| a.to_bits() != b.to_bits())
                .count();
            assert_eq!(
                differ, 0,
                "{model}: {differ} nodes of the shipped table differ from the solved ones: \
                 rewrite it with BEAM_WRITE_SPAN_TABLES=1 cargo test --release -p beam"
            );
        }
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
