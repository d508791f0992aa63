//! Scenes: the workspace, the object, the obstacles and the query of one planning
//! problem, loaded from the TOML format of `docs/SCENES.md`.

mod error;
mod file;
mod index;
mod obstacle;

use std::path::{Path, PathBuf};

pub use error::{Problem, SceneError};
pub use index::{Leaf, ObstacleIndex};
pub use obstacle::{Obstacle, ObstacleKind, check_simple_polygon};

use crate::model::ShapeError;
use beamplan_contacts::Peg;

use crate::model::{ChainModel, ContactModel, ContactPeg, HeldModel, ModelKind, ObjectModel};
use crate::settings::{Algorithm, MotionCheck};
use crate::space::{Config, ConfigSpace, Deformations, Interval, Workspace};

/// How messages name an object that rests on contact pegs.
const RESTING: &str = "an object resting on pegs";

/// The elastic object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectSpec {
    /// Arc length (inextensible) or span (extensible).
    pub length: f64,
    /// Half-thickness: clearance to obstacles and bounds must exceed it.
    pub radius: f64,
    pub model: ModelKind,
    pub extensible: bool,
    /// Points along the curve for collision checks.
    pub samples: usize,
    /// Sampling range of delta.
    pub delta: Interval,
    /// Sampling range of phi.
    pub phi: Interval,
    /// Plan a hyper-redundant robot fitted onto the curve instead of the curve itself.
    pub robot: Option<RobotSpec>,
    /// Unstable equilibria are invalid states (the elastica).
    pub require_stable: bool,
    /// Held at one end (the far end free) or at both (two grippers).
    pub held: Held,
    /// Sampling range of the span (held at both ends; `[0, 0]` otherwise).
    pub span: Interval,
    /// A curve that touches itself is an invalid state (held at both ends).
    pub forbid_self_contact: bool,
    /// Which equilibrium a pose held at both ends has, where it has two.
    pub branch: elastica::HeldBranch,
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

/// The names of `object.branch` (and `shape --branch`), the default first.
pub const BRANCHES: [(&str, elastica::HeldBranch); 3] = [
    ("upper", elastica::HeldBranch::Upper),
    ("lower", elastica::HeldBranch::Lower),
    ("least-energy", elastica::HeldBranch::LeastEnergy),
];

/// The branch called `name` in [`BRANCHES`].
pub fn branch_named(name: &str) -> Option<elastica::HeldBranch> {
    BRANCHES.iter().find(|(n, _)| *n == name).map(|&(_, b)| b)
}

/// `branch`'s name in [`BRANCHES`].
pub fn branch_name(branch: elastica::HeldBranch) -> &'static str {
    BRANCHES
        .iter()
        .find(|(_, b)| *b == branch)
        .map_or("upper", |&(n, _)| n)
}

impl Held {
    pub fn name(self) -> &'static str {
        match self {
            Held::One => "one",
            Held::Both => "both",
        }
    }
}

/// The scene's `[robot]` table: equal rigid modules (width `2 radius`, round ends)
/// fitted onto the object's curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotSpec {
    pub modules: usize,
    /// Every relative joint angle within `[-limit, limit]` radians.
    pub joint_limit: Option<f64>,
}

impl ObjectSpec {
    pub const DEFAULT_SAMPLES: usize = 64;

    /// How many numbers this object's configurations have: 6 held at both ends, else 5.
    pub fn config_len(&self) -> usize {
        if self.held == Held::Both { 6 } else { 5 }
    }

    /// `q` as scene and path files write it for this object.
    pub fn numbers(&self, q: &Config) -> Vec<f64> {
        q.numbers(self.held == Held::Both)
    }

    /// The object's shape model.
    ///
    /// # Errors
    /// When the model cannot be built (a loaded scene's always can).
    pub fn model(&self) -> Result<ObjectModel, ShapeError> {
        if self.held == Held::Both {
            let held = HeldModel::new(self.length, self.samples)?.on_branch(self.branch);
            return Ok(ObjectModel::Held(if self.forbid_self_contact {
                held.forbid_self_contact(self.radius)
            } else {
                held
            }));
        }
        let curve = match ObjectModel::new(self.model, self.length, self.extensible, self.samples)?
        {
            ObjectModel::Elastica(m) if self.require_stable => {
                ObjectModel::Elastica(m.stable_only())
            }
            curve => curve,
        };
        match self.robot {
            None => Ok(curve),
            Some(r) => Ok(ObjectModel::Chain(Box::new(ChainModel::new(
                curve,
                r.modules,
                r.joint_limit,
            )?))),
        }
    }
}

