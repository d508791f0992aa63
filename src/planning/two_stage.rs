//! The paper's global planner (Section 5.2): the clamped end's trajectory first, then the
//! deformations along it.
//!
//! Stage 1 is RRT-Connect over poses `(x0, y0, theta0)` alone. A pose is valid when some
//! deformation is valid there, and a pose motion when one deformation is valid all along
//! it; so every tree node carries such a *witness* deformation. An extension first keeps
//! its node's witness; when that motion is invalid it tries a few other deformations from
//! a lattice over the scene's ranges (drawn from the seeded stream), each reached by
//! deforming in place before the pose moves. The stage-1 path is therefore a valid path
//! of full configurations: pose motions at a fixed deformation and deformations at a
//! fixed pose, which is then shortcut as any planner's path is. Stage 2 ([`lower_energy`])
//! re-chooses the deformation at every step of
//! that trajectory, keeping the poses, for the least curvature energy with every state and
//! motion valid; the witnesses are always among its choices, so it always completes and is
//! never worse than stage 1.

use rand::Rng;

use super::{
    NearestTree, Planner, Query, SHORTCUT_ATTEMPTS, Search, Termination, lower_energy, shortcut,
};
use crate::space::{Config, Deformations, Interval, StateSpace};
use crate::validity::Validity;

/// Lattice values per deformation axis for the witnesses.
const WITNESS_LATTICE: usize = 5;
/// Other witnesses an extension tries after its own.
const WITNESS_TRIES: usize = 2;

/// The two-stage planner for deformations in the given ranges.
#[derive(Debug, Clone)]
pub struct TwoStage {
    /// Candidate witnesses: `(span, delta, phi)` on a lattice over the ranges.
    lattice: Vec<(f64, f64, f64)>,
    ranges: Deformations,
}

impl TwoStage {
    /// The planner for deformations in `ranges` (its witness lattice spans them).
    pub fn new(ranges: Deformations) -> TwoStage {
        let at =
            |r: Interval, i: usize| r.min + r.width() * i as f64 / (WITNESS_LATTICE - 1) as f64;
        // The span of an object held at one end (width 0) has one value.
        let spans = if ranges.span.width() > 0.0 {
            WITNESS_LATTICE
        } else {
            1
        };
        let mut lattice = Vec::new();
        for k in 0..spans {
            for i in 0..WITNESS_LATTICE {
                for j in 0..WITNESS_LATTICE {
                    lattice.push((at(ranges.span, k), at(ranges.delta, i), at(ranges.phi, j)));
                }
            }
        }
        // As before there was a span: neighbouring repeats (a range of width 0) go.
        lattice.dedup();
        TwoStage { lattice, ranges }
    }
}

/// A stage-1 node: its configuration (pose and witness) and, when its witness differs
/// from its parent's, the configuration between them (the parent's pose with this node's
/// witness: the deformation in place).
struct Node {
    q: Config,
    parent: usize,
    via: Option<Config>,
}

/// A tree over poses.
struct PoseTree {
    nodes: Vec<Node>,
    nearest: NearestTree<4>,
}

/// The pose part of `q`'s embedding: pose distances for the nearest-neighbour tree.
fn pose_of(space: &impl StateSpace, q: &Config) -> [f64; 4] {
    let [x, y, c, s, ..] = space.embed(q);
    [x, y, c, s]
}

fn same_pose(a: &Config, b: &Config) -> bool {
    (a.x, a.y, a.theta) == (b.x, b.y, b.theta)
}

enum Extension {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

impl PoseTree {
    fn new(space: &impl StateSpace, root: Config) -> PoseTree {
        let mut nearest = NearestTree::new();
        nearest.add(pose_of(space, &root), 0);
        PoseTree {
            nodes: vec![Node {
                q: root,
                parent: 0,
                via: None,
            }],
            nearest,
        }
    }

