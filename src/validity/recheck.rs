//! A brute-force recheck of a planned path.

use super::{Invalidity, StateChecker};
use crate::model::ShapeModel;
use crate::space::{Config, ConfigSpace, StateSpace};

/// Where a path failed its recheck.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathFault {
    /// No waypoints.
    #[error("the path is empty")]
    Empty,
    /// The first waypoint is not the start.
    #[error("the path starts at {0:?}, not at the start")]
    WrongStart(Vec<f64>),
    /// The last waypoint is not the goal.
    #[error("the path ends at {0:?}, not at the goal")]
    WrongGoal(Vec<f64>),
    /// A state of a motion, rechecked at the spacing of the motion's bound, is invalid.
    #[error("motion {motion}, state {state} of {states}: {why}")]
    Invalid {
        /// The motion's index along the path.
        motion: usize,
        /// The state's index along the motion.
        state: usize,
        /// How many states the motion was rechecked at.
        states: usize,
        /// Why it is invalid.
        why: Invalidity,
    },
    /// A state of a motion rechecked on measured displacements is invalid.
    #[error("motion {motion} at t = {t:.9}: {why}")]
    InvalidAt {
        /// The motion's index along the path.
        motion: usize,
        /// Where along it.
        t: f64,
        /// Why it is invalid.
        why: Invalidity,
    },
    /// A motion's shapes do not come closer however often it is halved.
    #[error(
        "motion {motion}: the shape jumps near t = {t:.9} (a model without a displacement bound, rechecked on measured displacements: states 2^-30 apart still move more than the spacing)"
    )]
    Jump {
        /// The motion's index along the path.
        motion: usize,
        /// Where along it.
        t: f64,
    },
}

/// Halvings after which two states still more than the spacing apart are a jump.
const MAX_HALVINGS: u32 = 30;

/// A brute-force recheck of a planned path in `space`: it starts at `start`, ends at
/// `goal`, and every state along every motion is valid when the states are spaced so that
/// no point of the curve moves more than `spacing` between two of them (by
/// [`StateChecker::displacement_bound`]). Use a spacing finer than the problem's
/// resolution (benches and tests use a tenth).
///
/// A model without a displacement bound (a robot, an object resting on pegs), or a motion
/// without one (an elastica change through deformations with no equilibrium), is rechecked
/// on measured displacements instead: states are halved until every sample point (joint)
/// of consecutive ones is at most `spacing` apart.
///
/// It is independent of the motion checks (discrete, certified and lazy planning alike):
/// it shares with them only the state check and the displacement bound, which the tests
/// check on their own.
///
/// # Errors
/// The first fault found.
pub fn recheck_path<M: ShapeModel>(
    checker: &mut StateChecker<'_, M>,
    space: &ConfigSpace,
    (start, goal): (&Config, &Config),
    path: &[Config],
    spacing: f64,
) -> Result<(), PathFault> {
    let (Some(first), Some(last)) = (path.first(), path.last()) else {
        return Err(PathFault::Empty);
    };
    if first != start {
        return Err(PathFault::WrongStart(space.numbers(first)));
    }
    if last != goal {
        return Err(PathFault::WrongGoal(space.numbers(last)));
    }
    let invalid = |motion, state, states, why| PathFault::Invalid {
        motion,
        state,
        states,
        why,
    };
    if path.len() == 1 {
        return checker
            .check_state(first)
            .map_err(|why| invalid(0, 0, 1, why));
    }
    for (motion, w) in path.windows(2).enumerate() {
        let Some(bound) = checker
            .displacement_bound(&w[0], &w[1])
            .filter(|b| b.is_finite())
        else {
            measured(checker, space, w, spacing, motion)?;
            continue;
        };
        let states = (bound / spacing).ceil().max(1.0) as usize;
        for state in 0..=states {
            let q = space.interpolate(&w[0], &w[1], state as f64 / states as f64);
            checker
                .check_state(&q)
                .map_err(|why| invalid(motion, state, states, why))?;
        }
    }
    Ok(())
}

/// Checks the motion `w[0] -> w[1]` halving until consecutive states' placed sample points
/// are at most `spacing` apart.
fn measured<M: ShapeModel>(
    checker: &mut StateChecker<'_, M>,
    space: &impl StateSpace,
    w: &[Config],
    spacing: f64,
    motion: usize,
) -> Result<(), PathFault> {
    let place = |checker: &mut StateChecker<'_, M>, t: f64| {
        let q = space.interpolate(&w[0], &w[1], t);
        let mut points = Vec::new();
        checker
            .place(&q, &mut points)
            .and_then(|sampled| {
                checker
                    .collider
                    .margin(&points, checker.required(sampled), 0.0)
            })
            .map_err(|why| PathFault::InvalidAt { motion, t, why })?;
        Ok::<_, PathFault>(points)
    };
    let mut stack = vec![(0.0, place(checker, 0.0)?, 1.0, place(checker, 1.0)?, 0)];
    while let Some((ta, a, tb, b, depth)) = stack.pop() {
        let moved = a
            .iter()
            .zip(&b)
            .map(|(p, q)| (p - q).norm())
            .fold(0.0, f64::max);
        if moved <= spacing {
            continue;
        }
        if depth >= MAX_HALVINGS {
            return Err(PathFault::Jump { motion, t: ta });
        }
        let tm = 0.5 * (ta + tb);
        let m = place(checker, tm)?;
        stack.push((tm, m.clone(), tb, b, depth + 1));
        stack.push((ta, a, tm, m, depth + 1));
    }
    Ok(())
}
