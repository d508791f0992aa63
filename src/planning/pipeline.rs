//! One planning run on a scene as `beamplan plan` and `beamplan bench` make it: the search,
//! its certification (lazy mode), and the post-processing every planner's path gets, in
//! one place.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::certify::{CertifyError, Certifying, certify_path};
use super::{
    AnyPlanner, Objective, OptimizationObjective, Outcome, Plan, Query, SHORTCUT_ATTEMPTS,
    SearchObserver, Stop, Termination, default_step, lower_energy, shortcut, solve,
};
use crate::model::{ShapeError, ShapeModel};
use crate::scene::Scene;
use crate::settings::{Algorithm, MotionCheck, ObjectiveKind};
use crate::space::Config;
use crate::space::ConfigSpace;
use crate::validity::{Validity, ValidityChecker};

/// What to run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanRequest {
    pub algorithm: Algorithm,
    pub seed: u64,
    /// Seconds for the whole run (search, certification and post-processing).
    pub time_limit: f64,
    /// What rrt-star minimises and the energy pass lowers; `None`: the planner's default.
    pub objective: Option<ObjectiveKind>,
    /// Re-choose delta and phi along the path for lower energy (two-stage always does).
    pub lower_energy: bool,
    /// Stop an anytime planner at its first solution (benchmarks measure the time to it).
    pub first_solution: bool,
    pub motion_check: MotionCheck,
    /// The extension step (configuration distance); `None`: the scene's.
    pub range: Option<f64>,
}

impl PlanRequest {
    /// The scene's own planner, seed, time limit and motion check.
    pub fn for_scene(scene: &Scene) -> PlanRequest {
        PlanRequest {
            algorithm: scene.planner.algorithm,
            seed: scene.planner.seed,
            time_limit: scene.planner.time_limit,
            objective: None,
            lower_energy: false,
            first_solution: false,
            motion_check: scene.planner.motion_check,
            range: None,
        }
    }
}

/// A run's result.
#[derive(Debug, Clone)]
pub struct Planned {
    /// The outcome, and the statistics of the search (its time includes the certification
    /// of its path in lazy mode, not the post-processing).
    pub plan: Plan,
    /// The search's path (certified, and repaired where needed, in lazy mode).
    pub raw: Vec<Config>,
    /// The final path: `raw` shortcut (unless an energy objective chose it) and, if asked,
    /// given lower-energy deformations. Every motion passes the final motion check
    /// (certified unless the mode is discrete). Empty unless solved.
    pub path: Vec<Config>,
    /// Configuration distance along `path`.
    pub length: f64,
    /// Curvature energy integrated along `path` over configuration distance.
    pub energy: f64,
    pub motion_check: MotionCheck,
    /// The least clearance margin certified along `path` (`None` in discrete mode).
    pub certified_margin: Option<f64>,
    /// Motions of the search's path that failed certification and were repaired.
    pub repaired: usize,
    /// The deadline cut work short (an anytime search or the post-processing): the result
    /// is valid but may differ from an unhurried run's.
    pub cut_short: bool,
    /// Seconds of post-processing.
    pub post_s: f64,
}

impl Planned {
    pub fn solved(&self) -> bool {
        self.plan.outcome == Outcome::Solved
    }
}

