//! One planning run on a scene as `beamplan plan` and `beamplan bench` make it: the
//! planner, then the post-processing the planner's path gets.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::{
    Algorithm, Deformation, Objective, Outcome, Plan, Query, SHORTCUT_ATTEMPTS, SearchObserver,
    Termination, default_step, path_energy, path_length, shortcut,
};
use crate::beam::ShapeError;
use crate::scene::{Config, Scene};
use crate::space::ConfigSpace;
use crate::validity::ValidityChecker;

/// What to run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanRequest {
    pub algorithm: Algorithm,
    pub seed: u64,
    /// Seconds.
    pub time_limit: f64,
    /// What rrt-star minimises.
    pub objective: Objective,
    /// Re-choose delta and phi along the path for lower energy (two-stage always does).
    pub lower_energy: bool,
    /// Stop an anytime planner at its first solution (benchmarks measure the time to it).
    pub first_solution: bool,
}

impl PlanRequest {
    /// The scene's own planner, seed and time limit, minimising path length.
    pub fn for_scene(scene: &Scene) -> PlanRequest {
        PlanRequest {
            algorithm: scene.planner.algorithm,
            seed: scene.planner.seed,
            time_limit: scene.planner.time_limit,
            objective: Objective::PathLength,
            lower_energy: false,
            first_solution: false,
        }
    }
}

/// A run's result.
#[derive(Debug, Clone)]
pub struct Planned {
    /// The planner's outcome, statistics and path.
    pub plan: Plan,
    /// The search's path, before any post-processing (empty unless solved).
    pub raw: Vec<Config>,
    /// The path after post-processing (empty unless solved).
    pub path: Vec<Config>,
    /// Configuration distance along `path`.
    pub length: f64,
    /// Curvature energy integrated along `path` over configuration distance.
    pub energy: f64,
}

impl Planned {
    pub fn solved(&self) -> bool {
        self.plan.outcome == Outcome::Solved
    }
}

/// Plans `scene` as `request` says; `observer`, if any, watches the search. The path is
/// then shortcut (unless an energy objective chose it: shortcutting only shortens, so it
/// would undo that work) and, if asked, given lower-energy deformations. Deterministic
/// for the request's seed.
///
/// # Errors
/// When the scene's object cannot form shapes (a loaded scene always can).
pub fn plan_scene(
    scene: &Scene,
    request: &PlanRequest,
    observer: Option<&mut dyn SearchObserver>,
) -> Result<Planned, ShapeError> {
    let mut checker = ValidityChecker::new(scene)?;
    let space = ConfigSpace::new(scene);
    let step = default_step(scene.object.length, scene.planner.resolution);
    let deformation = Deformation::for_scene(scene)?;
    let mut query = Query::new(
        &space,
        &mut checker,
        scene.start,
        scene.goal,
        step,
        request.seed,
    )
    .with_deformation(deformation)
    .with_objective(request.objective);
    // Reborrowed: a trait object's lifetime behind `&mut` only shortens by coercion.
    query.observer = observer.map(|o| -> &mut dyn SearchObserver { o });
    let mut termination = Termination::none().time_limit(request.time_limit);
    if request.first_solution {
        termination = termination.first_solution();
    }
    let plan = request.algorithm.solve(&mut query, &termination);
    let mut path = plan.path.clone();
    // Post-processing is not the planner's: the time limit does not cut it short, so the
    // result stays the same at any machine load. Two-stage shortcuts and lowers the
    // energy itself, within its limit.
    let after = Termination::none();
    if request.algorithm != Algorithm::TwoStage {
        let energy_objective =
            request.algorithm == Algorithm::RrtStar && request.objective != Objective::PathLength;
        if !energy_objective {
            let mut rng = ChaCha8Rng::seed_from_u64(request.seed ^ 0x5eed_5407);
            shortcut(&mut checker, &mut path, &mut rng, SHORTCUT_ATTEMPTS, &after);
        }
        if request.lower_energy {
            path = deformation.lower_energy(&space, &mut checker, &path, &after);
        }
    }
    Ok(Planned {
        raw: plan
            .search_path
            .clone()
            .unwrap_or_else(|| plan.path.clone()),
        length: path_length(&space, &path),
        energy: path_energy(&space, &deformation.beam, &path, scene.planner.resolution),
        plan,
        path,
    })
}
