//! Plane geometry shared by every layer: points, frames, angles, and the segment distances
//! both the shape models (self-contact, pegs) and collision checks use.

use std::f64::consts::{PI, TAU};

/// A point of the plane, in whichever frame the caller works in; [`place`] puts a local
/// point in the world.
pub use beam::{Point, place};

/// `angle` wrapped into `[-pi, pi)`.
#[inline]
pub fn wrap_angle(angle: f64) -> f64 {
    let shifted = angle + PI;
    // `rem_euclid` returns a value already in `[0, 2 pi)` unchanged: the same result
    // without its `fmod` call, which interpolation makes twice per state.
    if (0.0..TAU).contains(&shifted) {
        shifted - PI
    } else {
        shifted.rem_euclid(TAU) - PI
    }
}

/// The inverse of [`place`]: the local coordinates of `world` in the frame at `(x, y)`
/// turned by the angle whose `(sin, cos)` is given.
#[inline]
pub fn unplace(world: &Point, x: f64, y: f64, (sin, cos): (f64, f64)) -> Point {
    let (dx, dy) = (world.x - x, world.y - y);
    Point::new(cos * dx + sin * dy, cos * dy - sin * dx)
}

/// The z component of the cross product of two plane vectors.
#[inline]
pub fn cross(a: nalgebra::Vector2<f64>, b: nalgebra::Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The signed area of the polygon `v` (positive when counter-clockwise).
pub fn signed_area(v: &[Point]) -> f64 {
    let n = v.len();
    0.5 * (0..n)
        .map(|i| cross(v[i].coords, v[(i + 1) % n].coords))
        .sum::<f64>()
}

/// Squared distance from `p` to the segment `ab`.
#[inline]
pub fn point_segment_distance_sq(p: &Point, a: &Point, b: &Point) -> f64 {
    let ab = b - a;
    let length_sq = ab.norm_squared();
    let t = if length_sq > 0.0 {
        ((p - a).dot(&ab) / length_sq).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm_squared()
}

/// Whether the closed segments `ab` and `cd` share a point.
#[inline]
pub fn segments_touch(a: &Point, b: &Point, c: &Point, d: &Point) -> bool {
    let (d1, d2) = (cross(b - a, c - a), cross(b - a, d - a));
    let (d3, d4) = (cross(d - c, a - c), cross(d - c, b - c));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    // Touching or collinear cases: an endpoint on the other segment.
    (d1 == 0.0 && on_segment(a, b, c))
        || (d2 == 0.0 && on_segment(a, b, d))
        || (d3 == 0.0 && on_segment(c, d, a))
        || (d4 == 0.0 && on_segment(c, d, b))
}

/// `p`, collinear with `ab`, lies within its bounding box.
fn on_segment(a: &Point, b: &Point, p: &Point) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// Squared distance between the segments `ab` and `cd` (0 when they touch).
#[inline]
pub fn segment_segment_distance_sq(a: &Point, b: &Point, c: &Point, d: &Point) -> f64 {
    if segments_touch(a, b, c, d) {
        return 0.0;
    }
    point_segment_distance_sq(a, c, d)
        .min(point_segment_distance_sq(b, c, d))
        .min(point_segment_distance_sq(c, a, b))
        .min(point_segment_distance_sq(d, a, b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The fast path gives `rem_euclid`'s result bit for bit, at the range's ends, around
    /// them and far from them.
    #[test]
    fn wrap_angle_is_the_euclidean_remainder_bit_for_bit() {
        let reference = |angle: f64| (angle + PI).rem_euclid(TAU) - PI;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let edges = [
            0.0,
            -0.0,
            PI,
            -PI,
            TAU,
            -TAU,
            3.0 * PI,
            -3.0 * PI,
            1e-300,
            1e9,
        ];
        let near = edges.iter().flat_map(|&e| [e, e.next_up(), e.next_down()]);
        let random = (0..100_000).map(|_| rng.random_range(-20.0..20.0));
        for angle in near.chain(random) {
            assert_eq!(
                wrap_angle(angle).to_bits(),
                reference(angle).to_bits(),
                "{angle:e}"
            );
        }
        assert!(wrap_angle(f64::NAN).is_nan());
    }
}
