//! A bound on how fast the free-end elastica's points move along a motion whose end
//! conditions change linearly, `(delta, phi)(t) = (1 - t) (da, pa) + t (db, pb)`.
//!
//! MEASURED, NOT PROVEN (NOTES.md, "Displacement bound"). The velocity of the point at
//! arc length `s` is `dP/dt = S(s; t) (db - da, pb - pa)` with the sensitivity
//! `S = dP/d(delta, phi) = dP/da . (d(y, theta)(1)/da)^-1` from the variational equations
//! (columns `a1`, `a3`). It is evaluated at `t = 0, 1/2, 1` on a grid of arc lengths;
//! between the three `t` the velocity is modelled as the quadratic through them, whose
//! norm is at most `max(|u0|, |u1|) + |u0 - 2 u_half + u1| / 2`, and between grid
//! points in `s` by the angle rate `|dtheta/dt|` (`|d/ds dP/dt| = |dtheta/dt|`). The
//! result is multiplied by [`SAFETY`], validated by dense sampling of random motions in
//! `tests/motion.rs`. The second difference shrinks quadratically with the interval, so
//! the bound becomes tight on short sub-intervals; when it is large against the
//! velocity itself the quadratic model is not trusted and the call fails (split the
//! interval).
//!
//! [`held_displacement_bound`] is the same for the held elastica (far end moving along
//! `(span, delta, phi)(t)`, three variational columns), with a test that the three
//! independent held solves stay on one equilibrium branch.

use nalgebra::{Matrix3, Vector3};

use crate::error::{ElasticaError, finite};
use crate::free_end::free_end;
use crate::held::held_on;
use crate::held_seed::HeldBranch;
use crate::taylor::{self, DT, DX, DY, FullRecorder, ORDER, X, Y};

/// Multiplier on the modelled maximum speed.
pub const SAFETY: f64 = 1.15;
/// Grid intervals in arc length.
const GRID: usize = 128;

/// What [`displacement_bound`] and [`held_displacement_bound`] return (local frame, scene units per unit of `t`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionBound {
    /// Upper bound on `max over s, t of |dP(s; t)/dt|`.
    pub speed: f64,
    /// Upper bound on `max over s, t of |P(s; t)|` (at most the length).
    pub reach: f64,
}

/// Per grid point at one `t`: velocity `(vx, vy)`, angle rate, distance from the clamp.
fn profile(
    length: f64,
    delta: f64,
    phi: f64,
    dd: f64,
    dp: f64,
) -> Result<Vec<[f64; 4]>, ElasticaError> {
    let shape = free_end(length, delta, phi, 2)?;
    let [a1, _, a3] = shape.wrench();
    let mut rec = FullRecorder::<2> { steps: Vec::new() };
    let end = taylor::integrate::<2, true, ORDER>([a1, 0.0, a3], [0, 2], &mut rec)?;
    let [v0, v1] = end.var;
    // J = d(y, theta)(1) / d(a1, a3); w = J^-1 (dd / length, dp) is da/dt.
    let (j11, j12, j21, j22) = (v0[DY], v1[DY], v0[DT], v1[DT]);
    let det = j11 * j22 - j12 * j21;
    if det == 0.0 || !det.is_finite() {
        return Err(ElasticaError::NotConverged {
            problem: "displacement bound (singular sensitivity: a fold)",
            residual: f64::INFINITY,
            iterations: 0,
        });
    }
    let (r1, r2) = (dd / length, dp);
    let w = [(j22 * r1 - j12 * r2) / det, (j11 * r2 - j21 * r1) / det];
    let mut out = Vec::with_capacity(GRID + 1);
    let mut j = 0;
    for i in 0..=GRID {
        let s = i as f64 / GRID as f64;
        while j + 1 < rec.steps.len() && rec.steps[j + 1].0 <= s {
            j += 1;
        }
        let (s0, _, base, var) = &rec.steps[j];
        let t = s - s0;
        let col =
            |r: usize| w[0] * taylor::horner(&var[0][r], t) + w[1] * taylor::horner(&var[1][r], t);
        let (x, y) = (taylor::horner(&base[X], t), taylor::horner(&base[Y], t));
        out.push([
            length * col(DX),
            length * col(DY),
            col(DT),
            length * x.hypot(y),
        ]);
    }
    Ok(out)
}

/// The three sampled profiles combined (module docs): the quadratic model's maximum
/// speed, the largest sampled speed, the largest second difference, the largest angle
/// rate and the largest distance from the clamp.
struct Combined {
    model: f64,
    sampled: f64,
    second: f64,
    rate: f64,
    reach: f64,
}

