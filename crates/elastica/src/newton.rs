//! Newton's method with a contraction test, and predictor-corrector continuation, for the
//! shooting problems (2 unknowns for the free end, 3 for the held rod).

use nalgebra::{SMatrix, SVector};

use crate::error::ElasticaError;
use crate::taylor::Recorder;

/// Final tolerance on the end conditions (dimensionless, max norm).
pub(crate) const FINAL_TOLERANCE: f64 = 1e-12;
/// Tolerance at intermediate continuation points.
pub(crate) const STEP_TOLERANCE: f64 = 1e-6;
/// Largest accepted ratio of successive Newton corrections.
const CONTRACTION: f64 = 0.5;
const MAX_ITERATIONS: usize = 16;
/// Continuation gives up below this step in `t`.
pub(crate) const MIN_STEP: f64 = 1.0 / 4096.0;

/// A shooting map: unknown load coordinates `u` to the end quantities it produces and
/// their Jacobian, recording the base shape's dense output into the recorder.
pub(crate) trait Shooting<const N: usize> {
    /// End quantities and, when `jacobian`, their Jacobian (else `None`), integrated with
    /// local truncation tolerance `tolerance` (recorded into `rec` only when it is the
    /// accurate [`crate::taylor::TOLERANCE`]).
    fn shoot(
        &self,
        u: &SVector<f64, N>,
        rec: &mut Recorder,
        jacobian: bool,
        tolerance: f64,
    ) -> Result<(SVector<f64, N>, Option<SMatrix<f64, N, N>>), ElasticaError>;

    /// Told the residual before each trial shot of the corrector (the held shot scans for
    /// conjugate points only when close to convergence).
    fn hint(&self, _residual: f64) {}

    /// Finishes a solve without another integration, if the problem can: called with the
    /// point `u`, its residual vector `r` (from an accurate shot, recorded in `rec`) when
    /// that residual is above the final tolerance, and the Jacobian Newton is using (from
    /// an earlier, coarse shot). Returns the corrected point and an estimate of its
    /// residual, having corrected `rec` to its shape.
    fn polish(
        &self,
        _u: &SVector<f64, N>,
        _r: &SVector<f64, N>,
        _jacobian: &SMatrix<f64, N, N>,
        _rec: &mut Recorder,
    ) -> Option<(SVector<f64, N>, f64)> {
        None
    }

    /// The predictor from the start of a continuation (`t = 0`) to the end conditions
    /// `target`, if the problem has a better one than the tangent.
    fn seed(&self, _target: &SVector<f64, N>) -> Option<SVector<f64, N>> {
        None
    }
}

/// Below this residual the corrector stops updating the Jacobian (chord steps): the
/// remaining corrections are tiny and the Jacobian from the last full step is accurate
/// enough for them, at a third of the cost per integration.
const CHORD_RESIDUAL: f64 = 1e-5;
/// Above this residual the corrector integrates coarsely (about twice the step): only
/// the final iterations need the accurate shape.
const COARSE_RESIDUAL: f64 = 1e-5;
/// The integration tolerance for the next shot, from the current residual. (A third,
/// rougher level for the first iterations was tried: it made Newton fail more often.)
fn accuracy(residual: f64) -> f64 {
    if residual > COARSE_RESIDUAL {
        crate::taylor::COARSE_TOLERANCE
    } else {
        crate::taylor::TOLERANCE
    }
}
/// Corrections below this always pass the contraction test: they are at the level of
/// the coarse integrations' truncation error, which the switch to accurate ones exposes.
const CORRECTION_FLOOR: f64 = 1e-6;

/// A converged point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Solution<const N: usize> {
    pub u: SVector<f64, N>,
    pub jacobian: SMatrix<f64, N, N>,
    pub residual: f64,
    pub iterations: usize,
}

/// Why a corrector stopped without converging.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Failure {
    pub residual: f64,
    pub iterations: usize,
}

