//! The obstacles as the collision checker queries them: a bounding volume hierarchy
//! (parry2d's) over small leaves, each with a closed-form distance to a segment.
//!
//! Circles and convex polygons of a few vertices (rectangles among them) are one leaf
//! each. Other polygons (non-convex, or convex with many vertices) are their boundary
//! edges in runs of up to [`EDGES_PER_LEAF`] whose box stays tight (long edges at an
//! angle get a leaf each), so a curve near a large polygon looks at the few edges near
//! it; whether a curve clear of every edge is inside such a polygon is decided by
//! casting a ray from one of its points through the same hierarchy. Building is
//! `O(n log n)` in the vertex count.

use nalgebra::Vector2;
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};

use super::{Obstacle, ObstacleKind};
use crate::geometry::{
    Point, cross, point_segment_distance_sq, segment_segment_distance_sq, segments_touch,
};

/// Most boundary edges per leaf of a large polygon. A run of edges takes the next one
/// while its box, grown by the query scale, covers no more area than the run's and the
/// edge's grown boxes apart: a leaf that a segment meets without coming near any of its
/// edges is wasted work.
pub const EDGES_PER_LEAF: usize = 4;
/// Convex polygons with more vertices than this are checked edge by edge.
const CONVEX_LEAF_VERTICES: usize = 8;

#[derive(Debug, Clone)]
enum Shape {
    Circle {
        center: Point,
        radius: f64,
    },
    /// Counter-clockwise vertices, and each edge's outward unit normal `n` with the
    /// polygon's extent `c` along it (`n . p <= c` for every point `p` of the polygon).
    Convex {
        vertices: Vec<Point>,
        normals: Vec<(Vector2<f64>, f64)>,
    },
    /// Edges `first .. first + count` of polygon `polygon` (edge `i` runs from vertex `i`
    /// to vertex `i + 1`, cyclically).
    Edges {
        polygon: usize,
        first: usize,
        count: usize,
    },
}

/// One leaf of the hierarchy.
#[derive(Debug, Clone)]
pub struct Leaf {
    /// The obstacle's index in the scene file's list.
    pub obstacle: usize,
    /// The leaf's bounding box.
    pub aabb: Aabb,
    shape: Shape,
}

/// A polygon checked edge by edge.
#[derive(Debug, Clone)]
struct EdgePolygon {
    obstacle: usize,
    vertices: Vec<Point>,
    aabb: Aabb,
}

/// The scene's obstacles, indexed for collision queries.
#[derive(Debug, Clone)]
pub struct ObstacleIndex {
    leaves: Vec<Leaf>,
    bvh: Bvh,
    polygons: Vec<EdgePolygon>,
    /// The polygons' boxes, for containment queries.
    polygon_bvh: Bvh,
}

