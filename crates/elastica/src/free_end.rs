//! The free-end elastica: clamp at the origin along +x, free end at lateral position
//! `delta` with tangent angle `phi`, its x free (zero end force along x, so `a2 = 0`).

use nalgebra::{Matrix2, SMatrix, SVector, Vector2};

use crate::error::{ElasticaError, check_length, check_samples, finite};
use crate::newton::{self, Shooting, Solution, Stop};
use crate::shape::{Elastica, Variant};
use crate::taylor::{self, DT, DY, Recorder, T, Y};

/// Order of the variational series in Newton's Jacobian.
pub(crate) const NEWTON_VAR_ORDER: usize = 8;

/// Shooting on `u = (a1, a3)`: end quantities `(y(1), theta(1))` of the unit rod.
pub(crate) struct FreeEndShot;

impl Shooting<2> for FreeEndShot {
    fn shoot(
        &self,
        u: &SVector<f64, 2>,
        rec: &mut Recorder,
        jacobian: bool,
        tolerance: f64,
    ) -> Result<(SVector<f64, 2>, Option<SMatrix<f64, 2, 2>>), ElasticaError> {
        let a = [u[0], 0.0, u[1]];
        if !jacobian {
            let end = taylor::shoot_with::<0, false, 0>(a, [], rec, tolerance)?;
            return Ok((Vector2::new(end.base[Y], end.base[T]), None));
        }
        let end = taylor::shoot_with::<2, false, NEWTON_VAR_ORDER>(a, [0, 2], rec, tolerance)?;
        let [v0, v1] = end.var;
        Ok((
            Vector2::new(end.base[Y], end.base[T]),
            Some(Matrix2::new(v0[DY], v1[DY], v0[DT], v1[DT])),
        ))
    }

    fn seed(&self, target: &SVector<f64, 2>) -> Option<SVector<f64, 2>> {
        let s = seed(target[0], target[1]);
        s.iter().all(|v| v.is_finite()).then_some(s)
    }
}

/// The load seed for end conditions `(d, phi)` of the unit rod: the small-deflection
/// cubic's loads `a1 = 6 d - 2 phi`, `a3 = 6 phi - 12 d` (tip force and moment of
/// `v = (3d - phi) x^2 + (phi - 2d) x^3`, slope read as the angle), corrected to third
/// order: with `theta1 = a1 s + a3 s^2 / 2`, the nonlinear terms of `theta'' = a3 cos
/// theta` and `y' = sin theta` shift the end by `theta3 = -(a3 / 2) int (1 - s) theta1^2`
/// and `y3 = -(a3 / 4) int (1 - s)^2 theta1^2 - int theta1^3 / 6`, which the straight
/// rod's Jacobian turns into a load correction (one Newton step done in closed form).
pub(crate) fn seed(d: f64, phi: f64) -> Vector2<f64> {
    let (a1, a3) = (6.0 * d - 2.0 * phi, 6.0 * phi - 12.0 * d);
    // 4-point Gauss-Legendre on [0, 1]: exact for these degree <= 6 polynomials.
    const X: [f64; 4] = [
        0.069_431_844_202_973_71,
        0.330_009_478_207_571_9,
        0.669_990_521_792_428_1,
        0.930_568_155_797_026_3,
    ];
    const W: [f64; 4] = [
        0.173_927_422_568_726_93,
        0.326_072_577_431_273_07,
        0.326_072_577_431_273_07,
        0.173_927_422_568_726_93,
    ];
    let (mut i1, mut i2, mut i3) = (0.0, 0.0, 0.0);
    for (&s, &w) in X.iter().zip(&W) {
        let th = a1 * s + 0.5 * a3 * s * s;
        let t2 = th * th;
        i1 += w * (1.0 - s) * t2;
        i2 += w * (1.0 - s) * (1.0 - s) * t2;
        i3 += w * t2 * th;
    }
    let theta3 = -0.5 * a3 * i1;
    let y3 = -0.25 * a3 * i2 - i3 / 6.0;
    // Inverse of the straight-rod Jacobian [[1/2, 1/6], [1, 1/2]].
    Vector2::new(
        a1 - (6.0 * y3 - 2.0 * theta3),
        a3 - (-12.0 * y3 + 6.0 * theta3),
    )
}

/// The Jacobian of `(y(1), theta(1))` with respect to `(a1, a3)` at the straight rod:
/// `theta = a1 s + a3 s^2 / 2`, `y = a1 s^2 / 2 + a3 s^3 / 6` to first order.
pub(crate) const STRAIGHT_JACOBIAN: [[f64; 2]; 2] = [[0.5, 1.0 / 6.0], [1.0, 0.5]];

/// Checks the common inputs; returns `(length, delta / length)`.
pub(crate) fn check_inputs(
    length: f64,
    delta: f64,
    phi: f64,
    samples: usize,
) -> Result<(f64, f64), ElasticaError> {
    let length = check_length(length)?;
    finite("delta", delta)?;
    finite("phi", phi)?;
    check_samples(samples)?;
    if delta.abs() >= length {
        return Err(ElasticaError::DeflectionUnreachable { delta, length });
    }
    if phi.abs() > 1e3 {
        return Err(ElasticaError::OutOfRange {
            name: "phi",
            value: phi,
            accepted: "|phi| <= 1000 rad",
        });
    }
    Ok((length, delta / length))
}