    /// The path from the root to `node` (or back, `reversed`), deformations in place
    /// included.
    fn path_to(&self, mut node: usize, reversed: bool) -> Vec<Config> {
        let mut path = vec![self.nodes[node].q];
        while self.nodes[node].parent != node {
            if let Some(via) = self.nodes[node].via {
                path.push(via);
            }
            node = self.nodes[node].parent;
            path.push(self.nodes[node].q);
        }
        if !reversed {
            path.reverse();
        }
        path
    }
}

impl TwoStage {
    /// One step of `tree` toward `target`'s pose: with the nearest node's witness, or else
    /// with a few others, each reached by deforming in place first.
    fn extend<S: StateSpace, V: Validity>(
        &self,
        query: &mut Query<S, V>,
        tree: &mut PoseTree,
        target: &Config,
    ) -> Extension {
        let near = tree.nearest.nearest(&pose_of(query.space, target));
        let from = tree.nodes[near].q;
        let goal_pose = target.with_deformation_of(&from);
        let to = query.steer(&from, &goal_pose);
        if same_pose(&to, &from) {
            return Extension::Trapped;
        }
        let mut added = None;
        if query.validity.check_motion(&from, &to) {
            added = Some((to, None));
        } else {
            for _ in 0..WITNESS_TRIES {
                let (span, delta, phi) =
                    self.lattice[query.rng.random_range(0..self.lattice.len())];
                let via = Config {
                    span,
                    delta,
                    phi,
                    ..from
                };
                let there = Config {
                    span,
                    delta,
                    phi,
                    ..to
                };
                if via != from
                    && query.validity.is_valid(&via)
                    && query.validity.check_motion(&from, &via)
                    && query.validity.check_motion(&via, &there)
                {
                    added = Some((there, Some(via)));
                    break;
                }
            }
        }
        let Some((q, via)) = added else {
            return Extension::Trapped;
        };
        let index = tree.nodes.len();
        tree.nearest.add(pose_of(query.space, &q), index);
        tree.nodes.push(Node {
            q,
            parent: near,
            via,
        });
        query.observe(|o| o.connected(&from, &q));
        if same_pose(&q, target) {
            Extension::Reached(index)
        } else {
            Extension::Advanced(index)
        }
    }

    /// Stage 1: RRT-Connect over poses; the path of full configurations.
    fn trajectory<S: StateSpace, V: Validity>(
        &self,
        query: &mut Query<S, V>,
        termination: &Termination,
    ) -> Search {
        let mut trees = [
            PoseTree::new(query.space, query.start),
            PoseTree::new(query.space, query.goal),
        ];
        let mut grow = 0;
        let mut iteration = 0;
        loop {
            if let Some(stop) = termination.stop(iteration) {
                return Search {
                    path: None,
                    iterations: iteration,
                    graph_size: trees.iter().map(|t| t.nodes.len()).sum(),
                    stopped: Some(stop),
                };
            }
            iteration += 1;
            query.observe(|o| o.iteration(iteration));
            let target = query.sample();
            let path = self.connect_step(query, &mut trees, grow, &target);
            grow = 1 - grow;
            if let Some(path) = path {
                return Search {
                    path: Some(path),
                    iterations: iteration,
                    graph_size: trees.iter().map(|t| t.nodes.len()).sum(),
                    stopped: None,
                };
            }
        }
    }

    fn connect_step<S: StateSpace, V: Validity>(
        &self,
        query: &mut Query<S, V>,
        trees: &mut [PoseTree; 2],
        grow: usize,
        target: &Config,
    ) -> Option<Vec<Config>> {
        let [first, second] = trees;
        let (a, b) = if grow == 0 {
            (first, second)
        } else {
            (second, first)
        };
        let (Extension::Advanced(new) | Extension::Reached(new)) = self.extend(query, a, target)
        else {
            return None;
        };
        let meet = a.nodes[new].q;
        let joined = loop {
            match self.extend(query, b, &meet) {
                Extension::Reached(j) => break j,
                Extension::Advanced(_) => {}
                Extension::Trapped => return None,
            }
        };
        // The two witnesses meet at one pose: deform from one to the other in place.
        let other = b.nodes[joined].q;
        if other != meet && !query.validity.check_motion(&meet, &other) {
            return None;
        }
        let mut path = a.path_to(new, false);
        let rest = b.path_to(joined, true);
        path.extend(rest.into_iter().skip(usize::from(other == meet)));
        if grow == 1 {
            path.reverse();
        }
        Some(path)
    }
}

impl Planner for TwoStage {
    fn name(&self) -> &'static str {
        "two-stage"
    }

    fn search<S: StateSpace, V: Validity>(
        &mut self,
        query: &mut Query<S, V>,
        termination: &Termination,
    ) -> Search {
        let mut search = self.trajectory(query, termination);
        // The trajectory as a planner would smooth it: shortcut between its waypoints
        // (each shortcut a valid motion), before the deformations are chosen along it.
        if let Some(path) = &mut search.path
            && !shortcut(
                query.validity,
                path,
                &mut query.rng,
                SHORTCUT_ATTEMPTS,
                &termination.deadline_only(),
            )
        {
            search.stopped = Some(super::Stop::Deadline);
        }
        if let (Some(path), Some(objective)) = (&search.path, query.objective) {
            let lowered = lower_energy(
                query.space,
                query.validity,
                objective,
                path,
                self.ranges,
                query.step / 2.0,
                &termination.deadline_only(),
            );
            if lowered.is_none() {
                search.stopped = Some(super::Stop::Deadline);
            }
            search.path = Some(lowered.unwrap_or_else(|| path.clone()));
        }
        search
    }
}
