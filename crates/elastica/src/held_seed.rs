//! The analytic held beam (issue 14, item 1): the Koh-Liu family of Eq. 13 with its
//! null-space parameter chosen so that the arc length equals the rod's length at a
//! prescribed span, and the load seed it gives the held elastica.

use std::sync::LazyLock;

use beam::{BeamModel, NullSpaceBeam, quadrature, root};
use nalgebra::{Matrix3, Vector3};

use crate::error::{ElasticaError, check_length, finite};

/// The analytic held beam: a [`NullSpaceBeam`] (Koh-Liu) of span `span` through
/// `(span, delta)` with end slope `tan(phi)` and the `lambda` whose arc length is
/// `length`.
///
/// With `p(u) = (delta / L) f1'(u) + tan(phi) f2'(u) + lambda w'(u)` the arc length is
/// `l(lambda) = L integral_0^1 sqrt(1 + p^2) du`, a convex function of `lambda` (the
/// integrand is the norm of a vector affine in `lambda`) growing without bound as
/// `|lambda| -> infinity`. So `l(lambda) = length` has no root when `min l > length`
/// (the span is too long: even the shortest member is longer than the rod), else two
/// roots on either side of the minimiser. The small-slope energy is
/// `E(0) + lambda^2 * 8 pi^4 / L` (the cross term vanishes: `lambda* = 0` is Eq. 16's
/// optimum), so the root of smaller `|lambda|` is the one of lower energy; on a tie
/// (symmetric ends) the positive one (bulge to +y).
///
/// # Errors
/// Non-finite input, `length <= 0`, `span <= 0` (no graph over `[0, span]`),
/// `|phi| >= pi/2` (no graph with that end slope), [`ElasticaError::NoAnalyticHeld`]
/// when `span` is too long for the length or the root solve fails.
pub fn analytic_held(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
) -> Result<NullSpaceBeam, ElasticaError> {
    solve_lambda(length, span, delta, phi, None, HeldBranch::LeastEnergy)
}

/// Which of the analytic held beam's two members (the two roots `lambda` of the arc
/// length, on either side of its minimiser) seeds a held solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum HeldBranch {
    /// The root of smaller `|lambda|` (lower small-slope energy), the positive one on a
    /// tie: the lower-energy bulge. It switches sides where the two tie (`phi = 0`), so
    /// the solved shape jumps there.
    #[default]
    LeastEnergy,
    /// The larger root: the member bulging to `+y` of the other. Both roots move
    /// continuously with the pose while they exist, so the solved shape does not switch
    /// bulges across `phi = 0` (it may become unstable instead, where it would snap).
    /// Below [`crate::BRANCH_FOLLOW_BELOW`] of the length the bulge is followed by
    /// continuation in the span instead ([`crate::held_on`]).
    Upper,
    /// The smaller root: the member bulging to `-y` (the mirror image of `Upper`).
    Lower,
}

/// Basis values at the nodes of one composite rule on `[0, 1]`:
/// `[u, weight, f1, f1', f1'', f2, f2', f2'', w, w', w'']` (Koh-Liu).
struct Table {
    rows: Vec<[f64; 11]>,
}

/// Tables for `2^level` panels, `level = 0..=9`.
static TABLES: LazyLock<Vec<Table>> = LazyLock::new(|| {
    (0..=9)
        .map(|level| {
            let mut rows = Vec::new();
            quadrature::for_each_node(0.0, 1.0, 1 << level, |u, w| {
                let b = BeamModel::KohLiu.basis(u);
                let [f1, d1, dd1] = b.deflection;
                let [f2, d2, dd2] = b.slope;
                let [n, dn, ddn] = BeamModel::KohLiu.null_space(u);
                rows.push([u, w, f1, d1, dd1, f2, d2, dd2, n, dn, ddn]);
            });
            Table { rows }
        })
        .collect()
});

/// The panel level the seed uses (4 panels, 64 nodes): enough for a seed.
const SEED_LEVEL: usize = 2;