/// Solves `m x = b` by Gaussian elimination with partial pivoting; `None` when `m` is
/// singular (a zero pivot) or the solution is not finite.
pub(crate) fn solve<const N: usize>(
    m: &SMatrix<f64, N, N>,
    b: &SVector<f64, N>,
) -> Option<SVector<f64, N>> {
    let mut a = *m;
    let mut x = *b;
    for col in 0..N {
        let mut pivot = col;
        for row in col + 1..N {
            if a[(row, col)].abs() > a[(pivot, col)].abs() {
                pivot = row;
            }
        }
        if a[(pivot, col)] == 0.0 {
            return None;
        }
        if pivot != col {
            a.swap_rows(pivot, col);
            x.swap_rows(pivot, col);
        }
        for row in col + 1..N {
            let f = a[(row, col)] / a[(col, col)];
            for k in col..N {
                a[(row, k)] -= f * a[(col, k)];
            }
            x[row] -= f * x[col];
        }
    }
    for col in (0..N).rev() {
        let mut v = x[col];
        for k in col + 1..N {
            v -= a[(col, k)] * x[k];
        }
        x[col] = v / a[(col, col)];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Determinant (for N = 2 or 3 in closed form, else by elimination).
pub(crate) fn det<const N: usize>(m: &SMatrix<f64, N, N>) -> f64 {
    match N {
        1 => m[(0, 0)],
        2 => m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)],
        3 => {
            m[(0, 0)] * (m[(1, 1)] * m[(2, 2)] - m[(1, 2)] * m[(2, 1)])
                - m[(0, 1)] * (m[(1, 0)] * m[(2, 2)] - m[(1, 2)] * m[(2, 0)])
                + m[(0, 2)] * (m[(1, 0)] * m[(2, 1)] - m[(1, 1)] * m[(2, 0)])
        }
        _ => {
            let mut a = *m;
            let mut d = 1.0;
            for col in 0..N {
                let mut pivot = col;
                for row in col + 1..N {
                    if a[(row, col)].abs() > a[(pivot, col)].abs() {
                        pivot = row;
                    }
                }
                if a[(pivot, col)] == 0.0 {
                    return 0.0;
                }
                if pivot != col {
                    a.swap_rows(pivot, col);
                    d = -d;
                }
                d *= a[(col, col)];
                for row in col + 1..N {
                    let f = a[(row, col)] / a[(col, col)];
                    for k in col..N {
                        a[(row, k)] -= f * a[(col, k)];
                    }
                }
            }
            d
        }
    }
}

