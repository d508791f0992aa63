//! Sampling-based planners with the beam as steering function.
//!
//! As in OMPL, the pieces are small interfaces: a [`StateSpace`] (sampling, distance,
//! interpolation), a [`Validity`] (state and motion checks), a [`Termination`] condition,
//! and an [`Outcome`]. The planners are generic over the first two, so the hot path is
//! monomorphised. Every decision depends only on the seed; wall time only stops a run.

mod deformation;
mod nearest;
mod path;
mod prm;
mod request;
mod rrt;
mod rrt_star;

use std::time::{Duration, Instant};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

pub use deformation::lower_energy;
pub use nearest::NearestTree;
pub use path::{path_energy, path_length, shortcut};
pub use prm::Prm;
pub use request::{PlanRequest, Planned, plan_scene};

use crate::beam::Beam;
use crate::scene::{Config, Interval, Scene};
use crate::space::ConfigSpace;
use crate::validity::{CheckCounts, Invalidity, MotionOutcome, ValidityChecker};

/// Sampling, distance and interpolation of configurations.
pub trait StateSpace {
    fn sample(&self, rng: &mut ChaCha8Rng) -> Config;
    fn distance(&self, a: &Config, b: &Config) -> f64;
    fn interpolate(&self, a: &Config, b: &Config, t: f64) -> Config;
    /// A point of R^6 whose Euclidean distances are [`StateSpace::distance`].
    fn embed(&self, q: &Config) -> [f64; 6];
}

impl StateSpace for ConfigSpace {
    fn sample(&self, rng: &mut ChaCha8Rng) -> Config {
        ConfigSpace::sample(self, rng)
    }
    fn distance(&self, a: &Config, b: &Config) -> f64 {
        ConfigSpace::distance(self, a, b)
    }
    fn interpolate(&self, a: &Config, b: &Config, t: f64) -> Config {
        ConfigSpace::interpolate(self, a, b, t)
    }
    fn embed(&self, q: &Config) -> [f64; 6] {
        ConfigSpace::embed(self, q)
    }
}

/// State and motion validity ("the local planner").
pub trait Validity {
    fn check_state(&mut self, q: &Config) -> Result<(), Invalidity>;
    /// From a valid `a` to `b`.
    fn check_motion(&mut self, a: &Config, b: &Config) -> MotionOutcome;
    fn counts(&self) -> CheckCounts;
}

impl Validity for ValidityChecker<'_> {
    fn check_state(&mut self, q: &Config) -> Result<(), Invalidity> {
        ValidityChecker::check_state(self, q)
    }
    fn check_motion(&mut self, a: &Config, b: &Config) -> MotionOutcome {
        ValidityChecker::check_motion(self, a, b)
    }
    fn counts(&self) -> CheckCounts {
        self.counts
    }
}

/// What a planner reports while it searches, for recordings ([`crate::recording`]); every
/// method does nothing unless overridden. Events carry no decisions back, so an observed
/// run takes exactly the path an unobserved one does.
pub trait SearchObserver {
    /// Iteration `iteration` (from 1) begins.
    fn iteration(&mut self, _iteration: u64) {}
    /// The planner drew `q` from the space (goal-biased draws are not reported).
    fn sampled(&mut self, _q: &Config) {}
    /// The valid motion `from -> to` joined the tree or roadmap.
    fn connected(&mut self, _from: &Config, _to: &Config) {}
}

/// When a planner stops: any of a deadline, an iteration count, and (for anytime planners)
/// the first solution.
#[derive(Debug, Clone, Copy)]
pub struct Termination {
    deadline: Option<Instant>,
    max_iterations: Option<u64>,
    first_solution: bool,
}

impl Termination {
    /// Never stops by itself; combine with the builders below.
    pub fn none() -> Termination {
        Termination {
            deadline: None,
            max_iterations: None,
            first_solution: false,
        }
    }
    /// Stop `seconds` from now.
    pub fn time_limit(self, seconds: f64) -> Termination {
        Termination {
            // A limit too far away to represent is no limit.
            deadline: Duration::try_from_secs_f64(seconds.max(0.0))
                .ok()
                .and_then(|d| Instant::now().checked_add(d)),
            ..self
        }
    }
    pub fn iterations(self, n: u64) -> Termination {
        Termination {
            max_iterations: Some(n),
            ..self
        }
    }
    /// Anytime planners stop at their first solution.
    pub fn first_solution(self) -> Termination {
        Termination {
            first_solution: true,
            ..self
        }
    }
    pub fn stops_at_first_solution(&self) -> bool {
        self.first_solution
    }
    /// Whether the deadline, if any, has passed.
    pub fn out_of_time(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// Whether to stop before iteration number `iteration` (0-based).
    pub fn reached(&self, iteration: u64) -> bool {
        self.max_iterations.is_some_and(|n| iteration >= n) || self.out_of_time()
    }
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Solved,
    /// The termination condition came first.
    TimedOut,
    InvalidStart(Invalidity),
    InvalidGoal(Invalidity),
}

/// What a run did.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    pub iterations: u64,
    /// Nodes of the tree(s) or roadmap.
    pub graph_size: usize,
    pub states_checked: u64,
    pub motions_checked: u64,
    pub time_s: f64,
}

