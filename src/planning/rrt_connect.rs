//! RRT-Connect: two trees, one from each end, each extended toward a sample in turn and
//! the other greedily toward the new node.

use super::query::trace;
use super::tree::{Extension, Tree};
use super::{Planner, Query, Search, Termination};
use crate::space::{Config, StateSpace};
use crate::validity::Validity;

/// RRT-Connect: two trees, each extended toward samples in turn and the other greedily toward it.
#[derive(Debug, Clone, Copy, Default)]
pub struct RrtConnect;

impl Planner for RrtConnect {
    fn name(&self) -> &'static str {
        "rrt-connect"
    }

    fn search<S: StateSpace, V: Validity>(
        &mut self,
        query: &mut Query<S, V>,
        termination: &Termination,
    ) -> Search {
        let mut trees = [
            Tree::new(query.space, query.start),
            Tree::new(query.space, query.goal),
        ];
        // Which tree extends toward the sample; they alternate.
        let mut grow = 0;
        let mut iteration = 0;
        let (path, stopped) = loop {
            if let Some(stop) = termination.stop(iteration) {
                break (None, Some(stop));
            }
            iteration += 1;
            query.observe(|o| o.iteration(iteration));
            let path = connect_step(query, &mut trees, grow);
            grow = 1 - grow;
            if path.is_some() {
                break (path, None);
            }
        };
        Search {
            path,
            iterations: iteration,
            graph_size: trees.iter().map(|t| t.nodes.len()).sum(),
            stopped,
        }
    }
}

/// Extends tree `grow` toward a sample, then the other greedily toward the new node; the
/// path when they meet.
fn connect_step<S: StateSpace, V: Validity>(
    query: &mut Query<S, V>,
    trees: &mut [Tree; 2],
    grow: usize,
) -> Option<Vec<Config>> {
    let target = query.sample();
    let [first, second] = trees;
    let (a, b) = if grow == 0 {
        (first, second)
    } else {
        (second, first)
    };
    let (Extension::Advanced(new) | Extension::Reached(new)) = a.extend(query, &target) else {
        return None;
    };
    let meet = a.nodes[new];
    let joined = loop {
        match b.extend(query, &meet) {
            Extension::Reached(j) => break j,
            Extension::Advanced(_) => {}
            Extension::Trapped => return None,
        }
    };
    let mut path = trace(&a.nodes, &a.parents, new);
    let mut rest = trace(&b.nodes, &b.parents, joined);
    rest.pop(); // the meeting configuration, already the last of `path`
    rest.reverse();
    path.extend(rest);
    if grow == 1 {
        path.reverse();
    }
    Some(path)
}
