//! The analytic beam as the planner sees it: [`Beam`] (a model, a length, whether it is
//! extensible) turns end conditions into a [`Shape`], the graph `y = v(x)` on `[0, L]`.

use std::f64::consts::FRAC_PI_2;

use crate::error::{BeamError, finite};
use crate::graph::Graph;
use crate::model::BeamModel;
use crate::quadrature::{self, Rule};
use crate::span::{slope_rate, solve_span, span_table};

/// Largest length or deflection the integrals handle without overflow.
pub(crate) const MAX_SCALE: f64 = 1e100;
/// Smallest length they handle without underflow.
pub(crate) const MIN_SCALE: f64 = 1e-100;

/// An elastic object as the planner sees it: a shape model, a length, and whether the
/// length is the arc length (inextensible, the default) or the span `L` (extensible).
///
/// # Example
/// ```
/// use beam::{Beam, BeamModel};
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
    /// The object of shape model `model` and length `length` (the arc length, or the span
    /// when `extensible`).
    ///
    /// Behavior: the first inextensible beam of a model in a process builds that model's
    /// table of starting spans (about 7 ms).
    ///
    /// # Errors
    /// [`BeamError::NonFinite`], [`BeamError::NonPositiveLength`] or
    /// [`BeamError::OutOfScale`] (outside `[1e-100, 1e100]`) for an unusable `length`.
    pub fn new(model: BeamModel, length: f64, extensible: bool) -> Result<Beam, BeamError> {
        finite("length", length)?;
        if length <= 0.0 {
            return Err(BeamError::NonPositiveLength(length));
        }
        if !(MIN_SCALE..=MAX_SCALE).contains(&length) {
            return Err(BeamError::OutOfScale { size: length });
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

    /// The shape model.
    pub fn model(&self) -> BeamModel {
        self.model
    }
    /// Arc length (inextensible) or span (extensible).
    pub fn length(&self) -> f64 {
        self.length
    }
    /// Whether the length is the span (extensible) rather than the arc length.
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
    pub fn shape(&self, delta: f64, phi: f64) -> Result<Shape, BeamError> {
        finite("delta", delta)?;
        finite("phi", phi)?;
        if phi.abs() >= FRAC_PI_2 {
            return Err(BeamError::SlopeOutOfRange { phi });
        }
        self.shape_with(delta, phi, phi.tan())
    }

    /// The shape with free-end deflection `delta` and end slope `v'(L) = slope`, whose end
    /// angle is `atan(slope)` (for a slope chosen by another convention than `tan(phi)`,
    /// e.g. [`SlopeConvention::Angle`](crate::SlopeConvention::Angle)); otherwise as
    /// [`Beam::shape`].
    ///
    /// # Errors
    /// As [`Beam::shape`] (a slope beyond about 1.6e16 has the end angle `pi/2`).
    ///
    /// # Example
    /// ```
    /// use beam::{Beam, BeamModel, SlopeConvention};
    /// let beam = Beam::new(BeamModel::Cubic, 1.0, false).unwrap();
    /// let shape = beam.shape_with_end_slope(0.2, SlopeConvention::Angle.slope(0.4)).unwrap();
    /// assert_eq!(shape.end_slope(), 0.4);
    /// assert!((shape.arc_length() - 1.0).abs() < 1e-14);
    /// ```
    pub fn shape_with_end_slope(&self, delta: f64, slope: f64) -> Result<Shape, BeamError> {
        finite("delta", delta)?;
        finite("slope", slope)?;
        let phi = slope.atan();
        if phi.abs() >= FRAC_PI_2 {
            return Err(BeamError::SlopeOutOfRange { phi });
        }
        self.shape_with(delta, phi, slope)
    }

    /// [`Beam::shape`] once `delta`, `phi` and `slope` are checked.
    fn shape_with(&self, delta: f64, phi: f64, slope: f64) -> Result<Shape, BeamError> {
        let size = delta.abs().max(self.length * slope.abs());
        if size > MAX_SCALE {
            return Err(BeamError::OutOfScale { size });
        }
        let (span, level) = if self.extensible {
            let span = self.length;
            (
                span,
                quadrature::arc_length_level(slope_rate(self.model, delta, slope, span)),
            )
        } else {
            if delta.abs() >= self.length {
                return Err(BeamError::DeflectionUnreachable {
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

/// One shape: the graph `y = v(x)` on `[0, span]` in the local frame.
///
/// `v(x) = delta f1(x/L) + tan(phi) L f2(x/L)` with the model's basis (see
/// [`BeamModel::basis`]). All quantities are exact for the model except the integrals
/// (arc length, energies), which use composite Gauss-Legendre rules fine enough for
/// near machine precision (beamplan's `tests/beam_models.rs` checks them against adaptive quadrature).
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
    /// The shape model.
    pub fn model(&self) -> BeamModel {
        self.model
    }
    /// `L`: the local x of the free end.
    pub fn span(&self) -> f64 {
        self.span
    }
    /// `delta = v(L)`: the free end's deflection.
    pub fn delta(&self) -> f64 {
        self.delta
    }
    /// `phi`: the free end's tangent angle (radians).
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
        Graph::arc_length_between(self, a, b)
    }

    /// The local x at which the arc length from the clamped end is `s` (clamped to the
    /// curve), by Newton's method on `s(x)`, whose derivative `sqrt(1 + v'^2) >= 1`.
    pub fn x_at_arc_length(&self, s: f64) -> f64 {
        self.x_at_arc_length_from(0.0, 0.0, s)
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

impl Graph for Shape {
    fn span(&self) -> f64 {
        self.span
    }
    fn end_deflection(&self) -> f64 {
        self.delta
    }
    fn level(&self) -> usize {
        self.level
    }
    fn deflection_at(&self, x: f64) -> f64 {
        self.deflection(x)
    }
    fn slope_at(&self, x: f64) -> f64 {
        self.derivatives(x)[1]
    }
    fn whole_arc_length(&self) -> f64 {
        self.arc_length()
    }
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