/// The scene's `[planner]` table with its defaults filled in.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerSettings {
    pub algorithm: Algorithm,
    pub seed: u64,
    /// Seconds.
    pub time_limit: f64,
    /// Largest motion of any point of the curve between two checked shapes.
    pub resolution: f64,
    pub motion_check: MotionCheck,
}

impl PlannerSettings {
    pub const DEFAULT_ALGORITHM: Algorithm = Algorithm::RrtConnect;
    pub const DEFAULT_TIME_LIMIT: f64 = 10.0;

    /// Defaults: rrt-connect, seed 0, 10 s, and a resolution of 1 % of the object's length.
    pub fn defaults_for(object: &ObjectSpec) -> PlannerSettings {
        PlannerSettings {
            algorithm: Self::DEFAULT_ALGORITHM,
            seed: 0,
            time_limit: Self::DEFAULT_TIME_LIMIT,
            resolution: 0.01 * object.length,
            // A robot's motions have no displacement bound to certify them with.
            motion_check: if object.robot.is_some() {
                MotionCheck::Discrete
            } else {
                MotionCheck::default()
            },
        }
    }
}

/// One planning problem.
#[derive(Debug, Clone)]
pub struct Scene {
    /// Where it was loaded from (for messages).
    pub path: PathBuf,
    pub name: String,
    pub description: Option<String>,
    pub workspace: Workspace,
    pub object: ObjectSpec,
    pub obstacles: Vec<Obstacle>,
    /// The obstacles indexed for collision queries.
    pub index: ObstacleIndex,
    /// How much rounding can shift a computed distance at this scene's coordinates: the
    /// clearance every check requires is raised by it, so precision loss fails safe.
    pub precision: f64,
    pub start: Config,
    pub goal: Config,
    pub planner: PlannerSettings,
}

impl Scene {
    /// Reads and validates a scene file.
    ///
    /// # Errors
    /// [`SceneError`] naming the file, and where known the line, column and key, with
    /// what is wrong.
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        let text = std::fs::read_to_string(path).map_err(|source| SceneError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Scene::parse(path, &text)
    }

    /// The configuration space of the scene's object.
    pub fn space(&self) -> ConfigSpace {
        let o = &self.object;
        let deformations = Deformations {
            span: o.span,
            delta: o.delta,
            phi: o.phi,
        };
        ConfigSpace::with_deformations(self.workspace, deformations, o.length)
    }

    /// The object's shape model: its own ([`ObjectSpec::model`]), resting on the contact
    /// pegs when the scene has any.
    ///
    /// # Errors
    /// When the model cannot be built (a loaded scene's always can).
    pub fn model(&self) -> Result<ObjectModel, ShapeError> {
        let radius = self.object.radius;
        let pegs = self
            .obstacles
            .iter()
            .filter(|o| o.contact)
            .map(|o| {
                let peg = match o.kind {
                    ObstacleKind::Circle { center, radius: r } => {
                        Ok(Peg::round(center, r + radius))
                    }
                    // Loading refuses polygons: four corners counter-clockwise.
                    _ => Peg::rounded_polygon(&o.outline(0), radius),
                };
                peg.map(|peg| ContactPeg {
                    obstacle: o.index,
                    peg,
                })
                .map_err(|e| ShapeError::Contact {
                    obstacle: o.index,
                    why: e.to_string(),
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        if pegs.is_empty() {
            return self.object.model();
        }
        let o = &self.object;
        Ok(ObjectModel::Contact(Box::new(ContactModel::new(
            o.length,
            o.extensible,
            o.samples,
            pegs,
        )?)))
    }

    /// Whether motions can be certified: not a robot's, nor an object's resting on pegs
    /// (neither has a displacement bound).
    pub fn motions_certifiable(&self) -> bool {
        self.object.robot.is_none() && !self.obstacles.iter().any(|o| o.contact)
    }

    /// How messages name the object whose motions [`Scene::motions_certifiable`] refuses
    /// (meaningful only when it refuses).
    pub fn uncertifiable_model(&self) -> &'static str {
        if self.object.robot.is_some() {
            "a robot"
        } else {
            RESTING
        }
    }

    /// Validates a scene from its text; `path` only names it in messages.
    pub fn parse(path: &Path, text: &str) -> Result<Scene, SceneError> {
        file::parse(path, text)
    }
}
