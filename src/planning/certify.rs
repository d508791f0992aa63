//! Lazy certification: a path found with discrete motion checks is certified motion by
//! motion by conservative advancement; a motion that fails is repaired by a small
//! certified search between its ends, so the answer is always certified.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::{Outcome, Query, RrtConnect, Termination, solve};
use crate::space::{Config, StateSpace};
use crate::validity::{Certificate, CheckCounts, Invalidity, Uncertified, Validity};

/// Iterations a repair search may take.
const REPAIR_ITERATIONS: u64 = 20_000;

/// A path whose every motion is certified.
#[derive(Debug, Clone, PartialEq)]
pub struct CertifiedPath {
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
    #[error("the time limit passed while certifying the path")]
    TimedOut,
    #[error(
        "motion {motion} could not be certified ({why}) and no certified detour was found within {REPAIR_ITERATIONS} iterations"
    )]
    Unrepairable { motion: usize, why: Uncertified },
}

/// A validity whose motion check certifies (for repairs and for work after a lazy search).
pub struct Certifying<'v, V>(pub &'v mut V);

impl<V: Validity> Validity for Certifying<'_, V> {
    fn check_state(&mut self, q: &Config) -> Result<(), Invalidity> {
        self.0.check_state(q)
    }
    fn is_valid(&mut self, q: &Config) -> bool {
        self.0.is_valid(q)
    }
    fn check_motion(&mut self, a: &Config, b: &Config) -> bool {
        self.0.check_certified(a, b)
    }
    fn certify(&mut self, a: &Config, b: &Config) -> Result<Certificate, Uncertified> {
        self.0.certify(a, b)
    }
    fn check_certified(&mut self, a: &Config, b: &Config) -> bool {
        self.0.check_certified(a, b)
    }
    fn counts(&self) -> CheckCounts {
        self.0.counts()
    }
}

/// Certifies every motion of `path` (start to goal, every state valid), repairing those
/// that fail with a certified RRT-Connect between their ends (extension `step`, random
/// stream `rng`). Deterministic unless the deadline passes.
///
/// # Errors
/// The deadline passed, or a motion could be neither certified nor repaired.
pub fn certify_path<S: StateSpace, V: Validity>(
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
                let detour = repair(space, validity, &w[0], &w[1], step, rng, termination)
                    .ok_or(CertifyError::Unrepairable { motion, why })?;
                certified.margin = certified.margin.min(detour.margin);
                certified.path.extend_from_slice(&detour.path[1..]);
                certified.repaired += 1;
            }
        }
    }
    Ok(certified)
}

/// A certified path from `a` to `b`, with its margin.
fn repair<S: StateSpace, V: Validity>(
    space: &S,
    validity: &mut V,
    a: &Config,
    b: &Config,
    step: f64,
    rng: &mut ChaCha8Rng,
    termination: &Termination,
) -> Option<CertifiedPath> {
    let mut certifying = Certifying(validity);
    let mut query = Query::new(space, &mut certifying, *a, *b, step, rng.random());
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
