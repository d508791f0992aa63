//! An object resting on a round peg: a roller support that slides on the peg's circle to
//! where the curve is tangent to it.
//!
//! The peg is a circle of centre `c` and radius `R` (the peg's radius plus the object's
//! half-thickness: the distance the centre line keeps from `c`), given in the local frame.
//! With the peg on side `sigma` of the curve (`+1` below, `-1` above), the contact point
//! on the circle at abscissa `x` is `(x, c_y + sigma sqrt(R^2 - (x - c_x)^2))`, and the
//! curve through it is tangent to the circle there when
//!
//! ```text
//!     g(x) = v'(x) (y(x) - c_y) + (x - c_x) = 0
//! ```
//!
//! (the tangent `(1, v')` is orthogonal to the radius `(x - c_x, y - c_y)`). At the
//! circle's leftmost and rightmost points `g = -R` and `+R`, so a root exists in between
//! wherever the support system can be solved there; it is found by Brent's method. The
//! shape is the family's beam through that one support: for [`Family::Spline`] with zero
//! reaction it is the free cubic, so making and releasing contact (where the reaction
//! crosses zero) is continuous.

use nalgebra::Point2;

use crate::contact::{ObstacleSide, SupportContact};
use crate::error::ContactError;
use crate::root::brent;
use crate::sampler::Shape;
use crate::supports::{Family, SupportedBeam, SupportedShape};
use crate::validate::{finite, positive_in_scale};

/// Evaluations of `g` the search for a bracket makes beyond its first (from `R / 16`,
/// doubling, the circle is crossed in 6; the rest halve steps toward points with no
/// solution).
const MAX_BRACKET_EVALUATIONS: usize = 24;

/// Largest `|g| / R` accepted at the root (Brent stops at 1e-15, or at a bracket of
/// 1e-14 R where `g` changes by about that much).
const MAX_TANGENCY_RESIDUAL: f64 = 1e-9;

/// Contact points closer than this fraction of the span to an end are refused: a roller
/// at the clamp or at the free end is not a contact of this model.
pub const MIN_END_GAP: f64 = 0.02;

/// A round peg in the local frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peg {
    /// The peg's centre.
    pub center: Point2<f64>,
    /// The distance the curve keeps from the centre: the peg's radius plus the object's
    /// half-thickness.
    pub radius: f64,
}

/// An object resting on a peg: its shape and the contact.
#[derive(Debug, Clone, PartialEq)]
pub struct PegShape {
    /// The beam through the contact point.
    pub shape: SupportedShape,
    /// The contact point (on the peg's circle), its reaction and whether it pushes.
    pub contact: SupportContact,
}

