//! The exact inextensible rod (the planar Euler elastica, `crates/elastica`) as a
//! [`ShapeModel`]: the free-end variant, clamped at the origin along +x with the free end
//! at lateral position `delta` and tangent angle `phi` (any angle where the branch
//! continuous with the straight rod has an equilibrium), its position along x free.
//!
//! Its motion bound is *measured*, not derived: the sensitivities of the shape at both
//! ends and the middle of a change, a quadratic model between them, and the crate's
//! safety factor of 1.15 validated against dense sampling (`crates/elastica/NOTES.md`).
//! Random motions among this project's scenes (large end angles) exceeded it by 0.4 %, so
//! this model multiplies it by a further [`EXTRA_SAFETY`]; the reach is the rod's length
//! (no point is farther from the clamp), which is exact as a bound. Certified motions of
//! the elastica are certified with that bound.

use super::{Equilibrium, Loads, MotionBound, NoBound, Sampled, ShapeModel, Stability};
use crate::geometry::Point;
use crate::model::ShapeError;
use crate::space::{Config, Interval};

/// Halvings of a change whose bound the quadratic model does not trust.
const MAX_SPLITS: u32 = 6;
/// The factor on the crate's measured travel (see the module's docs).
pub const EXTRA_SAFETY: f64 = 1.5;

/// `Ok` when `rod` is a stable equilibrium, else why not.
fn stable(rod: &elastica::Elastica) -> Result<(), ShapeError> {
    match rod.stability()? {
        elastica::Stability::Stable { .. } => Ok(()),
        elastica::Stability::Unstable { conjugate_point } => Err(ShapeError::Unstable {
            conjugate_point: conjugate_point * rod.length(),
        }),
    }
}

/// The chord gap of `samples` points equally spaced in arc length `h` along `rod`:
/// `h^2 / 8 max|kappa|` (the error of linear interpolation of a unit-speed curve,
/// `|P''| = |kappa|`).
pub(super) fn chord_gap(rod: &elastica::Elastica, samples: usize) -> f64 {
    let h = rod.length() / (samples - 1) as f64;
    h * h / 8.0 * rod.max_curvature()
}

/// The solved rod's continuous curve (its dense output) at `points` equal steps of arc
/// length.
///
/// # Errors
/// Fewer than 2 points.
pub(super) fn rod_curve(rod: &elastica::Elastica, points: usize) -> Result<Vec<Point>, ShapeError> {
    if points < 2 {
        return Err(ShapeError::Beam(beam::BeamError::TooFewSamples(points)));
    }
    let h = rod.length() / (points - 1) as f64;
    let mut curve: Vec<Point> = (0..points - 1)
        .map(|i| rod.at(h * i as f64).position)
        .collect();
    curve.push(rod.tip());
    Ok(curve)
}

/// `Ok` when both ends of the delta range are within reach of a rod of `length`.
///
/// # Errors
/// [`ShapeError::DeflectionUnreachable`] for the first that is not.
pub(super) fn reachable(delta: Interval, length: f64) -> Result<(), ShapeError> {
    for delta in [delta.min, delta.max] {
        if delta.abs() >= length {
            return Err(ShapeError::Beam(beam::BeamError::DeflectionUnreachable {
                delta,
                length,
            }));
        }
    }
    Ok(())
}

/// A solved rod's equilibrium: its exact loads (the solver's are for a unit rod: forces
/// scale by `1 / length^2`, moments by `1 / length`) and its stability.
///
/// # Errors
/// When the stability test fails to integrate (never for a converged rod).
pub(super) fn rod_equilibrium(rod: &elastica::Elastica) -> Result<Equilibrium, ShapeError> {
    let (l, loads) = (rod.length(), rod.loads());
    let stability = match rod.stability()? {
        elastica::Stability::Stable { end_determinant } => Stability::Stable {
            margin: end_determinant,
        },
        elastica::Stability::Unstable { conjugate_point } => Stability::Unstable {
            conjugate_point: conjugate_point * l,
        },
    };
    Ok(Equilibrium {
        span: rod.span(),
        arc_length: l,
        energy: rod.curvature_energy(),
        loads: Loads {
            clamp_force: [loads.clamp_force.x / (l * l), loads.clamp_force.y / (l * l)],
            clamp_moment: loads.clamp_moment / l,
            tip_force: [loads.tip_force.x / (l * l), loads.tip_force.y / (l * l)],
            tip_moment: loads.tip_moment / l,
        },
        stability: Some(stability),
    })
}

/// The free-end elastica of one object.
#[derive(Debug, Clone, Copy)]
pub struct ElasticaModel {
    length: f64,
    samples: usize,
    /// Unstable equilibria have no shape (the scene's `require_stable`).
    require_stable: bool,
}

