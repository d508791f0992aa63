//! The analytic beams as curves: a [`beam::Shape`]'s graph `y = v(x)` with `x = u L`.

use beam::Shape;
use nalgebra::{Point2, Vector2};

use crate::curve::Curve;

/// An analytic beam's graph `y = v(x)` as the curve `P(u) = (u L, v(u L))`: what robots
/// are fitted onto (a hyper-redundant robot posed on the object model's shape).
///
/// # Example
/// ```
/// use beam::{Beam, BeamModel};
/// use chainfit::{BeamCurve, Curve, fit_to_end};
/// // The extensible beam of span 1 through (1, 0.2) with end angle 0.5.
/// let shape = Beam::new(BeamModel::KohLiu, 1.0, true)?.shape(0.2, 0.5)?;
/// let curve = BeamCurve::new(shape);
/// let end = curve.point(1.0);
/// assert!((end.x - 1.0).abs() < 1e-15 && (end.y - 0.2).abs() < 1e-15);
/// let fit = fit_to_end(&curve, 8).unwrap();
/// assert!(fit.end_error.distance < 1e-12);
/// # Ok::<(), beam::BeamError>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct BeamCurve {
    shape: Shape,
    speed_bound: f64,
    turn_rate: f64,
    arc_length: f64,
}

impl BeamCurve {
    /// The curve of `shape`, with its speed bound `L sqrt(1 + max|v'|^2)` (`|v'| <= |d|
    /// max|f1'| + |tan phi|`, `d = delta / L`), turning rate bound `L max|v''|` and arc
    /// length.
    pub fn new(shape: Shape) -> BeamCurve {
        let l = shape.span();
        let d = shape.delta() / l;
        let s = shape.end_slope();
        let model = shape.model();
        // |v'| <= |d| max|f1'| + |s| max|f2'|, and max|f2'| = 1 for both models.
        let max_slope = d.abs() * model.max_deflection_basis_slope() + s.abs();
        BeamCurve {
            shape,
            speed_bound: l * (1.0 + max_slope * max_slope).sqrt(),
            // |d theta / du| = L |v''| / (1 + v'^2) <= L max|v''|.
            turn_rate: model.max_slope_rate(d, s),
            arc_length: shape.arc_length(),
        }
    }

    /// The shape it is the curve of.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }
}

impl Curve for BeamCurve {
    fn point(&self, u: f64) -> Point2<f64> {
        self.point_and_derivative(u).0
    }

    fn tangent_angle(&self, u: f64) -> f64 {
        self.shape.derivatives(u * self.shape.span())[1].atan()
    }

    fn derivative(&self, u: f64) -> Vector2<f64> {
        self.point_and_derivative(u).1
    }

    #[inline]
    fn point_and_derivative(&self, u: f64) -> (Point2<f64>, Vector2<f64>) {
        let l = self.shape.span();
        let [v, dv, _] = self.shape.derivatives(u * l);
        (Point2::new(u * l, v), Vector2::new(l, l * dv))
    }

    fn speed_bound(&self) -> f64 {
        self.speed_bound
    }

    fn arc_length(&self) -> f64 {
        self.arc_length
    }

    /// At least one ulp ahead (so the fitter always advances): beyond `turn` by at most
    /// the turning over one ulp of `u`.
    fn turn_limit(&self, u: f64, turn: f64) -> f64 {
        if self.turn_rate > 0.0 {
            (u + turn / self.turn_rate).max(u.next_up()).min(1.0)
        } else {
            1.0
        }
    }
}
