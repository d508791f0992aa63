//! Scenes: the workspace, the object, the obstacles and the query of one planning
//! problem, loaded from the TOML format of `shared/spec/SCENES.md`.

mod error;
mod file;
mod obstacle;

use std::path::{Path, PathBuf};

pub use error::{Problem, SceneError};
pub use obstacle::{Obstacle, ObstacleKind, Piece};

use crate::beam::{Beam, BeamModel, Point, ShapeError};
use crate::planning::Algorithm;

/// A configuration `q = [x0, y0, theta0, delta, phi]`: the clamped end's position and
/// tangent direction in the world, and the free end's deflection and tangent angle in the
/// local frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
    pub delta: f64,
    pub phi: f64,
}

impl Config {
    pub fn from_array([x, y, theta, delta, phi]: [f64; 5]) -> Config {
        Config {
            x,
            y,
            theta,
            delta,
            phi,
        }
    }

    pub fn to_array(self) -> [f64; 5] {
        [self.x, self.y, self.theta, self.delta, self.phi]
    }
}

/// A closed range `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    pub min: f64,
    pub max: f64,
}

impl Interval {
    pub fn contains(self, v: f64) -> bool {
        self.min <= v && v <= self.max
    }
    pub fn width(self) -> f64 {
        self.max - self.min
    }
}

/// The axis-aligned box the whole object must stay inside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Workspace {
    pub min: Point,
    pub max: Point,
}

/// The elastic object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectSpec {
    /// Arc length (inextensible) or span (extensible).
    pub length: f64,
    /// Half-thickness: clearance to obstacles and bounds must exceed it.
    pub radius: f64,
    pub model: BeamModel,
    pub extensible: bool,
    /// Points along the curve for collision checks.
    pub samples: usize,
    /// Sampling range of delta.
    pub delta: Interval,
    /// Sampling range of phi.
    pub phi: Interval,
}

impl ObjectSpec {
    pub const DEFAULT_SAMPLES: usize = 64;

    pub fn beam(&self) -> Result<Beam, ShapeError> {
        Beam::new(self.model, self.length, self.extensible)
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

    /// Validates a scene from its text; `path` only names it in messages.
    pub fn parse(path: &Path, text: &str) -> Result<Scene, SceneError> {
        file::parse(path, text)
    }
}
