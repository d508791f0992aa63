//! The analytic beam with the Koh-Liu family's null-space term: the whole family of the
//! paper's Eq. 13 (Eq. 18 is its member `lambda = 0`), which a held object's analytic
//! model needs (the span is prescribed there, and `lambda` makes the arc length match).
//!
//! Why a second type next to [`Shape`]: `Shape` is the planner's hot path (every state
//! check builds one and samples it through precomputed tables of `f1`, `f2` and their
//! derivatives); carrying `lambda` would add a term and a field to every evaluation of
//! it. This type evaluates the same basis ([`BeamModel::basis`] plus
//! [`BeamModel::null_space`]) and integrates with the same quadrature
//! ([`quadrature::integrate`] at the levels [`quadrature::arc_length_level`] and
//! [`quadrature::energy_level`] choose); its inextensible form takes its span from
//! [`Shape`]'s span solve.

use crate::error::{BeamError, finite};
use crate::graph::Graph;
use crate::model::BeamModel;
use crate::plane::Point;
use crate::quadrature;
use crate::shape::{Beam, MAX_SCALE, MIN_SCALE, Shape};

/// One analytic beam shape with a null-space term: the graph `y = v(x)`, `0 <= x <= L`,
///
/// ```text
/// v(x) = delta f1(u) + slope L f2(u) + lambda L w(u),   u = x / L,
/// ```
///
/// with `v(0) = v'(0) = 0`, `v(L) = delta`, `v'(L) = slope` for every `lambda`
/// ([`BeamModel::null_space`]'s `w` vanishes in value and slope at both ends). The bending
/// moment is `a0 + a1 sin(2 pi u) + a2 cos(2 pi u)` with `a2 = lambda 4 pi^2 / L` (unit
/// `EI`); the small-slope energy grows by `8 pi^4 lambda^2 / L` over `lambda = 0` (the
/// cross term vanishes), so Eq. 18 (`lambda = 0`) is the family's optimum.
///
/// # Example
/// ```
/// use beam::{BeamModel, NullSpaceBeam};
/// let beam = NullSpaceBeam::new(BeamModel::KohLiu, 0.8, 0.1, 0.2, 0.05).unwrap();
/// let [v, slope, _] = beam.derivatives(0.8);
/// assert!((v - 0.1).abs() < 1e-15 && (slope - 0.2).abs() < 1e-14);
/// // The null-space term lengthens the curve.
/// let plain = NullSpaceBeam::new(BeamModel::KohLiu, 0.8, 0.1, 0.2, 0.0).unwrap();
/// assert!(beam.arc_length() > plain.arc_length());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NullSpaceBeam {
    model: BeamModel,
    span: f64,
    delta: f64,
    slope: f64,
    lambda: f64,
}

impl NullSpaceBeam {
    /// The beam of span `span` through `(span, delta)` with end slope `slope` and
    /// null-space amplitude `lambda` (Koh-Liu only; 0 for the cubic).
    ///
    /// # Errors
    /// [`BeamError::SpanOutOfRange`] for a span that is not finite or outside
    /// `[1e-100, 1e100]`, [`BeamError::NonFinite`] for `delta`, `slope` or `lambda`,
    /// [`BeamError::NullSpaceOfCubic`] for `lambda != 0` with the cubic.
    pub fn new(
        model: BeamModel,
        span: f64,
        delta: f64,
        slope: f64,
        lambda: f64,
    ) -> Result<NullSpaceBeam, BeamError> {
        if !(MIN_SCALE..=MAX_SCALE).contains(&span) {
            return Err(BeamError::SpanOutOfRange { span });
        }
        finite("delta", delta)?;
        finite("slope", slope)?;
        finite("lambda", lambda)?;
        if model == BeamModel::Cubic && lambda != 0.0 {
            return Err(BeamError::NullSpaceOfCubic { lambda });
        }
        Ok(NullSpaceBeam {
            model,
            span,
            delta,
            slope,
            lambda,
        })
    }

    /// The inextensible beam (Eqs. 19-20) with `lambda = 0`: the span at which the arc
    /// length is `length`, from [`Beam::shape_with_end_slope`]'s span solve.
    ///
    /// # Errors
    /// As [`Beam::new`] (inextensible) and [`Beam::shape_with_end_slope`]: non-finite
    /// input, `length <= 0`, `|delta| >= length`, sizes beyond 1e100, or no convergence.
    ///
    /// # Example
    /// ```
    /// use beam::{BeamModel, NullSpaceBeam};
    /// let beam = NullSpaceBeam::inextensible(BeamModel::Cubic, 1.0, 0.3, 0.5).unwrap();
    /// assert!((beam.arc_length() - 1.0).abs() < 1e-13);
    /// assert!(beam.span() < 1.0);
    /// ```
    pub fn inextensible(
        model: BeamModel,
        length: f64,
        delta: f64,
        slope: f64,
    ) -> Result<NullSpaceBeam, BeamError> {
        let shape = Beam::new(model, length, false)?.shape_with_end_slope(delta, slope)?;
        Ok(NullSpaceBeam::from(shape))
    }

