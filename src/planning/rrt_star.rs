//! RRT* (k-nearest variant): an anytime, asymptotically optimal tree for the query's
//! objective, stopped by a deterministic convergence rule (the deadline only caps it).

use rand::Rng;

use super::query::trace;
use super::{NearestTree, Planner, Query, Search, Stop, Termination};
use crate::space::{Config, EMBEDDING, StateSpace};
use crate::validity::Validity;

/// RRT*. After its first solution it keeps improving, and checks every
/// `convergence_window` iterations whether the best cost fell by at least
/// `convergence_ratio` since the last check; when it did not, it has converged and stops
/// (or at the termination's iteration budget, if that comes first).
#[derive(Debug, Clone, Copy)]
pub struct RrtStar {
    /// Share of iterations that sample the goal.
    pub goal_bias: f64,
    /// Iterations over which the best cost must fall by `convergence_ratio` to go on.
    pub convergence_window: u64,
    /// The least relative fall of the best cost over the window that goes on.
    pub convergence_ratio: f64,
}

impl Default for RrtStar {
    fn default() -> Self {
        RrtStar {
            goal_bias: 0.05,
            convergence_window: 1000,
            convergence_ratio: 0.01,
        }
    }
}

struct Node {
    q: Config,
    parent: usize,
    /// Cost from the start.
    cost: f64,
    /// The objective's state cost of `q`.
    rate: f64,
    children: Vec<usize>,
}

impl Planner for RrtStar {
    fn name(&self) -> &'static str {
        "rrt-star"
    }

    fn search<S: StateSpace, V: Validity>(
        &mut self,
        query: &mut Query<S, V>,
        termination: &Termination,
    ) -> Search {
        let goal_rate = query.state_cost(&query.goal);
        let mut nodes = vec![Node {
            q: query.start,
            parent: 0,
            cost: 0.0,
            rate: query.state_cost(&query.start),
            children: Vec::new(),
        }];
        let mut nearest = NearestTree::new();
        nearest.add(query.space.embed(&query.start), 0);
        // Nodes with a valid motion to the goal.
        let mut goal_links: Vec<usize> = Vec::new();
        let best = |nodes: &[Node], links: &[usize], query: &Query<S, V>| {
            links
                .iter()
                .map(|&i| {
                    let n = &nodes[i];
                    let c = n.cost + query.motion_cost(&n.q, n.rate, &query.goal, goal_rate);
                    (c, i)
                })
                .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
        };
        let mut checkpoint: Option<(u64, f64)> = None;
        let mut iteration = 0;
        let stopped = loop {
            if let Some(stop) = termination.stop(iteration) {
                break Some(stop);
            }
            if let Some((c, _)) = best(&nodes, &goal_links, query) {
                if termination.stops_at_first_solution() {
                    break None;
                }
                match checkpoint {
                    None => checkpoint = Some((iteration, c)),
                    Some((at, previous)) if iteration >= at + self.convergence_window => {
                        if c > previous * (1.0 - self.convergence_ratio) {
                            break None;
                        }
                        checkpoint = Some((iteration, c));
                    }
                    Some(_) => {}
                }
            }
            iteration += 1;
            query.observe(|o| o.iteration(iteration));
            self.grow(query, &mut nodes, &mut nearest, &mut goal_links);
        };
        let path = best(&nodes, &goal_links, query).map(|(_, b)| {
            let parents: Vec<usize> = nodes.iter().map(|n| n.parent).collect();
            let configs: Vec<Config> = nodes.iter().map(|n| n.q).collect();
            let mut path = trace(&configs, &parents, b);
            if configs[b] != query.goal {
                path.push(query.goal);
            }
            path
        });
        Search {
            stopped: if path.is_some() && stopped == Some(Stop::Budget) {
                None
            } else {
                stopped
            },
            path,
            iterations: iteration,
            graph_size: nodes.len(),
        }
    }
}

impl RrtStar {
    /// One iteration: a new node with the cheapest valid parent among its neighbours, then
    /// the neighbours rewired through it where that is cheaper.
    fn grow<S: StateSpace, V: Validity>(
        &self,
        query: &mut Query<S, V>,
        nodes: &mut Vec<Node>,
        nearest: &mut NearestTree<EMBEDDING>,
        goal_links: &mut Vec<usize>,
    ) {
        let target = if query.rng.random_bool(self.goal_bias) {
            query.goal
        } else {
            query.sample()
        };
        let near = nearest.nearest(&query.space.embed(&target));
        let to = query.steer(&nodes[near].q, &target);
        // A zero-length extension adds nothing (and a k-d tree cannot split equal points).
        if to == nodes[near].q || !query.validity.check_motion(&nodes[near].q, &to) {
            return;
        }
        let rate = query.state_cost(&to);
        // k-nearest RRT*: k = 2e ln(n) neighbours keeps asymptotic optimality without a
        // radius to tune against the space's volume.
        let k = (2.0 * std::f64::consts::E * (nodes.len() as f64 + 1.0).ln()).ceil() as usize;
        let neighbours = nearest.k_nearest(&query.space.embed(&to), k);
        let cost_via = |m: usize, nodes: &[Node]| {
            nodes[m].cost + query.motion_cost(&nodes[m].q, nodes[m].rate, &to, rate)
        };
        // The parent: candidates cheaper than the nearest node by cost, the first with a
        // valid motion (the nearest node's motion is known valid).
        let near_cost = cost_via(near, nodes);
        let mut candidates: Vec<(f64, usize)> = neighbours
            .iter()
            .filter(|&&m| m != near)
            .map(|&m| (cost_via(m, nodes), m))
            .filter(|&(c, _)| c < near_cost)
            .collect();
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let (mut parent, mut cost) = (near, near_cost);
        for (c, m) in candidates {
            if query.validity.check_motion(&nodes[m].q, &to) {
                (parent, cost) = (m, c);
                break;
            }
        }
        let new = nodes.len();
        nodes.push(Node {
            q: to,
            parent,
            cost,
            rate,
            children: Vec::new(),
        });
        nodes[parent].children.push(new);
        let from = nodes[parent].q;
        query.observe(|o| o.connected(&from, &to));
        nearest.add(query.space.embed(&to), new);
        for &m in &neighbours {
            let c = cost + query.motion_cost(&to, rate, &nodes[m].q, nodes[m].rate);
            if m != parent && c < nodes[m].cost && query.validity.check_motion(&to, &nodes[m].q) {
                let old = nodes[m].parent;
                nodes[old].children.retain(|&k| k != m);
                nodes[m].parent = new;
                nodes[new].children.push(m);
                let target = nodes[m].q;
                query.observe(|o| o.connected(&to, &target));
                // Lower the whole subtree's costs by the same amount.
                let drop = nodes[m].cost - c;
                let mut stack = vec![m];
                while let Some(k) = stack.pop() {
                    nodes[k].cost -= drop;
                    stack.extend(nodes[k].children.iter().copied());
                }
            }
        }
        if query.space.distance(&to, &query.goal) <= query.step
            && (to == query.goal || query.validity.check_motion(&to, &query.goal))
        {
            goal_links.push(new);
        }
    }
}
