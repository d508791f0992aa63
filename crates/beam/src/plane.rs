//! Points of the plane and the placement of a local frame in the world.

/// A point of the plane, in whichever frame the caller works in.
pub type Point = nalgebra::Point2<f64>;

/// `local` placed in the world by the frame at `(x, y)` turned by the angle whose sine
/// and cosine are given: `(x + cos lx - sin ly, y + sin lx + cos ly)`.
///
/// # Example
/// ```
/// use beam::{Point, place};
/// let p = place(&Point::new(1.0, 0.0), 2.0, 3.0, (1.0, 0.0)); // a quarter turn
/// assert_eq!((p.x, p.y), (2.0, 4.0));
/// ```
#[inline]
pub fn place(local: &Point, x: f64, y: f64, (sin, cos): (f64, f64)) -> Point {
    Point::new(
        x + cos * local.x - sin * local.y,
        y + sin * local.x + cos * local.y,
    )
}