fn max_norm<const N: usize>(v: &SVector<f64, N>) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Newton from `u` towards `target`; on success `rec` holds the shape of the returned
/// solution.
///
/// Each correction `du = -J^-1 r` is tried in full; the trial is accepted when the next
/// simplified correction `J^-1 r(u + lambda du)` (old Jacobian) has shrunk: below
/// [`CONTRACTION`] times `|du|` when undamped (continuation correctors: a failure means
/// the predictor was too far, and the step in `t` is halved), below `(1 - lambda / 4)
/// |du|` when `damped` (Deuflhard's natural monotonicity test), halving `lambda` down to
/// 1/64 otherwise. Fails on a singular Jacobian, a non-finite value or 16 iterations.
/// A damped solve may end with [`Shooting::polish`] instead of a last shot.
pub(crate) fn correct<const N: usize>(
    problem: &impl Shooting<N>,
    target: &SVector<f64, N>,
    u0: SVector<f64, N>,
    tolerance: f64,
    rec: &mut Recorder,
    damped: bool,
) -> Result<Solution<N>, Failure> {
    let fail = |residual: f64, iterations: usize| Failure {
        residual,
        iterations,
    };
    let mut u = u0;
    rec.steps.clear();
    let mut accurate = crate::taylor::COARSE_TOLERANCE;
    let (mut end, jac) = problem
        .shoot(&u, rec, true, accurate)
        .map_err(|_| fail(f64::INFINITY, 1))?;
    let mut jacobian = jac.ok_or(fail(f64::INFINITY, 1))?;
    let mut r = end - target;
    let mut shoots = 1;
    for iteration in 0..MAX_ITERATIONS {
        let residual = max_norm(&r);
        if !residual.is_finite() {
            return Err(fail(residual, shoots));
        }
        let solution = Solution {
            u,
            jacobian,
            residual,
            iterations: shoots,
        };
        let coarse = accurate != crate::taylor::TOLERANCE;
        if residual <= tolerance && !coarse {
            return Ok(solution);
        }
        // Only from a seed: a continuation's corrector may sit where the linear
        // correction's second-order error is not negligible (large, ill-conditioned
        // loads). Not in the last iteration, whose shot could not be checked (the same
        // failures as with the shot).
        if damped
            && !coarse
            && iteration + 1 < MAX_ITERATIONS
            && let Some((u, residual)) = problem.polish(&u, &r, &jacobian, rec)
        {
            return Ok(Solution {
                u,
                residual,
                ..solution
            });
        }
        let du = solve(&jacobian, &(-r)).ok_or(fail(residual, shoots))?;
        let step = max_norm(&du);
        // Round-off floor: the correction no longer changes u and the residual is small.
        if step <= 4.0 * f64::EPSILON * (1.0 + max_norm(&u))
            && residual <= 1e3 * tolerance
            && !coarse
        {
            return Ok(solution);
        }
        let chord = residual <= CHORD_RESIDUAL;
        accurate = accuracy(residual);
        let mut lambda = 1.0;
        loop {
            let trial = u + du * lambda;
            problem.hint(residual);
            rec.steps.clear();
            shoots += 1;
            let shot = problem.shoot(&trial, rec, !chord, accurate);
            let accepted = match &shot {
                Ok((e, _)) => solve(&jacobian, &(target - e)).is_some_and(|bar| {
                    let limit = if damped {
                        (1.0 - 0.25 * lambda) * step
                    } else {
                        CONTRACTION * step
                    };
                    max_norm(&bar) <= limit.max(CORRECTION_FLOOR)
                }),
                Err(_) => false,
            };
            if accepted {
                if let Ok((e, j)) = shot {
                    u = trial;
                    end = e;
                    r = end - target;
                    if let Some(j) = j {
                        jacobian = j;
                    }
                }
                break;
            }
            if !damped || lambda <= 1.0 / 64.0 {
                return Err(fail(residual, shoots));
            }
            lambda *= 0.5;
        }
    }
    Err(fail(max_norm(&r), shoots))
}

/// Where a continuation stopped.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Stop {
    /// The step in `t` fell below [`MIN_STEP`] at `t = reached` (a fold, or a region the
    /// corrector cannot resolve).
    Fold { reached: f64 },
}

/// Follows the solutions of `end(u) = from + t (to - from)` from `t = 0` (where `start`
/// solves it) to `t = 1`: Euler predictor along the tangent `J^-1 (to - from)`, Newton
/// corrector, step halving on failure and doubling after easy steps. A point whose
/// Jacobian determinant has another sign than at the start is rejected (it lies past a
/// fold, on another branch). The first step tries the whole way.
pub(crate) fn continuation<const N: usize>(
    problem: &impl Shooting<N>,
    start: Solution<N>,
    from: SVector<f64, N>,
    to: SVector<f64, N>,
    rec: &mut Recorder,
) -> Result<Solution<N>, Stop> {
    let sign = det(&start.jacobian).signum();
    let direction = to - from;
    let mut current = start;
    let mut t = 0.0;
    let mut dt: f64 = 1.0;
    loop {
        let next = (t + dt).min(1.0);
        let last = next >= 1.0;
        let target = if last { to } else { from + direction * next };
        let seeded = if t == 0.0 {
            problem.seed(&target)
        } else {
            None
        };
        let predicted = match seeded {
            Some(p) => p,
            None => {
                let tangent =
                    solve(&current.jacobian, &direction).ok_or(Stop::Fold { reached: t })?;
                current.u + tangent * (next - t)
            }
        };
        let tolerance = if last {
            FINAL_TOLERANCE
        } else {
            STEP_TOLERANCE
        };
        match correct(problem, &target, predicted, tolerance, rec, false) {
            Ok(solution) if det(&solution.jacobian).signum() == sign => {
                if last {
                    return Ok(solution);
                }
                t = next;
                if solution.iterations <= 3 {
                    dt = (2.0 * dt).min(1.0);
                }
                current = solution;
            }
            _ => {
                dt = 0.5 * (next - t);
                if dt < MIN_STEP {
                    return Err(Stop::Fold { reached: t });
                }
            }
        }
    }
}
