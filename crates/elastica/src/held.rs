//! The held elastica: both end poses prescribed, arc length fixed. Unknowns: the three
//! base-wrench coordinates `a = (a1, a2, a3)` (Bretl and McCarthy's planar chart).

use std::cell::{Cell, RefCell};

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::error::{ElasticaError, check_length, check_samples, finite};
use crate::free_end::{self, end_state};
use crate::held_seed::{HeldBranch, seed_wrench};
use crate::newton::{self, FINAL_TOLERANCE, STEP_TOLERANCE, Shooting, Solution};
use crate::shape::{Elastica, Variant};
use crate::stability::DetScan;
use crate::taylor::{self, DK, DT, DX, DY, Observer, Recorder, StepData, T, Tee, X, Y};

/// Order of the variational series in Newton's Jacobian.
const NEWTON_VAR_ORDER: usize = 10;

/// Shooting on `u = a`: end quantities `(x(1), y(1), theta(1))` of the unit rod.
///
/// A shot with a Jacobian taken close to convergence (residual below [`SCAN_RESIDUAL`]
/// before it) also scans the conjugate-point determinant along the way; `stable` holds
/// the verdict of the last shot with a Jacobian (`None`: not scanned), the screen `held`
/// uses.
#[derive(Default)]
pub(crate) struct HeldShot {
    stable: Cell<Option<bool>>,
    scan: Cell<bool>,
    /// The last accurate base shot's variational columns, for [`Shooting::polish`].
    linear: RefCell<Linear>,
}

/// Order of the variational columns integrated beside an accurate base shot. They
/// only carry a correction of at most [`LINEAR_RESIDUAL`] times the Jacobian's inverse,
/// so a relative error of about 1e-6 (order 6 at the accurate step, `h` about 0.155 times
/// the radius of convergence: `0.155^7 = 2e-6` per step) is negligible; where the
/// truncation is worse, `polish`'s guard declines.
const LINEAR_VAR_ORDER: usize = 6;
/// Coefficients kept per column series.
const LINEAR_NCOEF: usize = LINEAR_VAR_ORDER + 1;
/// Largest residual that [`Shooting::polish`] removes by the linear correction instead
/// of another shot: the neglected second-order term is about `K r^2` with Newton's
/// quadratic constant `K` (0.1 to 15 on planner-like poses), below 1e-14 here.
const LINEAR_RESIDUAL: f64 = 1e-8;

/// Largest disagreement of the two Jacobians' predicted residuals accepted by
/// [`Shooting::polish`].
const POLISH_CHECK: f64 = 1e-13;

/// One step's columns `[dtheta, dk, dx, dy]` (truncated series) per wrench coordinate.
type LinearStep = [[[f64; LINEAR_NCOEF]; 4]; 3];

/// The variational columns of the last accurate base shot and where it was taken.
#[derive(Default)]
struct Linear {
    at: Option<[f64; 3]>,
    jacobian: Matrix3<f64>,
    steps: Vec<LinearStep>,
}

/// Records the base shape into a [`Recorder`] and the columns' series beside it.
struct LinearRecorder<'a> {
    rec: &'a mut Recorder,
    steps: &'a mut Vec<LinearStep>,
}

impl Observer<3> for LinearRecorder<'_> {
    #[inline]
    fn step(&mut self, d: &StepData<'_, 3>) {
        self.rec.step(d);
        self.steps.push(std::array::from_fn(|j| {
            std::array::from_fn(|r| std::array::from_fn(|n| d.var[j][r][n]))
        }));
    }
}

/// Residual below which the next Jacobian shot scans for conjugate points.
const SCAN_RESIDUAL: f64 = 1e-2;