fn combine(p0: &[[f64; 4]], ph: &[[f64; 4]], p1: &[[f64; 4]]) -> Combined {
    let (mut model, mut sampled, mut second, mut rate, mut reach) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for ((a, b), c) in p0.iter().zip(ph).zip(p1) {
        let na = a[0].hypot(a[1]);
        let nb = b[0].hypot(b[1]);
        let nc = c[0].hypot(c[1]);
        let d2 = (a[0] - 2.0 * b[0] + c[0]).hypot(a[1] - 2.0 * b[1] + c[1]);
        model = model.max(na.max(nc) + 0.5 * d2);
        sampled = sampled.max(na.max(nb).max(nc));
        second = second.max(d2);
        rate = rate.max(a[2].abs().max(b[2].abs()).max(c[2].abs()));
        reach = reach.max(a[3].max(b[3]).max(c[3]));
    }
    Combined {
        model,
        sampled,
        second,
        rate,
        reach,
    }
}

impl Combined {
    /// Whether the quadratic model is not trusted (second difference above half the
    /// sampled speed).
    fn refused(&self) -> bool {
        self.second > 0.5 * self.sampled
    }

    fn refusal(&self) -> ElasticaError {
        ElasticaError::Domain {
            name: "second difference / speed",
            value: self.second / self.sampled,
            accepted: "intervals short enough that the speed's second difference is at most \
                       half the speed (split the motion)",
        }
    }

    /// The bound (speed with the grid term and [`SAFETY`]; reach).
    fn bound(&self, length: f64) -> MotionBound {
        let grid = 0.5 * length / GRID as f64 * self.rate;
        let speed = SAFETY * (self.model + grid);
        MotionBound {
            speed,
            reach: (self.reach + 0.25 * speed + 0.5 * length / GRID as f64).min(length),
        }
    }
}

/// Bounds for the motion from `(da, pa)` to `(db, pb)` of the free-end elastica of arc
/// length `length` (three shape solves and three variational integrations).
///
/// # Errors
/// Any input or shape error of [`free_end`] at `t = 0, 1/2, 1`; a singular sensitivity;
/// [`ElasticaError::Domain`] when the interval is too long for the quadratic model (its
/// second difference exceeds half the largest sampled speed): split it.
pub fn displacement_bound(
    length: f64,
    from: (f64, f64),
    to: (f64, f64),
) -> Result<MotionBound, ElasticaError> {
    for (n, v) in [("da", from.0), ("pa", from.1), ("db", to.0), ("pb", to.1)] {
        finite(n, v)?;
    }
    let (dd, dp) = (to.0 - from.0, to.1 - from.1);
    let mid = (0.5 * (from.0 + to.0), 0.5 * (from.1 + to.1));
    let p0 = profile(length, from.0, from.1, dd, dp)?;
    let ph = profile(length, mid.0, mid.1, dd, dp)?;
    let p1 = profile(length, to.0, to.1, dd, dp)?;
    let combined = combine(&p0, &ph, &p1);
    if combined.refused() {
        return Err(combined.refusal());
    }
    Ok(combined.bound(length))
}

/// Absolute slack (relative to the length) of the branch-consistency test: the held
/// solves meet their end conditions to 1e-12, so nearby poses' shapes carry that much
/// noise, far below any change of equilibrium.
const BRANCH_SLACK: f64 = 1e-9;
/// When the quadratic model is refused, its speed is not trusted either, and a gap only
/// this many times what it allows is called a branch change (a jump's gap stays while
/// the speed shrinks with the interval, so splitting ends here; a smooth motion's gap
/// shrinks with it).
const JUMP: f64 = 4.0;

/// Largest accepted misfit between the solved shapes' displacement over a half interval
/// and the integral of the quadratic velocity model, relative to the speed bound (smooth
/// accepted motions measured at most 0.033 in `tests/held_motion.rs`).
const MISFIT: f64 = 0.05;

/// One held solve with its sensitivity profile: per grid point the velocity, angle rate
/// and distance (as [`profile`]) and, separately, the position.
type HeldProfile = (Vec<[f64; 4]>, Vec<[f64; 2]>);