/// The shape of an object of `family` and `length` (extensible or not) with free-end
/// conditions `delta`, `phi`, resting on `peg` that lies on `side` of it. `span` is where
/// the free end is expected (the free shape's span): contact points are searched within
/// `[MIN_END_GAP, 1 - MIN_END_GAP] * span`, starting at the abscissa `guess` and
/// stepping away from it (R / 16, doubling) until `g` changes sign. Where the free curve
/// has slope `s` near the peg, `c_x - sigma R s / sqrt(1 + s^2)` is a good guess.
///
/// # Errors
/// Non-finite inputs, a peg whose circle has no part within that range, no tangent point
/// in it (`g` without a sign change), or any error of the support system there.
///
/// # Example
/// ```
/// use beamplan_contacts::{Family, ObstacleSide, Peg, rest_on_peg};
/// use nalgebra::Point2;
/// // A straight object pressed up by a peg just below it at mid-span.
/// let peg = Peg { center: Point2::new(0.5, -0.09), radius: 0.1 };
/// let rest = rest_on_peg(Family::Spline, 1.0, true, peg, ObstacleSide::Below, 0.0, 0.0, (1.0, 0.5))
///     .unwrap();
/// assert!(rest.contact.reaction > 0.0 && rest.contact.pushes);
/// assert!((rest.contact.position.x - 0.5).abs() < 1e-9);
/// ```
#[allow(clippy::too_many_arguments)] // the object, the peg and the end conditions
pub fn rest_on_peg(
    family: Family,
    length: f64,
    extensible: bool,
    peg: Peg,
    side: ObstacleSide,
    delta: f64,
    phi: f64,
    (span, guess): (f64, f64),
) -> Result<PegShape, ContactError> {
    finite("peg centre x", peg.center.x)?;
    finite("peg centre y", peg.center.y)?;
    positive_in_scale("peg radius", peg.radius)?;
    positive_in_scale("span", span)?;
    finite("contact guess", guess)?;
    let (c, r) = (peg.center, peg.radius);
    let lo = (c.x - r).max(MIN_END_GAP * span);
    let hi = (c.x + r).min((1.0 - MIN_END_GAP) * span);
    if lo >= hi {
        return Err(ContactError::PegOutOfReach {
            x: c.x,
            radius: r,
            span,
        });
    }
    let point = |x: f64| {
        let h = (r * r - (x - c.x) * (x - c.x)).max(0.0).sqrt();
        Point2::new(x, c.y + side.sign() * h)
    };
    let solve = |x: f64| {
        let p = point(x);
        SupportedBeam::new(family, length, extensible, &[p])?
            .shape(delta, phi)
            .map(|shape| (p, shape))
    };
    let g = |x: f64| -> Result<f64, ContactError> {
        let (p, shape) = solve(x)?;
        Ok((shape.derivatives(p.x)[1] * (p.y - c.y) + (p.x - c.x)) / r)
    };
    let ends = bracket(&g, guess.clamp(lo, hi), (lo, hi), r)?;
    let (x, residual, _) = brent(g, ends.0, ends.1, (1e-14 * r, 1e-15), 200)?;
    // A sign change without a zero (the support system jumping between solutions) is not
    // a tangent point.
    if residual.abs() > MAX_TANGENCY_RESIDUAL {
        return Err(ContactError::NoTangentPoint { lo, hi });
    }
    let (_, shape) = solve(x)?;
    let report = shape.contacts(&[side])?;
    Ok(PegShape {
        contact: report.contacts[0],
        shape,
    })
}

/// `(x, g(x))`.
type Sample = (f64, f64);

/// A bracket of a sign change of `g` in `[lo, hi]`: from `start`, steps of `r / 16`
/// (doubling) toward the side where `g` has the other sign (`g` runs from `-r` at the
/// circle's left to `+r` at its right). Where `g` cannot be evaluated (the support system
/// has no solution there: near an end, an inextensible span that would leave the support
/// beyond the free end) the search stops short of that point, halving its step (down to
/// `1e-6 R`, in at most [`MAX_BRACKET_EVALUATIONS`] evaluations).
fn bracket(
    g: &impl Fn(f64) -> Result<f64, ContactError>,
    start: f64,
    (lo, hi): (f64, f64),
    r: f64,
) -> Result<(Sample, Sample), ContactError> {
    let first = (start, g(start)?);
    if first.1 == 0.0 {
        return Ok((first, first));
    }
    let direction = if first.1 < 0.0 { 1.0 } else { -1.0 };
    let mut limit = if direction > 0.0 { hi } else { lo };
    let mut step = r / 16.0;
    let mut last = first;
    let mut evaluations = 0;
    loop {
        let x = if direction > 0.0 {
            (last.0 + step).min(limit)
        } else {
            (last.0 - step).max(limit)
        };
        evaluations += 1;
        if x == last.0 || step < 1e-6 * r || evaluations > MAX_BRACKET_EVALUATIONS {
            return Err(ContactError::NoTangentPoint { lo, hi });
        }
        match g(x) {
            Ok(value) => {
                let next = (x, value);
                if (next.1 > 0.0) != (last.1 > 0.0) || next.1 == 0.0 {
                    return Ok(if direction > 0.0 {
                        (last, next)
                    } else {
                        (next, last)
                    });
                }
                last = next;
                step *= 2.0;
            }
            Err(_) => {
                limit = x;
                step = 0.5 * (x - last.0).abs();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_peg_beyond_the_free_end_is_out_of_reach() {
        let peg = Peg {
            center: Point2::new(1.5, 0.0),
            radius: 0.1,
        };
        let err = rest_on_peg(
            Family::Spline,
            1.0,
            true,
            peg,
            ObstacleSide::Below,
            0.0,
            0.0,
            (1.0, 1.5),
        );
        assert!(matches!(err, Err(ContactError::PegOutOfReach { .. })));
    }
}
