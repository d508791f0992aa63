//! Obstacles: parry2d shapes for bounding volumes and reference queries, plus the
//! closed-form segment distances the validity check runs on its hot path.

use nalgebra::{Isometry2, Vector2};
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::shape::{Ball, ConvexPolygon, Cuboid, Polyline, SharedShape};
use parry2d_f64::utils::point_in_poly2d;

use super::error::Problem;
use crate::beam::Point;

/// An obstacle as the scene file describes it.
#[derive(Debug, Clone, PartialEq)]
pub enum ObstacleKind {
    Circle {
        center: Point,
        radius: f64,
    },
    /// Rotated by `angle` (radians, counter-clockwise) about its center.
    Rectangle {
        center: Point,
        half_extents: [f64; 2],
        angle: f64,
    },
    /// A simple polygon, convex or not, in either orientation.
    Polygon {
        vertices: Vec<Point>,
    },
}

/// How the narrow phase sees an obstacle.
#[derive(Debug, Clone)]
enum Region {
    Circle {
        center: Point,
        radius: f64,
    },
    /// Counter-clockwise vertices of a convex polygon (rectangles too).
    Convex(Vec<Point>),
    /// Vertices of a simple, non-convex polygon.
    Simple(Vec<Point>),
}

/// One obstacle of a scene.
#[derive(Debug, Clone)]
pub struct Obstacle {
    /// Its position in the scene file's `[[obstacles]]` list.
    pub index: usize,
    pub kind: ObstacleKind,
    region: Region,
    aabb: Aabb,
    shape: SharedShape,
    pose: Isometry2<f64>,
}

impl Obstacle {
    /// `kind` must be valid (positive sizes, a simple polygon: see
    /// [`check_simple_polygon`]); the scene loader guarantees it.
    pub fn new(index: usize, kind: ObstacleKind) -> Obstacle {
        let (region, shape, pose) = match &kind {
            &ObstacleKind::Circle { center, radius } => (
                Region::Circle { center, radius },
                SharedShape::new(Ball::new(radius)),
                Isometry2::translation(center.x, center.y),
            ),
            &ObstacleKind::Rectangle {
                center,
                half_extents: [hx, hy],
                angle,
            } => {
                let pose = Isometry2::new(center.coords, angle);
                let corners = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
                    .map(|(x, y)| pose * Point::new(x, y))
                    .to_vec();
                (
                    Region::Convex(corners),
                    SharedShape::new(Cuboid::new(Vector2::new(hx, hy))),
                    pose,
                )
            }
            ObstacleKind::Polygon { vertices } => {
                let mut ccw = vertices.clone();
                if signed_area(&ccw) < 0.0 {
                    ccw.reverse();
                }
                let pose = Isometry2::identity();
                if is_convex(&ccw) {
                    let shape = ConvexPolygon::from_convex_polyline(ccw.clone())
                        .map(SharedShape::new)
                        .unwrap_or_else(|| closed_polyline(&ccw));
                    (Region::Convex(ccw), shape, pose)
                } else {
                    let shape = closed_polyline(&ccw);
                    (Region::Simple(ccw), shape, pose)
                }
            }
        };
        let aabb = shape.compute_aabb(&pose);
        Obstacle {
            index,
            kind,
            region,
            aabb,
            shape,
            pose,
        }
    }