fn held_profile(
    length: f64,
    pose: (f64, f64, f64),
    rate: (f64, f64, f64),
    branch: HeldBranch,
) -> Result<HeldProfile, ElasticaError> {
    let (shape, _, _) = held_on(length, pose.0, pose.1, pose.2, 2, branch)?;
    let mut rec = FullRecorder::<3> { steps: Vec::new() };
    let end = taylor::integrate::<3, true, ORDER>(shape.wrench(), [0, 1, 2], &mut rec)?;
    let [v0, v1, v2] = end.var;
    // J = d(x, y, theta)(1) / d(a1, a2, a3); w = J^-1 (dspan / length, ddelta / length,
    // dphi) is da/dt.
    let j = Matrix3::new(
        v0[DX], v1[DX], v2[DX], v0[DY], v1[DY], v2[DY], v0[DT], v1[DT], v2[DT],
    );
    let w = j
        .try_inverse()
        .map(|inv| inv * Vector3::new(rate.0 / length, rate.1 / length, rate.2))
        .filter(|w| w.iter().all(|v| v.is_finite()))
        .ok_or(ElasticaError::NotConverged {
            problem: "held displacement bound (singular sensitivity: a fold)",
            residual: f64::INFINITY,
            iterations: 0,
        })?;
    // Per step, the combined series `sum_j w_j (dx, dy, dtheta)_j` and the base `x, y`,
    // evaluated side by side at the grid points in the step.
    let mut out = Vec::with_capacity(GRID + 1);
    let mut at = Vec::with_capacity(GRID + 1);
    let mut i = 0;
    for (k, (s0, _, base, var)) in rec.steps.iter().enumerate() {
        let next = rec.steps.get(k + 1).map_or(f64::INFINITY, |st| st.0);
        let mut series = [[0.0; taylor::NCOEF]; 5];
        for n in 0..taylor::NCOEF {
            for (row, r) in [DX, DY, DT].into_iter().enumerate() {
                series[row][n] = w[0] * var[0][r][n] + w[1] * var[1][r][n] + w[2] * var[2][r][n];
            }
            series[3][n] = base[X][n];
            series[4][n] = base[Y][n];
        }
        while i <= GRID {
            let s = i as f64 / GRID as f64;
            if s >= next {
                break;
            }
            let t = s - s0;
            let mut v = series.map(|c| c[ORDER]);
            for n in (0..ORDER).rev() {
                for (v, c) in v.iter_mut().zip(&series) {
                    *v = *v * t + c[n];
                }
            }
            let [dx, dy, dt, x, y] = v;
            out.push([length * dx, length * dy, dt, length * x.hypot(y)]);
            at.push([length * x, length * y]);
            i += 1;
        }
    }
    if out.len() != GRID + 1 {
        // Unreachable (the first step starts at 0, the last runs to 1); an error, not a
        // panic, if it ever were.
        return Err(ElasticaError::NotConverged {
            problem: "held displacement bound (the integration does not cover the rod)",
            residual: f64::INFINITY,
            iterations: 0,
        });
    }
    Ok((out, at))
}

/// Largest distance between two position profiles.
fn gap(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (p, q)| m.max((p[0] - q[0]).hypot(p[1] - q[1])))
}

/// Bounds for the motion of the held elastica of arc length `length` whose far end
/// moves linearly from `from` to `to`, each `(span, delta, phi)` (the far end's position
/// in the clamp frame and its tangent angle; `P(s; t)` is the rod that [`held`] solves
/// for the pose at `t`).
///
/// As [`displacement_bound`] (MEASURED, NOT PROVEN; NOTES.md, "Held displacement
/// bound"): the rod is solved by [`held`] at `t = 0, 1/2, 1`, the velocity of the point
/// at arc length `s` is `length dP/da (s) w` with `w = J^-1 (dspan / length,
/// ddelta / length, dphi)`, `J = d(x, y, theta)(1) / d(a1, a2, a3)` from the three
/// variational columns, and the quadratic model, grid term and [`SAFETY`] are the free
/// end's. Branch consistency: the three solves are independent and a held pose can have
/// several equilibria (bulge up, bulge down), so the solved shapes at consecutive sample
/// times must be within what the speed bound allows (`|P(s; 1/2) - P(s; 0)|` and
/// `|P(s; 1) - P(s; 1/2)|` at most half the speed, plus 1e-9 of the length, at every
/// grid point), and their displacement over each half must match the integral of the
/// quadratic velocity model to 5 % of the speed (else the interval is refused: a jump
/// that a long interval's speed would allow). A switch of branch and back between two
/// sample times is not seen. Cost: three [`held`] solves and three accurate
/// three-column variational integrations (about 140 us for a unit rod).
///
/// # Errors
/// Non-finite input; any input or solve error of [`held`] at `t = 0, 1/2, 1`
/// (unreachable poses, no convergence); a singular sensitivity (a fold,
/// [`ElasticaError::NotConverged`]); [`ElasticaError::BranchChange`] when the solved
/// equilibrium jumps (splitting does not help: the motion is discontinuous in this
/// model; e.g. any motion whose `phi` crosses 0, where the bulge `held` prefers flips);
/// [`ElasticaError::Domain`] when the interval is too long for the quadratic model or
/// the displacements do not fit it: split it. When the model is refused, a gap is called
/// a branch change only if it exceeds 4 times what the untrusted speed allows (a jump's
/// gap does not shrink with the interval, so splitting a motion with a jump ends in
/// `BranchChange`).
///
/// # Example
/// ```
/// let b = elastica::held_displacement_bound(1.0, (0.8, 0.0, 0.1), (0.8, 0.02, 0.15)).unwrap();
/// assert!(b.speed > 0.0 && b.reach <= 1.0);
/// // Across phi = 0 the solved bulge flips: a jump, not a motion.
/// let jump = elastica::held_displacement_bound(1.0, (0.8, 0.0, -0.05), (0.8, 0.0, 0.1));
/// assert!(matches!(jump, Err(elastica::ElasticaError::BranchChange { .. })));
/// ```
pub fn held_displacement_bound(
    length: f64,
    from: (f64, f64, f64),
    to: (f64, f64, f64),
) -> Result<MotionBound, ElasticaError> {
    held_displacement_bound_on(length, from, to, HeldBranch::LeastEnergy)
}

