//! The contract between a shape model and the rest of the program: [`ShapeModel`], what
//! its methods return, and the questions asked of every model.

use super::{ActiveContact, ShapeError};
use crate::geometry::{Point, place};
use crate::space::{Config, Interval};

/// What the rest of the program needs from a shape model.
///
/// The contract, for every model:
/// - A configuration `q` gives at most one shape (an equilibrium), deterministically: the
///   same `q` gives the same points on every machine. Where it has none (no equilibrium, an
///   unstable one, a joint beyond its limit...) every method says why with a
///   [`ShapeError`].
/// - The curve is returned in the object's local frame (the clamped end at the origin, the
///   clamped tangent along +x). A shape may depend on all of `q`, the clamp's place and
///   heading in the world included (an object resting on the scene's pegs does; a weight
///   would make it depend on `theta0`): methods take the whole configuration.
/// - [`ShapeModel::energy`] is the object's energy in units of `EI / 2`: the curvature
///   energy `CE = integral kappa^2 ds`, plus, for a model with a potential (a weight), twice
///   its potential energy over `EI`. Planners minimise it and recordings plot it.
/// - [`ShapeModel::motion_bound`] bounds how far points move in the local frame while the
///   configuration moves, or says that it cannot ([`NoBound`]): certification asks nothing
///   else of a model.
///
/// # Example
/// ```
/// use beamplan::model::{ModelKind, ObjectDescription, ObjectModel, ShapeModel};
/// use beamplan::space::Config;
/// let model = ObjectModel::new(&ObjectDescription::new(ModelKind::KohLiu, 1.0)).unwrap();
/// let q = Config::from_array([0.0, 0.0, 0.0, 0.3, 0.5]);
/// let mut points = Vec::new();
/// let sampled = model.sample_into(&q, &mut points).unwrap();
/// assert_eq!(points.len(), model.samples());
/// assert!((points.last().unwrap().y - 0.3).abs() < 1e-12);
/// assert!(sampled.chord_gap > 0.0 && model.energy(&q).unwrap() > 0.0);
/// // A small change of the deformation moves no point farther than the bound.
/// let bound = model.motion_bound(&q, &Config { delta: 0.31, ..q }).unwrap();
/// assert!(bound.travel < 0.05);
/// ```
pub trait ShapeModel {
    /// How many points [`ShapeModel::sample_into`] gives.
    fn samples(&self) -> usize;

    /// Replaces `out` with the curve's sample points (first the clamped end at the
    /// origin, last the free end) and returns how far the continuous curve can stray from
    /// the polyline through them. The hot path of every state check.
    ///
    /// # Errors
    /// When the configuration has no shape in this model.
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError>;

    /// [`ShapeModel::sample_into`] with the points placed in the world at `q`'s clamp
    /// (`p + R(theta) P`) into `world`; `local` is scratch. A model may do both in one
    /// pass (the graph models do: the same points, bit for bit).
    ///
    /// # Errors
    /// As [`ShapeModel::sample_into`].
    fn sample_placed_into(
        &self,
        q: &Config,
        local: &mut Vec<Point>,
        world: &mut Vec<Point>,
    ) -> Result<Sampled, ShapeError> {
        let sampled = self.sample_into(q, local)?;
        let frame = q.theta.sin_cos();
        world.clear();
        world.extend(local.iter().map(|p| place(p, q.x, q.y, frame)));
        Ok(sampled)
    }

    /// `points` points along the curve, equally spaced in arc length, for drawing and
    /// output (a robot: its joints, whatever `points` asks).
    ///
    /// # Errors
    /// As [`ShapeModel::sample_into`], or fewer than 2 points.
    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError>;

    /// The object's energy in units of `EI / 2` (see the trait's contract): the curvature
    /// energy, plus twice the potential energy over `EI` for a model that has one.
    ///
    /// # Errors
    /// As [`ShapeModel::sample_into`].
    fn energy(&self, q: &Config) -> Result<f64, ShapeError>;

    /// Bounds on the curve's motion in its local frame while the configuration moves
    /// linearly from `a` to `b` (a motion or any part of one: the bounds of a part never
    /// exceed those of the whole, so they tighten as the part shrinks). Both ends must have
    /// shapes.
    ///
    /// # Errors
    /// [`NoBound::Model`] when the model has no bound for any motion (its motions can only
    /// be checked at the resolution), [`NoBound::Motion`] when this motion has none (e.g.
    /// no equilibrium somewhere along it).
    fn motion_bound(&self, a: &Config, b: &Config) -> Result<MotionBound, NoBound>;

    /// Whether every deformation in the ranges can have a shape, as far as can be told
    /// without solving for one (e.g. `|phi| < pi/2` for the graph models).
    ///
    /// # Errors
    /// The first end condition of the ranges that cannot.
    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError>;

    /// Whether a state can have no shape for reasons no motion bound covers (no stable
    /// equilibrium between two that have one): certifying a motion then also checks its
    /// states at the resolution, as the discrete check does.
    fn shapes_checked_along_motions(&self) -> bool {
        false
    }

    /// Everything the model can say about `q`'s equilibrium beyond its points: span, arc
    /// length, energy, the loads holding it and, where the model has a stability test, its
    /// stability (`beamplan shape` reports it).
    ///
    /// # Errors
    /// As [`ShapeModel::sample_into`].
    fn equilibrium(&self, q: &Config) -> Result<Equilibrium, ShapeError>;

