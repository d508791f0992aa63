//! Closed forms for the end-loaded cantilever (unit length, unit `EI`, vertical tip force
//! `P` pointing down, `alpha^2 = P L^2 / EI`): Bisshopp and Drucker's elliptic-integral
//! solution, Howell's pseudo-rigid-body model, and the paper's error measure (Eqs. 33-35).

use nalgebra::Point2;

use crate::elliptic::{elliptic_e, elliptic_e_incomplete, elliptic_f, elliptic_k};
use crate::error::{ElasticaError, finite};

/// Howell's characteristic radius factor for a vertical end force.
pub const PRB_GAMMA: f64 = 0.85;
/// Howell's parametric angle coefficient: tip angle `= PRB_C_THETA * Theta`.
pub const PRB_C_THETA: f64 = 1.2385;
/// Howell's stiffness coefficient `K_Theta` for `gamma = 0.85` (vertical force): the
/// spring is `gamma K_Theta EI / L`.
pub const PRB_K_THETA: f64 = 2.65;

/// The tip of a cantilever model, in the local frame (deflection downward: `y < 0`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CantileverTip {
    /// `alpha^2 = P L^2 / EI`.
    pub alpha2: f64,
    /// Tip position.
    pub tip: Point2<f64>,
    /// Tip tangent angle (negative: turned down), radians.
    pub tip_angle: f64,
}

/// Bisshopp-Drucker from the tip angle `psi0` (downward, `0 <= psi0 < pi/2`).
///
/// With `psi` the downward angle, `psi'' = -P cos psi`, `psi'(1) = 0` integrate once to
/// `psi'^2 = 2 P (sin psi0 - sin psi)`. Substituting `1 + sin psi = 2 k^2 sin^2 t`,
/// `k^2 = (1 + sin psi0) / 2`, turns `ds` into `dt / (alpha sqrt(1 - k^2 sin^2 t))` from
/// `t1 = asin(1 / (k sqrt 2))` to `pi/2`, so
/// `alpha = K(k) - F(t1, k)`, tip `x = sqrt(2 sin psi0) / alpha`,
/// `y = -(1 - 2 (E(k) - E(t1, k)) / alpha)`.
///
/// # Errors
/// Non-finite `psi0` or outside `[0, pi/2)`.
pub fn bisshopp_drucker_from_angle(psi0: f64) -> Result<CantileverTip, ElasticaError> {
    finite("psi0", psi0)?;
    if !(0.0..std::f64::consts::FRAC_PI_2).contains(&psi0) {
        return Err(ElasticaError::Domain {
            name: "psi0",
            value: psi0,
            accepted: "a downward tip angle 0 <= psi0 < pi/2",
        });
    }
    if psi0 == 0.0 {
        return Ok(CantileverTip {
            alpha2: 0.0,
            tip: Point2::new(1.0, 0.0),
            tip_angle: 0.0,
        });
    }
    let sin0 = psi0.sin();
    let k = ((1.0 + sin0) / 2.0).sqrt();
    let t1 = (1.0 / (1.0 + sin0).sqrt()).asin();
    let alpha = elliptic_k(k)? - elliptic_f(t1, k)?;
    let x = (2.0 * sin0).sqrt() / alpha;
    let y = -(1.0 - 2.0 * (elliptic_e(k)? - elliptic_e_incomplete(t1, k)?) / alpha);
    Ok(CantileverTip {
        alpha2: alpha * alpha,
        tip: Point2::new(x, y),
        tip_angle: -psi0,
    })
}