impl Shooting<3> for HeldShot {
    fn shoot(
        &self,
        u: &SVector<f64, 3>,
        rec: &mut Recorder,
        jacobian: bool,
        tolerance: f64,
    ) -> Result<(SVector<f64, 3>, Option<SMatrix<f64, 3, 3>>), ElasticaError> {
        let a = [u[0], u[1], u[2]];
        if !jacobian && tolerance == taylor::TOLERANCE {
            // An accurate chord shot: the columns beside it (about 0.4 us of 3.6) let
            // `polish` replace the next shot by a linear correction. The base series are
            // the same bits as without them.
            let mut linear = self.linear.borrow_mut();
            let Linear {
                at,
                jacobian,
                steps,
            } = &mut *linear;
            *at = None;
            steps.clear();
            // Room for a typical integration, as the recorder's (one allocation per solve).
            steps.reserve(32);
            let end = taylor::integrate_with::<3, true, LINEAR_VAR_ORDER>(
                a,
                [0, 1, 2],
                &mut LinearRecorder { rec, steps },
                tolerance,
            )?;
            let (e, j) = held_end(&end);
            *at = Some(a);
            *jacobian = j.expect("held_end returns a Jacobian");
            return Ok((e, None));
        }
        if !jacobian {
            let end = taylor::shoot_with::<0, false, 0>(a, [], rec, tolerance)?;
            return Ok((Vector3::new(end.base[X], end.base[Y], end.base[T]), None));
        }
        if !self.scan.get() {
            self.stable.set(None);
            let end =
                taylor::shoot_with::<3, true, NEWTON_VAR_ORDER>(a, [0, 1, 2], rec, tolerance)?;
            return Ok(held_end(&end));
        }
        let mut scan = DetScan { positive: true };
        let end = if tolerance != taylor::TOLERANCE {
            taylor::integrate_with::<3, true, NEWTON_VAR_ORDER>(a, [0, 1, 2], &mut scan, tolerance)?
        } else {
            taylor::integrate_with::<3, true, NEWTON_VAR_ORDER>(
                a,
                [0, 1, 2],
                &mut Tee(rec, &mut scan),
                taylor::TOLERANCE,
            )?
        };
        self.stable.set(Some(scan.positive));
        Ok(held_end(&end))
    }

    fn hint(&self, residual: f64) {
        self.scan.set(residual < SCAN_RESIDUAL);
    }

    /// The last Newton correction `du = -J^-1 r` from the accurate shot at `u` applied to
    /// its recorded shape through the columns integrated with it (instead of a final
    /// shot at `u + du`), when the residual is below [`LINEAR_RESIDUAL`]. The dense
    /// output, the end and the wrench then describe the rod at `u + du` up to the
    /// neglected `O(|du|^2)` and the columns' truncation, both far below the
    /// integration's own error. The returned residual is that of the linear model, or
    /// the check's disagreement when larger (at most 1e-13).
    fn polish(
        &self,
        u: &SVector<f64, 3>,
        r: &SVector<f64, 3>,
        jacobian: &SMatrix<f64, 3, 3>,
        rec: &mut Recorder,
    ) -> Option<(SVector<f64, 3>, f64)> {
        let linear = self.linear.borrow();
        if linear.at != Some([u[0], u[1], u[2]])
            || linear.steps.len() != rec.steps.len()
            || r.amax() > LINEAR_RESIDUAL
        {
            return None;
        }
        let du = newton::solve(&linear.jacobian, &(-r))?;
        // Guard on the truncated columns: Newton's own Jacobian (order 10, from the last
        // coarse shot, within the last correction) must predict the same residual for
        // `du` (they differ by about 1e-6 relative, i.e. 1e-14 here). Where the columns'
        // truncation is not negligible (e.g. a weakly loaded rod covered in a few long
        // steps) it does not, and a final shot is taken instead.
        let check = r + jacobian * du;
        if check.amax() > POLISH_CHECK {
            return None;
        }
        // Dense series [x, y, theta, k] against column rows [dx, dy, dtheta, dk].
        for (step, cols) in rec.steps.iter_mut().zip(&linear.steps) {
            for (series, row) in step.series.iter_mut().zip([DX, DY, DT, DK]) {
                for n in 0..LINEAR_NCOEF {
                    series[n] +=
                        du[0] * cols[0][row][n] + du[1] * cols[1][row][n] + du[2] * cols[2][row][n];
                }
            }
        }
        // The reported residual: the linear model's, or the two Jacobians' disagreement
        // when larger (the model's own is at rounding level).
        let model = r + linear.jacobian * du;
        Some((u + du, model.amax().max(check.amax())))
    }
}