    /// The boundary as a closed polygon (first vertex not repeated), counter-clockwise;
    /// a circle as a regular `circle_vertices`-gon inscribed in it.
    pub fn outline(&self, circle_vertices: usize) -> Vec<Point> {
        match &self.region {
            Region::Circle { center, radius } => (0..circle_vertices)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / circle_vertices as f64;
                    Point::new(center.x + radius * a.cos(), center.y + radius * a.sin())
                })
                .collect(),
            Region::Convex(v) | Region::Simple(v) => v.clone(),
        }
    }

    pub fn aabb(&self) -> &Aabb {
        &self.aabb
    }

    /// The parry2d shape and its pose (a non-convex polygon is its closed boundary
    /// polyline: parry's distance to it is the distance to the boundary).
    pub fn parry_shape(&self) -> (&SharedShape, &Isometry2<f64>) {
        (&self.shape, &self.pose)
    }

    /// Distance from the segment `ab` to the obstacle; 0 where they touch or the segment
    /// lies inside.
    #[inline]
    pub fn distance_to_segment(&self, a: &Point, b: &Point) -> f64 {
        self.region.distance_to_segment(a, b)
    }

    /// The obstacle as convex pieces whose union it is: itself when convex (or a circle),
    /// else the triangles of an ear-clipping triangulation. A checker that bounds each
    /// piece separately looks at the few edges near a curve instead of all of them, and
    /// the distance to the obstacle is the least distance to a piece.
    pub fn pieces(&self) -> Vec<Piece> {
        let piece = |region: Region| Piece {
            index: self.index,
            aabb: region.aabb(),
            region,
        };
        match &self.region {
            Region::Simple(v) => match triangulate(v) {
                Some(triangles) => triangles
                    .into_iter()
                    .map(|t| piece(Region::Convex(t.to_vec())))
                    .collect(),
                // Rounding can hide every ear of a nearly degenerate polygon: keep it whole.
                None => vec![piece(self.region.clone())],
            },
            region => vec![piece(region.clone())],
        }
    }
}

/// A convex part of an obstacle (see [`Obstacle::pieces`]).
#[derive(Debug, Clone)]
pub struct Piece {
    /// The obstacle's index in the scene file's list.
    pub index: usize,
    region: Region,
    aabb: Aabb,
}

impl Piece {
    pub fn aabb(&self) -> &Aabb {
        &self.aabb
    }

    /// Distance from the segment `ab` to the piece; 0 where they touch or the segment lies
    /// inside.
    #[inline]
    pub fn distance_to_segment(&self, a: &Point, b: &Point) -> f64 {
        self.region.distance_to_segment(a, b)
    }
}

impl Region {
    #[inline]
    fn distance_to_segment(&self, a: &Point, b: &Point) -> f64 {
        match self {
            Region::Circle { center, radius } => {
                (point_segment_distance(center, a, b) - radius).max(0.0)
            }
            Region::Convex(v) => polygon_segment_distance(v, a, b, |p| convex_contains(v, p)),
            Region::Simple(v) => polygon_segment_distance(v, a, b, |p| point_in_poly2d(p, v)),
        }
    }

    fn aabb(&self) -> Aabb {
        match self {
            Region::Circle { center, radius } => Aabb::new(
                Point::new(center.x - radius, center.y - radius),
                Point::new(center.x + radius, center.y + radius),
            ),
            Region::Convex(v) | Region::Simple(v) => Aabb::from_points(v.iter().copied()),
        }
    }
}

/// Triangles of the counter-clockwise simple polygon `v` by ear clipping; `None` when
/// rounding leaves no ear to clip.
fn triangulate(v: &[Point]) -> Option<Vec<[Point; 3]>> {
    let mut left: Vec<Point> = v.to_vec();
    let mut triangles = Vec::with_capacity(v.len().saturating_sub(2));
    while left.len() > 3 {
        let n = left.len();
        let corner = |i: usize| (left[(i + n - 1) % n], left[i], left[(i + 1) % n]);
        // A vertex on a straight edge bounds nothing (a simple polygon has no spikes).
        if let Some(straight) = (0..n).find(|&i| {
            let (a, b, c) = corner(i);
            cross(b - a, c - b) == 0.0
        }) {
            left.remove(straight);
            continue;
        }
        let ear = (0..n).find(|&i| {
            let (a, b, c) = corner(i);
            cross(b - a, c - b) > 0.0
                && left
                    .iter()
                    .all(|p| *p == a || *p == b || *p == c || !convex_contains(&[a, b, c], p))
        })?;
        triangles.push([left[(ear + n - 1) % n], left[ear], left[(ear + 1) % n]]);
        left.remove(ear);
    }
    if signed_area(&left) > 0.0 {
        triangles.push([left[0], left[1], left[2]]);
    }
    Some(triangles)
}

