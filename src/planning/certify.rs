//! Lazy certification: a path found with discrete motion checks is certified motion by
//! motion by conservative advancement; a motion that fails is repaired by a small
//! certified search between its ends, so the answer is always certified.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::{Outcome, Query, RrtConnect, Termination, solve};
use crate::space::{Config, StateSpace};
use crate::validity::{Certify, Uncertified};

/// Iterations a repair search may take.
const REPAIR_ITERATIONS: u64 = 20_000;

/// A path whose every motion is certified.
#[derive(Debug, Clone, PartialEq)]
pub struct CertifiedPath {
    /// Start to goal.
    pub path: Vec<Config>,
    /// The least clearance margin certified along it (clearance minus the object's radius
    /// and the polyline's chord gap).
    pub margin: f64,
    /// Motions that failed certification and were replaced by a certified search.
    pub repaired: usize,
}

/// Why a path could not be certified.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CertifyError {
    /// The deadline passed first.
    #[error("the time limit passed while certifying the path")]
    TimedOut,
    #[error(
        "motion {motion} could not be certified ({why}) and no certified detour was found within {REPAIR_ITERATIONS} iterations"
    )]
    /// A motion could be neither certified nor repaired.
    Unrepairable {
        /// The motion's index along the path.
        motion: usize,
        /// Why it could not be certified.
        why: Uncertified,
    },
}

/// Certifies every motion of `path` (start to goal, every state valid), repairing those
/// that fail with a certified RRT-Connect between their ends (extension `step`, random
/// stream `rng`; `validity`'s motion check certifies). Deterministic unless the deadline
/// passes.
///
/// # Errors
/// The deadline passed, or a motion could be neither certified nor repaired.
pub fn certify_path<S: StateSpace, V: Certify>(
    space: &S,
    validity: &mut V,
    path: &[Config],
    step: f64,
    rng: &mut ChaCha8Rng,
    termination: &Termination,
) -> Result<CertifiedPath, CertifyError> {
    let mut certified = CertifiedPath {
        path: path.first().copied().into_iter().collect(),
        margin: f64::INFINITY,
        repaired: 0,
    };
    for (motion, w) in path.windows(2).enumerate() {
        if termination.out_of_time() {
            return Err(CertifyError::TimedOut);
        }
        match validity.certify(&w[0], &w[1]) {
            Ok(c) => {
                certified.margin = certified.margin.min(c.margin);
                certified.path.push(w[1]);
            }
            Err(Uncertified::Deadline { .. }) => return Err(CertifyError::TimedOut),
            Err(why) => {
                let Some(detour) = repair(space, validity, &w[0], &w[1], step, rng, termination)
                else {
                    // A repair the deadline stopped is the deadline's, not the motion's.
                    if termination.out_of_time() {
                        return Err(CertifyError::TimedOut);
                    }
                    return Err(CertifyError::Unrepairable { motion, why });
                };
                certified.margin = certified.margin.min(detour.margin);
                certified.path.extend_from_slice(&detour.path[1..]);
                certified.repaired += 1;
            }
        }
    }
    Ok(certified)
}

/// A certified path from `a` to `b`, with its margin.
fn repair<S: StateSpace, V: Certify>(
    space: &S,
    validity: &mut V,
    a: &Config,
    b: &Config,
    step: f64,
    rng: &mut ChaCha8Rng,
    termination: &Termination,
) -> Option<CertifiedPath> {
    let mut query = Query::new(space, &mut *validity, *a, *b, step, rng.random());
    let plan = solve(
        &mut RrtConnect,
        &mut query,
        &termination.deadline_only().iterations(REPAIR_ITERATIONS),
    );
    if plan.outcome != Outcome::Solved {
        return None;
    }
    let mut margin = f64::INFINITY;
    for w in plan.path.windows(2) {
        margin = margin.min(validity.certify(&w[0], &w[1]).ok()?.margin);
    }
    Some(CertifiedPath {
        path: plan.path,
        margin,
        repaired: 0,
    })
}