type HeldShotResult = (SVector<f64, 3>, Option<SMatrix<f64, 3, 3>>);

fn held_end(end: &taylor::End<3>) -> HeldShotResult {
    let [v0, v1, v2] = end.var;
    (
        Vector3::new(end.base[X], end.base[Y], end.base[T]),
        Some(Matrix3::new(
            v0[DX], v1[DX], v2[DX], v0[DY], v1[DY], v2[DY], v0[DT], v1[DT], v2[DT],
        )),
    )
}

/// Which seed a held solve used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HeldSeed {
    /// Newton from the wrench fitted to the analytic held beam converged.
    Analytic,
    /// Continuation from the analytic seed's own far-end pose to the requested one.
    AnalyticContinuation,
    /// Continuation in the span from the free-end elastica with the same `(delta, phi)`
    /// (whose span is free).
    FreeEndContinuation,
    /// A chosen branch ([`HeldBranch::Upper`], [`HeldBranch::Lower`]) at a span below
    /// [`BRANCH_FOLLOW_BELOW`] of the length: continuation in the span, at the requested
    /// `(delta, phi)`, from the branch's own solve (Newton from its analytic seed) at half
    /// the length, or where that is not a stable equilibrium, at
    /// [`BRANCH_FOLLOW_BELOW`].
    SpanContinuation,
}

/// The span (as a share of the length) below which a chosen branch
/// ([`HeldBranch::Upper`], [`HeldBranch::Lower`]) is followed by continuation in the span
/// ([`HeldSeed::SpanContinuation`]) instead of Newton from its analytic seed. Below about
/// 0.22 of the length (`delta = phi = 0`) Newton from the seed fails or lands on other
/// equilibria (unstable figure-eights, the other bulge), although the bulge it follows at
/// larger spans stays stable down to where the rod touches itself (0.1513 of the length
/// for `delta = phi = 0`; crates/elastica/NOTES.md, section 11).
pub const BRANCH_FOLLOW_BELOW: f64 = 0.25;

/// Reference spans (shares of the length) of that continuation, tried in order: the first
/// where Newton from the branch's analytic seed converges to an equilibrium that passes
/// the stability screen starts it. Half the length first: the seed is reliable there
/// (and the continuation from it stays on the bulge that Newton from the seed finds at
/// the larger spans); then [`BRANCH_FOLLOW_BELOW`] itself (the solve `held_on` returns
/// there), where the first is not stable or not reachable.
const REFERENCE_SPANS: [f64; 2] = [0.5, BRANCH_FOLLOW_BELOW];

/// Largest step of that continuation in the span (unit rod): from half the length, 3 or
/// 4 steps.
const SPAN_STEP: f64 = 0.125;
/// Corrections below this (relative to the wrench) never count as a jump: rounding and
/// the integration's truncation, for steps too short to resolve.
const JUMP_FLOOR: f64 = 1e-6;
/// Refinements of a continuation step before it gives up (a fold, or no convergence).
const MAX_REFINE: u64 = 64;

/// Checks the held inputs; returns the unit-rod target `(span, delta, phi) / length`.
fn check(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
    samples: usize,
) -> Result<(f64, Vector3<f64>), ElasticaError> {
    let length = check_length(length)?;
    finite("span", span)?;
    finite("delta", delta)?;
    finite("phi", phi)?;
    check_samples(samples)?;
    let distance = span.hypot(delta);
    if distance >= length {
        return Err(ElasticaError::HeldUnreachable {
            span,
            delta,
            distance,
            length,
        });
    }
    if phi.abs() > 1e3 {
        return Err(ElasticaError::OutOfRange {
            name: "phi",
            value: phi,
            accepted: "|phi| <= 1000 rad",
        });
    }
    Ok((length, Vector3::new(span / length, delta / length, phi)))
}