    /// For an object that may rest on contact obstacles: what `q` rests on (empty when it
    /// rests on none, or has no shape); `None` for a model without contacts.
    fn contacts(&self, _q: &Config) -> Option<Vec<ActiveContact>> {
        None
    }

    /// For an object held at both ends: the outlines of both grippers in the world at `q`
    /// (each an open jaw of 4 points: the clamp's, then the far one's); `None` otherwise.
    fn grippers(&self, _q: &Config) -> Option<[[Point; 4]; 2]> {
        None
    }

    /// For a model with a stability test that recordings should plot (an object held at
    /// both ends): the stability margin of `q`'s equilibrium (positive when stable, 0 when
    /// unstable), or `None` where it has none.
    fn stability_margin(&self, _q: &Config) -> Option<f64> {
        None
    }
}

/// A reference to a model is the model (checkers borrow a scene's model).
impl<T: ShapeModel + ?Sized> ShapeModel for &T {
    fn samples(&self) -> usize {
        (**self).samples()
    }
    #[inline]
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError> {
        (**self).sample_into(q, out)
    }
    #[inline]
    fn sample_placed_into(
        &self,
        q: &Config,
        local: &mut Vec<Point>,
        world: &mut Vec<Point>,
    ) -> Result<Sampled, ShapeError> {
        (**self).sample_placed_into(q, local, world)
    }
    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError> {
        (**self).curve(q, points)
    }
    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        (**self).energy(q)
    }
    #[inline]
    fn motion_bound(&self, a: &Config, b: &Config) -> Result<MotionBound, NoBound> {
        (**self).motion_bound(a, b)
    }
    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError> {
        (**self).check_ranges(delta, phi)
    }
    fn shapes_checked_along_motions(&self) -> bool {
        (**self).shapes_checked_along_motions()
    }
    fn equilibrium(&self, q: &Config) -> Result<Equilibrium, ShapeError> {
        (**self).equilibrium(q)
    }
    fn contacts(&self, q: &Config) -> Option<Vec<ActiveContact>> {
        (**self).contacts(q)
    }
    fn grippers(&self, q: &Config) -> Option<[[Point; 4]; 2]> {
        (**self).grippers(q)
    }
    fn stability_margin(&self, q: &Config) -> Option<f64> {
        (**self).stability_margin(q)
    }
}

/// What [`ShapeModel::sample_into`] says about the sampled curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampled {
    /// No point of the continuous curve is farther than this from the polyline through the
    /// samples.
    pub chord_gap: f64,
}

/// Bounds on the curve's motion in its local frame while its deformation changes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionBound {
    /// No point of the curve is farther than this from the clamped end, all along.
    pub reach: f64,
    /// No point of the curve (matched by its parameter along the curve) moves more than
    /// this over the whole change.
    pub travel: f64,
}

/// Why [`ShapeModel::motion_bound`] has no bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum NoBound {
    /// The model bounds no motion; the message says why, in words a user can act on.
    #[error("{0}")]
    Model(&'static str),
    /// This motion has no bound (e.g. no equilibrium somewhere along it).
    #[error("no displacement bound for this motion (no equilibrium somewhere along it)")]
    Motion,
}

/// The loads holding an equilibrium (unit bending stiffness `EI`): what the clamp exerts on
/// the object and what acts at the far end, in the local frame. The beams' are the
/// small-deflection reading (moment `EI v''`, shear `EI v'''`); the elastica's are exact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads {
    /// Force of the clamp on the object.
    pub clamp_force: [f64; 2],
    /// Moment of the clamp on the object.
    pub clamp_moment: f64,
    /// Force on the far end.
    pub tip_force: [f64; 2],
    /// Moment on the far end.
    pub tip_moment: f64,
}

/// Whether an equilibrium is stable (a strict local minimum of the energy).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stability {
    /// No conjugate point: `margin` is positive (the far end's Jacobi determinant over the
    /// straight rod's).
    Stable {
        /// How far from losing stability (1 for the straight rod).
        margin: f64,
    },
    /// The arc length of the first conjugate point.
    Unstable {
        /// Arc length from the clamp.
        conjugate_point: f64,
    },
}

/// A configuration's equilibrium as [`ShapeModel::equilibrium`] describes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// The far end's local x.
    pub span: f64,
    /// The curve's arc length.
    pub arc_length: f64,
    /// As [`ShapeModel::energy`].
    pub energy: f64,
    /// The loads holding the shape.
    pub loads: Loads,
    /// `None` for models without a stability test (the beams minimise their own energy).
    pub stability: Option<Stability>,
}

/// `Err(why)` when `model` bounds no motion (asked of the motion from `at` to itself): its
/// motions can then be checked at the resolution only, never certified. The one place
/// that tells.
///
/// # Errors
/// The model's reason ([`NoBound::Model`]).
pub fn motion_bounds(model: &(impl ShapeModel + ?Sized), at: &Config) -> Result<(), &'static str> {
    match model.motion_bound(at, at) {
        Err(NoBound::Model(why)) => Err(why),
        _ => Ok(()),
    }
}

/// The curve of `q` in workspace coordinates: `points` points equally spaced in arc
/// length, from the clamped end to the free end (a robot: its joints).
///
/// # Errors
/// When `q` has no shape for `model`, or `points < 2`.
pub fn world_curve(
    model: &(impl ShapeModel + ?Sized),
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
