//! State and motion validity: is a configuration's curve clear of every obstacle and of
//! the workspace bounds by more than the object's radius, and is a motion between two
//! configurations clear all along?
//!
//! As in OMPL, state validity and motion validation are apart: a [`StateChecker`] checks
//! states of one [`Problem`] for one shape model, and a [`MotionValidator`] checks motions
//! with it: [`DiscreteMotion`] at the resolution, [`CertifiedMotion`] by conservative
//! advancement on the model's motion bounds. A [`Checker`] pairs the two for the planners,
//! which see only [`Validity`].
//!
//! A state is checked on the polyline through the model's sample points, with the
//! clearance requirement raised by the model's bound on how far the true curve strays from
//! that polyline, so a valid state's *continuous* curve has clearance > radius. Thin
//! obstacles between samples are found because segments, not points, are tested. The
//! checker sees the shape only through [`ShapeModel`].

mod collision;
mod index;
mod motion;
mod obstacle;
mod recheck;
mod simplicity;

pub use index::{EDGES_PER_LEAF, Leaf, ObstacleIndex, convex_contains};
pub use motion::{Certificate, CertifiedMotion, DiscreteMotion, MotionValidator, Uncertified};
pub use obstacle::{Obstacle, ObstacleKind, PolygonFault, check_simple_polygon};
pub use recheck::{PathFault, recheck_path};

use collision::Collider;

use crate::geometry::Point;
use crate::model::{ObjectDescription, Sampled, ShapeError, ShapeModel};
use crate::space::{Config, Workspace};

/// What validity needs to know of a planning problem, and nothing else: where the object
/// may be, what it must keep clear of and by how much, and how finely motions are checked.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The box the whole object stays inside.
    pub workspace: Workspace,
    /// The obstacles, in the scene file's order (contact pegs among them: those are the
    /// shape model's, not checked for collision).
    pub obstacles: Vec<Obstacle>,
    /// The object's half-thickness: clearance must exceed it.
    pub radius: f64,
    /// How much rounding can shift a computed distance at this problem's coordinates: the
    /// clearance every check requires is raised by it, so precision loss fails safe.
    pub precision: f64,
    /// Largest motion of any point of the curve between two checked shapes.
    pub resolution: f64,
    /// The obstacles indexed for collision queries.
    index: ObstacleIndex,
}

impl Problem {
    /// The problem of `object` among `obstacles` in `workspace`, with motions checked at
    /// `resolution`; the obstacles are indexed for segments of the object's sample spacing.
    pub fn new(
        workspace: Workspace,
        obstacles: Vec<Obstacle>,
        object: &ObjectDescription,
        resolution: f64,
    ) -> Problem {
        // Distances come from coordinates of at most this magnitude; a few dozen roundings
        // of it bound their error.
        let magnitude = obstacles
            .iter()
            .flat_map(|o| o.outline(4))
            .chain([workspace.min, workspace.max])
            .map(|p| p.coords.amax())
            .fold(object.length, f64::max);
        Problem {
            workspace,
            // The polyline's segments, and the clearance they need.
            index: ObstacleIndex::new(
                &obstacles,
                object.length / object.samples as f64 + 2.0 * object.radius,
            ),
            obstacles,
            radius: object.radius,
            precision: 64.0 * f64::EPSILON * magnitude,
            resolution,
        }
    }

    /// The obstacles as the collision checks query them.
    pub fn index(&self) -> &ObstacleIndex {
        &self.index
    }
}

/// Why a configuration is invalid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Invalidity {
    /// The configuration has no shape.
    #[error("no shape: {0}")]
    Shape(#[from] ShapeError),
    /// Some point comes too close to a side of the workspace.
    #[error(
        "the object leaves the workspace on its {side} side (clearance {clearance:.6} needs > {required:.6})"
    )]
    OutOfBounds {
        /// `left`, `bottom`, `right` or `top`.
        side: &'static str,
        /// The curve's clearance to that side.
        clearance: f64,
        /// The clearance it needs (radius, chord gap and rounding).
        required: f64,
    },
    /// Some point comes too close to an obstacle.
    #[error("the object hits obstacle {obstacle} (clearance {clearance:.6} needs > {required:.6})")]
    Collision {
        /// Index in the scene's `[[obstacles]]` list.
        obstacle: usize,
        /// The curve's clearance to it.
        clearance: f64,
        /// The clearance it needs.
        required: f64,
    },
}

/// Work done by a checker.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CheckCounts {
    /// Every shape checked, motion checks included.
    pub states: u64,
    /// Motions checked or certified.
    pub motions: u64,
}

/// State and motion validity ("the local planner"), as the planners see it.
pub trait Validity {
    /// `Ok(())` when the state is valid; else why not.
    ///
    /// # Errors
    /// Why the state is invalid.
    fn check_state(&mut self, q: &Config) -> Result<(), Invalidity>;
    /// Whether the state is valid: [`Validity::check_state`] without finding out why not
    /// (cheaper for invalid states).
    fn is_valid(&mut self, q: &Config) -> bool;
    /// Whether the motion from a valid `a` to `b` is valid, by the motion validator's check.
    fn check_motion(&mut self, a: &Config, b: &Config) -> bool;
    /// The work done so far.
    fn counts(&self) -> CheckCounts;
}

