//! Nearest neighbours over configurations: kiddo's mutable k-d tree on the embedding of
//! [`ConfigSpace::embed`](crate::space::ConfigSpace::embed), whose Euclidean distance is
//! the configuration distance (theta0's wrap-around included).

use std::num::NonZeroUsize;

use kiddo::{MutableKdTree, SquaredEuclidean};

use super::StateSpace;
use crate::scene::Config;

/// Configurations by index, searchable by distance.
pub struct NearestTree {
    tree: MutableKdTree<f64, 6>,
}

impl NearestTree {
    pub fn new() -> NearestTree {
        NearestTree {
            tree: MutableKdTree::default(),
        }
    }

    /// Adds configuration number `index`.
    pub fn add(&mut self, space: &impl StateSpace, q: &Config, index: usize) {
        let index = u32::try_from(index).expect("more than 4 billion nodes");
        self.tree
            .add(&space.embed(q), index)
            .expect("a finite point always fits the tree");
    }

    /// The index of the nearest configuration (the tree must not be empty).
    pub fn nearest(&self, space: &impl StateSpace, q: &Config) -> usize {
        let found = self
            .tree
            .query(&space.embed(q))
            .nearest_one::<SquaredEuclidean<f64>>()
            .execute();
        found.item as usize
    }

    /// The indices of the `k` nearest configurations, nearest first.
    pub fn k_nearest(&self, space: &impl StateSpace, q: &Config, k: usize) -> Vec<usize> {
        let Some(k) = NonZeroUsize::new(k) else {
            return Vec::new();
        };
        self.tree
            .query(&space.embed(q))
            .nearest_n::<SquaredEuclidean<f64>>(k)
            .execute()
            .into_iter()
            .map(|r| r.item as usize)
            .collect()
    }

    /// The indices within `radius` (configuration distance), nearest first.
    pub fn within(&self, space: &impl StateSpace, q: &Config, radius: f64) -> Vec<usize> {
        self.tree
            .query(&space.embed(q))
            .within::<SquaredEuclidean<f64>>(radius * radius)
            .execute()
            .into_iter()
            .map(|r| r.item as usize)
            .collect()
    }
}

impl Default for NearestTree {
    fn default() -> Self {
        Self::new()
    }
}