impl ElasticaModel {
    /// # Errors
    /// A length that is not positive and finite, or fewer than 2 samples.
    pub fn new(length: f64, samples: usize) -> Result<ElasticaModel, ShapeError> {
        // A solve of the straight rod checks the inputs the way every later solve will.
        elastica::free_end(length, 0.0, 0.0, samples)?;
        Ok(ElasticaModel {
            length,
            samples,
            require_stable: false,
        })
    }

    /// The same model, giving unstable equilibria no shape ([`ShapeError::Unstable`]):
    /// every state it accepts is a strict local minimum of the energy (no conjugate point).
    pub fn stable_only(self) -> ElasticaModel {
        ElasticaModel {
            require_stable: true,
            ..self
        }
    }

    /// Whether unstable equilibria have no shape.
    pub fn requires_stability(&self) -> bool {
        self.require_stable
    }

    /// The solved rod of `q`'s deformation, at the model's sample count. Every use of the
    /// model (checks, drawings, energies) solves at that count: the solver's branch
    /// following can end on a different branch at another count.
    ///
    /// # Errors
    /// No equilibrium on the branch, or an unreachable `delta`.
    pub fn solve(&self, q: &Config) -> Result<elastica::Elastica, ShapeError> {
        let rod = elastica::free_end(self.length, q.delta, q.phi, self.samples)?;
        if self.require_stable {
            stable(&rod)?;
        }
        Ok(rod)
    }

    /// The bound of the change from `a` to `b`, split into parts where the quadratic model
    /// is not trusted (travel adds up over the parts; reach is the largest).
    fn bound(&self, a: (f64, f64), b: (f64, f64), splits: u32) -> Option<MotionBound> {
        match elastica::displacement_bound(self.length, a, b) {
            Ok(m) => Some(MotionBound {
                reach: self.length,
                travel: EXTRA_SAFETY * m.speed,
            }),
            Err(elastica::ElasticaError::Domain { .. }) if splits < MAX_SPLITS => {
                let mid = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
                let (first, second) = (
                    self.bound(a, mid, splits + 1)?,
                    self.bound(mid, b, splits + 1)?,
                );
                Some(MotionBound {
                    reach: first.reach.max(second.reach),
                    travel: first.travel + second.travel,
                })
            }
            Err(_) => None,
        }
    }
}

impl ShapeModel for ElasticaModel {
    fn samples(&self) -> usize {
        self.samples
    }

    /// Points equally spaced in arc length `h`; the chord gap is `h^2 / 8 max|kappa|` (the
    /// error of linear interpolation of a unit-speed curve, `|P''| = |kappa|`).
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError> {
        let rod = self.solve(q)?;
        out.clear();
        out.extend_from_slice(rod.points());
        Ok(Sampled {
            chord_gap: chord_gap(&rod, self.samples),
        })
    }

    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError> {
        rod_curve(&self.solve(q)?, points)
    }

    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        Ok(self.solve(q)?.curvature_energy())
    }

    /// The measured bound (module docs); a change with no equilibrium somewhere along it
    /// has none, so that it is never certified.
    fn motion_bound(&self, a: &Config, b: &Config) -> Result<MotionBound, NoBound> {
        self.bound((a.delta, a.phi), (b.delta, b.phi), 0)
            .ok_or(NoBound::Motion)
    }

    fn equilibrium(&self, q: &Config) -> Result<Equilibrium, ShapeError> {
        rod_equilibrium(&self.solve(q)?)
    }

    /// With `require_stable`, stability can fail between two states that pass.
    fn shapes_checked_along_motions(&self) -> bool {
        self.require_stable
    }

    fn check_ranges(&self, delta: Interval, _phi: Interval) -> Result<(), ShapeError> {
        reachable(delta, self.length)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The crate's known unstable free-end equilibrium (end loads a1 = 0, a3 = 40: off the
    /// branch the solver follows) has no shape for a stable-only model; the branch's do.
    #[test]
    fn unstable_equilibria_are_refused() {
        let unstable = elastica::free_end_from_loads(1.0, 0.0, 40.0, 64).unwrap();
        let err = stable(&unstable).unwrap_err();
        assert!(
            matches!(err, ShapeError::Unstable { conjugate_point } if conjugate_point > 0.0 && conjugate_point < 1.0),
            "{err}"
        );
        assert!(err.to_string().contains("unstable"));
        let model = ElasticaModel::new(1.0, 64).unwrap().stable_only();
        let q = Config {
            x: 0.0,
            y: 0.0,
            theta: 0.0,
            span: 0.0,
            delta: 0.3,
            phi: 2.0,
        };
        assert!(model.requires_stability());
        stable(&model.solve(&q).unwrap()).unwrap();
    }
}
