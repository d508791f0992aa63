//! One planning run as `beamplan plan` and `beamplan bench` make it: the search, its
//! certification (lazy mode), and the post-processing every planner's path gets, in one
//! place.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::certify::{CertifyError, certify_path};
use super::{
    Algorithm, AnyPlanner, MotionCheck, Objective, ObjectiveKind, OptimizationObjective, Outcome,
    Plan, Query, SHORTCUT_ATTEMPTS, SearchObserver, Stop, Termination, default_step, lower_energy,
    shortcut, solve,
};
use crate::model::{ShapeModel, motion_bounds};
use crate::space::{Config, ConfigSpace};
use crate::validity::{
    CertifiedMotion, Certify, Checker, DiscreteMotion, MotionValidator, Problem, StateChecker,
    Validity,
};

/// What a planning run needs: the validity problem, the object's model, its configuration
/// space and the query's ends.
#[derive(Debug, Clone, Copy)]
pub struct PlanningProblem<'a, M> {
    /// Workspace, obstacles, radius and resolution.
    pub problem: &'a Problem,
    /// The object's shape model.
    pub model: &'a M,
    /// Where configurations are sampled, and how far apart they are.
    pub space: ConfigSpace,
    /// Where the path starts.
    pub start: Config,
    /// Where it ends.
    pub goal: Config,
}

/// What to run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanRequest {
    /// Which planner.
    pub algorithm: Algorithm,
    /// The random stream's seed: the same seed gives the same path.
    pub seed: u64,
    /// Seconds for the whole run (search, certification and post-processing).
    pub time_limit: f64,
    /// What rrt-star minimises and the energy pass lowers; `None`: the planner's default.
    pub objective: Option<ObjectiveKind>,
    /// Re-choose delta and phi along the path for lower energy (two-stage always does).
    pub lower_energy: bool,
    /// Stop an anytime planner at its first solution (benchmarks measure the time to it).
    pub first_solution: bool,
    /// How motions are checked.
    pub motion_check: MotionCheck,
    /// The extension step (configuration distance); `None`: a third of the object's length.
    pub range: Option<f64>,
}

/// A request to certify motions of a model that bounds none (a robot, an object resting on
/// pegs); the message is the model's reason.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct Uncertifiable(pub &'static str);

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
    /// The energy integrated along `path` over configuration distance.
    pub energy: f64,
    /// How motions were checked.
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
    /// Whether a path was found (and, unless discrete, certified).
    pub fn solved(&self) -> bool {
        self.plan.outcome == Outcome::Solved
    }
}