/// The load seed from the analytic held beam ([`crate::analytic_held`], on a 4-panel
/// rule), as base-wrench
/// coordinates of the unit rod (`a1` in `1 / length`, `(a2, a3)` in `EI / length^2`).
///
/// # Errors
/// As [`crate::analytic_held`], or a degenerate fit.
pub fn analytic_held_seed(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
) -> Result<[f64; 3], ElasticaError> {
    seed_wrench(length, span, delta, phi, HeldBranch::LeastEnergy)
}

/// Newton's method (no fallback) for the held elastica from the seed `a0` (unit-rod
/// base-wrench coordinates, as [`Elastica::wrench`]).
///
/// # Errors
/// Invalid input as [`held`], [`ElasticaError::NotConverged`] when Newton fails (a
/// singular Jacobian, growing corrections, or 16 iterations).
pub fn held_from_seed(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
    samples: usize,
    a0: [f64; 3],
) -> Result<Elastica, ElasticaError> {
    let (length, target) = check(length, span, delta, phi, samples)?;
    let mut rec = Recorder::default();
    let sol = newton::correct(
        &HeldShot::default(),
        &target,
        Vector3::from(a0),
        FINAL_TOLERANCE,
        &mut rec,
        true,
    )
    .map_err(|f| ElasticaError::NotConverged {
        problem: "held elastica (Newton from the given seed)",
        residual: f.residual,
        iterations: f.iterations,
    })?;
    Ok(finish(length, span, delta, phi, samples, sol, rec))
}

fn finish(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
    samples: usize,
    sol: Solution<3>,
    rec: Recorder,
) -> Elastica {
    let end = end_state(&rec);
    Elastica::build(
        length,
        Variant::Held { span, delta, phi },
        [sol.u[0], sol.u[1], sol.u[2]],
        rec.steps,
        end,
        samples,
        (sol.iterations, sol.residual),
    )
}

/// The held elastica of arc length `length` (unit `EI`), clamped at the origin along +x,
/// its far end held at `(span, delta)` with tangent angle `phi`, preferring a stable
/// equilibrium.
///
/// Strategies, in order, each deterministic: (1) damped Newton on the base wrench from
/// the analytic held seed ([`analytic_held_seed`]); (2) continuation from the seed's own
/// far-end pose (the seed wrench is an exact equilibrium for the pose it produces) to the
/// requested one; (3) continuation in the span from the free-end elastica with the same
/// `(delta, phi)`. The first converged equilibrium that passes the conjugate-point test
/// (screened during Newton's last Jacobian integration, at a point within the last
/// correction of the solution; confirm with [`Elastica::stability`]) is returned; when none is stable, the first converged one
/// (check its stability). End conditions are met to 1e-12 of the length. Returns the
/// strategy used beside the shape ([`held_checked`] also returns the screen's verdict).
///
/// # Errors
/// Non-finite input, `length <= 0`, `samples` outside `2..=10_000_000`, `|(span, delta)| >= length`
/// ([`ElasticaError::HeldUnreachable`]), `|phi| > 1000`,
/// [`ElasticaError::NotConverged`] when every strategy fails.
///
/// # Example
/// ```
/// let (e, _) = elastica::held(1.0, 0.6, 0.0, 0.0, 64).unwrap();
/// assert!((e.tip().x - 0.6).abs() < 1e-9 && e.tip().y.abs() < 1e-9);
/// assert!(e.stability().unwrap().is_stable());
/// ```
pub fn held(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
    samples: usize,
) -> Result<(Elastica, HeldSeed), ElasticaError> {
    held_checked(length, span, delta, phi, samples).map(|(shape, seed, _)| (shape, seed))
}

