//! An object resting on a convex obstacle: a roller support that slides on the obstacle's
//! outline to where the curve is tangent to it.
//!
//! The obstacle, a [`Peg`], is a convex core (one point for a round peg, a polygon's
//! corners for a block) dilated by a radius `r` (for a round peg its radius, and always
//! the object's half-thickness): the centre line must keep at least `r` from the core.
//! With the obstacle on side `sigma` of the curve (`+1` below, `-1` above), the contact
//! lies on the outline's upper (resp. lower) chain, a graph `y = c(x)` over the
//! obstacle's x-extent with outward normal `n(x)` (rounded corners are arcs of radius `r`,
//! faces are the polygon's edges moved out by `r`). The curve through `(x, c(x))` is
//! tangent to the outline there when
//!
//! ```text
//!     g(x) = n_x(x) + v'(x) n_y(x) = 0
//! ```
//!
//! (the tangent `(1, v')` is orthogonal to the normal). At the chain's leftmost and
//! rightmost points `n = (-1, 0)` and `(1, 0)`, so `g = -1` and `+1`, and a root exists in
//! between wherever the support system can be solved there; it is found by Brent's method
//! (`g` is continuous: the outline is C1 when `r > 0`, which is why a polygon needs one).
//! For a round peg of radius `R` this is `g = (v' (y - c_y) + (x - c_x)) / R`. The shape
//! is the family's beam through that one support: for [`Family::Spline`] with zero
//! reaction it is the free cubic, so making and releasing contact (where the reaction
//! crosses zero) is continuous. Whether the curve keeps out of the obstacle elsewhere is
//! the caller's to check ([`Peg::distance`]): resting on a face it is tangent to, a curve
//! bent toward the face enters it on both sides (it would lie along the face, a
//! continuous contact this model does not have).

use beam::root::brent;
use nalgebra::{Point2, Vector2};

use crate::contact::{ObstacleSide, SupportContact};
use crate::error::ContactError;
use crate::sampler::Shape;
use crate::supports::{Family, SupportedBeam, SupportedShape};
use crate::validate::{finite, positive_in_scale};

/// Evaluations of `g` the search for a bracket makes beyond its first (from a sixteenth of
/// the obstacle's size, doubling, the outline is crossed in 6; the rest halve steps toward
/// points with no solution).
const MAX_BRACKET_EVALUATIONS: usize = 24;

/// Largest `|g|` accepted at the root (Brent stops at 1e-15, or at a bracket of 1e-14 of
/// the obstacle's size where `g` changes by about that much).
const MAX_TANGENCY_RESIDUAL: f64 = 1e-9;

/// Contact points closer than this fraction of the span to an end are refused: a roller
/// at the clamp or at the free end is not a contact of this model.
pub const MIN_END_GAP: f64 = 0.02;

/// Most corners of a [`Peg`]'s core.
pub const MAX_CORE_VERTICES: usize = 8;

/// A convex obstacle in the local frame: a core (a point, or a convex polygon) dilated by
/// `radius`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peg {
    core: [Point2<f64>; MAX_CORE_VERTICES],
    len: usize,
    radius: f64,
}

impl Peg {
    /// A round peg: the curve keeps `radius` (the peg's radius plus the object's
    /// half-thickness) from `center`.
    pub fn round(center: Point2<f64>, radius: f64) -> Peg {
        let mut core = [Point2::origin(); MAX_CORE_VERTICES];
        core[0] = center;
        Peg {
            core,
            len: 1,
            radius,
        }
    }

    /// A convex polygon (corners in counter-clockwise order) that the curve keeps
    /// `radius` (the object's half-thickness) from.
    ///
    /// # Errors
    /// Fewer than 3 or more than [`MAX_CORE_VERTICES`] corners, non-finite ones, a
    /// polygon that is not strictly convex and counter-clockwise, or `radius <= 0`
    /// ([`ContactError::NonPositive`]: a sharp corner has no tangent).
    pub fn rounded_polygon(corners: &[Point2<f64>], radius: f64) -> Result<Peg, ContactError> {
        positive_in_scale("radius of a polygon peg", radius)?;
        let n = corners.len();
        if !(3..=MAX_CORE_VERTICES).contains(&n) {
            return Err(ContactError::PegCorners { corners: n });
        }
        for p in corners {
            finite("peg corner x", p.x)?;
            finite("peg corner y", p.y)?;
        }
        let convex = (0..n).all(|i| {
            let (a, b, c) = (corners[i], corners[(i + 1) % n], corners[(i + 2) % n]);
            (b - a).perp(&(c - b)) > 0.0
        });
        if !convex {
            return Err(ContactError::PegCorners { corners: n });
        }
        let mut core = [Point2::origin(); MAX_CORE_VERTICES];
        core[..n].copy_from_slice(corners);
        Ok(Peg {
            core,
            len: n,
            radius,
        })
    }