/// Plans `problem` as `request` says; `observer`, if any, watches the search.
/// Deterministic for the request's seed unless the time limit cuts it short (the result
/// says so).
///
/// # Errors
/// [`Uncertifiable`] when motions are to be certified (lazy or certified) and the model
/// bounds none.
///
/// # Example
/// ```
/// use beamplan::planning::{Algorithm, MotionCheck, PlanRequest, PlanningProblem, plan};
/// use beamplan::scene::Scene;
/// let scene = Scene::load(std::path::Path::new("scenes/fig11-open.toml")).unwrap();
/// let request = PlanRequest {
///     algorithm: Algorithm::RrtConnect,
///     seed: 0,
///     time_limit: 10.0,
///     objective: None,
///     lower_energy: false,
///     first_solution: false,
///     motion_check: MotionCheck::Lazy,
///     range: None,
/// };
/// let planned = plan(&scene.planning_problem(), &request, None).unwrap();
/// assert!(planned.solved() && planned.certified_margin.unwrap() > 0.0);
/// assert_eq!(planned.path.first(), Some(&scene.start));
/// assert_eq!(planned.path.last(), Some(&scene.goal));
/// ```
pub fn plan<M: ShapeModel>(
    problem: &PlanningProblem<'_, M>,
    request: &PlanRequest,
    observer: Option<&mut dyn SearchObserver>,
) -> Result<Planned, Uncertifiable> {
    let deadline = Termination::none().time_limit(request.time_limit);
    if request.motion_check != MotionCheck::Discrete {
        motion_bounds(problem.model, &problem.start).map_err(Uncertifiable)?;
    }
    let states = StateChecker::new(problem.problem, problem.model);
    let resolution = problem.problem.resolution;
    let discrete =
        DiscreteMotion::new(problem.space, resolution).with_deadline(deadline.deadline());
    let certified =
        CertifiedMotion::new(problem.space, resolution).with_deadline(deadline.deadline());
    let run = Run::new(problem, request, deadline);
    Ok(match request.motion_check {
        MotionCheck::Discrete => {
            let mut checker = Checker::new(states, discrete);
            let plan = run.search(&mut checker, observer);
            run.finish(&mut checker, plan, 0, |_, _| None)
        }
        MotionCheck::Certified => {
            let mut checker = Checker::new(states, certified);
            let plan = run.search(&mut checker, observer);
            run.finish(&mut checker, plan, 0, least_margin)
        }
        MotionCheck::Lazy => {
            let mut searching = Checker::new(states, discrete);
            let mut plan = run.search(&mut searching, observer);
            // The search's checks that gave up at the deadline are not the certifier's.
            plan.cut_short |= plan.outcome == Outcome::Solved && searching.motions.gave_up();
            let mut checker = searching.with_motions(certified);
            let repaired = run.certify(&mut checker, &mut plan);
            run.finish(&mut checker, plan, repaired, least_margin)
        }
    })
}

/// The least margin certified along `path`'s motions. Every motion of the path was
/// certified when it was accepted; when the deadline stops certifying them again, the
/// least margin of every motion the run certified bounds it from below (the run then says
/// it was cut short).
fn least_margin<M: ShapeModel>(
    checker: &mut Checker<'_, M, CertifiedMotion>,
    path: &[Config],
) -> Option<f64> {
    path.windows(2)
        .map(|w| checker.certify(&w[0], &w[1]).map(|c| c.margin))
        .collect::<Result<Vec<f64>, _>>()
        .ok()
        .map(|margins| margins.into_iter().fold(f64::INFINITY, f64::min))
        .or_else(|| checker.motions.least_certified())
}

/// The parts of one run that every motion check shares.
struct Run<'a, M> {
    problem: &'a PlanningProblem<'a, M>,
    request: &'a PlanRequest,
    deadline: Termination,
    step: f64,
    objective_kind: ObjectiveKind,
    /// The post-processing's random stream (also the repairs').
    rng: std::cell::RefCell<ChaCha8Rng>,
}