/// A run's result: the outcome and, when solved, the path from start to goal.
#[derive(Debug, Clone)]
pub struct Plan {
    pub outcome: Outcome,
    pub path: Vec<Config>,
    pub stats: Stats,
    /// The search's own path when the planner post-processed it (two-stage); `None` when
    /// `path` is the search's path.
    pub search_path: Option<Vec<Config>>,
}

/// What choosing deformations along a trajectory needs (the two-stage planner and the
/// energy pass): the object's shapes, the delta and phi ranges, and the step spacing.
#[derive(Debug, Clone, Copy)]
pub struct Deformation {
    pub beam: Beam,
    pub delta: Interval,
    pub phi: Interval,
    /// Largest configuration distance between two trajectory steps.
    pub spacing: f64,
}

impl Deformation {
    /// # Errors
    /// When the scene's object cannot form shapes (a loaded scene always can).
    pub fn for_scene(scene: &Scene) -> Result<Deformation, crate::beam::ShapeError> {
        Ok(Deformation {
            beam: scene.object.beam()?,
            delta: scene.object.delta,
            phi: scene.object.phi,
            spacing: default_step(scene.object.length, scene.planner.resolution) / 2.0,
        })
    }

    /// [`lower_energy`] on `path`, given up (returning `path`) if `termination`'s time
    /// runs out first.
    pub fn lower_energy(
        &self,
        space: &impl StateSpace,
        validity: &mut impl Validity,
        path: &[Config],
        termination: &Termination,
    ) -> Vec<Config> {
        lower_energy(
            space,
            validity,
            &self.beam,
            path,
            (self.delta, self.phi),
            self.spacing,
            termination,
        )
    }
}

/// What RRT* minimises.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Objective {
    /// The configuration distance travelled.
    #[default]
    PathLength,
    /// The curvature energy integrated over the configuration distance (needs the query's
    /// [`Deformation`]; without it, path length).
    Deformation,
    /// `w * length + (1 - w) * deformation`, `w` in `[0, 1]`.
    Weighted(f64),
}

/// The error for an objective that is not `length`, `deformation` or `weighted:W`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "unknown objective '{0}': use \"length\", \"deformation\" or \"weighted:W\" with W in [0, 1] (the weight of length)"
)]
pub struct UnknownObjective(pub String);

impl std::str::FromStr for Objective {
    type Err = UnknownObjective;
    fn from_str(s: &str) -> Result<Objective, UnknownObjective> {
        match s {
            "length" => Ok(Objective::PathLength),
            "deformation" => Ok(Objective::Deformation),
            _ => s
                .strip_prefix("weighted:")
                .and_then(|w| w.parse::<f64>().ok())
                .filter(|w| (0.0..=1.0).contains(w))
                .map(Objective::Weighted)
                .ok_or_else(|| UnknownObjective(s.to_string())),
        }
    }
}

impl Plan {
    /// The plan of a search that found `path` (or, with `None`, ran out of time).
    fn from_search(path: Option<Vec<Config>>, iterations: u64, graph_size: usize) -> Plan {
        Plan {
            outcome: if path.is_some() {
                Outcome::Solved
            } else {
                Outcome::TimedOut
            },
            path: path.unwrap_or_default(),
            stats: Stats {
                iterations,
                graph_size,
                ..Stats::default()
            },
            search_path: None,
        }
    }
}

/// One planning query: the space, the checker, the ends, the step and the random stream.
pub struct Query<'a, S, V> {
    pub space: &'a S,
    pub validity: &'a mut V,
    pub start: Config,
    pub goal: Config,
    /// Largest configuration distance one extension covers.
    pub step: f64,
    pub rng: ChaCha8Rng,
    /// For the two-stage planner and RRT*'s energy objectives; without it, two-stage is
    /// RRT-Connect alone.
    pub deformation: Option<Deformation>,
    pub objective: Objective,
    /// Told about the search as it happens; `None` costs one branch per event.
    pub observer: Option<&'a mut dyn SearchObserver>,
}

impl<'a, S: StateSpace, V: Validity> Query<'a, S, V> {
    pub fn new(
        space: &'a S,
        validity: &'a mut V,
        start: Config,
        goal: Config,
        step: f64,
        seed: u64,
    ) -> Self {
        Query {
            space,
            validity,
            start,
            goal,
            step,
            rng: ChaCha8Rng::seed_from_u64(seed),
            deformation: None,
            objective: Objective::PathLength,
            observer: None,
        }
    }

    pub fn with_observer(mut self, observer: &'a mut dyn SearchObserver) -> Self {
        self.observer = Some(observer);
        self
    }

