//! Shape models: the one seam between a model of the object's shape and the rest of the
//! program. Validity, planning, recordings and pictures see a model only through
//! [`ShapeModel`]; a new model is added by implementing it (and naming it in
//! [`ModelKind`]), touching nothing in validity or planning.

mod chain;
mod contact;
mod elastica;
mod fitting;
mod graph;
mod held;

use std::fmt;
use std::str::FromStr;

/// Why a shape could not be computed (every model's).
pub use crate::beam::ShapeError;
pub use chain::ChainModel;
pub use contact::{ActiveContact, ContactModel, ContactPeg, Resting};
pub use elastica::ElasticaModel;
pub use fitting::{BeamCurve, ElasticaCurve, ModelCurve};
pub use graph::GraphModel;
pub use held::HeldModel;

use crate::beam::BeamModel;
use crate::geometry::{Point, place};
use crate::space::{Config, Interval};

/// What the rest of the program needs from a shape model. The curve is in its local frame
/// (clamped end at the origin, clamped tangent along +x). Every method reads only the
/// configuration's deformation (`delta`, `phi`, and the span when held at both ends),
/// except an object's that may rest on pegs ([`ContactModel`]): its shape depends on where
/// the clamp is relative to them.
pub trait ShapeModel {
    /// How many points [`ShapeModel::sample_into`] gives.
    fn samples(&self) -> usize;

    /// Replaces `out` with the curve's sample points (first the clamped end at the
    /// origin, last the free end) and returns how far the continuous curve can stray from
    /// the polyline through them. The hot path of every state check.
    ///
    /// # Errors
    /// When the deformation has no shape in this model.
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
    /// output.
    ///
    /// # Errors
    /// As [`ShapeModel::sample_into`], or fewer than 2 points.
    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError>;

    /// The curvature energy `CE = integral kappa^2 ds` of the curve (strain energy
    /// `EI / 2 * CE`).
    ///
    /// # Errors
    /// As [`ShapeModel::sample_into`].
    fn energy(&self, q: &Config) -> Result<f64, ShapeError>;

    /// Bounds on the curve's motion in its local frame while the deformation moves
    /// linearly from `a`'s to `b`'s (a motion or any part of one: the bounds of a part
    /// never exceed those of the whole, so they tighten as the part shrinks). Both ends
    /// must have shapes.
    fn motion_bound(&self, a: &Config, b: &Config) -> MotionBound;

    /// Whether every deformation in the ranges can have a shape, as far as can be told
    /// without solving for one (e.g. `|phi| < pi/2` for the graph models).
    ///
    /// # Errors
    /// The first end condition of the ranges that cannot.
    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError>;

    /// Whether [`ShapeModel::motion_bound`] is a bound, so that motions can be certified
    /// (a robot's chain has none: its motions are checked discretely).
    fn certifiable(&self) -> bool {
        true
    }

    /// Whether a state can have no shape for reasons no motion bound covers (no stable
    /// equilibrium between two that have one): certifying a motion then also checks its
    /// states at the resolution, as the discrete check does.
    fn shapes_checked_along_motions(&self) -> bool {
        false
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

/// The models a scene can name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ModelKind {
    /// The paper's Eq. (18).
    #[default]
    KohLiu,
    /// The exact small-deflection optimum (Eq. 32).
    Cubic,
    /// The exact large-deflection rod (the free-end Euler elastica).
    Elastica,
}

impl ModelKind {
    pub const ALL: [ModelKind; 3] = [ModelKind::KohLiu, ModelKind::Cubic, ModelKind::Elastica];