impl<'a, M: ShapeModel> Run<'a, M> {
    fn new(
        problem: &'a PlanningProblem<'a, M>,
        request: &'a PlanRequest,
        deadline: Termination,
    ) -> Run<'a, M> {
        let step = request
            .range
            .unwrap_or_else(|| default_step(problem.space.length(), problem.problem.resolution));
        let objective_kind = request
            .objective
            .unwrap_or_else(|| request.algorithm.default_objective());
        Run {
            problem,
            request,
            deadline,
            step,
            objective_kind,
            rng: std::cell::RefCell::new(ChaCha8Rng::seed_from_u64(request.seed ^ 0x5eed_5407)),
        }
    }

    fn objective(&self) -> Objective<'_> {
        Objective::new(
            self.objective_kind,
            &self.problem.space,
            self.problem.model,
            self.step / 2.0,
        )
    }

    /// The search, with `validity`'s motion checks.
    fn search<V: Validity>(
        &self,
        validity: &mut V,
        observer: Option<&mut dyn SearchObserver>,
    ) -> Plan {
        let mut planner = AnyPlanner::new(
            self.request.algorithm,
            self.problem.space.deformation_ranges(),
        );
        let termination = if self.request.first_solution {
            self.deadline.first_solution()
        } else {
            self.deadline
        };
        let objective = self.objective();
        let mut query = Query::new(
            &self.problem.space,
            validity,
            self.problem.start,
            self.problem.goal,
            self.step,
            self.request.seed,
        )
        .with_objective(&objective);
        // Reborrowed: a trait object's lifetime behind `&mut` only shortens by coercion.
        query.observer = observer.map(|o| -> &mut dyn SearchObserver { o });
        solve(&mut planner, &mut query, &termination)
    }

    /// Lazy mode: certifies the search's path, repairing motions that fail; counts the work
    /// into the search's statistics. Returns how many motions were repaired.
    fn certify<C: Certify>(&self, checker: &mut C, plan: &mut Plan) -> usize {
        if plan.outcome != Outcome::Solved {
            return 0;
        }
        let certifying = std::time::Instant::now();
        let before = checker.counts();
        let mut repaired = 0;
        let result = certify_path(
            &self.problem.space,
            checker,
            &plan.path,
            self.step,
            &mut self.rng.borrow_mut(),
            &self.deadline,
        );
        match result {
            Ok(certified) => {
                plan.path = certified.path;
                repaired = certified.repaired;
            }
            Err(CertifyError::TimedOut) => plan.outcome = Outcome::Unsolved(Stop::Deadline),
            Err(e @ CertifyError::Unrepairable { .. }) => plan.outcome = Outcome::Uncertified(e),
        }
        let after = checker.counts();
        plan.stats.states_checked += after.states - before.states;
        plan.stats.motions_checked += after.motions - before.motions;
        // The search's time (setup excluded, as OMPL's `solve()`) and its certification.
        plan.stats.time_s += certifying.elapsed().as_secs_f64();
        repaired
    }

    /// The post-processing (with `checker`'s motion checks) and the result; `margin` gives
    /// the least margin certified along the final path, if the mode certifies.
    fn finish<'c, N: ShapeModel, V: MotionValidator>(
        &self,
        checker: &mut Checker<'c, N, V>,
        plan: Plan,
        repaired: usize,
        margin: impl FnOnce(&mut Checker<'c, N, V>, &[Config]) -> Option<f64>,
    ) -> Planned {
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
        let objective = self.objective();
        if solved {
            let completed = self.post_process(checker, &objective, &mut path);
            certified_margin = margin(checker, &path);
            // A motion check that gave up at the deadline answered "invalid" (or left the
            // margin a bound): the result may differ from an unhurried run's.
            cut_short |= !completed || checker.motions.gave_up();
        }
        Planned {
            length: objective
                .with_kind(ObjectiveKind::PathLength)
                .path_cost(&path),
            energy: objective
                .with_kind(ObjectiveKind::Deformation)
                .path_cost(&path),
            plan,
            raw,
            path,
            motion_check: self.request.motion_check,
            certified_margin,
            repaired,
            cut_short,
            post_s: post_started.elapsed().as_secs_f64(),
        }
    }

    /// Shortcutting (unless the objective is an energy, which shortcutting would undo: it
    /// only shortens) and, when asked, the energy pass, with `validity`'s motion checks.
    /// `false` when the deadline cut it short (the path is then valid as far as it got).
    fn post_process<V: Validity>(
        &self,
        validity: &mut V,
        objective: &Objective<'_>,
        path: &mut Vec<Config>,
    ) -> bool {
        let termination = self.deadline.deadline_only();
        let rng = &mut self.rng.borrow_mut();
        if objective.kind() == ObjectiveKind::PathLength
            && !shortcut(validity, path, rng, SHORTCUT_ATTEMPTS, &termination)
        {
            return false;
        }
        if !self.request.lower_energy {
            return true;
        }
        let energy = objective.with_kind(ObjectiveKind::Deformation);
        let space = &self.problem.space;
        match lower_energy(
            space,
            validity,
            &energy,
            path,
            space.deformation_ranges(),
            objective.spacing(),
            &termination,
        ) {
            Some(lowered) => {
                *path = lowered;
                true
            }
            None => false,
        }
    }
}
