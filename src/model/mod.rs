//! Shape models: the one seam between a model of the object's shape and the rest of the
//! program. Validity, planning, recordings, pictures and the command line see a model only
//! through [`ShapeModel`] (and the few questions [`ObjectModel`] answers for all models);
//! none of them names a model.
//!
//! This file is the one list: [`ObjectModel`] names every model, and [`ObjectModel::new`]
//! is the one place that builds one from an [`ObjectDescription`] (what a scene file or
//! the command line says about the object). The contract every model meets is
//! [`ShapeModel`] (`contract.rs`). Adding a model: implement [`ShapeModel`] in a file of
//! this module, and here add its `mod` line, a variant of [`ObjectModel`] (and its arm in
//! `each_model!`), and its arm in the factory: a new [`ModelKind`] name for a new curve
//! model, or a new [`ObjectDescription`] field for a wrapper such as a robot or contact
//! pegs (the scene file's key for it is in `scene/file.rs`). `docs/architecture.md` walks
//! through it.

mod chain;
mod contact;
mod contract;
mod elastica;
mod error;
mod fitting;
mod graph;
mod held;
pub mod supports;

use std::fmt;
use std::str::FromStr;

/// Which equilibrium an object held at both ends takes, where a pose has two.
pub use ::elastica::HeldBranch;
pub use chain::ChainModel;
pub use contact::{ActiveContact, ContactModel, ContactPeg, Resting};
pub use contract::{
    Equilibrium, Loads, MotionBound, NoBound, Sampled, ShapeModel, Stability, motion_bounds,
    world_curve,
};
pub use elastica::ElasticaModel;
pub use error::ShapeError;
pub use fitting::{ElasticaCurve, ModelCurve};
pub use graph::GraphModel;
pub use held::HeldModel;

/// The analytic beam as a fitting curve (the robot's chain is fitted onto it).
pub use chainfit::BeamCurve;

use beamplan_contacts::Peg;

use crate::geometry::Point;
use crate::space::{Config, Interval};
use beam::BeamModel;

/// The curve models a scene's `object.model` can name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ModelKind {
    /// The paper's Eq. (18).
    #[default]
    KohLiu,
    /// The exact small-deflection optimum (Eq. 32).
    Cubic,
    /// The exact large-deflection rod (the Euler elastica).
    Elastica,
}

impl ModelKind {
    /// Every curve model, in the order messages list them.
    pub const ALL: [ModelKind; 3] = [ModelKind::KohLiu, ModelKind::Cubic, ModelKind::Elastica];

    /// The name used in scene files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::KohLiu => "koh-liu",
            ModelKind::Cubic => "cubic",
            ModelKind::Elastica => "elastica",
        }
    }

    /// The analytic beam this curve model is, if it is one (supports and surfaces are
    /// modelled for those).
    pub fn beam(self) -> Option<BeamModel> {
        match self {
            ModelKind::KohLiu => Some(BeamModel::KohLiu),
            ModelKind::Cubic => Some(BeamModel::Cubic),
            ModelKind::Elastica => None,
        }
    }
}

