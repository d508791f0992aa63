//! RRT (goal-biased) and RRT-Connect (two trees, greedy connection).

use rand::Rng;

use super::{NearestTree, Plan, Query, StateSpace, Termination, Validity, trace};
use crate::scene::Config;

/// The share of RRT samples that are the goal.
const GOAL_BIAS: f64 = 0.05;

struct Tree {
    nodes: Vec<Config>,
    parents: Vec<usize>,
    nearest: NearestTree,
}

impl Tree {
    fn new(space: &impl StateSpace, root: Config) -> Tree {
        let mut nearest = NearestTree::new();
        nearest.add(space, &root, 0);
        Tree {
            nodes: vec![root],
            parents: vec![0],
            nearest,
        }
    }

    fn push(&mut self, space: &impl StateSpace, q: Config, parent: usize) -> usize {
        let index = self.nodes.len();
        self.nearest.add(space, &q, index);
        self.nodes.push(q);
        self.parents.push(parent);
        index
    }
}

enum Extension {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

/// One step of `tree` toward `target`.
fn extend<S: StateSpace, V: Validity>(
    query: &mut Query<S, V>,
    tree: &mut Tree,
    target: &Config,
) -> Extension {
    let near = tree.nearest.nearest(query.space, target);
    let from = tree.nodes[near];
    let to = query.steer(&from, target);
    // A zero-length extension adds nothing (and a k-d tree cannot split equal points).
    if to == from || !query.validity.check_motion(&from, &to).valid {
        return Extension::Trapped;
    }
    let index = tree.push(query.space, to, near);
    query.observe(|o| o.connected(&from, &to));
    if to == *target {
        Extension::Reached(index)
    } else {
        Extension::Advanced(index)
    }
}

pub(super) fn solve<S: StateSpace, V: Validity>(
    query: &mut Query<S, V>,
    termination: &Termination,
    connect: bool,
) -> Plan {
    // RRT grows one tree from the start; RRT-Connect a second from the goal.
    let mut trees = vec![Tree::new(query.space, query.start)];
    if connect {
        trees.push(Tree::new(query.space, query.goal));
    }
    // RRT-Connect alternates which tree extends toward the sample.
    let mut grow = 0;
    let mut iteration = 0;
    let path = loop {
        if termination.reached(iteration) {
            break None;
        }
        iteration += 1;
        query.observe(|o| o.iteration(iteration));
        let path = if connect {
            let path = connect_step(query, &mut trees, grow);
            grow = 1 - grow;
            path
        } else {
            rrt_step(query, &mut trees[0])
        };
        if path.is_some() {
            break path;
        }
    };
    let graph_size = trees.iter().map(|t| t.nodes.len()).sum();
    Plan::from_search(path, iteration, graph_size)
}

/// Extends one tree toward a sample, then the other greedily toward the new node; the
/// path when they meet.
fn connect_step<S: StateSpace, V: Validity>(
    query: &mut Query<S, V>,
    trees: &mut [Tree],
    grow: usize,
) -> Option<Vec<Config>> {
    let target = query.sample();
    let (first, second) = trees.split_at_mut(1);
    let (a, b) = if grow == 0 {
        (&mut first[0], &mut second[0])
    } else {
        (&mut second[0], &mut first[0])
    };
    let (Extension::Advanced(new) | Extension::Reached(new)) = extend(query, a, &target) else {
        return None;
    };
    let meet = a.nodes[new];
    let joined = loop {
        match extend(query, b, &meet) {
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

/// Extends the tree toward a sample (the goal, now and then) and tries the goal from the
/// new node.
fn rrt_step<S: StateSpace, V: Validity>(
    query: &mut Query<S, V>,
    tree: &mut Tree,
) -> Option<Vec<Config>> {
    let target = if query.rng.random_bool(GOAL_BIAS) {
        query.goal
    } else {
        query.sample()
    };
    let (Extension::Advanced(new) | Extension::Reached(new)) = extend(query, tree, &target) else {
        return None;
    };
    let q = tree.nodes[new];
    if q == query.goal {
        return Some(trace(&tree.nodes, &tree.parents, new));
    }
    if query.space.distance(&q, &query.goal) <= query.step
        && query.validity.check_motion(&q, &query.goal).valid
    {
        let mut path = trace(&tree.nodes, &tree.parents, new);
        path.push(query.goal);
        return Some(path);
    }
    None
}