/// [`held`] with its stability screen's verdict: the same solve (the same shape, bit for
/// bit, and the same strategy), and `true` when the returned equilibrium passed the
/// conjugate-point screen `held` uses to prefer stable equilibria.
///
/// The screen scans the determinant of the held Jacobi test during Newton's last
/// Jacobian integration (tolerance 1e-8, variational order 10, at a point within the last
/// Newton correction of the solution) instead of re-integrating the returned shape, so it
/// costs nothing extra; [`Elastica::stability`] is the accurate test (the two can differ
/// near a fold, where `D(1)` is close to 0). `false` means no strategy found an
/// equilibrium that passed the screen (the shape returned is then the first converged
/// one, as in [`held`]).
///
/// # Errors
/// As [`held`].
pub fn held_checked(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
    samples: usize,
) -> Result<(Elastica, HeldSeed, bool), ElasticaError> {
    held_on(length, span, delta, phi, samples, HeldBranch::LeastEnergy)
}

/// [`held_checked`] seeded from the analytic held beam's member `branch` instead of the
/// lower-energy one ([`HeldBranch::Upper`] follows one bulge continuously across
/// `phi = 0`, where the lower-energy choice switches bulges). For [`HeldBranch::Upper`]
/// and [`HeldBranch::Lower`] the fallbacks of [`held`] are not tried (they land on
/// whichever equilibrium they reach): at spans from [`BRANCH_FOLLOW_BELOW`] of the length
/// up, only Newton from that member's wrench; below it (`0 < span <
/// BRANCH_FOLLOW_BELOW * length`), where Newton from the seed is erratic, continuation
/// in the span at the requested `(delta, phi)` from the branch's own solve at half the
/// length (else at [`BRANCH_FOLLOW_BELOW`]), which follows the same bulge continuously
/// down to where it folds ([`HeldSeed::SpanContinuation`]; between parallel grippers it
/// stays stable through the span where the rod touches itself, 0.1513 of the length,
/// and beyond: self-contact is the caller's to check). Where that does not converge, or
/// the analytic beam does not exist, the pose is an error
/// ([`ElasticaError::NotConverged`] or [`ElasticaError::NoAnalyticHeld`]).
///
/// # Errors
/// As [`held`].
///
/// # Example
/// ```
/// use elastica::{HeldBranch, HeldSeed, held_on};
/// // Parallel grippers 0.2 apart: the upper bulge, a loop whose neck is still open.
/// let (e, seed, stable) = held_on(1.0, 0.2, 0.0, 0.0, 64, HeldBranch::Upper).unwrap();
/// assert_eq!(seed, HeldSeed::SpanContinuation);
/// assert!(stable && e.stability().unwrap().is_stable());
/// assert!(e.points().iter().all(|p| p.y > -1e-9));
/// ```
pub fn held_on(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
    samples: usize,
    branch: HeldBranch,
) -> Result<(Elastica, HeldSeed, bool), ElasticaError> {
    let (length, target) = check(length, span, delta, phi, samples)?;
    if branch != HeldBranch::LeastEnergy && target[0] > 0.0 && target[0] < BRANCH_FOLLOW_BELOW {
        return follow_branch(length, (span, delta, phi), samples, &target, branch);
    }
    let mut first: Option<(Elastica, HeldSeed, bool)> = None;
    let seed = match (branch, seed_wrench(length, span, delta, phi, branch)) {
        (_, Ok(a0)) => Some(a0),
        (HeldBranch::LeastEnergy, Err(_)) => None,
        (_, Err(e)) => return Err(e),
    };
    // A chosen branch is followed only from its own seed: the fallbacks start elsewhere
    // and land on whichever equilibrium they reach (often the other bulge).
    let strategies: &[HeldSeed] = match branch {
        HeldBranch::LeastEnergy => &[
            HeldSeed::Analytic,
            HeldSeed::AnalyticContinuation,
            HeldSeed::FreeEndContinuation,
        ],
        HeldBranch::Upper | HeldBranch::Lower => &[HeldSeed::Analytic],
    };
    for &strategy in strategies {
        let mut rec = Recorder::default();
        let shot = HeldShot::default();
        let solved = match (strategy, seed) {
            (HeldSeed::Analytic, Some(a0)) => newton::correct(
                &shot,
                &target,
                Vector3::from(a0),
                FINAL_TOLERANCE,
                &mut rec,
                true,
            )
            .ok(),
            (HeldSeed::AnalyticContinuation, Some(a0)) => {
                continue_from(&shot, Vector3::from(a0), &target, &mut rec)
            }
            (HeldSeed::FreeEndContinuation, _) => {
                free_end::solve_unit(target[1], target[2], &mut rec)
                    .ok()
                    .and_then(|free| {
                        continue_from(
                            &shot,
                            Vector3::new(free.u[0], 0.0, free.u[1]),
                            &target,
                            &mut rec,
                        )
                    })
            }
            _ => None,
        };
        let Some(sol) = solved else { continue };
        let shape = finish(length, span, delta, phi, samples, sol, rec);
        let stable = screened(&shot, &shape);
        if stable {
            return Ok((shape, strategy, true));
        }
        first.get_or_insert((shape, strategy, false));
    }
    first.ok_or(ElasticaError::NotConverged {
        problem: if branch == HeldBranch::LeastEnergy {
            "held elastica (analytic seed, seed continuation and free-end continuation)"
        } else {
            "held elastica on the chosen branch (Newton from its analytic seed)"
        },
        residual: f64::INFINITY,
        iterations: 0,
    })
}

