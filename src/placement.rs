//! Shapes placed in the workspace, for pictures and recordings: the curve of a
//! configuration, and a path interpolated densely.

use crate::geometry::{Point, place};
use crate::model::ShapeError;
use crate::model::ShapeModel;
use crate::space::{Config, StateSpace};

/// The curve of `q` in workspace coordinates: `points` points equally spaced in arc
/// length, from the clamped end to the free end.
///
/// # Errors
/// When `q`'s deformation has no shape for `model`, or `points < 2`.
pub fn world_curve(
    model: &impl ShapeModel,
    q: &Config,
    points: usize,
) -> Result<Vec<Point>, ShapeError> {
    let frame = q.theta.sin_cos();
    Ok(model
        .curve(q, points)?
        .iter()
        .map(|p| place(p, q.x, q.y, frame))
        .collect())
}

/// `path` with every motion cut into equal steps of at most `spacing` (configuration
/// distance); the waypoints themselves are kept exactly.
pub fn densify(space: &impl StateSpace, path: &[Config], spacing: f64) -> Vec<Config> {
    let mut dense: Vec<Config> = path.first().copied().into_iter().collect();
    for w in path.windows(2) {
        let steps = (space.distance(&w[0], &w[1]) / spacing).ceil().max(1.0) as usize;
        dense.extend((1..=steps).map(|i| space.interpolate(&w[0], &w[1], i as f64 / steps as f64)));
    }
    dense
}

/// How large grippers are drawn, as a share of the object's length.
pub const GRIPPER_SHARE: f64 = 0.06;

/// The outlines of the grippers of an object held at both ends in `q`, each an open jaw of
/// 4 points around one end (mouth toward the object, `size` deep and `size` wide): first
/// the clamp's (behind `(x0, y0)` along `-theta0`), then the far one's (beyond the far end
/// `(span, delta)` along its tangent `theta0 + phi`). Read from the configuration alone.
pub fn gripper_outlines(q: &Config, size: f64) -> [[Point; 4]; 2] {
    let frame = q.theta.sin_cos();
    let far = place(&Point::new(q.span, q.delta), q.x, q.y, frame);
    let jaw = |end: Point, angle: f64, behind: f64| {
        let (s, c) = angle.sin_cos();
        let (t, n) = (nalgebra::Vector2::new(c, s), nalgebra::Vector2::new(-s, c));
        let (half, back) = (0.5 * size * n, behind * size * t);
        [end + half, end + half - back, end - half - back, end - half]
    };
    [
        jaw(Point::new(q.x, q.y), q.theta, 1.0),
        jaw(far, q.theta + q.phi, -1.0),
    ]
}
