//! Shapes placed in the workspace, for pictures and recordings: the curve of a
//! configuration, and a path interpolated densely.

use crate::beam::{Beam, Point, ShapeError, Spacing};
use crate::planning::StateSpace;
use crate::scene::Config;

/// The curve of `q` in workspace coordinates: `samples` points equally spaced in arc
/// length, from the clamped end to the free end.
///
/// # Errors
/// When `(q.delta, q.phi)` has no shape for `beam`, or `samples < 2`.
pub fn world_curve(beam: &Beam, q: &Config, samples: usize) -> Result<Vec<Point>, ShapeError> {
    let local = beam
        .shape(q.delta, q.phi)?
        .points(samples, Spacing::UniformArcLength)?;
    let (sin, cos) = q.theta.sin_cos();
    Ok(local
        .iter()
        .map(|p| Point::new(q.x + cos * p.x - sin * p.y, q.y + sin * p.x + cos * p.y))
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