    /// Which family.
    pub fn model(&self) -> BeamModel {
        self.model
    }
    /// The span `L` (local x of the far end).
    pub fn span(&self) -> f64 {
        self.span
    }
    /// `v(L)`.
    pub fn delta(&self) -> f64 {
        self.delta
    }
    /// `v'(L)`.
    pub fn slope(&self) -> f64 {
        self.slope
    }
    /// The null-space amplitude: `v` contains `lambda L (1 - cos(2 pi x / L))` (the
    /// paper's Eq. 13 parameter is `lambda L` with unit `EI`).
    pub fn lambda(&self) -> f64 {
        self.lambda
    }

    /// `[v, dv/dx, d2v/dx2]` at local `x`.
    pub fn derivatives(&self, x: f64) -> [f64; 3] {
        let l = self.span;
        let u = x / l;
        let b = self.model.basis(u);
        let w = self.model.null_space(u);
        let (d, s, m) = (self.delta, self.slope * l, self.lambda * l);
        [
            d * b.deflection[0] + s * b.slope[0] + m * w[0],
            (d * b.deflection[1] + s * b.slope[1] + m * w[1]) / l,
            (d * b.deflection[2] + s * b.slope[2] + m * w[2]) / (l * l),
        ]
    }

    /// An upper bound of `max |d v' / du|` (the slope's rate per unit `u`), which sets the
    /// quadrature's level: [`BeamModel::max_slope_rate`] plus `|lambda|` times
    /// [`BeamModel::max_null_space_rate`].
    pub fn slope_rate(&self) -> f64 {
        self.model
            .max_slope_rate(self.delta / self.span, self.slope)
            + self.lambda.abs() * self.model.max_null_space_rate()
    }

    /// The slope `p = v'` and its rate `dp/du` at `u`: `p = d f1' + s f2' + lambda w'`
    /// (`d = delta / L`), `dp/du = d f1'' + s f2'' + lambda w''`.
    fn slope_and_rate(&self, u: f64) -> (f64, f64) {
        let b = self.model.basis(u);
        let w = self.model.null_space(u);
        let (d, s, m) = (self.delta / self.span, self.slope, self.lambda);
        (
            d * b.deflection[1] + s * b.slope[1] + m * w[1],
            d * b.deflection[2] + s * b.slope[2] + m * w[2],
        )
    }

    /// Arc length `integral_0^L sqrt(1 + v'^2) dx` (Eq. 19), scale-free: `L integral_0^1
    /// sqrt(1 + p^2) du`.
    pub fn arc_length(&self) -> f64 {
        let panels = 1 << quadrature::arc_length_level(self.slope_rate());
        let sum = quadrature::integrate(0.0, 1.0, panels, |u| {
            let p = self.slope_and_rate(u).0;
            (1.0 + p * p).sqrt()
        });
        self.span * sum
    }

    /// Curvature energy with the exact curvature, `integral_0^L v''^2 / (1 + v'^2)^(5/2)
    /// dx`, scale-free as [`Shape::curvature_energy`]: `(1 / L) integral_0^1 p'^2 / (1 +
    /// p^2)^(5/2) du`.
    pub fn curvature_energy(&self) -> f64 {
        let panels = 1 << quadrature::energy_level(self.slope_rate());
        let sum = quadrature::integrate(0.0, 1.0, panels, |u| {
            let (w, dw) = self.slope_and_rate(u);
            let r2 = 1.0 + w * w;
            dw * dw / (r2 * r2 * r2.sqrt())
        });
        sum / self.span
    }

    /// `samples` points at equal steps of arc length from `(0, 0)` to `(L, delta)` (the
    /// arc length inverted by Newton's method, as for
    /// [`Shape::points`](crate::Shape::points) with
    /// [`Spacing::UniformArcLength`](crate::Spacing::UniformArcLength)).
    ///
    /// # Errors
    /// [`BeamError::TooFewSamples`] when `samples < 2`.
    pub fn points_by_arc_length(&self, samples: usize) -> Result<Vec<Point>, BeamError> {
        if samples < 2 {
            return Err(BeamError::TooFewSamples(samples));
        }
        Ok(Graph::points_by_arc_length(self, samples))
    }
}

/// The shape's beam with `lambda = 0` (the same curve).
impl From<Shape> for NullSpaceBeam {
    fn from(shape: Shape) -> NullSpaceBeam {
        NullSpaceBeam {
            model: shape.model(),
            span: shape.span(),
            delta: shape.delta(),
            slope: shape.end_slope(),
            lambda: 0.0,
        }
    }
}

impl Graph for NullSpaceBeam {
    fn span(&self) -> f64 {
        self.span
    }
    fn end_deflection(&self) -> f64 {
        self.delta
    }
    fn level(&self) -> usize {
        quadrature::arc_length_level(self.slope_rate())
    }
    fn deflection_at(&self, x: f64) -> f64 {
        self.derivatives(x)[0]
    }
    fn slope_at(&self, x: f64) -> f64 {
        self.slope_and_rate(x / self.span).0
    }
    fn whole_arc_length(&self) -> f64 {
        self.arc_length()
    }
}