/// [`held_displacement_bound`] for the shapes [`crate::held_on`] solves on `branch`.
///
/// # Errors
/// As [`held_displacement_bound`].
pub fn held_displacement_bound_on(
    length: f64,
    from: (f64, f64, f64),
    to: (f64, f64, f64),
    branch: HeldBranch,
) -> Result<MotionBound, ElasticaError> {
    for (n, v) in [
        ("span_a", from.0),
        ("delta_a", from.1),
        ("phi_a", from.2),
        ("span_b", to.0),
        ("delta_b", to.1),
        ("phi_b", to.2),
    ] {
        finite(n, v)?;
    }
    let rate = (to.0 - from.0, to.1 - from.1, to.2 - from.2);
    let mid = (
        0.5 * (from.0 + to.0),
        0.5 * (from.1 + to.1),
        0.5 * (from.2 + to.2),
    );
    let (p0, x0) = held_profile(length, from, rate, branch)?;
    let (ph, xh) = held_profile(length, mid, rate, branch)?;
    let (p1, x1) = held_profile(length, to, rate, branch)?;
    let combined = combine(&p0, &ph, &p1);
    let bound = combined.bound(length);
    let slack = BRANCH_SLACK * length;
    let allowed = 0.5 * bound.speed + slack;
    let factor = if combined.refused() { JUMP } else { 1.0 };
    for (a, b, from, to) in [(&x0, &xh, 0.0, 0.5), (&xh, &x1, 0.5, 1.0)] {
        let gap = gap(a, b);
        if gap > factor * allowed || gap.is_nan() {
            return Err(ElasticaError::BranchChange {
                from,
                to,
                gap,
                allowed: factor * allowed,
            });
        }
    }
    // The displacement over each half against the integral of the quadratic velocity
    // model, (5 u0 + 8 u_half - u1) / 24 over the first half and (-u0 + 8 u_half + 5 u1)
    // / 24 over the second: a jump that the gap test lets through (a long interval, whose
    // speed allows much) does not fit it.
    let mut misfit = 0.0f64;
    for i in 0..=GRID {
        let (u0, uh, u1) = (&p0[i], &ph[i], &p1[i]);
        for (a, b, w) in [
            (&x0[i], &xh[i], [5.0, 8.0, -1.0]),
            (&xh[i], &x1[i], [-1.0, 8.0, 5.0]),
        ] {
            let model = |c: usize| (w[0] * u0[c] + w[1] * uh[c] + w[2] * u1[c]) / 24.0;
            misfit = misfit.max((b[0] - a[0] - model(0)).hypot(b[1] - a[1] - model(1)));
        }
    }
    if combined.refused() {
        return Err(combined.refusal());
    }
    if misfit > MISFIT * bound.speed + slack || misfit.is_nan() {
        return Err(ElasticaError::Domain {
            name: "displacement misfit / speed",
            value: misfit / bound.speed,
            accepted: "intervals short enough that the solved shapes' displacements over each \
                       half agree with the velocity model to 5 % of the speed (split the \
                       motion; a change of branch inside ends as BranchChange)",
        });
    }
    Ok(bound)
}