/// A [`Validity`] that certifies motions: what a lazy search's path and the work after it
/// are checked with.
pub trait Certify: Validity {
    /// Certifies the motion from a valid `a` to `b`: the whole continuous curve keeps
    /// clearance all along.
    ///
    /// # Errors
    /// Why it could not be certified.
    fn certify(&mut self, a: &Config, b: &Config) -> Result<Certificate, Uncertified>;
}

/// State validity of one [`Problem`] for one shape model (OMPL's state validity checker).
pub struct StateChecker<'p, M> {
    problem: &'p Problem,
    model: M,
    collider: Collider<'p>,
    /// Scratch: the local and placed sample points of the state being checked.
    local: Vec<Point>,
    world: Vec<Point>,
    /// Work done so far.
    pub counts: CheckCounts,
}

impl<'p, M: ShapeModel> StateChecker<'p, M> {
    /// The state checker of `problem` for the shape model `model` (a reference to a model
    /// is a model too).
    pub fn new(problem: &'p Problem, model: M) -> StateChecker<'p, M> {
        let samples = model.samples();
        StateChecker {
            problem,
            collider: Collider::new(problem),
            model,
            local: Vec::with_capacity(samples),
            world: Vec::with_capacity(samples),
            counts: CheckCounts::default(),
        }
    }

    /// The shape model.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The problem.
    pub fn problem(&self) -> &'p Problem {
        self.problem
    }

    /// `Ok(())` when the state's curve keeps clearance > radius; else why not.
    ///
    /// # Errors
    /// Why the state is invalid.
    pub fn check_state(&mut self, q: &Config) -> Result<(), Invalidity> {
        self.margin(q, 0.0).map(|_| ())
    }

    /// Whether the state's curve keeps clearance > radius (what
    /// [`StateChecker::check_state`] says, without measuring the clearance of a collision).
    pub fn is_valid(&mut self, q: &Config) -> bool {
        let mut world = std::mem::take(&mut self.world);
        let valid = self.clear_into(q, &mut world);
        self.world = world;
        valid
    }

    /// [`StateChecker::is_valid`], leaving the state's placed points in `world`.
    fn clear_into(&mut self, q: &Config, world: &mut Vec<Point>) -> bool {
        self.place(q, world)
            .is_ok_and(|sampled| self.collider.clear(world, self.required(sampled)))
    }

    /// The state's clearance margin: clearance of the continuous curve minus the radius,
    /// capped at `cutoff` (farther obstacles are not looked at).
    ///
    /// # Errors
    /// Why the state is invalid (its margin is not positive).
    pub fn margin(&mut self, q: &Config, cutoff: f64) -> Result<f64, Invalidity> {
        let mut world = std::mem::take(&mut self.world);
        let result = self
            .place(q, &mut world)
            .and_then(|sampled| self.collider.margin(&world, self.required(sampled), cutoff));
        self.world = world;
        result
    }

    /// Counts a state and places its sample points in `world`.
    fn place(&mut self, q: &Config, world: &mut Vec<Point>) -> Result<Sampled, Invalidity> {
        self.counts.states += 1;
        Ok(self.model.sample_placed_into(q, &mut self.local, world)?)
    }

    /// The clearance the polyline of a state sampled as `sampled` needs.
    fn required(&self, sampled: Sampled) -> f64 {
        self.problem.radius + sampled.chord_gap + self.problem.precision
    }
}

/// A [`StateChecker`] and a [`MotionValidator`]: the [`Validity`] planners search with.
pub struct Checker<'p, M, V> {
    /// The states' checker (and the work counts).
    pub states: StateChecker<'p, M>,
    /// How motions are checked.
    pub motions: V,
}

impl<'p, M: ShapeModel, V: MotionValidator> Checker<'p, M, V> {
    /// `states` with motions checked by `motions`.
    pub fn new(states: StateChecker<'p, M>, motions: V) -> Checker<'p, M, V> {
        Checker { states, motions }
    }

    /// The same states' checker (and counts) with motions checked by `motions`.
    pub fn with_motions<W: MotionValidator>(self, motions: W) -> Checker<'p, M, W> {
        Checker {
            states: self.states,
            motions,
        }
    }
}

impl<M: ShapeModel, V: MotionValidator> Validity for Checker<'_, M, V> {
    fn check_state(&mut self, q: &Config) -> Result<(), Invalidity> {
        self.states.check_state(q)
    }
    fn is_valid(&mut self, q: &Config) -> bool {
        self.states.is_valid(q)
    }
    fn check_motion(&mut self, a: &Config, b: &Config) -> bool {
        self.states.counts.motions += 1;
        self.motions.check(&mut self.states, a, b)
    }
    fn counts(&self) -> CheckCounts {
        self.states.counts
    }
}

impl<M: ShapeModel> Certify for Checker<'_, M, CertifiedMotion> {
    fn certify(&mut self, a: &Config, b: &Config) -> Result<Certificate, Uncertified> {
        self.states.counts.motions += 1;
        self.motions.certify(&mut self.states, a, b)
    }
}