/// The stability screen's verdict for `shape`, just solved with `shot`: the scan of its
/// last Jacobian shot, or a coarse conjugate-point test when that shot did not scan.
fn screened(shot: &HeldShot, shape: &Elastica) -> bool {
    match shot.stable.get() {
        Some(verdict) => verdict,
        None => shape
            .stability_with::<NEWTON_VAR_ORDER>(taylor::COARSE_TOLERANCE)
            .is_ok_and(|s| s.is_stable()),
    }
}

/// A chosen branch at a span below [`BRANCH_FOLLOW_BELOW`] ([`HeldSeed::SpanContinuation`]):
/// the branch's own solve at the first reference span ([`REFERENCE_SPANS`]) that is
/// reachable and screened stable, followed in the span (at the requested `(delta, phi)`)
/// down to the requested one by [`follow_span`].
fn follow_branch(
    length: f64,
    (span, delta, phi): (f64, f64, f64),
    samples: usize,
    target: &Vector3<f64>,
    branch: HeldBranch,
) -> Result<(Elastica, HeldSeed, bool), ElasticaError> {
    let fail = |problem| ElasticaError::NotConverged {
        problem,
        residual: f64::INFINITY,
        iterations: 0,
    };
    for share in REFERENCE_SPANS {
        // The pose `held_on` solves at that span, the same way.
        let reference_span = share * length;
        if reference_span.hypot(delta) >= length {
            continue;
        }
        let Ok(a0) = seed_wrench(length, reference_span, delta, phi, branch) else {
            continue;
        };
        let reference = Vector3::new(reference_span / length, target[1], target[2]);
        let shot = HeldShot::default();
        let mut rec = Recorder::default();
        let Ok(start) = newton::correct(
            &shot,
            &reference,
            Vector3::from(a0),
            FINAL_TOLERANCE,
            &mut rec,
            true,
        ) else {
            continue;
        };
        let stable = shot.stable.get().unwrap_or_else(|| {
            let steps = std::mem::take(&mut rec.steps);
            let shape = finish(
                length,
                reference_span,
                delta,
                phi,
                2,
                start,
                Recorder { steps },
            );
            screened(&shot, &shape)
        });
        if !stable {
            continue;
        }
        let Some(sol) = follow_span(&shot, start, reference[0], target, &mut rec) else {
            return Err(fail(
                "held elastica on the chosen branch (continuation in the span from its \
                 reference span: a fold, or no convergence)",
            ));
        };
        let shape = finish(length, span, delta, phi, samples, sol, rec);
        let stable = screened(&shot, &shape);
        return Ok((shape, HeldSeed::SpanContinuation, stable));
    }
    Err(fail(
        "held elastica on the chosen branch (no stable solve from its analytic seed at the \
         reference spans of the span continuation)",
    ))
}