impl fmt::Display for ModelKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A model name that is not one of [`ModelKind::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown model \"{0}\": use \"koh-liu\", \"cubic\" or \"elastica\"")]
pub struct UnknownModel(pub String);

impl FromStr for ModelKind {
    type Err = UnknownModel;
    fn from_str(s: &str) -> Result<ModelKind, UnknownModel> {
        ModelKind::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownModel(s.to_string()))
    }
}

impl clap::ValueEnum for ModelKind {
    fn value_variants<'a>() -> &'a [Self] {
        &ModelKind::ALL
    }
    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.name()))
    }
}

/// The model of one object: the one list of models (built by [`ObjectModel::new`]).
#[derive(Debug, Clone)]
pub enum ObjectModel {
    /// An analytic beam (Koh-Liu or cubic): a graph over the local x axis.
    Graph(GraphModel),
    /// The free-end elastica.
    Elastica(ElasticaModel),
    /// An object held at both ends (the held elastica).
    Held(HeldModel),
    /// A hyper-redundant robot fitted onto another model's curves.
    Chain(Box<ChainModel>),
    /// The cubic resting on a scene's contact pegs.
    Contact(Box<ContactModel>),
}

/// `$body` with `$m` bound to the model inside each variant.
macro_rules! each_model {
    ($self:expr, $m:ident => $body:expr) => {
        match $self {
            ObjectModel::Graph($m) => $body,
            ObjectModel::Elastica($m) => $body,
            ObjectModel::Held($m) => $body,
            ObjectModel::Chain($m) => $body,
            ObjectModel::Contact($m) => $body,
        }
    };
}

impl ObjectModel {
    /// The model an object description asks for: the one factory.
    ///
    /// Held at both ends: the held elastica (on its branch, optionally forbidding
    /// self-contact). Otherwise the curve model (`koh-liu`, `cubic`, or `elastica`, stable
    /// only when `require_stable`), carried by a robot's chain when there is a robot, or
    /// resting on the contact pegs when there are any.
    ///
    /// # Errors
    /// An unusable length or sample count, an extensible elastica, a robot without
    /// modules or with an unusable joint limit, or a contact peg the object cannot rest on.
    pub fn new(object: &ObjectDescription) -> Result<ObjectModel, ShapeError> {
        build(object)
    }

    /// A robot of `modules` equal modules (no joint limit) fitted onto this object's curve
    /// (a robot's own curve, for a robot): what `plan --record-chain` draws.
    ///
    /// # Errors
    /// No modules.
    pub fn robot_on_curve(&self, modules: usize) -> Result<ChainModel, ShapeError> {
        let curve = match self {
            ObjectModel::Chain(robot) => robot.curve_model().clone(),
            curve => curve.clone(),
        };
        ChainModel::new(curve, modules, None)
    }
}

impl ObjectModel {
    /// The model of an object that may rest on contact obstacles, for callers that need
    /// its resting shapes themselves ([`ContactModel::rest`]); `None` for other objects.
    pub fn contact_model(&self) -> Option<&ContactModel> {
        match self {
            ObjectModel::Contact(m) => Some(m),
            _ => None,
        }
    }
}

impl ShapeModel for ObjectModel {
    fn samples(&self) -> usize {
        each_model!(self, m => m.samples())
    }
    #[inline]
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError> {
        each_model!(self, m => m.sample_into(q, out))
    }
    #[inline]
    fn sample_placed_into(
        &self,
        q: &Config,
        local: &mut Vec<Point>,
        world: &mut Vec<Point>,
    ) -> Result<Sampled, ShapeError> {
        each_model!(self, m => m.sample_placed_into(q, local, world))
    }
    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError> {
        each_model!(self, m => m.curve(q, points))
    }
    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        each_model!(self, m => m.energy(q))
    }
    #[inline]
    fn motion_bound(&self, a: &Config, b: &Config) -> Result<MotionBound, NoBound> {
        each_model!(self, m => m.motion_bound(a, b))
    }
    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError> {
        each_model!(self, m => m.check_ranges(delta, phi))
    }
    fn shapes_checked_along_motions(&self) -> bool {
        each_model!(self, m => m.shapes_checked_along_motions())
    }
    fn equilibrium(&self, q: &Config) -> Result<Equilibrium, ShapeError> {
        each_model!(self, m => m.equilibrium(q))
    }
    fn contacts(&self, q: &Config) -> Option<Vec<ActiveContact>> {
        each_model!(self, m => m.contacts(q))
    }
    fn grippers(&self, q: &Config) -> Option<[[Point; 4]; 2]> {
        each_model!(self, m => m.grippers(q))
    }
    fn stability_margin(&self, q: &Config) -> Option<f64> {
        each_model!(self, m => m.stability_margin(q))
    }
}

/// How the object is held: the scene's `object.held`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Held {
    /// Clamped at one end, the other free: `q = [x0, y0, theta0, delta, phi]`.
    #[default]
    One,
    /// Held by two grippers: `q = [x0, y0, theta0, span, delta, phi]`, the second
    /// gripper's pose relative to the first.
    Both,
}

impl Held {
    /// The name used in scene and path files.
    pub fn name(self) -> &'static str {
        match self {
            Held::One => "one",
            Held::Both => "both",
        }
    }
}

/// The names of `object.branch` (and `shape --branch`), the default first.
pub const BRANCHES: [(&str, HeldBranch); 3] = [
    ("upper", HeldBranch::Upper),
    ("lower", HeldBranch::Lower),
    ("least-energy", HeldBranch::LeastEnergy),
];

/// The branch called `name` in [`BRANCHES`].
pub fn branch_named(name: &str) -> Option<HeldBranch> {
    BRANCHES.iter().find(|(n, _)| *n == name).map(|&(_, b)| b)
}

/// `branch`'s name in [`BRANCHES`].
pub fn branch_name(branch: HeldBranch) -> &'static str {
    BRANCHES
        .iter()
        .find(|(_, b)| *b == branch)
        .map_or("upper", |&(n, _)| n)
}

/// A hyper-redundant robot (a scene's `[robot]` table): equal rigid modules (width
/// `2 radius`, round ends) fitted onto the object's curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotSpec {
    /// How many modules.
    pub modules: usize,
    /// Every relative joint angle within `[-limit, limit]` radians.
    pub joint_limit: Option<f64>,
}

/// The outline of an obstacle the object may rest on, in world coordinates.
#[derive(Debug, Clone, PartialEq)]
pub enum ContactShape {
    /// A round peg.
    Round {
        /// Its centre.
        center: Point,
        /// Its radius.
        radius: f64,
    },
    /// A convex block: its corners, counter-clockwise.
    Block {
        /// The corners.
        corners: Vec<Point>,
    },
}

/// An obstacle the object may rest on (a scene's `contact = true`).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactObstacle {
    /// Its index in the scene file's `[[obstacles]]` list (messages and path files name it).
    pub obstacle: usize,
    /// Its outline.
    pub shape: ContactShape,
}

/// Everything that decides the object's model: its size, its curve model, how it is held,
/// and what carries it or what it may rest on.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectDescription {
    /// Arc length (inextensible) or span (extensible).
    pub length: f64,
    /// Half-thickness: clearance to obstacles and bounds must exceed it.
    pub radius: f64,
    /// The curve model.
    pub model: ModelKind,
    /// Whether `length` is the span rather than the arc length (the beams only).
    pub extensible: bool,
    /// Points along the curve for collision checks.
    pub samples: usize,
    /// Held at one end (the far end free) or at both (two grippers).
    pub held: Held,
    /// Unstable equilibria have no shape (always true for scenes held at both ends: an
    /// unstable equilibrium is not where a held cable rests).
    pub require_stable: bool,
    /// A curve that touches itself has no shape (held at both ends).
    pub forbid_self_contact: bool,
    /// Which equilibrium a pose held at both ends has, where it has two.
    pub branch: HeldBranch,
    /// A robot fitted onto the curve, planned instead of the curve itself.
    pub robot: Option<RobotSpec>,
    /// Obstacles the object may rest on.
    pub contacts: Vec<ContactObstacle>,
}

impl ObjectDescription {
    /// Points along the curve unless told otherwise.
    pub const DEFAULT_SAMPLES: usize = 64;

    /// An inextensible object of `length` with the curve model `model`, held at one end,
    /// of radius 0 and the default sample count, carried by nothing and resting on nothing.
    pub fn new(model: ModelKind, length: f64) -> ObjectDescription {
        ObjectDescription {
            length,
            radius: 0.0,
            model,
            extensible: false,
            samples: Self::DEFAULT_SAMPLES,
            held: Held::One,
            require_stable: false,
            forbid_self_contact: false,
            branch: HeldBranch::Upper,
            robot: None,
            contacts: Vec::new(),
        }
    }
}

/// [`ObjectModel::new`].
fn build(o: &ObjectDescription) -> Result<ObjectModel, ShapeError> {
    if o.held == Held::Both {
        if o.extensible {
            return Err(ShapeError::ExtensibleElastica);
        }
        let held = HeldModel::new(o.length, o.samples)?
            .on_branch(o.branch)
            .accepting_unstable(!o.require_stable);
        return Ok(ObjectModel::Held(if o.forbid_self_contact {
            held.forbid_self_contact(o.radius)
        } else {
            held
        }));
    }
    if !o.contacts.is_empty() {
        return resting_on(o).map(|m| ObjectModel::Contact(Box::new(m)));
    }
    let curve = match o.model {
        ModelKind::KohLiu => ObjectModel::Graph(GraphModel::new(
            BeamModel::KohLiu,
            o.length,
            o.extensible,
            o.samples,
        )?),
        ModelKind::Cubic => ObjectModel::Graph(GraphModel::new(
            BeamModel::Cubic,
            o.length,
            o.extensible,
            o.samples,
        )?),
        ModelKind::Elastica if o.extensible => return Err(ShapeError::ExtensibleElastica),
        ModelKind::Elastica => {
            let rod = ElasticaModel::new(o.length, o.samples)?;
            ObjectModel::Elastica(if o.require_stable {
                rod.stable_only()
            } else {
                rod
            })
        }
    };
    match o.robot {
        None => Ok(curve),
        Some(r) => Ok(ObjectModel::Chain(Box::new(ChainModel::new(
            curve,
            r.modules,
            r.joint_limit,
        )?))),
    }
}

/// The cubic resting on the description's contact obstacles: a round peg is the circle of
/// its radius plus the object's, a block its outline moved out by the object's radius
/// (corners rounded), both as the object's centre line sees them.
fn resting_on(o: &ObjectDescription) -> Result<ContactModel, ShapeError> {
    let refuse = |obstacle: usize, why: String| ShapeError::Contact { obstacle, why };
    let pegs = o
        .contacts
        .iter()
        .map(|c| {
            if o.model != ModelKind::Cubic || o.robot.is_some() {
                return Err(refuse(
                    c.obstacle,
                    "only the cubic held at one end (no robot) rests on pegs".into(),
                ));
            }
            let peg = match &c.shape {
                ContactShape::Round { center, radius } => {
                    Ok(Peg::round(*center, radius + o.radius))
                }
                ContactShape::Block { corners } => Peg::rounded_polygon(corners, o.radius),
            };
            peg.map(|peg| ContactPeg {
                obstacle: c.obstacle,
                peg,
            })
            .map_err(|e| refuse(c.obstacle, e.to_string()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    ContactModel::new(o.length, o.extensible, o.samples, pegs)
}
