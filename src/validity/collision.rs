//! Clearance of a placed polyline: the workspace bounds, then the obstacles through the
//! problem's [`ObstacleIndex`] (broad phase), then closed-form segment distances (narrow
//! phase), skipping every part of the curve too far from a candidate to matter.

use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};

use super::index::{Leaf, ObstacleIndex, box_gap_sq};
use super::{Invalidity, Problem};
use crate::geometry::Point;
use crate::space::Workspace;

/// Segments per bounding box of the curve.
const CHUNK: usize = 8;

/// Scratch space for clearance queries against one problem (reused between queries).
#[derive(Debug)]
pub struct Collider<'s> {
    workspace: Workspace,
    index: &'s ObstacleIndex,
    chunks: Vec<Aabb>,
    /// Leaves near the curve, by box distance.
    candidates: Vec<(f64, usize)>,
    /// Chunks near a leaf, by box distance.
    order: Vec<(f64, usize)>,
}

impl<'s> Collider<'s> {
    pub fn new(problem: &'s Problem) -> Collider<'s> {
        Collider {
            workspace: problem.workspace,
            index: &problem.index,
            chunks: Vec::new(),
            candidates: Vec::new(),
            order: Vec::new(),
        }
    }

    /// The clearance margin of the polyline `world`: its clearance to the bounds and the
    /// obstacles minus `required`, capped at `cutoff` (farther obstacles are not looked
    /// at). `Err` when it is not positive.
    pub fn margin(
        &mut self,
        world: &[Point],
        required: f64,
        cutoff: f64,
    ) -> Result<f64, Invalidity> {
        let curve = self.boxes(world);
        let margin = bounds_margin(&self.workspace, &curve, required)?.min(cutoff);
        if let Some(obstacle) = self.index.polygon_containing(&world[0]) {
            return Err(Invalidity::Collision {
                obstacle,
                clearance: 0.0,
                required,
            });
        }
        let query = curve.loosened(required + margin);
        if margin <= 0.0 {
            // A plain state check: any order will do, and the first collision ends it.
            return match self.first_collision(world, &query, required) {
                None => Ok(margin),
                Some(leaf) => Err(self.collision(world, leaf, required)),
            };
        }
        // A margin query: nearest boxes first, so that the margin shrinks early and the
        // farther leaves are skipped.
        let mut candidates = std::mem::take(&mut self.candidates);
        candidates.clear();
        candidates.extend(self.index.leaves_meeting(&query).map(|leaf| {
            (
                box_gap_sq(&curve.mins, &curve.maxs, &self.index.leaf(leaf).aabb),
                leaf,
            )
        }));
        candidates.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let result = self.margin_among(world, candidates.iter().copied(), required, margin);
        self.candidates = candidates;
        result
    }

    /// Boxes the polyline `world` in chunks of [`CHUNK`] segments; the box of all of it.
    fn boxes(&mut self, world: &[Point]) -> Aabb {
        self.chunks.clear();
        let last = world.len() - 1;
        // Whole chunks as fixed-length arrays, so that their loops unroll: the per-chunk
        // overhead of a loop of unknown length was most of this function's cost.
        let whole = last / CHUNK;
        let mut all = Aabb::new_invalid();
        for c in 0..whole {
            let points: &[Point; CHUNK + 1] = world[c * CHUNK..=(c + 1) * CHUNK]
                .try_into()
                .expect("CHUNK + 1 points");
            let chunk = chunk_box(points);
            all = all.merged(&chunk);
            self.chunks.push(chunk);
        }
        if whole * CHUNK < last {
            let chunk = chunk_box(&world[whole * CHUNK..]);
            all = all.merged(&chunk);
            self.chunks.push(chunk);
        }
        all
    }

    /// Whether the polyline `world` keeps clearance > `required` from the bounds and the
    /// obstacles: [`Collider::margin`] with no cutoff, without measuring the clearance of
    /// a collision (the searches only need to know that there is one).
    pub fn clear(&mut self, world: &[Point], required: f64) -> bool {
        let curve = self.boxes(world);
        bounds_margin(&self.workspace, &curve, required).is_ok()
            && self.index.polygon_containing(&world[0]).is_none()
            && self
                .first_collision(world, &curve.loosened(required), required)
                .is_none()
    }

    /// The first leaf found among those meeting `query` that a segment comes within
    /// `required` of.
    fn first_collision(&self, world: &[Point], query: &Aabb, required: f64) -> Option<usize> {
        self.index.leaves_meeting(query).find(|&leaf| {
            let leaf = self.index.leaf(leaf);
            self.segments_near(world, leaf, required)
                .any(|(a, b)| leaf.within(self.index, a, b, required))
        })
    }

    /// The collision with `leaf`, with the curve's clearance to it.
    fn collision(&self, world: &[Point], leaf: usize, required: f64) -> Invalidity {
        let leaf = self.index.leaf(leaf);
        let clearance = self
            .segments_near(world, leaf, required)
            .map(|(a, b)| leaf.distance_to_segment(self.index, a, b))
            .fold(f64::INFINITY, f64::min);
        Invalidity::Collision {
            obstacle: leaf.obstacle,
            clearance,
            required,
        }
    }

    /// The segments of `world` whose boxes come within `distance` of `leaf`'s box, in
    /// chunks whose boxes may come within `distance` of the leaf itself.
    fn segments_near<'w>(
        &'w self,
        world: &'w [Point],
        leaf: &'w Leaf,
        distance: f64,
    ) -> impl Iterator<Item = (&'w Point, &'w Point)> + 'w {
        let bounds = &leaf.aabb;
        let near = bounds.loosened(distance);
        let last = world.len() - 1;
        self.chunks
            .iter()
            .enumerate()
            .filter(move |(_, chunk)| {
                chunk.intersects(&near) && leaf.box_within(self.index, chunk, distance)
            })
            .flat_map(move |(c, _)| c * CHUNK..(c * CHUNK + CHUNK).min(last))
            .map(move |i| (&world[i], &world[i + 1]))
            .filter(move |(a, b)| box_gap_sq(&a.inf(b), &a.sup(b), bounds) <= distance * distance)
    }

    /// The margin left by the `leaves`, given as (a lower bound on their squared distance
    /// from the curve, leaf) in increasing order of the bound.
    fn margin_among(
        &mut self,
        world: &[Point],
        leaves: impl Iterator<Item = (f64, usize)>,
        required: f64,
        mut margin: f64,
    ) -> Result<f64, Invalidity> {
        let last = world.len() - 1;
        let mut order = std::mem::take(&mut self.order);
        let mut result = Ok(());
        for (gap_sq, leaf) in leaves {
            // This leaf and every later one are too far to matter.
            if gap_sq > (required + margin).powi(2) {
                break;
            }
            let leaf = self.index.leaf(leaf);
            let bounds = &leaf.aabb;
            // Nearest chunks first, so that the closest distance found shrinks early and
            // the rest of the curve is passed over on box distances alone.
            order.clear();
            let reach = required + margin;
            order.extend(self.chunks.iter().enumerate().filter_map(|(c, chunk)| {
                let gap = box_gap_sq(&chunk.mins, &chunk.maxs, bounds);
                (gap <= reach * reach && leaf.box_within(self.index, chunk, reach))
                    .then_some((gap, c))
            }));
            order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            let mut closest = f64::INFINITY;
            for &(gap, c) in &order {
                // Parts of the curve farther than what could lower the margin, or than the
                // closest so far, cannot change the outcome.
                let reach = closest.min(required + margin).powi(2);
                if gap > reach {
                    break;
                }
                let first = c * CHUNK;
                for i in first..(first + CHUNK).min(last) {
                    let (a, b) = (&world[i], &world[i + 1]);
                    if box_gap_sq(&a.inf(b), &a.sup(b), bounds)
                        > closest.min(required + margin).powi(2)
                    {
                        continue;
                    }
                    closest = closest.min(leaf.distance_to_segment(self.index, a, b));
                }
            }
            if closest <= required {
                result = Err(Invalidity::Collision {
                    obstacle: leaf.obstacle,
                    clearance: closest,
                    required,
                });
                break;
            }
            margin = margin.min(closest - required);
        }
        self.order = order;
        result.map(|()| margin)
    }
}