impl ObstacleIndex {
    /// The index of every obstacle but the contact pegs, for queries by segments of about
    /// `scale` (their length plus the clearance they need) from edges.
    pub fn new(obstacles: &[Obstacle], scale: f64) -> ObstacleIndex {
        let mut leaves = Vec::new();
        let mut polygons = Vec::new();
        // Contact pegs are the shape model's (an object resting on one touches it).
        for obstacle in obstacles.iter().filter(|o| !o.contact) {
            let index = obstacle.index;
            if let ObstacleKind::Circle { center, radius } = obstacle.kind {
                let r = nalgebra::Vector2::new(radius, radius);
                leaves.push(Leaf {
                    obstacle: index,
                    aabb: Aabb::new(center - r, center + r),
                    shape: Shape::Circle { center, radius },
                });
                continue;
            }
            let vertices = obstacle.outline(0);
            if vertices.len() <= CONVEX_LEAF_VERTICES && is_convex(&vertices) {
                let n = vertices.len();
                let normals = (0..n)
                    .map(|i| {
                        let (p, q) = (vertices[i], vertices[(i + 1) % n]);
                        let normal = Vector2::new(q.y - p.y, p.x - q.x).normalize();
                        (normal, normal.dot(&p.coords))
                    })
                    .collect();
                leaves.push(Leaf {
                    obstacle: index,
                    aabb: Aabb::from_points(vertices.iter().copied()),
                    shape: Shape::Convex { vertices, normals },
                });
                continue;
            }
            let n = vertices.len();
            let polygon = polygons.len();
            let edge_box = |i: usize| Aabb::from_points([vertices[i], vertices[(i + 1) % n]]);
            let grown = |b: &Aabb| (b.maxs.x - b.mins.x + scale) * (b.maxs.y - b.mins.y + scale);
            let mut first = 0;
            while first < n {
                let mut aabb = edge_box(first);
                let mut count = 1;
                while count < EDGES_PER_LEAF && first + count < n {
                    let edge = edge_box(first + count);
                    let merged = aabb.merged(&edge);
                    if grown(&merged) > grown(&aabb) + grown(&edge) {
                        break;
                    }
                    (aabb, count) = (merged, count + 1);
                }
                leaves.push(Leaf {
                    obstacle: index,
                    aabb,
                    shape: Shape::Edges {
                        polygon,
                        first,
                        count,
                    },
                });
                first += count;
            }
            polygons.push(EdgePolygon {
                obstacle: index,
                aabb: Aabb::from_points(vertices.iter().copied()),
                vertices,
            });
        }
        let boxes: Vec<Aabb> = leaves.iter().map(|l| l.aabb).collect();
        let polygon_boxes: Vec<Aabb> = polygons.iter().map(|p| p.aabb).collect();
        ObstacleIndex {
            bvh: Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes),
            polygon_bvh: Bvh::from_leaves(BvhBuildStrategy::Binned, &polygon_boxes),
            leaves,
            polygons,
        }
    }

    /// The leaf at `leaf`.
    pub fn leaf(&self, leaf: usize) -> &Leaf {
        &self.leaves[leaf]
    }

    /// The leaves whose boxes meet `query`.
    #[inline]
    pub fn leaves_meeting<'a>(&'a self, query: &'a Aabb) -> impl Iterator<Item = usize> + 'a {
        self.bvh.intersect_aabb(query).map(|leaf| leaf as usize)
    }

    /// The obstacle whose interior (away from its boundary edges) holds `p`, among the
    /// polygons checked edge by edge. A curve that keeps clear of every edge is wholly
    /// inside or wholly outside each such polygon, so one of its points decides.
    pub fn polygon_containing(&self, p: &Point) -> Option<usize> {
        let at = Aabb::new(*p, *p);
        self.polygon_bvh
            .intersect_aabb(&at)
            .map(|i| i as usize)
            .find(|&i| self.crossings_right_of(i, p) % 2 == 1)
            .map(|i| self.polygons[i].obstacle)
    }

    /// How many edges of polygon `polygon` a ray from `p` toward +x crosses (the even-odd
    /// rule: an edge counts when exactly one end lies above `p`).
    fn crossings_right_of(&self, polygon: usize, p: &Point) -> usize {
        let target = &self.polygons[polygon];
        let ray = Aabb::new(*p, Point::new(target.aabb.maxs.x.max(p.x), p.y));
        let v = &target.vertices;
        let n = v.len();
        let mut crossings = 0;
        for leaf in self.bvh.intersect_aabb(&ray) {
            let Shape::Edges {
                polygon: owner,
                first,
                count,
            } = self.leaves[leaf as usize].shape
            else {
                continue;
            };
            if owner != polygon {
                continue;
            }
            for i in first..first + count {
                let (a, b) = (&v[i], &v[(i + 1) % n]);
                if (a.y > p.y) != (b.y > p.y) {
                    let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
                    crossings += usize::from(x > p.x);
                }
            }
        }
        crossings
    }
}

/// Squared Euclidean distance between the box `[mins, maxs]` and `b` (0 when they overlap):
/// no point of one is nearer the other. Squared, as the hot loop only compares it.
#[inline]
pub fn box_gap_sq(mins: &Point, maxs: &Point, b: &Aabb) -> f64 {
    let dx = (mins.x - b.maxs.x).max(b.mins.x - maxs.x).max(0.0);
    let dy = (mins.y - b.maxs.y).max(b.mins.y - maxs.y).max(0.0);
    dx * dx + dy * dy
}

/// Counter-clockwise `v` turns left (or goes straight) at every vertex.
fn is_convex(v: &[Point]) -> bool {
    let n = v.len();
    (0..n).all(|i| cross(v[(i + 1) % n] - v[i], v[(i + 2) % n] - v[(i + 1) % n]) >= 0.0)
}

/// Whether `p` lies in the counter-clockwise convex polygon `v` (boundary included).
#[inline]
pub fn convex_contains(v: &[Point], p: &Point) -> bool {
    let n = v.len();
    (0..n).all(|i| cross(v[(i + 1) % n] - v[i], p - v[i]) >= 0.0)
}

impl Leaf {
    /// Distance from the segment `ab` to the leaf; 0 where they touch, or where the
    /// segment lies inside a circle or convex leaf. (An edge leaf is only its edges: the
    /// interior of its polygon is [`ObstacleIndex::polygon_containing`]'s.)
    #[inline]
    pub fn distance_to_segment(&self, index: &ObstacleIndex, a: &Point, b: &Point) -> f64 {
        match &self.shape {
            Shape::Circle { center, radius } => {
                (point_segment_distance_sq(center, a, b).sqrt() - radius).max(0.0)
            }
            Shape::Convex { vertices: v, .. } => {
                let n = v.len();
                let mut best = f64::INFINITY;
                for i in 0..n {
                    let (p, q) = (&v[i], &v[(i + 1) % n]);
                    if segments_touch(a, b, p, q) {
                        return 0.0;
                    }
                    // The edges' far ends are the next edges' near ends.
                    best = best
                        .min(point_segment_distance_sq(a, p, q))
                        .min(point_segment_distance_sq(b, p, q))
                        .min(point_segment_distance_sq(p, a, b));
                }
                if convex_contains(v, a) {
                    0.0
                } else {
                    best.sqrt()
                }
            }
            &Shape::Edges {
                polygon,
                first,
                count,
            } => {
                let v = &index.polygons[polygon].vertices;
                let n = v.len();
                (first..first + count)
                    .map(|i| segment_segment_distance_sq(a, b, &v[i], &v[(i + 1) % n]))
                    .fold(f64::INFINITY, f64::min)
                    .sqrt()
            }
        }
    }

