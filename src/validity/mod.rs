//! State and motion validity: is a configuration's curve clear of every obstacle and of
//! the workspace bounds by more than the object's radius, and is a motion between two
//! configurations clear all along?
//!
//! A state is checked on the polyline through the model's sample points, with the
//! clearance requirement raised by the model's bound on how far the true curve strays from
//! that polyline, so a valid state's *continuous* curve has clearance > radius. Thin
//! obstacles between samples are found because segments, not points, are tested. The
//! checker sees the shape only through [`ShapeModel`].

mod collision;
mod motion;
mod recheck;

pub use motion::{Certificate, Uncertified};
pub use recheck::{PathFault, recheck_path};

use collision::Collider;

use crate::geometry::Point;
use crate::model::ShapeError;
use crate::model::{ObjectModel, Sampled, ShapeModel};
use crate::scene::Scene;
use crate::settings::MotionCheck;
use crate::space::{Config, ConfigSpace};

/// Why a configuration is invalid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Invalidity {
    #[error("no shape: {0}")]
    Shape(#[from] ShapeError),
    #[error(
        "the object leaves the workspace on its {side} side (clearance {clearance:.6} needs > {required:.6})"
    )]
    OutOfBounds {
        side: &'static str,
        clearance: f64,
        required: f64,
    },
    #[error("the object hits obstacle {obstacle} (clearance {clearance:.6} needs > {required:.6})")]
    Collision {
        /// Index in the scene's `[[obstacles]]` list.
        obstacle: usize,
        clearance: f64,
        required: f64,
    },
}

/// Work done by a checker.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CheckCounts {
    /// Every shape checked, motion checks included.
    pub states: u64,
    pub motions: u64,
}

/// State and motion validity ("the local planner"), as the planners see it.
pub trait Validity {
    fn check_state(&mut self, q: &Config) -> Result<(), Invalidity>;
    /// Whether the state is valid: [`Validity::check_state`] without finding out why not
    /// (cheaper for invalid states).
    fn is_valid(&mut self, q: &Config) -> bool;
    /// Whether the motion from a valid `a` to `b` is valid, by the search's motion check.
    fn check_motion(&mut self, a: &Config, b: &Config) -> bool;
    /// Certifies the motion from a valid `a` to `b`: the whole continuous curve keeps
    /// clearance all along.
    ///
    /// # Errors
    /// Why it could not be certified.
    fn certify(&mut self, a: &Config, b: &Config) -> Result<Certificate, Uncertified>;
    /// Whether the motion from a valid `a` to `b` is certified valid (what a certified
    /// search's [`Validity::check_motion`] is).
    fn check_certified(&mut self, a: &Config, b: &Config) -> bool;
    fn counts(&self) -> CheckCounts;
}

/// The validity checker of one scene, for one shape model.
pub struct ValidityChecker<'s, M = ObjectModel> {
    scene: &'s Scene,
    model: M,
    space: ConfigSpace,
    collider: Collider<'s>,
    /// Largest displacement of any curve point between two checked shapes (discrete).
    resolution: f64,
    /// Whether [`Validity::check_motion`] certifies motions (else it checks them at the
    /// resolution, as the lazy and discrete searches do).
    certify_motions: bool,
    /// Scratch: the local and placed sample points of the state being checked, and the
    /// placed points of a motion's states.
    local: Vec<Point>,
    world: Vec<Point>,
    pool: Vec<Vec<Point>>,
    queue: Vec<(usize, usize)>,
    /// Past it, long motion checks give up (as invalid): the run's time limit.
    deadline: Option<std::time::Instant>,
    /// Work done so far.
    pub counts: CheckCounts,
}