/// The box of `points` (not empty, all finite). On x86-64 both coordinates at once in
/// SSE2 (`minpd`/`maxpd` are the scalar loop's comparisons, so the box is the same bit for
/// bit): a tenth of a state check went to this loop.
#[inline(always)]
fn chunk_box(points: &[Point]) -> Aabb {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is part of every x86-64 processor (the target's baseline).
    return unsafe { chunk_box_sse2(points) };
    #[cfg(not(target_arch = "x86_64"))]
    chunk_box_scalar(points)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
#[inline]
fn chunk_box_sse2(points: &[Point]) -> Aabb {
    use std::arch::x86_64::{_mm_max_pd, _mm_min_pd, _mm_set_pd, _mm_storeu_pd};
    let lanes = |p: &Point| _mm_set_pd(p.y, p.x);
    let first = lanes(&points[0]);
    let (mut low, mut high) = (first, first);
    for p in &points[1..] {
        let v = lanes(p);
        // `minpd(a, b)` is `a < b ? a : b` per lane, as the scalar loop's comparisons.
        low = _mm_min_pd(v, low);
        high = _mm_max_pd(v, high);
    }
    let (mut mins, mut maxs) = ([0.0; 2], [0.0; 2]);
    // SAFETY: each store writes two f64 into a [f64; 2].
    unsafe {
        _mm_storeu_pd(mins.as_mut_ptr(), low);
        _mm_storeu_pd(maxs.as_mut_ptr(), high);
    }
    Aabb::new(Point::new(mins[0], mins[1]), Point::new(maxs[0], maxs[1]))
}

/// [`chunk_box`] one coordinate at a time (on x86-64, the reference its test holds the
/// SIMD loop to).
#[cfg(any(test, not(target_arch = "x86_64")))]
fn chunk_box_scalar(points: &[Point]) -> Aabb {
    let (mut low, mut high) = (points[0], points[0]);
    // Comparisons rather than `f64::min`, whose NaN rule costs several instructions each
    // (the points are finite).
    for p in &points[1..] {
        low.x = if p.x < low.x { p.x } else { low.x };
        low.y = if p.y < low.y { p.y } else { low.y };
        high.x = if p.x > high.x { p.x } else { high.x };
        high.y = if p.y > high.y { p.y } else { high.y };
    }
    Aabb::new(low, high)
}

/// The curve's clearance to the workspace bounds minus `required`, or the side it fails.
fn bounds_margin(w: &Workspace, curve: &Aabb, required: f64) -> Result<f64, Invalidity> {
    let sides = [
        ("left", curve.mins.x - w.min.x),
        ("bottom", curve.mins.y - w.min.y),
        ("right", w.max.x - curve.maxs.x),
        ("top", w.max.y - curve.maxs.y),
    ];
    let (side, clearance) = sides
        .into_iter()
        .fold(("", f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
    if clearance > required {
        Ok(clearance - required)
    } else {
        Err(Invalidity::OutOfBounds {
            side,
            clearance,
            required,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn chunk_box_matches_the_scalar_loop_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for n in 1..=9 {
            for _ in 0..2000 {
                let points: Vec<Point> = (0..n)
                    .map(|_| {
                        // Signed zeros and ties too, where min/max could tell operands apart.
                        let mut c = || match rng.random_range(0..4) {
                            0 => 0.0,
                            1 => -0.0,
                            _ => rng.random_range(-3.0..3.0),
                        };
                        Point::new(c(), c())
                    })
                    .collect();
                let (simd, scalar) = (chunk_box(&points), chunk_box_scalar(&points));
                for (u, v) in [
                    (simd.mins.x, scalar.mins.x),
                    (simd.mins.y, scalar.mins.y),
                    (simd.maxs.x, scalar.maxs.x),
                    (simd.maxs.y, scalar.maxs.y),
                ] {
                    assert_eq!(u.to_bits(), v.to_bits(), "{points:?}");
                }
            }
        }
    }
}
