//! The interface between the fitter and a continuous planar curve.

use nalgebra::{Point2, Vector2};

/// Total turning (radians) over which the distance from a point of the curve to the points
/// ahead of it is certainly increasing: while the tangent turns through less than a quarter
/// turn, every chord lies inside the cone of the tangents it spans, so the chord's length
/// grows along the curve and a circle around its start is crossed once. 1.5 < pi / 2.
pub const MONOTONE_TURN: f64 = 1.5;

/// Turning per scan step beyond [`MONOTONE_TURN`]. A circle crossed twice within one step
/// (out and back in) is met within this angle of tangency, so only near-grazing contacts
/// can be missed (see NOTES.md, "Robustness").
pub const SCAN_TURN: f64 = 0.25;

/// A continuous, regular planar curve in its local frame, parametrised by `u` in `[0, 1]`
/// from the clamped end (`u = 0`, conventionally at the origin with tangent along +x) to
/// the free end (`u = 1`).
///
/// The parametrisation need not be by arc length (a graph `y = v(x)` with `x = u L` is
/// fine), but it must be regular: `|dP/du| > 0` everywhere. The fitter only calls the
/// methods with `u` in `[0, 1]` and treats any non-finite value as an invalid curve.
///
/// Implementable by the analytic beams ([`crate::BeamCurve`]), by an arc-length
/// elastica with dense output (`P`, `theta` from the dense output, `dP/du = s_total (cos
/// theta, sin theta)`, turning rate from a curvature bound), and by polylines
/// ([`crate::Polyline`]).
pub trait Curve {
    /// The point at parameter `u`.
    fn point(&self, u: f64) -> Point2<f64>;

    /// The tangent angle at `u`, radians counter-clockwise from +x. It must be continuous
    /// along the curve (unwrapped), so a curve that curls past a half turn reports angles
    /// beyond pi. Corners (polylines) report the angle of the piece ahead, except at
    /// `u = 1`.
    fn tangent_angle(&self, u: f64) -> f64;

    /// The velocity `dP/du` at `u` (at a corner: the piece ahead, except at `u = 1`).
    fn derivative(&self, u: f64) -> Vector2<f64>;

    /// [`Curve::point`] and [`Curve::derivative`] together; override when they share work.
    fn point_and_derivative(&self, u: f64) -> (Point2<f64>, Vector2<f64>) {
        (self.point(u), self.derivative(u))
    }

    /// An upper bound of the speed `|dP/du|` over `[0, 1]` (a Lipschitz constant of
    /// `point`). Tighter bounds let the fitter take longer certified steps when scanning.
    fn speed_bound(&self) -> f64;

    /// The arc length of the whole curve. The default module length is bracketed by
    /// `arc_length / N`; an overestimate only costs iterations.
    fn arc_length(&self) -> f64;

    /// The largest `u' <= 1` after `u` (`u < 1`) such that the tangent angle turns through
    /// at most `turn` radians in total over the open interval `(u, u')`, counting corners
    /// inside it; any smaller `u' > u` is also correct, only slower. For a curve whose
    /// turning rate is bounded by `r` (radians per unit `u`): `min(1, u + turn / r)`.
    fn turn_limit(&self, u: f64, turn: f64) -> f64;
}

impl<C: Curve + ?Sized> Curve for &C {
    fn point(&self, u: f64) -> Point2<f64> {
        (**self).point(u)
    }
    fn tangent_angle(&self, u: f64) -> f64 {
        (**self).tangent_angle(u)
    }
    fn derivative(&self, u: f64) -> Vector2<f64> {
        (**self).derivative(u)
    }
    fn point_and_derivative(&self, u: f64) -> (Point2<f64>, Vector2<f64>) {
        (**self).point_and_derivative(u)
    }
    fn speed_bound(&self) -> f64 {
        (**self).speed_bound()
    }
    fn arc_length(&self) -> f64 {
        (**self).arc_length()
    }
    fn turn_limit(&self, u: f64, turn: f64) -> f64 {
        (**self).turn_limit(u, turn)
    }
}