/// Finds `lambda` (see [`analytic_held`]); `level` forces a quadrature level, else it is
/// chosen from the slope rate at the largest possible root,
/// `|lambda| <= (length / span + |delta| / span + 0.37 |tan phi|) / 4` (from
/// `integral |p| <= length / span` and `integral |w'| = 4`, `integral |f1'| = 1`,
/// `integral |f2'| < 0.37`): two levels finer than the arc length's rule at that rate (a
/// panel per 0.6 units of rate).
fn solve_lambda(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
    level: Option<usize>,
    branch: HeldBranch,
) -> Result<NullSpaceBeam, ElasticaError> {
    let length = check_length(length)?;
    finite("span", span)?;
    finite("delta", delta)?;
    finite("phi", phi)?;
    if span <= 0.0 {
        return Err(ElasticaError::NoAnalyticHeld {
            reason: format!("span = {span} is not positive: the beam is a graph over [0, span]"),
        });
    }
    if phi.abs() >= std::f64::consts::FRAC_PI_2 {
        return Err(ElasticaError::NoAnalyticHeld {
            reason: format!(
                "|phi| = {} is not below pi/2: a graph has a finite end slope",
                phi.abs()
            ),
        });
    }
    let slope = phi.tan();
    let d = delta / span;
    let lambda_bound = (length / span + d.abs() + 0.37 * slope.abs()) / 4.0;
    let probe = NullSpaceBeam::new(BeamModel::KohLiu, span, delta, slope, lambda_bound)?;
    // Newton's stopping steps (minimiser, roots). Both iterations converge
    // quadratically, so after a step below 1e-10 the error is far below rounding: the
    // seed stops there, one iteration earlier than the library's analytic beam.
    let stop = if level.is_some() {
        [1e-6, 1e-10]
    } else {
        [1e-15, 1e-14]
    };
    let level =
        level.unwrap_or_else(|| (quadrature::arc_length_level(probe.slope_rate()) + 2).min(9));
    let table = &TABLES[level];
    // The arc length and its first two derivatives in lambda; each caller sums only
    // what it uses (the same expressions, so the same bits as one joint sum).
    let arc = |lambda: f64, want: [bool; 3]| -> (f64, f64, f64) {
        let (mut l, mut dl, mut ddl) = (0.0, 0.0, 0.0);
        for r in &table.rows {
            let q = r[9];
            let p = d * r[3] + slope * r[6] + lambda * q;
            let g = (1.0 + p * p).sqrt();
            if want[0] {
                l += r[1] * g;
            }
            if want[1] {
                dl += r[1] * p * q / g;
            }
            if want[2] {
                ddl += r[1] * q * q / (g * g * g);
            }
        }
        (span * l, span * dl, span * ddl)
    };
    // Minimiser of the convex l(lambda): Newton on l'(lambda), l'' > 0.
    let mut curvature = f64::NAN;
    let lam = root::newton(
        |lam| {
            let (_, d1, d2) = arc(lam, [false, true, true]);
            curvature = d2;
            d1 / d2
        },
        0.0,
        |step, lam| step.abs() <= stop[0] * (1.0 + lam.abs()),
        100,
    )
    .x;
    let (l_min, _, _) = arc(lam, [true, false, false]);
    if l_min.is_nan() || l_min > length {
        return Err(ElasticaError::NoAnalyticHeld {
            reason: format!(
                "span = {span} is too long: the shortest member of the family through \
                 ({span}, {delta}) with end angle {phi} has arc length {l_min} > length {length}"
            ),
        });
    }
    // Roots on both sides: Newton from outside (convexity makes it monotone). A chosen
    // member needs only its own side (the root left of the minimiser is the smaller one):
    // the other root's Newton is a third of the seed's cost.
    let mut roots = [f64::NAN; 2];
    let sides: &[(usize, f64)] = match branch {
        HeldBranch::LeastEnergy => &[(0, -1.0), (1, 1.0)],
        HeldBranch::Upper => &[(1, 1.0)],
        HeldBranch::Lower => &[(0, -1.0)],
    };
    // Start: the root of the quadratic model at the minimiser (its curvature from the
    // last Newton iteration there), which saves the first iterations from far outside;
    // Newton on a convex function from inside a root jumps past it, then is monotone.
    let model = (2.0 * (length - l_min) / curvature).sqrt();
    for &(k, sign) in sides {
        let x = if model.is_finite() {
            lam + sign * model.max(1e-3 * (1.0 + lam.abs()))
        } else {
            lam + sign * 2.0 * lambda_bound.max(lam.abs())
        };
        let solved = root::newton(
            |x| {
                let (l, d1, _) = arc(x, [true, true, false]);
                (l - length) / d1
            },
            x,
            |step, x| step.abs() <= stop[1] * (1.0 + x.abs()),
            200,
        );
        if !solved.converged {
            return Err(ElasticaError::NoAnalyticHeld {
                reason: format!("the arc-length root for lambda did not converge (span {span})"),
            });
        }
        roots[k] = solved.x;
    }
    // With tan(phi) = 0 the family is symmetric (l(lambda) = l(-lambda)) and the roots
    // are +-lambda up to rounding: the tie goes to the positive root, deterministically
    // (a strict comparison would pick by rounding noise, flipping the bulge from one
    // delta to the next).
    let (r0, r1) = (roots[0].abs(), roots[1].abs());
    let lambda = if branch == HeldBranch::Upper {
        roots[1]
    } else if branch == HeldBranch::Lower {
        roots[0]
    } else if (r0 - r1).abs() <= 1e-12 * r0.max(r1) {
        roots[0].max(roots[1])
    } else if r0 < r1 {
        roots[0]
    } else {
        roots[1]
    };
    Ok(NullSpaceBeam::new(
        BeamModel::KohLiu,
        span,
        delta,
        slope,
        lambda,
    )?)
}