    /// The same peg seen from a frame whose origin is `origin` and whose x axis is turned
    /// by the angle with `(sin, cos)`: a rigid motion, so a checked peg stays valid (no
    /// check is repeated: this runs on every state of a scene with pegs).
    pub fn in_frame(&self, origin: Point2<f64>, (sin, cos): (f64, f64)) -> Peg {
        let mut moved = *self;
        for p in &mut moved.core[..self.len] {
            let d = *p - origin;
            *p = Point2::new(cos * d.x + sin * d.y, cos * d.y - sin * d.x);
        }
        moved
    }

    /// The core's corners (one point for a round peg).
    pub fn core(&self) -> &[Point2<f64>] {
        &self.core[..self.len]
    }

    /// The dilation radius.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The mean of the core's corners: which side of the curve the obstacle is on is
    /// decided by this point.
    pub fn center(&self) -> Point2<f64> {
        let sum = self
            .core()
            .iter()
            .fold(Vector2::zeros(), |s, p| s + p.coords);
        Point2::from(sum / self.len as f64)
    }

    /// The distance from `p` to the core (0 inside it): `p` is outside the obstacle when
    /// this is at least [`Peg::radius`].
    pub fn distance(&self, p: Point2<f64>) -> f64 {
        let core = self.core();
        if let [only] = core {
            return (p - only).norm();
        }
        let n = core.len();
        let edges = (0..n).map(|i| (core[i], core[(i + 1) % n]));
        if edges.clone().all(|(a, b)| (b - a).perp(&(p - a)) >= 0.0) {
            return 0.0;
        }
        edges
            .map(|(a, b)| {
                let ab = b - a;
                let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
                (p - (a + ab * t)).norm()
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Where to tell which side of a curve on `[lo, hi]` the obstacle is on: the abscissa
    /// of its centre clamped to `[lo, hi]` and to the core's x-extent, and the middle of the
    /// core's vertical cross-section there.
    pub fn middle_within(&self, lo: f64, hi: f64) -> (f64, f64) {
        let core = self.core();
        let (left, right) = core
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, r), p| {
                (l.min(p.x), r.max(p.x))
            });
        let x = self
            .center()
            .x
            .clamp(lo.max(left), hi.min(right).max(lo.max(left)));
        let x = x.clamp(left, right);
        let n = core.len();
        let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
        for i in 0..n {
            let (a, b) = (core[i], core[(i + 1) % n]);
            let y = if a.x == b.x {
                if a.x != x {
                    continue;
                }
                low = low.min(a.y.min(b.y));
                high = high.max(a.y.max(b.y));
                continue;
            } else {
                let t = (x - a.x) / (b.x - a.x);
                if !(0.0..=1.0).contains(&t) {
                    continue;
                }
                a.y + t * (b.y - a.y)
            };
            low = low.min(y);
            high = high.max(y);
        }
        if n == 1 || low > high {
            return (x, self.center().y);
        }
        (x, 0.5 * (low + high))
    }

    /// The outline's x-extent.
    fn x_range(&self) -> (f64, f64) {
        let (lo, hi) = self
            .core()
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.x), hi.max(p.x))
            });
        (lo - self.radius, hi + self.radius)
    }

    /// The size the bracket search steps by (a sixteenth of it first).
    fn size(&self) -> f64 {
        let (lo, hi) = self.x_range();
        0.5 * (hi - lo)
    }

    /// The point of the outline's chain on `side` at abscissa `x` (the upper chain for an
    /// obstacle below the curve), and its outward normal; `None` outside the x-extent.
    fn chain(&self, x: f64, side: ObstacleSide) -> Option<(Point2<f64>, Vector2<f64>)> {
        let s = side.sign();
        let r = self.radius;
        let flip = |p: Point2<f64>| Point2::new(p.x, s * p.y);
        let mut best: Option<(Point2<f64>, Vector2<f64>)> = None;
        let mut offer = |p: Point2<f64>, n: Vector2<f64>| {
            if best.is_none_or(|(b, _)| p.y > b.y) {
                best = Some((p, n));
            }
        };
        // In the flipped frame the obstacle's chain is always its upper one.
        let core = self.core();
        for &v in core {
            let v = flip(v);
            // At the outline's very ends rounding can put `x` a hair outside the arc.
            let dx = x - v.x;
            if dx.abs() <= r * (1.0 + 4.0 * f64::EPSILON) {
                let dx = dx.clamp(-r, r);
                let h = (r * r - dx * dx).max(0.0).sqrt();
                offer(Point2::new(x, v.y + h), Vector2::new(dx / r, h / r));
            }
        }
        let n = core.len();
        for i in (0..n).filter(|_| n > 1) {
            let (a, b) = (flip(core[i]), flip(core[(i + 1) % n]));
            let ab = b - a;
            if ab.x == 0.0 {
                continue;
            }
            // The edge's normal pointing up, and the edge moved out along it.
            let normal = Vector2::new(-ab.y, ab.x).normalize() * ab.x.signum();
            let (a, b) = (a + normal * r, b + normal * r);
            let t = (x - a.x) / (b.x - a.x);
            if (0.0..=1.0).contains(&t) {
                offer(a + (b - a) * t, normal);
            }
        }
        best.map(|(p, n)| (flip(p), Vector2::new(n.x, s * n.y)))
    }
}