/// Bisshopp-Drucker for the load `alpha2 = P L^2 / EI`: the tip angle solves
/// `alpha(psi0) = sqrt(alpha2)` (increasing in `psi0`), by 64 bisections on `[0, pi/2)`
/// (to the last bit).
///
/// # Errors
/// Non-finite or negative `alpha2`, or beyond 1e4 (tip angle within 1e-12 of a quarter
/// turn).
pub fn bisshopp_drucker(alpha2: f64) -> Result<CantileverTip, ElasticaError> {
    finite("alpha2", alpha2)?;
    if !(0.0..=1e4).contains(&alpha2) {
        return Err(ElasticaError::Domain {
            name: "alpha2",
            value: alpha2,
            accepted: "a load 0 <= alpha^2 <= 1e4",
        });
    }
    if alpha2 == 0.0 {
        return bisshopp_drucker_from_angle(0.0);
    }
    let target = alpha2.sqrt();
    let f = |psi: f64| -> Result<f64, ElasticaError> {
        Ok(bisshopp_drucker_from_angle(psi)?.alpha2.sqrt() - target)
    };
    let (lo, hi) = beam::root::bisect(
        |psi| {
            let residual = f(psi)?;
            Ok::<_, ElasticaError>(residual >= 0.0 || residual.is_nan())
        },
        (0.0, std::f64::consts::FRAC_PI_2 * (1.0 - 1e-15)),
        64,
    )?;
    bisshopp_drucker_from_angle(0.5 * (lo + hi))
}

/// Pseudo-rigid-body tip driven by the tip angle: `Theta = psi0 / c_theta`, tip
/// `(1 - gamma (1 - cos Theta), -gamma sin Theta)` (unit length).
///
/// # Errors
/// Non-finite `psi0`.
pub fn prb_from_angle(psi0: f64) -> Result<CantileverTip, ElasticaError> {
    finite("psi0", psi0)?;
    let theta = psi0 / PRB_C_THETA;
    Ok(prb_tip(theta, f64::NAN))
}

fn prb_tip(theta: f64, alpha2: f64) -> CantileverTip {
    CantileverTip {
        alpha2,
        tip: Point2::new(
            1.0 - PRB_GAMMA * (1.0 - theta.cos()),
            -PRB_GAMMA * theta.sin(),
        ),
        tip_angle: -PRB_C_THETA * theta,
    }
}

/// Pseudo-rigid-body tip driven by the load: the spring `gamma K_Theta EI / L` balances
/// the moment of the vertical force about the pivot, `K_Theta Theta = alpha^2 cos Theta`
/// (Newton's method; the left side increases, the right decreases on `[0, pi/2]`).
///
/// # Errors
/// Non-finite or negative `alpha2`.
pub fn prb_from_load(alpha2: f64) -> Result<CantileverTip, ElasticaError> {
    finite("alpha2", alpha2)?;
    if alpha2 < 0.0 {
        return Err(ElasticaError::Domain {
            name: "alpha2",
            value: alpha2,
            accepted: "a load alpha^2 >= 0",
        });
    }
    let theta = beam::root::newton(
        |theta| {
            let g = PRB_K_THETA * theta - alpha2 * theta.cos();
            let dg = PRB_K_THETA + alpha2 * theta.sin();
            g / dg
        },
        (alpha2 / PRB_K_THETA).min(1.0),
        |step, _| step.abs() < 1e-16,
        100,
    )
    .x;
    Ok(prb_tip(theta, alpha2))
}

/// The paper's error (Eqs. 33-35) of a model tip against the exact tip, unit length:
/// `delta_r = |(1 - a, b)|` is the exact tip's displacement from the unloaded tip
/// `(1, 0)` and `delta_o` the model's. Returns `(scalar, vector)`: the scalar reading
/// `|delta_r - delta_o| / delta_r` (difference of the two displacement magnitudes) and
/// the vector reading `|tip_r - tip_o| / delta_r` (distance between the tips).
pub fn paper_error(exact: Point2<f64>, model: Point2<f64>) -> (f64, f64) {
    let dr = (1.0 - exact.x).hypot(exact.y);
    let d_o = (1.0 - model.x).hypot(model.y);
    ((dr - d_o).abs() / dr, (exact - model).norm() / dr)
}
