//! PRM: a roadmap of valid configurations, each linked to its k nearest by valid motions;
//! it persists across queries on one scene.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::{NearestTree, Planner, Query, Search, Termination};
use crate::space::{Config, EMBEDDING, StateSpace};
use crate::validity::Validity;

/// Neighbours each new roadmap node tries to link to.
const NEIGHBOURS: usize = 10;

/// A probabilistic roadmap.
#[derive(Debug, Default)]
pub struct Prm {
    nodes: Vec<Config>,
    edges: Vec<Vec<(usize, f64)>>,
    /// Union-find over nodes: which are connected.
    components: Vec<usize>,
    nearest: NearestTree<EMBEDDING>,
}

impl Prm {
    /// An empty roadmap.
    pub fn new() -> Prm {
        Prm::default()
    }

    /// How many nodes the roadmap has.
    pub fn size(&self) -> usize {
        self.nodes.len()
    }

    fn root(&mut self, mut i: usize) -> usize {
        while self.components[i] != i {
            self.components[i] = self.components[self.components[i]];
            i = self.components[i];
        }
        i
    }

    /// Adds a valid configuration and links it to its nearest nodes.
    fn insert<S: StateSpace, V: Validity>(&mut self, query: &mut Query<S, V>, q: Config) -> usize {
        let index = self.nodes.len();
        let neighbours = if index == 0 {
            Vec::new()
        } else {
            self.nearest.k_nearest(&query.space.embed(&q), NEIGHBOURS)
        };
        self.nodes.push(q);
        self.edges.push(Vec::new());
        self.components.push(index);
        self.nearest.add(query.space.embed(&q), index);
        for m in neighbours {
            if query.validity.check_motion(&self.nodes[m], &q) {
                let d = query.space.distance(&self.nodes[m], &q);
                self.edges[m].push((index, d));
                self.edges[index].push((m, d));
                let (a, b) = (self.root(m), self.root(index));
                self.components[a.max(b)] = a.min(b);
                query.observe(|o| o.connected(&self.nodes[m], &q));
            }
        }
        index
    }

    /// Dijkstra over the roadmap (ties broken by node index, for determinism).
    fn shortest_path(&self, start: usize, goal: usize) -> Option<Vec<Config>> {
        let mut best = vec![f64::INFINITY; self.nodes.len()];
        let mut previous = vec![usize::MAX; self.nodes.len()];
        let mut heap = BinaryHeap::new();
        best[start] = 0.0;
        heap.push(Reverse((Ordered(0.0), start)));
        while let Some(Reverse((Ordered(d), i))) = heap.pop() {
            if i == goal {
                let mut path = vec![self.nodes[goal]];
                let mut k = goal;
                while k != start {
                    k = previous[k];
                    path.push(self.nodes[k]);
                }
                path.reverse();
                return Some(path);
            }
            if d > best[i] {
                continue;
            }
            for &(j, w) in &self.edges[i] {
                if d + w < best[j] {
                    best[j] = d + w;
                    previous[j] = i;
                    heap.push(Reverse((Ordered(d + w), j)));
                }
            }
        }
        None
    }
}

impl Planner for Prm {
    fn name(&self) -> &'static str {
        "prm"
    }

    /// Grows the roadmap until start and goal are connected, then returns the shortest
    /// roadmap path between them.
    fn search<S: StateSpace, V: Validity>(
        &mut self,
        query: &mut Query<S, V>,
        termination: &Termination,
    ) -> Search {
        let start = self.insert(query, query.start);
        let goal = self.insert(query, query.goal);
        let mut iteration = 0;
        let (path, stopped) = loop {
            if self.root(start) == self.root(goal) {
                break (self.shortest_path(start, goal), None);
            }
            if let Some(stop) = termination.stop(iteration) {
                break (None, Some(stop));
            }
            iteration += 1;
            query.observe(|o| o.iteration(iteration));
            let q = query.sample();
            if query.validity.is_valid(&q) {
                self.insert(query, q);
            }
        };
        Search {
            path,
            iterations: iteration,
            graph_size: self.nodes.len(),
            stopped,
        }
    }
}

/// A total order on finite distances for the heap.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ordered(f64);
impl Eq for Ordered {}
impl PartialOrd for Ordered {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Ordered {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}