/// An object resting on a peg: its shape and the contact.
#[derive(Debug, Clone, PartialEq)]
pub struct PegShape {
    /// The beam through the contact point.
    pub shape: SupportedShape,
    /// The contact point (on the peg's outline), its reaction and whether it pushes.
    pub contact: SupportContact,
}

/// The shape of an object of `family` and `length` (extensible or not) with free-end
/// conditions `delta`, `phi`, resting on `peg` that lies on `side` of it. `span` is where
/// the free end is expected (the free shape's span): contact points are searched within
/// `[MIN_END_GAP, 1 - MIN_END_GAP] * span`, starting at the abscissa `guess` (where the
/// free curve comes closest to the peg is a good one) and stepping away from it until `g`
/// changes sign.
///
/// # Errors
/// Non-finite inputs, a peg with no part within that range, no tangent point in it (`g`
/// without a sign change, or a sign change without a root), or any error of the support
/// system there.
///
/// # Example
/// ```
/// use beamplan_contacts::{Family, ObstacleSide, Peg, rest_on_peg};
/// use nalgebra::Point2;
/// // A straight object pressed up by a peg just below it at mid-span.
/// let peg = Peg::round(Point2::new(0.5, -0.09), 0.1);
/// let rest = rest_on_peg(Family::Spline, 1.0, true, &peg, ObstacleSide::Below, 0.0, 0.0, (1.0, 0.5))
///     .unwrap();
/// assert!(rest.contact.reaction > 0.0 && rest.contact.pushes);
/// assert!((rest.contact.position.x - 0.5).abs() < 1e-9);
/// ```
#[allow(clippy::too_many_arguments)] // the object, the peg and the end conditions
pub fn rest_on_peg(
    family: Family,
    length: f64,
    extensible: bool,
    peg: &Peg,
    side: ObstacleSide,
    delta: f64,
    phi: f64,
    (span, guess): (f64, f64),
) -> Result<PegShape, ContactError> {
    for p in peg.core() {
        finite("peg x", p.x)?;
        finite("peg y", p.y)?;
    }
    positive_in_scale("peg radius", peg.radius)?;
    positive_in_scale("span", span)?;
    finite("contact guess", guess)?;
    let (left, right) = peg.x_range();
    let lo = left.max(MIN_END_GAP * span);
    let hi = right.min((1.0 - MIN_END_GAP) * span);
    if lo >= hi {
        return Err(ContactError::PegOutOfReach {
            x: peg.center().x,
            radius: peg.size(),
            span,
        });
    }
    let solve = |x: f64| {
        let (p, normal) = peg
            .chain(x, side)
            .ok_or(ContactError::NoTangentPoint { lo, hi })?;
        let shape = SupportedBeam::new(family, length, extensible, &[p])?.shape(delta, phi)?;
        Ok::<_, ContactError>((p, normal, shape))
    };
    let g = |x: f64| -> Result<f64, ContactError> {
        let (p, n, shape) = solve(x)?;
        Ok(n.x + shape.derivatives(p.x)[1] * n.y)
    };
    let ends = bracket(&g, guess.clamp(lo, hi), (lo, hi), peg.size())?;
    let (x, residual, _) = brent(g, ends.0, ends.1, (1e-14 * peg.size(), 1e-15), 200)?;
    // A sign change without a zero (the support system jumping between solutions) is not
    // a tangent point.
    if residual.abs() > MAX_TANGENCY_RESIDUAL {
        return Err(ContactError::NoTangentPoint { lo, hi });
    }
    let (_, _, shape) = solve(x)?;
    let report = shape.contacts(&[side])?;
    Ok(PegShape {
        contact: report.contacts[0],
        shape,
    })
}

