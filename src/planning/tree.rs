//! A search tree and its extension step, shared by RRT, RRT-Connect and the two-stage
//! planner's first stage.

use super::{NearestTree, Query};
use crate::space::{Config, EMBEDDING, StateSpace};
use crate::validity::Validity;

pub(super) struct Tree {
    pub nodes: Vec<Config>,
    pub parents: Vec<usize>,
    nearest: NearestTree<EMBEDDING>,
}

pub(super) enum Extension {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

impl Tree {
    pub fn new(space: &impl StateSpace, root: Config) -> Tree {
        let mut nearest = NearestTree::new();
        nearest.add(space.embed(&root), 0);
        Tree {
            nodes: vec![root],
            parents: vec![0],
            nearest,
        }
    }

    pub fn push(&mut self, space: &impl StateSpace, q: Config, parent: usize) -> usize {
        let index = self.nodes.len();
        self.nearest.add(space.embed(&q), index);
        self.nodes.push(q);
        self.parents.push(parent);
        index
    }

    pub fn nearest(&self, space: &impl StateSpace, q: &Config) -> usize {
        self.nearest.nearest(&space.embed(q))
    }

    /// One step from the node nearest `target` toward it: the new node, if the motion
    /// there is valid.
    pub fn extend<S: StateSpace, V: Validity>(
        &mut self,
        query: &mut Query<S, V>,
        target: &Config,
    ) -> Extension {
        let near = self.nearest(query.space, target);
        let from = self.nodes[near];
        let to = query.steer(&from, target);
        // A zero-length extension adds nothing (and a k-d tree cannot split equal points).
        if to == from || !query.validity.check_motion(&from, &to) {
            return Extension::Trapped;
        }
        let index = self.push(query.space, to, near);
        query.observe(|o| o.connected(&from, &to));
        if to == *target {
            Extension::Reached(index)
        } else {
            Extension::Advanced(index)
        }
    }
}
