//! Placing the tangent point `B`: least small-slope energy among the contact points that
//! keep the object on the free side (canonical orientation, obstacle below).

use beam::root;

use crate::error::ContactError;

use super::free::FreePart;
use super::geometry::max_contact;
use super::{MIN_FREE_RELATIVE, Surface, SurfaceFamily};

/// Grid steps over `[0, x_max]` for the first scan.
const GRID: usize = 64;

/// The free part of least energy for span `span` and end `(delta, slope)`.
///
/// * Cubic: `J(x_B)` (wrapped plus free small-slope energy) is non-decreasing in `x_B`,
///   as `dJ/dx_B = (v''(B+) - g''(B))^2` (first variation; see `NOTES.md`), so the
///   optimum is the least feasible `x_B`: `0` when the free cubic from the clamp stays
///   on the free side, else where the curvature jump at `B` vanishes (the first grid
///   step that is feasible, then Brent's method on the jump `v''(B+) - g''(B)`).
///   Feasible points form the set above that root in every case tested.
/// * Fourier: `J` is not unimodal (flat surface: it has a local maximum at
///   `l = 3.5 delta / s`), so a grid of 65 points is scanned and the best feasible one
///   refined by golden-section search over its two neighbouring steps, infeasible points
///   counting as `+inf` (which also finds an optimum at the feasibility boundary).
pub(super) fn select(
    family: SurfaceFamily,
    surface: Surface,
    span: f64,
    delta: f64,
    slope: f64,
) -> Result<FreePart, ContactError> {
    let x_max = max_contact(surface, span, MIN_FREE_RELATIVE);
    let build = |x_b: f64| FreePart::build(family, surface, span, x_b, delta, slope);
    let feasible = |part: &FreePart| part.feasible(family, surface, delta, slope);
    let none = ContactError::NoFeasibleContact {
        max_contact: x_max,
        delta,
        slope,
    };
    let step = x_max / GRID as f64;
    match family {
        SurfaceFamily::Cubic => {
            let first = build(0.0);
            if feasible(&first) {
                return Ok(first);
            }
            let k = (1..=GRID)
                .find(|&k| feasible(&build(step * k as f64)))
                .ok_or(none)?;
            let (lo, hi) = (step * (k - 1) as f64, step * k as f64);
            let jump = |x: f64| Ok::<f64, ContactError>(build(x).jumps(surface)[0]);
            let (j_lo, j_hi) = (jump(lo)?, jump(hi)?);
            if j_lo < 0.0 && j_hi >= 0.0 {
                let (x, _, _) =
                    root::brent(jump, (lo, j_lo), (hi, j_hi), (1e-15 * span, 0.0), 200)?;
                let part = build(x);
                if feasible(&part) {
                    return Ok(part);
                }
            }
            // Bisect the feasibility boundary instead (`hi` is feasible, `lo` is not).
            let (_, hi) =
                root::bisect(|x| Ok::<_, ContactError>(feasible(&build(x))), (lo, hi), 60)?;
            Ok(build(hi))
        }
        SurfaceFamily::Fourier => {
            let energy = |x: f64| {
                let part = build(x);
                if feasible(&part) {
                    part.total_small_slope_energy(surface)
                } else {
                    f64::INFINITY
                }
            };
            let (k, best) = (0..=GRID)
                .map(|k| (k, energy(step * k as f64)))
                .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            if !best.is_finite() {
                return Err(none);
            }
            let lo = step * k.saturating_sub(1) as f64;
            let hi = step * (k + 1).min(GRID) as f64;
            let (x, refined) =
                root::golden(|x| Ok::<f64, ContactError>(energy(x)), lo, hi, 1e-13 * span)?;
            let x_b = if refined <= best { x } else { step * k as f64 };
            Ok(build(x_b))
        }
    }
}
