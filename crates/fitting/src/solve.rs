//! The default module length: the `l_m` that puts joint N on the free end.
//!
//! Let `u_N(l)` be the parameter of joint N when the chain is laid with module length `l`
//! (on the tangent extension past `u = 1`, so it is defined for every `l`). We solve
//! `F(l) = u_N(l) - 1 = 0` by Newton's method with the exact sensitivity `du_N / dl`,
//! safeguarded by bisection on a bracket.
//!
//! Well-posedness. While each module spans less than a quarter turn of the tangent (the
//! monotone range of [`crate::curve::MONOTONE_TURN`]), `|P(w) - P(u)|` increases in `w` and
//! decreases in `u`, so each `u_k+1` is a smooth increasing function of `(u_k, l)` and so is
//! `u_N(l)`: the root is unique and Newton's method converges from the bracket. Brackets:
//! `F(arc / N) >= 0` (each chord is at most the arc it spans), and `F -> -1` as `l -> 0`.
//! Where the condition fails (curls), `u_N(l)` can jump when a first crossing switches to a
//! later part of the curve; bisection then closes in on the jump and the solve reports
//! [`FitError::NoExactFit`].

use crate::crossing::Precision;
use crate::curve::Curve;
use crate::error::FitError;
use crate::probe::{Eval, Probe};
use crate::walk::{Guess, walk};

/// Relative tolerance (times the curve's size: the largest of its arc length, `|P(0)|` and
/// `|P(1)|`) within which joint N counts as on the free end.
pub const END_TOLERANCE: f64 = 1e-12;

/// Outer iterations before giving up (bisection alone reaches adjacent floats in ~60).
const MAX_OUTER: usize = 200;
/// Newton steps before bisection only.
const MAX_NEWTON: usize = 40;

/// The solved module length, with `joints` holding the chain (joint N snapped to `P(1)`).
pub(crate) struct Solved {
    /// The module length.
    pub length: f64,
    /// Whether every crossing of the final chain was found in its monotone range.
    pub monotone: bool,
    /// Chains laid during the solve.
    pub iterations: usize,
}

/// Solves for the module length that puts joint `modules` on the free end.
pub(crate) fn solve_end_length<C: Curve + ?Sized>(
    probe: &Probe<'_, C>,
    modules: usize,
    joints: &mut Vec<Eval>,
) -> Result<Solved, FitError> {
    let n = modules as f64;
    let end_speed = probe.end.d.norm();
    let converged = 64.0 * f64::EPSILON * probe.scale;
    let accept = END_TOLERANCE * probe.scale;
    // Bracket: F(lo) < 0, F(hi) >= 0; lo = 0 and hi = inf stand for "not found yet".
    let (mut lo, mut hi) = (0.0_f64, f64::INFINITY);
    let mut x = probe.arc_length / n;
    let mut best = (x, f64::INFINITY);
    let mut newton_steps = 0;
    let mut previous_f = f64::INFINITY;
    let mut sensitivities = Vec::with_capacity(modules + 1);
    let mut old_joints = Vec::with_capacity(modules + 1);
    let mut old_sensitivities = Vec::with_capacity(modules + 1);
    let mut old_length = f64::NAN;
    for iteration in 1..=MAX_OUTER {
        let guess = if iteration == 1 {
            Guess::Span
        } else {
            Guess::Previous {
                joints: &old_joints,
                sensitivities: &old_sensitivities,
                length: old_length,
            }
        };
        // The first chain only steers Newton's method: place its joints coarsely.
        let precision = if iteration == 1 {
            Precision::Coarse
        } else {
            Precision::Full
        };
        let walked = match walk(
            probe,
            x,
            modules,
            true,
            guess,
            precision,
            joints,
            &mut sensitivities,
        )? {
            Ok(w) => w,
            Err(off) => {
                return Err(FitError::NoExactFit {
                    modules,
                    reason: format!("joint {} found no crossing", off.joint),
                    jump: None,
                    best_length: best.0,
                    best_distance: best.1,
                });
            }
        };
        let last = joints[modules];
        let f = last.u - 1.0;
        if precision == Precision::Full {
            let distance = if f <= 0.0 {
                (last.p - probe.end.p).norm()
            } else {
                f * end_speed
            };
            if distance < best.1 {
                best = (x, distance);
            }
            if distance <= converged {
                return Ok(snap(joints, modules, probe, x, walked.monotone, iteration));
            }
            if f < 0.0 {
                lo = x;
            } else {
                hi = x;
            }
        }
        std::mem::swap(&mut old_joints, joints);
        std::mem::swap(&mut old_sensitivities, &mut sensitivities);
        old_length = x;
        let newton = walked
            .dudl
            .filter(|d| *d > 0.0)
            .map(|d| x - f / d)
            .filter(|v| *v > lo && *v < hi);
        if precision == Precision::Coarse {
            // The coarse chain's joints are off by up to ~1e-9 each, so its `F` is known only
            // to about N 1e-9. On a nearly straight curve `F(arc / N)` (the chord deficit) is
            // smaller than that, and the coarse sign can be wrong: taken as a bracket end, it
            // made bisection close in on a "jump" that is not there. So the coarse chain only
            // steers (a Newton step, or the same length again precisely); it neither
            // brackets nor counts as the best chain.
            x = match newton.filter(|v| *v <= 1e12 * probe.speed_bound) {
                Some(v) => {
                    newton_steps += 1;
                    v
                }
                None => x,
            };
            continue;
        }
        let shrinking = f.abs() < 0.5 * previous_f;
        previous_f = f.abs();
        x = match newton {
            Some(v) if newton_steps < MAX_NEWTON && (shrinking || newton_steps < 2) => {
                newton_steps += 1;
                v
            }
            _ if hi.is_infinite() => 2.0 * x,
            _ if lo == 0.0 => 0.5 * x,
            _ => 0.5 * (lo + hi),
        };
        if lo > 0.0 && hi.is_finite() && !(x > lo && x < hi) {
            break; // the bracket is down to adjacent floating-point numbers
        }
        if !(x.is_finite() && x > 0.0 && x <= 1e12 * probe.speed_bound) {
            break;
        }
    }
    if best.1 <= accept {
        let guess = Guess::Span;
        if let Ok(Ok(w)) = walk(
            probe,
            best.0,
            modules,
            true,
            guess,
            Precision::Full,
            joints,
            &mut sensitivities,
        ) {
            return Ok(snap(joints, modules, probe, best.0, w.monotone, MAX_OUTER));
        }
    }
    Err(FitError::NoExactFit {
        modules,
        reason: if lo > 0.0 && hi.is_finite() {
            format!(
                "joint {modules}'s parameter jumps past the free end between l_m = {lo} and \
                 {hi} (a first crossing switches to a later part of a curve that curls back)"
            )
        } else {
            "no bracket of the free end was found".to_string()
        },
        jump: (lo > 0.0 && hi.is_finite()).then_some((lo, hi)),
        best_length: best.0,
        best_distance: best.1,
    })
}

fn snap<C: Curve + ?Sized>(
    joints: &mut [Eval],
    modules: usize,
    probe: &Probe<'_, C>,
    length: f64,
    monotone: bool,
    iterations: usize,
) -> Solved {
    joints[modules] = probe.end;
    Solved {
        length,
        monotone,
        iterations,
    }
}