    /// Whether some point of `aabb` may come within `d` of the leaf: `false` only when none
    /// does. Tighter than the leaf's box for a circle (its corners), a convex polygon (its
    /// edges' lines) and a lone edge (its line), so that whole chunks of a curve beside
    /// an obstacle are passed over before their segments are looked at.
    #[inline]
    pub fn box_within(&self, index: &ObstacleIndex, aabb: &Aabb, d: f64) -> bool {
        let (center, half) = (aabb.center(), aabb.half_extents());
        match &self.shape {
            Shape::Circle { center: c, radius } => {
                box_gap_sq(&aabb.mins, &aabb.maxs, &Aabb::new(*c, *c)) <= (radius + d).powi(2)
            }
            Shape::Convex { normals, .. } => normals
                .iter()
                .all(|(n, c)| n.dot(&center.coords) - n.abs().dot(&half) <= c + d),
            // A run of edges has a tight box by construction; a lone edge may be long and
            // at an angle: its line, scaled by its length, against the box's extent
            // across it (the leaf's box already met `aabb`).
            &Shape::Edges {
                polygon,
                first,
                count: 1,
            } => {
                let v = &index.polygons[polygon].vertices;
                let (p, q) = (&v[first], &v[(first + 1) % v.len()]);
                let e = q - p;
                let across = e.perp(&(center - p));
                let spread = e.y.abs() * half.x + e.x.abs() * half.y;
                let beyond = across.abs() - spread;
                beyond <= 0.0 || beyond * beyond <= d * d * e.norm_squared()
            }
            Shape::Edges { .. } => true,
        }
    }

    /// Whether the segment `ab` comes within `d` of the leaf (as
    /// [`Leaf::distance_to_segment`] `<= d`, and cheaper: most segments near a leaf's box
    /// are told apart by a separating axis, without distances).
    #[inline]
    pub fn within(&self, index: &ObstacleIndex, a: &Point, b: &Point, d: f64) -> bool {
        match &self.shape {
            Shape::Circle { center, radius } => {
                let r = radius + d;
                point_segment_distance_sq(center, a, b) <= r * r
            }
            Shape::Convex { vertices, normals } => {
                // Separating axes of the polygon grown by `d` with square corners (a
                // superset of the points within `d`): the edges' normals...
                for (n, c) in normals {
                    if n.dot(&a.coords) > c + d && n.dot(&b.coords) > c + d {
                        return false;
                    }
                }
                // ... and the segment's own.
                let ab = b - a;
                let length = ab.norm();
                if length > 0.0 {
                    let m = Vector2::new(-ab.y, ab.x) / length;
                    let s = m.dot(&a.coords);
                    let (low, high) = vertices
                        .iter()
                        .map(|v| m.dot(&v.coords) - s)
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                            (l.min(p), h.max(p))
                        });
                    if low > d || high < -d {
                        return false;
                    }
                }
                // Near a corner or touching: the distance decides.
                self.distance_to_segment(index, a, b) <= d
            }
            &Shape::Edges {
                polygon,
                first,
                count,
            } => {
                let v = &index.polygons[polygon].vertices;
                let n = v.len();
                let (low, high) = (a.inf(b), a.sup(b));
                (first..first + count).any(|i| {
                    let (p, q) = (&v[i], &v[(i + 1) % n]);
                    // The edge's box against the segment's, grown by `d`...
                    if !(p.x.min(q.x) <= high.x + d
                        && p.x.max(q.x) >= low.x - d
                        && p.y.min(q.y) <= high.y + d
                        && p.y.max(q.y) >= low.y - d)
                    {
                        return false;
                    }
                    // ... then the edge's line: a segment wholly on one side of it, farther
                    // than `d`, is farther than `d` from the edge (a long edge at an angle
                    // has a large box).
                    let e = q - p;
                    let (side_a, side_b) = (e.perp(&(a - p)), e.perp(&(b - p)));
                    let far = d * d * e.norm_squared();
                    if side_a * side_b > 0.0 && side_a * side_a > far && side_b * side_b > far {
                        return false;
                    }
                    segment_segment_distance_sq(a, b, p, q) <= d * d
                })
            }
        }
    }
}
