//! Why a shape could not be computed, for every model.

use crate::num::Num;
use thiserror::Error;

/// Why a shape could not be computed. Every variant names the offending value and says
/// what would be accepted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ShapeError {
    /// A beam-model shape that cannot be computed (the beam crate's error).
    #[error(transparent)]
    Beam(#[from] beam::BeamError),
    /// An elastica asked to be extensible.
    #[error(
        "the elastica is an inextensible rod: set `extensible = false` (or drop --extensible), or use a beam model"
    )]
    ExtensibleElastica,
    /// The elastica crate's error (no equilibrium, an unreachable end, ...).
    #[error("{0}")]
    Elastica(Box<elastica::ElasticaError>),
    /// The equilibrium is unstable, and the model gives unstable ones no shape.
    #[error(
        "the equilibrium is unstable (a conjugate point at arc length {conjugate_point:.6}): \
         the object would snap to another shape; choose other end conditions (or, for an \
         object held at one end, drop require_stable)"
    )]
    Unstable {
        /// The arc length of the first conjugate point.
        conjugate_point: f64,
    },
    /// The curve touches itself, and the model forbids it.
    #[error(
        "the curve touches itself: its parts at arc lengths {first:.6} and {second:.6} come \
         {distance:.6} apart, within twice the radius {}; choose end conditions that \
         keep the loop open, or drop forbid_self_contact",
        Num(*.radius)
    )]
    SelfContact {
        /// Arc length of the first part.
        first: f64,
        /// Arc length of the second.
        second: f64,
        /// How far apart they come.
        distance: f64,
        /// The object's radius.
        radius: f64,
    },
    /// The robot's chain cannot be fitted (the fitting crate's reason).
    #[error("the robot's chain: {0}")]
    Chain(String),
    /// A robot's joint bends beyond its limit.
    #[error(
        "the robot's joint {joint} bends {angle:.6} rad, beyond its limit of {} rad: \
         choose a gentler deformation, more modules or a wider joint_limit",
        Num(*.limit)
    )]
    JointLimit {
        /// The joint (from the base).
        joint: usize,
        /// Its relative angle.
        angle: f64,
        /// The limit.
        limit: f64,
    },
    /// The contact model's sampler (a sample count it cannot take).
    #[error("the shape of an object that may rest on pegs: {0}")]
    ContactShape(String),
    /// The object cannot rest on a contact obstacle (the contacts crate's reason).
    #[error("the object cannot rest on contact obstacle {obstacle}: {why}")]
    Contact {
        /// The obstacle's index in the scene file.
        obstacle: usize,
        /// Why.
        why: String,
    },
    /// Resting on the peg would need a pulling reaction: no equilibrium.
    #[error(
        "resting on contact obstacle {obstacle} would need it to pull (reaction {reaction:e} \
         per unit EI): the object lifts off there, so this configuration has no equilibrium"
    )]
    ContactPulls {
        /// The obstacle's index in the scene file.
        obstacle: usize,
        /// The reaction per unit EI.
        reaction: f64,
    },
    /// The resting curve still enters its peg elsewhere.
    #[error(
        "resting on contact obstacle {obstacle}, the object still enters it ({depth:e} deep) \
         elsewhere: it would wrap around the peg, which is not modelled"
    )]
    ContactPenetrates {
        /// The obstacle's index in the scene file.
        obstacle: usize,
        /// How deep.
        depth: f64,
    },
    /// Two pegs at once.
    #[error(
        "the object would rest on contact obstacles {first} and {second} at once: one contact \
         at a time is modelled"
    )]
    TwoContacts {
        /// The first peg's index in the scene file.
        first: usize,
        /// The second's.
        second: usize,
    },
}

impl From<elastica::ElasticaError> for ShapeError {
    fn from(e: elastica::ElasticaError) -> ShapeError {
        ShapeError::Elastica(Box::new(e))
    }
}
