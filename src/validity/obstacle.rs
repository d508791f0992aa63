//! Obstacles, and the check that a polygon is simple.

use super::simplicity::intersecting_edges;
use crate::geometry::{Point, signed_area};

/// An obstacle's shape.
#[derive(Debug, Clone, PartialEq)]
pub enum ObstacleKind {
    /// A disc.
    Circle {
        /// Its centre.
        center: Point,
        /// Its radius.
        radius: f64,
    },
    /// A rectangle rotated by `angle` (radians, counter-clockwise) about its center.
    Rectangle {
        /// Its centre.
        center: Point,
        /// Half its width and height before the rotation.
        half_extents: [f64; 2],
        /// The rotation.
        angle: f64,
    },
    /// A simple polygon, convex or not, in either orientation.
    Polygon {
        /// Its vertices in order (the last joined to the first).
        vertices: Vec<Point>,
    },
}

/// What `beamplan check` says of the obstacle.
impl std::fmt::Display for ObstacleKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ObstacleKind::Circle { center, radius } => {
                write!(f, "circle at ({}, {}), radius {radius}", center.x, center.y)
            }
            ObstacleKind::Rectangle {
                center,
                half_extents,
                angle,
            } => write!(
                f,
                "rectangle at ({}, {}), half extents {} x {}, angle {angle}",
                center.x, center.y, half_extents[0], half_extents[1]
            ),
            ObstacleKind::Polygon { vertices } => {
                write!(f, "polygon of {} vertices", vertices.len())
            }
        }
    }
}

/// Why a polygon is not a usable obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum PolygonFault {
    /// Fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, not {0}")]
    TooFewVertices(usize),
    /// Two edges that are not neighbours meet, or neighbours fold back along each other.
    #[error(
        "the polygon intersects itself: edge {0} (from vertex {0}) meets edge {1}; give the vertices in order around a simple polygon"
    )]
    SelfIntersecting(usize, usize),
    /// No area, or a vertex repeated.
    #[error("the polygon has no area (its vertices are collinear or repeated)")]
    Degenerate,
}

/// One obstacle of a problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// Its position in the scene file's `[[obstacles]]` list.
    pub index: usize,
    /// Its shape.
    pub kind: ObstacleKind,
    /// The object may rest on it (a circle: a round peg; a rectangle: a block): a
    /// frictionless roller support that only pushes. Collision checks leave it to the shape
    /// model ([`crate::model::ContactModel`]).
    pub contact: bool,
}

impl Obstacle {
    /// The boundary as a closed polygon (first vertex not repeated), counter-clockwise;
    /// a circle as a regular `circle_vertices`-gon inscribed in it.
    pub fn outline(&self, circle_vertices: usize) -> Vec<Point> {
        match &self.kind {
            &ObstacleKind::Circle { center, radius } => (0..circle_vertices)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / circle_vertices as f64;
                    Point::new(center.x + radius * a.cos(), center.y + radius * a.sin())
                })
                .collect(),
            &ObstacleKind::Rectangle {
                center,
                half_extents: [hx, hy],
                angle,
            } => {
                let (sin, cos) = angle.sin_cos();
                [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
                    .map(|(x, y)| {
                        Point::new(center.x + cos * x - sin * y, center.y + sin * x + cos * y)
                    })
                    .to_vec()
            }
            ObstacleKind::Polygon { vertices } => {
                let mut ccw = vertices.clone();
                if signed_area(&ccw) < 0.0 {
                    ccw.reverse();
                }
                ccw
            }
        }
    }
}

/// A usable polygon has at least 3 vertices, an area, and no edge meeting another except
/// its neighbours at their shared vertex (nor folding back along them). `O(n log n)` for
/// `n` vertices of any shape (a sweep line).
///
/// # Errors
/// [`PolygonFault::TooFewVertices`], [`PolygonFault::Degenerate`] (no area, or a repeated
/// consecutive vertex), or [`PolygonFault::SelfIntersecting`] with a pair of edges that
/// meet.
pub fn check_simple_polygon(v: &[Point]) -> Result<(), PolygonFault> {
    let n = v.len();
    if n < 3 {
        return Err(PolygonFault::TooFewVertices(n));
    }
    let scale = v
        .iter()
        .map(|p| p.coords.amax())
        .fold(0.0, f64::max)
        .max(1e-300);
    if signed_area(v).abs() <= 1e-12 * scale * scale || (0..n).any(|i| v[i] == v[(i + 1) % n]) {
        return Err(PolygonFault::Degenerate);
    }
    match intersecting_edges(v) {
        Some((i, j)) => Err(PolygonFault::SelfIntersecting(i, j)),
        None => Ok(()),
    }
}