/// Plans `scene` as `request` says; `observer`, if any, watches the search. Deterministic
/// for the request's seed unless the time limit cuts it short (the result says so).
///
/// # Errors
/// When the scene's object cannot form shapes (a loaded scene always can), or a robot's
/// motions are to be certified.
pub fn plan_scene(
    scene: &Scene,
    request: &PlanRequest,
    observer: Option<&mut dyn SearchObserver>,
) -> Result<Planned, ShapeError> {
    let deadline = Termination::none().time_limit(request.time_limit);
    let mut checker = ValidityChecker::new(scene)?
        .with_motion_check(request.motion_check)
        .with_deadline(deadline.deadline());
    let model = scene.model()?;
    if request.motion_check != MotionCheck::Discrete && !model.certifiable() {
        return Err(ShapeError::Uncertifiable {
            model: scene.uncertifiable_model(),
        });
    }
    let space = scene.space();
    let step = request
        .range
        .unwrap_or_else(|| default_step(scene.object.length, scene.planner.resolution));
    let mut planner = AnyPlanner::new(request.algorithm, space.deformation_ranges());
    let kind = request
        .objective
        .unwrap_or_else(|| planner.default_objective());
    let spacing = step / 2.0;
    let objective = Objective::new(kind, &space, &model, spacing);
    let termination = if request.first_solution {
        deadline.first_solution()
    } else {
        deadline
    };
    let mut plan = {
        let mut query = Query::new(
            &space,
            &mut checker,
            scene.start,
            scene.goal,
            step,
            request.seed,
        )
        .with_objective(&objective);
        // Reborrowed: a trait object's lifetime behind `&mut` only shortens by coercion.
        query.observer = observer.map(|o| -> &mut dyn SearchObserver { o });
        solve(&mut planner, &mut query, &termination)
    };
    let mut rng = ChaCha8Rng::seed_from_u64(request.seed ^ 0x5eed_5407);
    let mut repaired = 0;
    if plan.outcome == Outcome::Solved && request.motion_check == MotionCheck::Lazy {
        let certifying = std::time::Instant::now();
        let before = checker.counts;
        match certify_path(&space, &mut checker, &plan.path, step, &mut rng, &deadline) {
            Ok(certified) => {
                plan.path = certified.path;
                repaired = certified.repaired;
            }
            Err(CertifyError::TimedOut) => plan.outcome = Outcome::Unsolved(Stop::Deadline),
            Err(e @ CertifyError::Unrepairable { .. }) => plan.outcome = Outcome::Uncertified(e),
        }
        plan.stats.states_checked += checker.counts.states - before.states;
        plan.stats.motions_checked += checker.counts.motions - before.motions;
        // The search's time (setup excluded, as OMPL's `solve()`) and its certification.
        plan.stats.time_s += certifying.elapsed().as_secs_f64();
    }
    let post_started = std::time::Instant::now();
    let solved = plan.outcome == Outcome::Solved;
    let raw = if solved {
        plan.path.clone()
    } else {
        Vec::new()
    };
    let mut path = raw.clone();
    let mut cut_short = plan.cut_short;
    let mut certified_margin = None;
    if solved {
        let post = PostProcess {
            objective: &objective,
            space: &space,
            lower_energy: request.lower_energy,
            termination: deadline.deadline_only(),
        };
        // After a lazy search, every accepted change is certified too.
        let completed = if request.motion_check == MotionCheck::Discrete {
            post.run(&mut checker, &mut path, &mut rng)
        } else {
            post.run(&mut Certifying(&mut checker), &mut path, &mut rng)
        };
        cut_short |= !completed;
        // Every motion was certified when it was accepted; certifying them again gives
        // the least margin (none when the deadline cuts that short).
        if request.motion_check.certifies() {
            certified_margin = path
                .windows(2)
                .map(|w| checker.certify(&w[0], &w[1]).map(|c| c.margin))
                .collect::<Result<Vec<f64>, _>>()
                .ok()
                .map(|margins| margins.into_iter().fold(f64::INFINITY, f64::min));
        }
    }
    Ok(Planned {
        length: objective
            .with_kind(ObjectiveKind::PathLength)
            .path_cost(&path),
        energy: objective
            .with_kind(ObjectiveKind::Deformation)
            .path_cost(&path),
        plan,
        raw,
        path,
        motion_check: request.motion_check,
        certified_margin,
        repaired,
        cut_short,
        post_s: post_started.elapsed().as_secs_f64(),
    })
}

/// The work after a search.
struct PostProcess<'a> {
    objective: &'a Objective<'a>,
    space: &'a ConfigSpace,
    lower_energy: bool,
    termination: Termination,
}

impl PostProcess<'_> {
    /// Shortcutting (unless the objective is an energy, which shortcutting would undo: it
    /// only shortens) and, when asked, the energy pass, with `validity`'s motion checks.
    /// `false` when the deadline cut it short (the path is then valid as far as it got).
    fn run<V: Validity>(
        &self,
        validity: &mut V,
        path: &mut Vec<Config>,
        rng: &mut ChaCha8Rng,
    ) -> bool {
        if self.objective.kind() == ObjectiveKind::PathLength
            && !shortcut(validity, path, rng, SHORTCUT_ATTEMPTS, &self.termination)
        {
            return false;
        }
        if !self.lower_energy {
            return true;
        }
        let energy = self.objective.with_kind(ObjectiveKind::Deformation);
        match lower_energy(
            self.space,
            validity,
            &energy,
            path,
            self.space.deformation_ranges(),
            self.objective.spacing(),
            &self.termination,
        ) {
            Some(lowered) => {
                *path = lowered;
                true
            }
            None => false,
        }
    }
}
