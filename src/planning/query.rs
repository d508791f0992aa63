//! One planning query: the space, the validity, the ends, the step, the random stream, the
//! objective and an optional observer.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::{OptimizationObjective, SearchObserver};
use crate::space::{Config, StateSpace};
use crate::validity::Validity;

/// One planning query.
pub struct Query<'a, S, V> {
    /// Where configurations are sampled and how they move.
    pub space: &'a S,
    /// State and motion validity.
    pub validity: &'a mut V,
    /// Where the path starts.
    pub start: Config,
    /// Where it ends.
    pub goal: Config,
    /// Largest configuration distance one extension covers.
    pub step: f64,
    /// The search's random stream (from the seed).
    pub rng: ChaCha8Rng,
    /// What optimising planners minimise (and the two-stage planner's deformation pass);
    /// `None` is the configuration path length.
    pub objective: Option<&'a dyn OptimizationObjective>,
    /// Told about the search as it happens; `None` costs one branch per event.
    pub observer: Option<&'a mut dyn SearchObserver>,
}

impl<'a, S: StateSpace, V: Validity> Query<'a, S, V> {
    /// The query from `start` to `goal` in `space`, checked by `validity`, extending by at most `step`, drawing from the stream of `seed`.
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
            objective: None,
            observer: None,
        }
    }

    /// The same query, telling `observer` what the search does.
    pub fn with_observer(mut self, observer: &'a mut dyn SearchObserver) -> Self {
        self.observer = Some(observer);
        self
    }

    /// The same query, minimising `objective` (optimising planners).
    pub fn with_objective(mut self, objective: &'a dyn OptimizationObjective) -> Self {
        self.objective = Some(objective);
        self
    }

    /// Tells the observer, if any, about an event.
    pub(super) fn observe(&mut self, event: impl FnOnce(&mut dyn SearchObserver)) {
        if let Some(observer) = self.observer.as_deref_mut() {
            event(observer);
        }
    }

    /// A configuration from the space, reported to the observer.
    pub(super) fn sample(&mut self) -> Config {
        let q = self.space.sample(&mut self.rng);
        self.observe(|o| o.sampled(&q));
        q
    }

    /// `to` moved at most `step` from `from`.
    pub(super) fn steer(&self, from: &Config, to: &Config) -> Config {
        let d = self.space.distance(from, to);
        if d > self.step {
            self.space.interpolate(from, to, self.step / d)
        } else {
            *to
        }
    }

    /// The cost of the motion `a -> b` with the ends' state costs (path length without an
    /// objective).
    pub(super) fn motion_cost(&self, a: &Config, ca: f64, b: &Config, cb: f64) -> f64 {
        match self.objective {
            Some(o) => o.motion_cost(a, ca, b, cb),
            None => self.space.distance(a, b),
        }
    }

    /// A state's cost rate (0 without an objective).
    pub(super) fn state_cost(&self, q: &Config) -> f64 {
        self.objective.map_or(0.0, |o| o.state_cost(q))
    }
}

/// Walks parent links from `node` to the root; returns root first.
pub(super) fn trace(nodes: &[Config], parents: &[usize], mut node: usize) -> Vec<Config> {
    let mut path = vec![nodes[node]];
    while parents[node] != node {
        node = parents[node];
        path.push(nodes[node]);
    }
    path.reverse();
    path
}