    pub fn name(self) -> &'static str {
        match self {
            ModelKind::KohLiu => "koh-liu",
            ModelKind::Cubic => "cubic",
            ModelKind::Elastica => "elastica",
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

/// The model of one object, as its scene (or the command line) chose it.
#[derive(Debug, Clone)]
pub enum ObjectModel {
    Graph(GraphModel),
    Elastica(ElasticaModel),
    /// An object held at both ends (the held elastica).
    Held(HeldModel),
    /// A hyper-redundant robot fitted onto another model's curves.
    Chain(Box<ChainModel>),
    /// The cubic resting on a scene's contact pegs.
    Contact(Box<ContactModel>),
}

impl ObjectModel {
    /// The model `kind` of an object of `length` (the arc length, or the span when
    /// `extensible`), sampled at `samples` points.
    ///
    /// # Errors
    /// An unusable length or sample count, or a model that is not available.
    pub fn new(
        kind: ModelKind,
        length: f64,
        extensible: bool,
        samples: usize,
    ) -> Result<ObjectModel, ShapeError> {
        let graph = |model| GraphModel::new(model, length, extensible, samples);
        match kind {
            ModelKind::KohLiu => Ok(ObjectModel::Graph(graph(BeamModel::KohLiu)?)),
            ModelKind::Cubic => Ok(ObjectModel::Graph(graph(BeamModel::Cubic)?)),
            ModelKind::Elastica if extensible => Err(ShapeError::ExtensibleElastica),
            ModelKind::Elastica => Ok(ObjectModel::Elastica(ElasticaModel::new(length, samples)?)),
        }
    }
}

impl ShapeModel for ObjectModel {
    fn samples(&self) -> usize {
        match self {
            ObjectModel::Graph(m) => m.samples(),
            ObjectModel::Elastica(m) => m.samples(),
            ObjectModel::Held(m) => m.samples(),
            ObjectModel::Chain(m) => m.samples(),
            ObjectModel::Contact(c) => c.samples(),
        }
    }
    #[inline]
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError> {
        match self {
            ObjectModel::Graph(m) => m.sample_into(q, out),
            ObjectModel::Elastica(m) => m.sample_into(q, out),
            ObjectModel::Held(m) => m.sample_into(q, out),
            ObjectModel::Chain(m) => m.sample_into(q, out),
            ObjectModel::Contact(c) => c.sample_into(q, out),
        }
    }
    fn sample_placed_into(
        &self,
        q: &Config,
        local: &mut Vec<Point>,
        world: &mut Vec<Point>,
    ) -> Result<Sampled, ShapeError> {
        match self {
            ObjectModel::Graph(m) => m.sample_placed_into(q, local, world),
            ObjectModel::Elastica(m) => m.sample_placed_into(q, local, world),
            ObjectModel::Held(m) => m.sample_placed_into(q, local, world),
            ObjectModel::Chain(m) => m.sample_placed_into(q, local, world),
            ObjectModel::Contact(c) => c.sample_placed_into(q, local, world),
        }
    }
    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError> {
        match self {
            ObjectModel::Graph(m) => m.curve(q, points),
            ObjectModel::Elastica(m) => m.curve(q, points),
            ObjectModel::Held(m) => m.curve(q, points),
            ObjectModel::Chain(m) => m.curve(q, points),
            ObjectModel::Contact(c) => c.curve(q, points),
        }
    }
    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        match self {
            ObjectModel::Graph(m) => m.energy(q),
            ObjectModel::Elastica(m) => m.energy(q),
            ObjectModel::Held(m) => m.energy(q),
            ObjectModel::Chain(m) => m.energy(q),
            ObjectModel::Contact(c) => c.energy(q),
        }
    }
    #[inline]
    fn motion_bound(&self, a: &Config, b: &Config) -> MotionBound {
        match self {
            ObjectModel::Graph(m) => m.motion_bound(a, b),
            ObjectModel::Elastica(m) => m.motion_bound(a, b),
            ObjectModel::Held(m) => m.motion_bound(a, b),
            ObjectModel::Chain(m) => m.motion_bound(a, b),
            ObjectModel::Contact(c) => c.motion_bound(a, b),
        }
    }
    fn certifiable(&self) -> bool {
        match self {
            ObjectModel::Chain(m) => m.certifiable(),
            ObjectModel::Contact(m) => m.certifiable(),
            _ => true,
        }
    }
    fn shapes_checked_along_motions(&self) -> bool {
        match self {
            ObjectModel::Elastica(m) => m.shapes_checked_along_motions(),
            ObjectModel::Held(m) => m.shapes_checked_along_motions(),
            _ => false,
        }
    }
    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError> {
        match self {
            ObjectModel::Graph(m) => m.check_ranges(delta, phi),
            ObjectModel::Elastica(m) => m.check_ranges(delta, phi),
            ObjectModel::Held(m) => m.check_ranges(delta, phi),
            ObjectModel::Chain(m) => m.check_ranges(delta, phi),
            ObjectModel::Contact(c) => c.check_ranges(delta, phi),
        }
    }
}
