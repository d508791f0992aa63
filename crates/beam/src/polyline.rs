//! The discrete curvature energy of a polyline.

use crate::error::BeamError;
use crate::plane::Point;

/// Discrete curvature energy of a polyline: `sum psi_i^2 / lbar_i` over its interior
/// vertices, where `psi_i = pi - theta_i` is the turning angle (theta_i the angle
/// between the adjacent segments, the paper's Eq. 36) and `lbar_i` the mean length of
/// the two segments. It converges to `CE` as the polyline refines a smooth curve.
///
/// The angle is taken with `atan2(cross, dot)` rather than `acos` of the normalised dot
/// product: the same angle, without `acos`'s loss of precision near 0.
///
/// # Errors
/// [`BeamError::DegeneratePolyline`] where two consecutive points coincide.
pub fn discrete_curvature_energy(points: &[Point]) -> Result<f64, BeamError> {
    let mut energy = 0.0;
    for (i, w) in points.windows(3).enumerate() {
        let (a, b) = (w[1] - w[0], w[2] - w[1]);
        let (la, lb) = (a.norm(), b.norm());
        if la == 0.0 {
            return Err(BeamError::DegeneratePolyline { index: i });
        }
        if lb == 0.0 {
            return Err(BeamError::DegeneratePolyline { index: i + 1 });
        }
        let turn = a.perp(&b).atan2(a.dot(&b));
        energy += turn * turn / (0.5 * (la + lb));
    }
    Ok(energy)
}