/// The analytic held beam on the seed's coarse rule and its fitted wrench.
pub(crate) fn seed_wrench(
    length: f64,
    span: f64,
    delta: f64,
    phi: f64,
    branch: HeldBranch,
) -> Result<[f64; 3], ElasticaError> {
    let beam = solve_lambda(length, span, delta, phi, Some(SEED_LEVEL), branch)?;
    fit_wrench(&beam, length, SEED_LEVEL).ok_or_else(|| ElasticaError::NoAnalyticHeld {
        reason: "the curvature fit of the analytic held beam is degenerate".to_string(),
    })
}

/// Base-wrench coordinates `a` of the unit rod fitted to an analytic curve: an elastica's
/// curvature is affine in its position, `kappa = a1 + a3 x - a2 y` (differentiate the
/// moment balance), so the least-squares fit of `(a1, a2, a3)` over the curve (weights
/// `ds`) is exact for an elastica and a seed otherwise. Lengths are scaled by `length`.
pub(crate) fn fit_wrench(beam: &NullSpaceBeam, length: f64, level: usize) -> Option<[f64; 3]> {
    let mut m = Matrix3::zeros();
    let mut rhs = Vector3::zeros();
    let (l, d, s, lam) = (
        beam.span(),
        beam.delta(),
        beam.slope() * beam.span(),
        beam.lambda() * beam.span(),
    );
    for r in &TABLES[level.min(9)].rows {
        let v = d * r[2] + s * r[5] + lam * r[8];
        let d1 = (d * r[3] + s * r[6] + lam * r[9]) / l;
        let d2 = (d * r[4] + s * r[7] + lam * r[10]) / (l * l);
        let x = l * r[0];
        let g = (1.0 + d1 * d1).sqrt();
        let kappa = d2 / (g * g * g) * length;
        let row = Vector3::new(1.0, -v / length, x / length);
        let ds = l * r[1] * g / length;
        m += row * row.transpose() * ds;
        rhs += row * (kappa * ds);
    }
    let a = m.try_inverse()? * rhs;
    a.iter().all(|v| v.is_finite()).then(|| [a[0], a[1], a[2]])
}
