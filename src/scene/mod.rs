//! Scene files: the TOML format of `docs/SCENES.md`, parsed and checked into what the
//! layers below take: an [`ObjectDescription`] (and the model built from it), a validity
//! [`Problem`], a configuration space and a query. Nothing below this module reads a file.

mod error;
mod file;
mod input;

use std::path::{Path, PathBuf};

pub use error::{BadValue, SceneError};
pub use file::limits;
pub use input::{FileKind, InputError, MAX_INPUT_BYTES, read_input};

use crate::model::{ObjectDescription, ObjectModel};
use crate::planning::{
    Algorithm, MotionCheck, PlanRequest, Planned, PlanningProblem, SearchObserver, Uncertifiable,
    plan,
};
use crate::space::{Config, ConfigSpace};
use crate::validity::{
    CertifiedMotion, Checker, DiscreteMotion, PathFault, Problem, StateChecker, recheck_path,
};

/// The scene's `[planner]` table with its defaults filled in.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerSettings {
    /// Which planner.
    pub algorithm: Algorithm,
    /// The random stream's seed.
    pub seed: u64,
    /// Seconds.
    pub time_limit: f64,
    /// Largest motion of any point of the curve between two checked shapes.
    pub resolution: f64,
    /// How motions are checked: lazy unless the model bounds no motion (discrete then).
    pub motion_check: MotionCheck,
}

impl PlannerSettings {
    /// The planner unless the scene names one.
    pub const DEFAULT_ALGORITHM: Algorithm = Algorithm::RrtConnect;
    /// Seconds unless the scene says.
    pub const DEFAULT_TIME_LIMIT: f64 = 10.0;
}

/// One planning problem, as a scene file describes it.
#[derive(Debug, Clone)]
pub struct Scene {
    /// Where it was loaded from (for messages).
    pub path: PathBuf,
    /// The scene's `name`.
    pub name: String,
    /// The scene's `description`, if any.
    pub description: Option<String>,
    /// What the file says about the object.
    pub object: ObjectDescription,
    /// The object's model, built from [`Scene::object`] once, at load.
    pub model: ObjectModel,
    /// The configuration space: the workspace the clamp is sampled in and the deformation
    /// ranges.
    pub space: ConfigSpace,
    /// What validity checks against: workspace, obstacles, radius, resolution.
    pub problem: Problem,
    /// The query's start.
    pub start: Config,
    /// The query's goal.
    pub goal: Config,
    /// The `[planner]` table.
    pub planner: PlannerSettings,
}

impl Scene {
    /// Reads and validates a scene file: a regular file (symbolic links followed) of at
    /// most [`MAX_INPUT_BYTES`] ([`read_input`]).
    ///
    /// # Errors
    /// [`SceneError`] naming the file, and where known the line, column and key, with
    /// what is wrong: [`SceneError::NotRegular`] and [`SceneError::TooLarge`] before
    /// anything is read.
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        let text = read_input(path).map_err(|e| SceneError::unread(path, e))?;
        Scene::parse(path, &text)
    }

    /// Validates a scene from its text; `path` only names it in messages.
    ///
    /// # Errors
    /// As [`Scene::load`].
    pub fn parse(path: &Path, text: &str) -> Result<Scene, SceneError> {
        file::parse(path, text)
    }

    /// What the planners need of this scene.
    pub fn planning_problem(&self) -> PlanningProblem<'_, ObjectModel> {
        PlanningProblem {
            problem: &self.problem,
            model: &self.model,
            space: self.space,
            start: self.start,
            goal: self.goal,
        }
    }

    /// The scene's own planner, seed, time limit and motion check, with the planners'
    /// defaults for the rest.
    pub fn request(&self) -> PlanRequest {
        PlanRequest {
            algorithm: self.planner.algorithm,
            seed: self.planner.seed,
            time_limit: self.planner.time_limit,
            objective: None,
            lower_energy: false,
            first_solution: false,
            motion_check: self.planner.motion_check,
            range: None,
        }
    }

    /// Plans this scene as `request` says ([`plan`] of [`Scene::planning_problem`]).
    ///
    /// # Errors
    /// As [`plan`].
    pub fn plan(
        &self,
        request: &PlanRequest,
        observer: Option<&mut dyn SearchObserver>,
    ) -> Result<Planned, Uncertifiable> {
        plan(&self.planning_problem(), request, observer)
    }

    /// The state checker of this scene's object.
    pub fn state_checker(&self) -> StateChecker<'_, &ObjectModel> {
        StateChecker::new(&self.problem, &self.model)
    }

    /// A checker of this scene with motions checked at its resolution.
    pub fn discrete_checker(&self) -> Checker<'_, &ObjectModel, DiscreteMotion> {
        Checker::new(
            self.state_checker(),
            DiscreteMotion::new(self.space, self.problem.resolution),
        )
    }

    /// A checker of this scene with motions certified.
    pub fn certified_checker(&self) -> Checker<'_, &ObjectModel, CertifiedMotion> {
        Checker::new(
            self.state_checker(),
            CertifiedMotion::new(self.space, self.problem.resolution),
        )
    }

    /// [`recheck_path`] of `path` from this scene's start to its goal.
    ///
    /// # Errors
    /// The first fault found.
    pub fn recheck_path(&self, path: &[Config], spacing: f64) -> Result<(), PathFault> {
        recheck_path(
            &mut self.state_checker(),
            &self.space,
            (&self.start, &self.goal),
            path,
            spacing,
        )
    }

    /// `q` as scene and path files write it for this object.
    pub fn numbers(&self, q: &Config) -> Vec<f64> {
        self.space.numbers(q)
    }
}