/// `(x, g(x))`.
type Sample = (f64, f64);

/// A bracket of a sign change of `g` in `[lo, hi]`: from `start`, steps of `size / 16`
/// (doubling) toward the side where `g` has the other sign (`g` runs from `-1` at the
/// outline's left to `+1` at its right). Where `g` cannot be evaluated (the support system
/// has no solution there: near an end, an inextensible span that would leave the support
/// beyond the free end) the search stops short of that point, halving its step (down to
/// `1e-6 size`, in at most [`MAX_BRACKET_EVALUATIONS`] evaluations after the first).
fn bracket(
    g: &impl Fn(f64) -> Result<f64, ContactError>,
    start: f64,
    (lo, hi): (f64, f64),
    size: f64,
) -> Result<(Sample, Sample), ContactError> {
    let first = (start, g(start)?);
    if first.1 == 0.0 {
        return Ok((first, first));
    }
    let direction = if first.1 < 0.0 { 1.0 } else { -1.0 };
    let mut limit = if direction > 0.0 { hi } else { lo };
    let mut step = size / 16.0;
    let mut last = first;
    let mut evaluations = 0;
    loop {
        let x = if direction > 0.0 {
            (last.0 + step).min(limit)
        } else {
            (last.0 - step).max(limit)
        };
        evaluations += 1;
        if x == last.0 || step < 1e-6 * size || evaluations > MAX_BRACKET_EVALUATIONS {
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
        let peg = Peg::round(Point2::new(1.5, 0.0), 0.1);
        let err = rest_on_peg(
            Family::Spline,
            1.0,
            true,
            &peg,
            ObstacleSide::Below,
            0.0,
            0.0,
            (1.0, 1.5),
        );
        assert!(matches!(err, Err(ContactError::PegOutOfReach { .. })));
    }

    #[test]
    fn a_blocks_chain_runs_over_its_rounded_corners_and_faces() {
        // The unit square dilated by 0.1: the top face at y = 1.1, corners round.
        let corners =
            [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(x, y)| Point2::new(x, y));
        let peg = Peg::rounded_polygon(&corners, 0.1).unwrap();
        let (p, n) = peg.chain(0.5, ObstacleSide::Below).unwrap();
        assert!((p.y - 1.1).abs() < 1e-15 && (n - Vector2::new(0.0, 1.0)).norm() < 1e-15);
        let (p, n) = peg.chain(1.05, ObstacleSide::Below).unwrap();
        assert!(((p - Point2::new(1.0, 1.0)).norm() - 0.1).abs() < 1e-15);
        assert!((n - (p - Point2::new(1.0, 1.0)) / 0.1).norm() < 1e-12);
        let (p, n) = peg.chain(0.5, ObstacleSide::Above).unwrap();
        assert!((p.y + 0.1).abs() < 1e-15 && (n - Vector2::new(0.0, -1.0)).norm() < 1e-15);
        assert!(peg.chain(1.2, ObstacleSide::Below).is_none());
        assert_eq!(peg.distance(Point2::new(0.5, 0.5)), 0.0);
        assert!((peg.distance(Point2::new(0.5, 1.3)) - 0.3).abs() < 1e-15);
        // Clockwise corners are refused, as is a sharp (undilated) block.
        let mut clockwise = corners;
        clockwise.reverse();
        assert!(Peg::rounded_polygon(&clockwise, 0.1).is_err());
        assert!(Peg::rounded_polygon(&corners, 0.0).is_err());
    }
}