impl<'s> ValidityChecker<'s, ObjectModel> {
    /// The checker of `scene` with its own model and motion check (the lazy search checks
    /// motions at the resolution; [`ValidityChecker::certify`] certifies them).
    ///
    /// # Errors
    /// When the scene's object cannot form shapes (a loaded scene always can).
    pub fn new(scene: &'s Scene) -> Result<ValidityChecker<'s, ObjectModel>, ShapeError> {
        Ok(ValidityChecker::with_model(scene, scene.model()?))
    }
}

impl<'s, M: ShapeModel> ValidityChecker<'s, M> {
    /// The checker of `scene` for the shape model `model`.
    pub fn with_model(scene: &'s Scene, model: M) -> ValidityChecker<'s, M> {
        let samples = model.samples();
        ValidityChecker {
            scene,
            space: scene.space(),
            collider: Collider::new(scene),
            resolution: scene.planner.resolution,
            certify_motions: scene.planner.motion_check == MotionCheck::Certified,
            model,
            local: Vec::with_capacity(samples),
            world: Vec::with_capacity(samples),
            pool: Vec::new(),
            queue: Vec::new(),
            deadline: None,
            counts: CheckCounts::default(),
        }
    }

    /// The same checker, giving up long motion checks past `deadline` (a motion given up
    /// is reported invalid, or uncertified: never valid).
    pub fn with_deadline(mut self, deadline: Option<std::time::Instant>) -> Self {
        self.deadline = deadline;
        self
    }

    /// Whether the deadline has passed, looked at once every 16 states: a clock read
    /// (~25 ns) is small beside 16 states even of the cheapest model, and a state of a
    /// large robot can take milliseconds (a 10 000-module fit: ~3 ms), so that 256 of them
    /// overran a time limit by most of a second.
    fn past_deadline(&self) -> bool {
        self.counts.states.is_multiple_of(16)
            && self
                .deadline
                .is_some_and(|d| std::time::Instant::now() >= d)
    }

    /// The same checker with motions checked as `mode` says during a search.
    pub fn with_motion_check(mut self, mode: MotionCheck) -> Self {
        self.certify_motions = mode == MotionCheck::Certified;
        self
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    /// `Ok(())` when the state's curve keeps clearance > radius; else why not.
    pub fn check_state(&mut self, q: &Config) -> Result<(), Invalidity> {
        self.margin(q, 0.0).map(|_| ())
    }

    /// Whether the state's curve keeps clearance > radius (what [`ValidityChecker::check_state`]
    /// says, without measuring the clearance of a collision).
    pub fn is_valid(&mut self, q: &Config) -> bool {
        let mut world = std::mem::take(&mut self.world);
        let valid = self.clear_into(q, &mut world);
        self.world = world;
        valid
    }

    /// [`ValidityChecker::is_valid`], leaving the state's placed points in `world`.
    fn clear_into(&mut self, q: &Config, world: &mut Vec<Point>) -> bool {
        self.place(q, world)
            .is_ok_and(|sampled| self.collider.clear(world, self.required(sampled)))
    }

    /// The state's clearance margin: clearance of the continuous curve minus the radius,
    /// capped at `cutoff` (farther obstacles are not looked at). `Err` when it is not
    /// positive.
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
        self.scene.object.radius + sampled.chord_gap + self.scene.precision
    }
}

impl<M: ShapeModel> Validity for ValidityChecker<'_, M> {
    fn check_state(&mut self, q: &Config) -> Result<(), Invalidity> {
        ValidityChecker::check_state(self, q)
    }
    fn is_valid(&mut self, q: &Config) -> bool {
        ValidityChecker::is_valid(self, q)
    }
    fn check_motion(&mut self, a: &Config, b: &Config) -> bool {
        self.counts.motions += 1;
        if self.certify_motions {
            self.check_certified(a, b)
        } else {
            self.check_discrete(a, b)
        }
    }
    fn certify(&mut self, a: &Config, b: &Config) -> Result<Certificate, Uncertified> {
        self.counts.motions += 1;
        ValidityChecker::certify(self, a, b)
    }
    fn check_certified(&mut self, a: &Config, b: &Config) -> bool {
        self.counts.motions += 1;
        ValidityChecker::check_certified(self, a, b)
    }
    fn counts(&self) -> CheckCounts {
        self.counts
    }
}