/// Continuation in the span (component 0 of `target`) from the equilibrium `start` at
/// span `from` to `target` (the same `delta`, `phi`; unit rod): `n = ceil(|target - from|
/// / SPAN_STEP)` equal steps, each a second-order predictor (the tangent `J^-1 e_span`
/// and its change since the previous point) and an undamped Newton corrector (tolerance
/// 1e-6, the last 1e-12). A failed step is halved (at most [`MAX_REFINE`] times finer
/// than the first), an easy one (at most 3 shots) doubles back. A point whose Jacobian
/// determinant has another sign than at the start lies past a fold, and a corrector that
/// moved farther than the predictor has jumped to another equilibrium: both count as
/// failures. Deterministic: the steps depend only on `from`, `target` and what the
/// correctors do.
fn follow_span(
    shot: &HeldShot,
    start: Solution<3>,
    from: f64,
    target: &Vector3<f64>,
    rec: &mut Recorder,
) -> Option<Solution<3>> {
    let sign = newton::det(&start.jacobian).signum();
    let distance = target[0] - from;
    let steps = (distance.abs() / SPAN_STEP).ceil().max(1.0) as u64;
    // The position is k / n of the way (exactly: refining doubles both).
    let (mut k, mut n) = (0u64, steps);
    let mut current = start;
    let mut at = from;
    // The previous point's du/dspan and the step from it.
    let mut previous: Option<(Vector3<f64>, f64)> = None;
    loop {
        let last = k + 1 == n;
        let next = if last {
            target[0]
        } else {
            from + distance * ((k + 1) as f64 / n as f64)
        };
        let rate = newton::solve(&current.jacobian, &Vector3::new(1.0, 0.0, 0.0))?;
        let h = next - at;
        let tangent = match previous {
            Some((rate0, h0)) => rate * h + (rate - rate0) * (0.5 * h * h / h0),
            None => rate * h,
        };
        let predicted = current.u + tangent;
        let tolerance = if last {
            FINAL_TOLERANCE
        } else {
            STEP_TOLERANCE
        };
        let floor = JUMP_FLOOR * (1.0 + current.u.amax());
        let goal = Vector3::new(next, target[1], target[2]);
        match newton::correct(shot, &goal, predicted, tolerance, rec, false) {
            Ok(solution)
                if newton::det(&solution.jacobian).signum() == sign
                    && (solution.u - predicted).amax() <= tangent.amax().max(floor) =>
            {
                if last {
                    return Some(solution);
                }
                k += 1;
                previous = Some((rate, h));
                at = next;
                current = solution;
                if solution.iterations <= 3 && n > steps && k % 2 == 0 {
                    (k, n) = (k / 2, n / 2);
                }
            }
            _ => {
                if n >= MAX_REFINE * steps {
                    return None;
                }
                (k, n) = (2 * k, 2 * n);
            }
        }
    }
}

/// Continuation from the equilibrium `u` (exact for the pose it produces) to `target`.
fn continue_from(
    shot: &HeldShot,
    u: Vector3<f64>,
    target: &Vector3<f64>,
    rec: &mut Recorder,
) -> Option<Solution<3>> {
    let (end, jac) = shot.shoot(&u, rec, true, taylor::TOLERANCE).ok()?;
    let start = Solution {
        u,
        jacobian: jac?,
        residual: 0.0,
        iterations: 0,
    };
    newton::continuation(shot, start, end, *target, rec).ok()
}