fn closed_polyline(vertices: &[Point]) -> SharedShape {
    let n = vertices.len() as u32;
    let indices = (0..n).map(|i| [i, (i + 1) % n]).collect();
    SharedShape::new(Polyline::new(vertices.to_vec(), Some(indices)))
}

fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

fn signed_area(v: &[Point]) -> f64 {
    let n = v.len();
    0.5 * (0..n)
        .map(|i| cross(v[i].coords, v[(i + 1) % n].coords))
        .sum::<f64>()
}

/// Counter-clockwise `v` turns left (or goes straight) at every vertex.
fn is_convex(v: &[Point]) -> bool {
    let n = v.len();
    (0..n).all(|i| cross(v[(i + 1) % n] - v[i], v[(i + 2) % n] - v[(i + 1) % n]) >= 0.0)
}

fn convex_contains(v: &[Point], p: &Point) -> bool {
    let n = v.len();
    (0..n).all(|i| cross(v[(i + 1) % n] - v[i], p - v[i]) >= 0.0)
}

#[inline]
pub(crate) fn point_segment_distance(p: &Point, a: &Point, b: &Point) -> f64 {
    point_segment_distance_sq(p, a, b).sqrt()
}

#[inline]
fn point_segment_distance_sq(p: &Point, a: &Point, b: &Point) -> f64 {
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
fn segments_touch(a: &Point, b: &Point, c: &Point, d: &Point) -> bool {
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

/// 0 when the segment crosses the boundary or lies inside; else the least distance
/// between the segment and the boundary edges.
#[inline]
fn polygon_segment_distance(
    v: &[Point],
    a: &Point,
    b: &Point,
    contains: impl Fn(&Point) -> bool,
) -> f64 {
    let n = v.len();
    let mut best = f64::INFINITY; // squared
    for i in 0..n {
        let (p, q) = (&v[i], &v[(i + 1) % n]);
        if segments_touch(a, b, p, q) {
            return 0.0;
        }
        best = best
            .min(point_segment_distance_sq(a, p, q))
            .min(point_segment_distance_sq(b, p, q))
            .min(point_segment_distance_sq(p, a, b));
    }
    // No crossing: the segment is wholly inside or wholly outside.
    if contains(a) { 0.0 } else { best.sqrt() }
}

/// A usable polygon has at least 3 vertices, an area, and no edge meeting another except
/// its neighbours at their shared vertex.
///
/// # Errors
/// The first [`Problem`] found.
pub fn check_simple_polygon(v: &[Point]) -> Result<(), Problem> {
    let n = v.len();
    if n < 3 {
        return Err(Problem::TooFewVertices(n));
    }
    let scale = v
        .iter()
        .map(|p| p.coords.amax())
        .fold(0.0, f64::max)
        .max(1e-300);
    if signed_area(v).abs() <= 1e-12 * scale * scale || (0..n).any(|i| v[i] == v[(i + 1) % n]) {
        return Err(Problem::Degenerate);
    }
    for i in 0..n {
        for j in i + 1..n {
            let (a, b, c, d) = (&v[i], &v[(i + 1) % n], &v[j], &v[(j + 1) % n]);
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            let meets = if adjacent {
                // Neighbours share a vertex; they may not fold back along each other.
                let shared_first = j == i + 1;
                let (shared, other_a, other_b) = if shared_first { (b, a, d) } else { (a, b, c) };
                cross(other_a - shared, other_b - shared) == 0.0
                    && (other_a - shared).dot(&(other_b - shared)) > 0.0
            } else {
                segments_touch(a, b, c, d)
            };
            if meets {
                return Err(Problem::SelfIntersecting(i, j));
            }
        }
    }
    Ok(())
}
