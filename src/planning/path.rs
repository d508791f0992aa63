//! Paths: length, deformation energy, and shortcutting.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::{StateSpace, Termination, Validity};
use crate::beam::Beam;
use crate::scene::Config;

/// Sum of the configuration distances between consecutive waypoints.
pub fn path_length(space: &impl StateSpace, path: &[Config]) -> f64 {
    path.windows(2).map(|w| space.distance(&w[0], &w[1])).sum()
}

/// The deformation along the path: the integral of the curvature energy CE over the
/// configuration distance travelled (trapezoids, one per `step` of distance at most).
/// Configurations without a shape (never on a valid path) count as zero.
pub fn path_energy(space: &impl StateSpace, beam: &Beam, path: &[Config], step: f64) -> f64 {
    let energy = |q: &Config| {
        beam.shape(q.delta, q.phi)
            .map_or(0.0, |s| s.curvature_energy())
    };
    let mut total = 0.0;
    for w in path.windows(2) {
        let d = space.distance(&w[0], &w[1]);
        let n = (d / step).ceil().max(1.0) as usize;
        let mut previous = energy(&w[0]);
        for i in 1..=n {
            let current = energy(&space.interpolate(&w[0], &w[1], i as f64 / n as f64));
            total += 0.5 * (previous + current) * d / n as f64;
            previous = current;
        }
    }
    total
}

/// Random shortcutting: `attempts` times, pick two waypoints and, when the direct motion
/// between them is valid, drop those in between. Every motion of the result is valid;
/// the result depends only on the path and the random stream, unless `termination`'s
/// time runs out first (then the attempts stop there).
pub fn shortcut(
    validity: &mut impl Validity,
    path: &mut Vec<Config>,
    rng: &mut ChaCha8Rng,
    attempts: usize,
    termination: &Termination,
) {
    for _ in 0..attempts {
        if path.len() < 3 || termination.out_of_time() {
            return;
        }
        let i = rng.random_range(0..path.len() - 2);
        let j = rng.random_range(i + 2..path.len());
        if validity.check_motion(&path[i], &path[j]).valid {
            path.drain(i + 1..j);
        }
    }
}