/// Solves the unit-length free-end problem on the branch continuous with the straight
/// rod; `rec` holds the solution's dense output.
pub(crate) fn solve_unit(
    d: f64,
    phi: f64,
    rec: &mut Recorder,
) -> Result<Solution<2>, ElasticaError> {
    let j0 = Matrix2::new(
        STRAIGHT_JACOBIAN[0][0],
        STRAIGHT_JACOBIAN[0][1],
        STRAIGHT_JACOBIAN[1][0],
        STRAIGHT_JACOBIAN[1][1],
    );
    let start = Solution {
        u: Vector2::zeros(),
        jacobian: j0,
        residual: 0.0,
        iterations: 0,
    };
    newton::continuation(
        &FreeEndShot,
        start,
        Vector2::zeros(),
        Vector2::new(d, phi),
        rec,
    )
    .map_err(
        |Stop::Fold { reached }| ElasticaError::NoEquilibriumOnBranch {
            delta: d,
            phi,
            reached,
        },
    )
}

/// The free-end elastica of arc length `length` (unit `EI`) clamped at the origin along
/// +x, whose free end has lateral position `delta` and tangent angle `phi`, its x free.
/// Returns `samples` points uniform in arc length and the dense output.
///
/// The branch is the one continuous with the straight rod: the solutions along the ray
/// `t (delta, phi)`, `t` from 0 to 1, followed by predictor-corrector continuation whose
/// first predictor is the small-deflection (cubic) load seed
/// `a1 = 6 d - 2 phi`, `a3 = 6 phi - 12 d` (`d = delta / length`) with its third-order
/// correction (see `seed`), and whose Newton corrector must contract; most requests
/// converge in that first step. A corrected point past a fold (Jacobian determinant of
/// the other sign) is rejected.
///
/// # Errors
/// Non-finite input, `length <= 0` (or beyond 1e+-100), `samples` outside `2..=10_000_000`,
/// `|delta| >= length`, `|phi| > 1000`, [`ElasticaError::NoEquilibriumOnBranch`] when the
/// branch folds before reaching `(delta, phi)`.
///
/// # Example
/// ```
/// let e = elastica::free_end(1.0, 0.3, 0.8, 64).unwrap();
/// assert!((e.tip().y - 0.3).abs() < 1e-9 && (e.tip_angle() - 0.8).abs() < 1e-9);
/// assert_eq!(e.points().len(), 64);
/// ```
pub fn free_end(
    length: f64,
    delta: f64,
    phi: f64,
    samples: usize,
) -> Result<Elastica, ElasticaError> {
    let (length, d) = check_inputs(length, delta, phi, samples)?;
    let mut rec = Recorder::default();
    let sol = solve_unit(d, phi, &mut rec).map_err(|e| match e {
        ElasticaError::NoEquilibriumOnBranch { reached, .. } => {
            ElasticaError::NoEquilibriumOnBranch {
                delta,
                phi,
                reached,
            }
        }
        other => other,
    })?;
    let end = end_state(&rec);
    Ok(Elastica::build(
        length,
        Variant::FreeEnd { delta, phi },
        [sol.u[0], 0.0, sol.u[1]],
        rec.steps,
        end,
        samples,
        (sol.iterations, sol.residual),
    ))
}

/// The end state `[x, y, c, s, k, theta]` of a recorded integration (its last step
/// evaluated at its end with [`taylor::estrin`], bit for bit what the integrator returned).
pub(crate) fn end_state(rec: &Recorder) -> [f64; 6] {
    let Some(last) = rec.steps.last() else {
        return [0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    };
    let theta = taylor::estrin(&last.series[2], last.h);
    [
        taylor::estrin(&last.series[0], last.h),
        taylor::estrin(&last.series[1], last.h),
        theta.cos(),
        theta.sin(),
        taylor::estrin(&last.series[3], last.h),
        theta,
    ]
}

/// The free-end equilibrium for given loads, with no end condition imposed: clamp
/// curvature `a1` (`length * kappa(0)`) and clamp force `(0, a3)` (units `EI / length^2`;
/// the free end carries `(0, -a3)`). Its end conditions are wherever the end lands; it is
/// any equilibrium of the family, on the branch or not (test stability with
/// [`Elastica::stability`]).
///
/// # Errors
/// Invalid `length` or `samples`, non-finite loads or loads beyond 1e6.
pub fn free_end_from_loads(
    length: f64,
    a1: f64,
    a3: f64,
    samples: usize,
) -> Result<Elastica, ElasticaError> {
    let length = check_length(length)?;
    finite("a1", a1)?;
    finite("a3", a3)?;
    check_samples(samples)?;
    let mut rec = Recorder::default();
    taylor::integrate::<0, false, 0>([a1, 0.0, a3], [], &mut rec)?;
    let end = end_state(&rec);
    Ok(Elastica::build(
        length,
        Variant::FreeEnd {
            delta: length * end[Y],
            phi: end[T],
        },
        [a1, 0.0, a3],
        rec.steps,
        end,
        samples,
        (0, 0.0),
    ))
}
