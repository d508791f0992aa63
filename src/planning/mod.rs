//! Sampling-based planners with the shape model as steering function.
//!
//! As in OMPL, the pieces are small interfaces: a [`StateSpace`] (sampling, distance,
//! interpolation), a [`Validity`] (state and motion checks), an
//! [`OptimizationObjective`], a [`Termination`] condition, a [`Planner`] and an
//! [`Outcome`]. Planners are generic over the space and the validity, so the hot path is
//! monomorphised. Every decision depends only on the seed and on deterministic budgets
//! until the time limit passes; past it the search stops and motion checks give up (as
//! invalid), and a result that either changed says it was cut short.

mod certify;
mod energy_pass;
mod nearest;
mod objective;
mod pipeline;
mod prm;
mod query;
mod registry;
mod rrt;
mod rrt_connect;
mod rrt_star;
mod settings;
mod shortcut;
mod termination;
mod tree;
mod two_stage;

pub use certify::{CertifiedPath, CertifyError, certify_path};
pub use energy_pass::lower_energy;
pub use nearest::NearestTree;
pub use objective::{Objective, OptimizationObjective};
pub use pipeline::{PlanRequest, Planned, PlanningProblem, Uncertifiable, plan};
pub use prm::Prm;
pub use query::Query;
pub use registry::{Algorithm, AnyPlanner};
pub use rrt::Rrt;
pub use rrt_connect::RrtConnect;
pub use rrt_star::RrtStar;
pub use settings::{MotionCheck, ObjectiveKind, UnknownName};
pub use shortcut::{SHORTCUT_ATTEMPTS, shortcut};
pub use termination::{Stop, Termination};
pub use two_stage::TwoStage;

use std::time::Instant;

use crate::space::{Config, StateSpace};
use crate::validity::{Invalidity, Validity};

/// A planner: solves a query under a termination condition.
///
/// A planner sees the problem only through its [`Query`]: the space (sampling, distance,
/// interpolation), the validity (state and motion checks) and the random stream. It stops
/// when [`Termination::stop`] says so and reports what it found as a [`Search`]; [`solve`]
/// checks the ends and counts the work around it.
///
/// # Example
/// The simplest planner: the straight motion, if it is valid.
/// ```
/// use beamplan::planning::{Outcome, Planner, Query, Search, Termination, solve};
/// use beamplan::scene::Scene;
/// use beamplan::space::StateSpace;
/// use beamplan::validity::Validity;
///
/// struct Straight;
///
/// impl Planner for Straight {
///     fn name(&self) -> &'static str {
///         "straight"
///     }
///     fn search<S: StateSpace, V: Validity>(
///         &mut self,
///         query: &mut Query<S, V>,
///         _: &Termination,
///     ) -> Search {
///         let valid = query.validity.check_motion(&query.start, &query.goal);
///         Search {
///             path: valid.then(|| vec![query.start, query.goal]),
///             iterations: 1,
///             graph_size: 2,
///             stopped: None,
///         }
///     }
/// }
///
/// let scene = Scene::load(std::path::Path::new("scenes/fig11-open.toml")).unwrap();
/// let mut checker = scene.discrete_checker();
/// let mut query = Query::new(&scene.space, &mut checker, scene.start, scene.goal, 0.3, 0);
/// let plan = solve(&mut Straight, &mut query, &Termination::none());
/// assert_eq!(plan.outcome, Outcome::Solved);
/// assert_eq!(plan.path, vec![scene.start, scene.goal]);
/// ```
pub trait Planner {
    /// The planner's name, as scene files and the command line write it.
    fn name(&self) -> &'static str;

    /// Searches from the query's start to its goal (both already checked valid).
    fn search<S: StateSpace, V: Validity>(
        &mut self,
        query: &mut Query<S, V>,
        termination: &Termination,
    ) -> Search;
}

/// What a search found.
#[derive(Debug, Clone, Default)]
pub struct Search {
    /// Start to goal, every motion valid by the query's motion check; `None` if not found.
    pub path: Option<Vec<Config>>,
    /// Iterations the search made.
    pub iterations: u64,
    /// Nodes of the tree(s) or roadmap.
    pub graph_size: usize,
    /// What stopped the search, if it stopped before it was done (an anytime planner cut
    /// short after a solution, or no solution at all).
    pub stopped: Option<Stop>,
}

/// What a planner reports while it searches, for recordings ([`crate::output::recording`]); every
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

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// A path was found.
    Solved,
    /// No path: the budget or the deadline came first.
    Unsolved(Stop),
    /// The start is not a valid state.
    InvalidStart(Invalidity),
    /// The goal is not a valid state.
    InvalidGoal(Invalidity),
    /// A lazy search's path had a motion that could be neither certified nor repaired.
    Uncertified(certify::CertifyError),
}

/// What a run did.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    /// Iterations the search made.
    pub iterations: u64,
    /// Nodes of the tree(s) or roadmap.
    pub graph_size: usize,
    /// Shapes checked, motion checks included.
    pub states_checked: u64,
    /// Motions checked.
    pub motions_checked: u64,
    /// Seconds of search.
    pub time_s: f64,
}

/// A run's result: the outcome and, when solved, the search's path from start to goal.
#[derive(Debug, Clone)]
pub struct Plan {
    /// How the run ended.
    pub outcome: Outcome,
    /// Start to goal (empty unless solved).
    pub path: Vec<Config>,
    /// The work done.
    pub stats: Stats,
    /// The deadline stopped the search before its budget (an anytime planner's path is
    /// then the best found so far).
    pub cut_short: bool,
}

/// Runs `planner` on `query`: checks the ends, searches, and counts the work.
pub fn solve<P: Planner, S: StateSpace, V: Validity>(
    planner: &mut P,
    query: &mut Query<S, V>,
    termination: &Termination,
) -> Plan {
    let started = Instant::now();
    let before = query.validity.counts();
    let ends = query
        .validity
        .check_state(&query.start)
        .map_err(Outcome::InvalidStart)
        .and_then(|()| {
            query
                .validity
                .check_state(&query.goal)
                .map_err(Outcome::InvalidGoal)
        });
    let mut plan = match ends {
        Err(outcome) => Plan {
            outcome,
            path: Vec::new(),
            stats: Stats::default(),
            cut_short: false,
        },
        Ok(()) => {
            let search = planner.search(query, termination);
            let solved = search.path.is_some();
            Plan {
                outcome: match (solved, search.stopped) {
                    (true, _) => Outcome::Solved,
                    (false, stop) => Outcome::Unsolved(stop.unwrap_or(Stop::Budget)),
                },
                cut_short: solved && search.stopped == Some(Stop::Deadline),
                path: search.path.unwrap_or_default(),
                stats: Stats {
                    iterations: search.iterations,
                    graph_size: search.graph_size,
                    ..Stats::default()
                },
            }
        }
    };
    let after = query.validity.counts();
    plan.stats.states_checked = after.states - before.states;
    plan.stats.motions_checked = after.motions - before.motions;
    plan.stats.time_s = started.elapsed().as_secs_f64();
    plan
}

/// The extension step for a scene: a third of the object's length, at least 10 resolutions.
pub fn default_step(length: f64, resolution: f64) -> f64 {
    (length / 3.0).max(10.0 * resolution)
}