/// The rod for given base-wrench coordinates `a` (unit-rod values, as
/// [`Elastica::wrench`]): integrates the equilibrium from the clamp, with no end
/// condition imposed (Bretl and McCarthy's chart: every `a` is an equilibrium of the held
/// rod whose far end is wherever it lands). The variant is [`Variant::Held`] with that
/// far end.
///
/// # Errors
/// Invalid `length` or `samples`, non-finite `a` or loads beyond 1e6.
pub fn from_wrench(length: f64, a: [f64; 3], samples: usize) -> Result<Elastica, ElasticaError> {
    let length = check_length(length)?;
    check_samples(samples)?;
    for (name, v) in ["a1", "a2", "a3"].into_iter().zip(a) {
        finite(name, v)?;
    }
    let mut rec = Recorder::default();
    taylor::integrate::<0, false, 0>(a, [], &mut rec)?;
    let end = end_state(&rec);
    Ok(Elastica::build(
        length,
        Variant::Held {
            span: length * end[X],
            delta: length * end[Y],
            phi: end[T],
        },
        a,
        rec.steps,
        end,
        samples,
        (0, 0.0),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The held shot without [`Shooting::polish`]: every solve ends with an accurate
    /// shot at the final wrench, as before the linear finish existed.
    struct Unpolished(HeldShot);

    impl Shooting<3> for Unpolished {
        fn shoot(
            &self,
            u: &SVector<f64, 3>,
            rec: &mut Recorder,
            jacobian: bool,
            tolerance: f64,
        ) -> Result<HeldShotResult, ElasticaError> {
            self.0.shoot(u, rec, jacobian, tolerance)
        }

        fn hint(&self, residual: f64) {
            self.0.hint(residual);
        }
    }

    fn solve(
        shot: &impl Shooting<3>,
        (x, y, p): (f64, f64, f64),
        a0: [f64; 3],
    ) -> Option<Elastica> {
        let mut rec = Recorder::default();
        let target = Vector3::new(x, y, p);
        let sol = newton::correct(
            shot,
            &target,
            Vector3::from(a0),
            FINAL_TOLERANCE,
            &mut rec,
            true,
        )
        .ok()?;
        Some(finish(1.0, x, y, p, 64, sol, rec))
    }

    #[test]
    fn linear_finish_agrees_with_a_final_shot() {
        // Planner-like poses, both seeds the planner and `held` use: the same
        // convergence verdict, the same equilibrium (positions to 2e-12: both meet the
        // end conditions to 1e-12, and the wrench is ill-conditioned for compressed rods),
        // and the finished shape is the rod of its wrench (re-integrated) to 1e-12,
        // meeting the end conditions to 1e-12.
        let mut state = 0x5eed_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut n, mut polished, mut worst_pos, mut worst_end) = (0, 0, 0.0f64, 0.0f64);
        while n < 1000 {
            let pose = (
                0.5 + 0.45 * next(),
                -0.3 + 0.6 * next(),
                -0.8 + 1.6 * next(),
            );
            if pose.0.hypot(pose.1) >= 0.98 {
                continue;
            }
            n += 1;
            for branch in [HeldBranch::LeastEnergy, HeldBranch::Upper] {
                let Ok(a0) = seed_wrench(1.0, pose.0, pose.1, pose.2, branch) else {
                    continue;
                };
                let new = solve(&HeldShot::default(), pose, a0);
                let old = solve(&Unpolished(HeldShot::default()), pose, a0);
                assert_eq!(new.is_some(), old.is_some(), "{pose:?}");
                let (Some(new), Some(old)) = (new, old) else {
                    continue;
                };
                polished += usize::from(new.iterations() < old.iterations());
                let exact = from_wrench(1.0, new.wrench(), 64).unwrap();
                for ((u, v), w) in new.points().iter().zip(old.points()).zip(exact.points()) {
                    worst_pos = worst_pos.max((u - v).norm());
                    assert!((u - w).norm() <= 1e-12, "{pose:?}: {}", (u - w).norm());
                }
                let end = (exact.tip().x - pose.0)
                    .abs()
                    .max((exact.tip().y - pose.1).abs())
                    .max((exact.tip_angle() - pose.2).abs());
                worst_end = worst_end.max(end);
                assert!(end <= FINAL_TOLERANCE, "{pose:?}: end residual {end}");
            }
        }
        eprintln!(
            "linear finish: {polished} solves polished, positions vs final shot {worst_pos:.2e}, \
             end residual {worst_end:.2e}"
        );
        assert!(worst_pos <= 2e-12, "positions differ by {worst_pos}");
        assert!(polished >= 1500, "polished {polished}");
    }
}
