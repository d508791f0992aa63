//! Nearest neighbours over configurations: kiddo's mutable k-d tree on an embedding of
//! the configurations in R^K whose Euclidean distance is the configuration distance (see
//! [`StateSpace::embed`](crate::space::StateSpace::embed)).
//!
//! A k-d tree cannot split a bucket whose points all share the splitting coordinate, so
//! embeddings must not have constant coordinates ([`ConfigSpace`](crate::space::ConfigSpace)
//! makes sure of it); a point the tree still refuses is kept in a list searched in full,
//! so an insertion never fails.

use std::num::NonZeroUsize;

use kiddo::{MutableKdTree, SquaredEuclidean};

/// Points by index, searchable by distance.
#[derive(Debug)]
pub struct NearestTree<const K: usize> {
    tree: MutableKdTree<f64, K>,
    /// Points the tree could not take (never seen with the shipped embeddings).
    refused: Vec<([f64; K], u32)>,
}

fn squared_distance<const K: usize>(a: &[f64; K], b: &[f64; K]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

impl<const K: usize> NearestTree<K> {
    /// An empty tree.
    pub fn new() -> NearestTree<K> {
        NearestTree {
            tree: MutableKdTree::default(),
            refused: Vec::new(),
        }
    }

    /// Adds point number `index` (at most `u32::MAX`: a planner's graph is far smaller).
    pub fn add(&mut self, point: [f64; K], index: usize) {
        let index = index as u32;
        if self.tree.add(&point, index).is_err() {
            self.refused.push((point, index));
        }
    }

    /// The index of the nearest point (the tree must not be empty); ties go to the lower
    /// index.
    pub fn nearest(&self, point: &[f64; K]) -> usize {
        let found = self
            .tree
            .query(point)
            .nearest_one::<SquaredEuclidean<f64>>()
            .execute();
        let mut best = (found.distance, found.item);
        for (p, i) in &self.refused {
            let d = squared_distance(p, point);
            if d < best.0 || (d == best.0 && *i < best.1) {
                best = (d, *i);
            }
        }
        best.1 as usize
    }

    /// The indices of the `k` nearest points, nearest first.
    pub fn k_nearest(&self, point: &[f64; K], k: usize) -> Vec<usize> {
        let Some(n) = NonZeroUsize::new(k) else {
            return Vec::new();
        };
        let mut found: Vec<(f64, u32)> = self
            .tree
            .query(point)
            .nearest_n::<SquaredEuclidean<f64>>(n)
            .execute()
            .into_iter()
            .map(|r| (r.distance, r.item))
            .collect();
        if !self.refused.is_empty() {
            found.extend(
                self.refused
                    .iter()
                    .map(|(p, i)| (squared_distance(p, point), *i)),
            );
            found.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            found.truncate(k);
        }
        found.into_iter().map(|(_, i)| i as usize).collect()
    }
}

impl<const K: usize> Default for NearestTree<K> {
    fn default() -> Self {
        Self::new()
    }
}