    /// Tells the observer, if any, about an event.
    fn observe(&mut self, event: impl FnOnce(&mut dyn SearchObserver)) {
        if let Some(observer) = self.observer.as_deref_mut() {
            event(observer);
        }
    }

    /// A configuration from the space, reported to the observer.
    fn sample(&mut self) -> Config {
        let q = self.space.sample(&mut self.rng);
        self.observe(|o| o.sampled(&q));
        q
    }

    pub fn with_objective(mut self, objective: Objective) -> Self {
        self.objective = objective;
        self
    }

    pub fn with_deformation(mut self, deformation: Deformation) -> Self {
        self.deformation = Some(deformation);
        self
    }

    /// `Err` with the outcome when the start or goal is invalid.
    fn check_ends(&mut self) -> Result<(), Outcome> {
        self.validity
            .check_state(&self.start)
            .map_err(Outcome::InvalidStart)?;
        self.validity
            .check_state(&self.goal)
            .map_err(Outcome::InvalidGoal)?;
        Ok(())
    }

    /// `to` moved at most `step` from `from`.
    fn steer(&self, from: &Config, to: &Config) -> Config {
        let d = self.space.distance(from, to);
        if d > self.step {
            self.space.interpolate(from, to, self.step / d)
        } else {
            *to
        }
    }
}

/// The planners beamplan offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    Prm,
    Rrt,
    RrtConnect,
    RrtStar,
    /// The paper's global planning idea: the clamped end's trajectory first (by
    /// RRT-Connect), then the deformation along it chosen for low curvature energy.
    TwoStage,
}

impl Algorithm {
    pub const ALL: [Algorithm; 5] = [
        Algorithm::Prm,
        Algorithm::Rrt,
        Algorithm::RrtConnect,
        Algorithm::RrtStar,
        Algorithm::TwoStage,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Prm => "prm",
            Algorithm::Rrt => "rrt",
            Algorithm::RrtConnect => "rrt-connect",
            Algorithm::RrtStar => "rrt-star",
            Algorithm::TwoStage => "two-stage",
        }
    }

    pub fn from_name(name: &str) -> Option<Algorithm> {
        Algorithm::ALL.into_iter().find(|a| a.name() == name)
    }

    /// `"prm, rrt, ..."`: the names, for messages.
    pub fn names() -> String {
        Algorithm::ALL.map(Algorithm::name).join(", ")
    }

    /// Runs the planner on the query.
    pub fn solve<S: StateSpace, V: Validity>(
        self,
        query: &mut Query<S, V>,
        termination: &Termination,
    ) -> Plan {
        let started = Instant::now();
        let before = query.validity.counts();
        let mut plan = match query.check_ends() {
            Err(outcome) => Plan {
                outcome,
                path: Vec::new(),
                stats: Stats::default(),
                search_path: None,
            },
            Ok(()) => match self {
                Algorithm::Prm => Prm::new().solve(query, termination),
                Algorithm::Rrt => rrt::solve(query, termination, false),
                Algorithm::RrtConnect => rrt::solve(query, termination, true),
                Algorithm::RrtStar => rrt_star::solve(query, termination),
                Algorithm::TwoStage => {
                    let mut plan = rrt::solve(query, termination, true);
                    if let (Outcome::Solved, Some(d)) = (&plan.outcome, query.deformation) {
                        let search = plan.path.clone();
                        shortcut(
                            query.validity,
                            &mut plan.path,
                            &mut query.rng,
                            SHORTCUT_ATTEMPTS,
                            termination,
                        );
                        plan.path =
                            d.lower_energy(query.space, query.validity, &plan.path, termination);
                        plan.search_path = Some(search);
                    }
                    plan
                }
            },
        };
        let after = query.validity.counts();
        plan.stats.states_checked = after.states - before.states;
        plan.stats.motions_checked = after.motions - before.motions;
        plan.stats.time_s = started.elapsed().as_secs_f64();
        plan
    }
}

impl std::str::FromStr for Algorithm {
    type Err = crate::scene::Problem;
    fn from_str(s: &str) -> Result<Algorithm, Self::Err> {
        Algorithm::from_name(s).ok_or_else(|| crate::scene::Problem::UnknownPlanner(s.to_string()))
    }
}

/// Shortcut attempts the two-stage planner (and `beamplan plan`) make.
pub const SHORTCUT_ATTEMPTS: usize = 200;

/// The extension step for a scene: a third of the object's length, at least 10 resolutions.
pub fn default_step(length: f64, resolution: f64) -> f64 {
    (length / 3.0).max(10.0 * resolution)
}

/// Walks parent links from `node` to the root; returns root first.
fn trace(nodes: &[Config], parents: &[usize], mut node: usize) -> Vec<Config> {
    let mut path = vec![nodes[node]];
    while parents[node] != node {
        node = parents[node];
        path.push(nodes[node]);
    }
    path.reverse();
    path
}
