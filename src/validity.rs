//! State and motion validity: is a configuration's curve clear of every obstacle and of
//! the workspace bounds by more than the object's radius, and is a motion between two
//! configurations clear all along?
//!
//! A state is checked on the polyline through the curve's `samples` points, with the
//! clearance requirement raised by a bound on how far the true curve strays from that
//! polyline (`dx^2 / 8 max|v''|`, in closed form), so a valid state's *continuous* curve
//! has clearance > radius. Thin obstacles between samples are found because segments,
//! not points, are tested.

use std::collections::VecDeque;

use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};

use crate::beam::{Beam, Point, ShapeError, ShapeSampler};
use crate::scene::{Config, Obstacle, Piece, Scene, Workspace};
use crate::space::{ConfigSpace, wrap_angle};

/// Segments per bounding box of the curve's narrow phase.
const CHUNK: usize = 8;

/// Why a configuration is invalid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Invalidity {
    #[error("no beam shape: {0}")]
    Shape(#[from] ShapeError),
    #[error(
        "the object leaves the workspace on its {side} side (clearance {clearance:.6} needs > {required:.6})"
    )]
    OutOfBounds {
        side: &'static str,
        clearance: f64,
        required: f64,
    },
    #[error("the object hits obstacle {obstacle} (clearance {clearance:.6} needs > {required:.6})")]
    Collision {
        /// Index in the scene's `[[obstacles]]` list.
        obstacle: usize,
        clearance: f64,
        required: f64,
    },
}

/// How motions are checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MotionCheck {
    /// States at most `resolution` apart (in curve displacement), as OMPL's discrete
    /// validator: a feature thinner than `resolution` can slip between checked shapes.
    Discrete,
    /// Conservative advancement: every state's clearance margin, divided by the motion's
    /// displacement bound, says how far along the motion is certainly clear, so the whole
    /// continuous motion of the whole continuous curve keeps clearance > radius.
    #[default]
    Certified,
}

/// The outcome of a motion check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionOutcome {
    pub valid: bool,
    /// The largest checked `t` up to which the motion is known valid (1 when valid).
    pub last_valid: f64,
}

/// Counts of the work done, for statistics.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CheckCounts {
    pub states: u64,
    pub motions: u64,
}

/// Checks states and motions of one scene. Owns its scratch buffers, so checking
/// allocates nothing.
pub struct ValidityChecker<'s> {
    scene: &'s Scene,
    space: ConfigSpace,
    beam: Beam,
    sampler: ShapeSampler,
    /// The obstacles' convex pieces, and the bounding volume hierarchy over them.
    pieces: Vec<Piece>,
    bvh: Bvh,
    mode: MotionCheck,
    resolution: f64,
    local: Vec<Point>,
    world: Vec<Point>,
    chunks: Vec<Aabb>,
    /// Pieces near the curve being checked, by box distance (reused between checks).
    candidates: Vec<(f64, usize)>,
    queue: VecDeque<(usize, usize)>,
    /// Work done so far.
    pub counts: CheckCounts,
}

impl<'s> ValidityChecker<'s> {
    /// # Errors
    /// When the scene's object cannot form shapes (a loaded scene always can).
    pub fn new(scene: &'s Scene) -> Result<ValidityChecker<'s>, ShapeError> {
        let object = &scene.object;
        let pieces: Vec<Piece> = scene.obstacles.iter().flat_map(Obstacle::pieces).collect();
        let aabbs: Vec<Aabb> = pieces.iter().map(|p| *p.aabb()).collect();
        Ok(ValidityChecker {
            scene,
            space: ConfigSpace::new(scene),
            beam: object.beam()?,
            sampler: ShapeSampler::new(object.model, object.samples)?,
            bvh: Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs),
            pieces,
            mode: MotionCheck::default(),
            resolution: scene.planner.resolution,
            local: Vec::with_capacity(object.samples),
            world: Vec::with_capacity(object.samples),
            chunks: Vec::new(),
            candidates: Vec::new(),
            queue: VecDeque::new(),
            counts: CheckCounts::default(),
        })
    }

    pub fn with_mode(mut self, mode: MotionCheck) -> Self {
        self.mode = mode;
        self
    }

    /// `Ok(())` when the state's curve keeps clearance > radius; else why not.
    pub fn check_state(&mut self, q: &Config) -> Result<(), Invalidity> {
        self.margin(q, 0.0).map(|_| ())
    }

    /// The state's clearance margin: clearance of the continuous curve minus the radius,
    /// capped at `cutoff` (farther obstacles are not looked at). `Err` when it is not
    /// positive.
    pub fn margin(&mut self, q: &Config, cutoff: f64) -> Result<f64, Invalidity> {
        self.counts.states += 1;
        let shape = self.beam.shape(q.delta, q.phi)?;
        self.sampler.sample_into(&shape, &mut self.local);
        let (sin, cos) = q.theta.sin_cos();
        self.world.clear();
        self.world.extend(
            self.local
                .iter()
                .map(|p| Point::new(q.x + cos * p.x - sin * p.y, q.y + sin * p.x + cos * p.y)),
        );
        let dx = shape.span() / (self.world.len() - 1) as f64;
        let required = self.scene.object.radius + dx * dx / 8.0 * shape.max_second_derivative();
        self.chunks.clear();
        let last = self.world.len() - 1;
        for first in (0..last).step_by(CHUNK) {
            let end = (first + CHUNK).min(last);
            self.chunks
                .push(Aabb::from_points(self.world[first..=end].iter().copied()));
        }
        let curve = self.chunks[1..]
            .iter()
            .fold(self.chunks[0], |all, chunk| all.merged(chunk));
        let margin = bounds_margin(&self.scene.workspace, &curve, required)?.min(cutoff);
        let query = curve.loosened(required + margin);
        if margin <= 0.0 {
            // A plain state check: any order will do, and the first collision ends it.
            let leaves = self
                .bvh
                .intersect_aabb(&query)
                .map(|leaf| (0.0, leaf as usize));
            return self.margin_among(leaves, required, margin);
        }
        // A margin query: nearest boxes first, so that the margin shrinks early and the
        // farther pieces are skipped.
        let mut candidates = std::mem::take(&mut self.candidates);
        candidates.clear();
        candidates.extend(self.bvh.intersect_aabb(&query).map(|leaf| {
            let leaf = leaf as usize;
            (
                box_gap_sq(&curve.mins, &curve.maxs, self.pieces[leaf].aabb()),
                leaf,
            )
        }));
        candidates.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let result = self.margin_among(candidates.iter().copied(), required, margin);
        self.candidates = candidates;
        result
    }

    /// The margin left by the `pieces`, given as (a lower bound on their squared distance
    /// from the curve, piece) in increasing order of the bound.
    fn margin_among(
        &self,
        pieces: impl Iterator<Item = (f64, usize)>,
        required: f64,
        mut margin: f64,
    ) -> Result<f64, Invalidity> {
        let last = self.world.len() - 1;
        for (gap_sq, piece) in pieces {
            // This piece and every later one are too far to matter.
            if gap_sq > (required + margin).powi(2) {
                break;
            }
            let obstacle = &self.pieces[piece];
            let bounds = obstacle.aabb();
            let near = bounds.loosened(required + margin);
            let mut closest = f64::INFINITY;
            for (c, chunk) in self.chunks.iter().enumerate() {
                // Parts of the curve farther than what could lower the margin, or than the
                // closest so far, cannot change the outcome.
                if !chunk.intersects(&near) {
                    continue;
                }
                let first = c * CHUNK;
                for i in first..(first + CHUNK).min(last) {
                    let (a, b) = (&self.world[i], &self.world[i + 1]);
                    // A segment whose box is farther than what matters: skip its exact
                    // distance.
                    if box_gap_sq(&a.inf(b), &a.sup(b), bounds)
                        > closest.min(required + margin).powi(2)
                    {
                        continue;
                    }
                    closest = closest.min(obstacle.distance_to_segment(a, b));
                }
            }
            if closest <= required {
                return Err(Invalidity::Collision {
                    obstacle: obstacle.index,
                    clearance: closest,
                    required,
                });
            }
            margin = margin.min(closest - required);
        }
        Ok(margin)
    }

    /// Checks the motion from `a` (assumed valid, as planners only extend from valid
    /// states) to `b` in the checker's [`MotionCheck`] mode.
    pub fn check_motion(&mut self, a: &Config, b: &Config) -> MotionOutcome {
        self.counts.motions += 1;
        match self.mode {
            MotionCheck::Discrete => self.check_discrete(a, b),
            MotionCheck::Certified => self.check_certified(a, b),
        }
    }

    /// An upper bound `V` on how fast any point of the curve moves along the motion, per
    /// unit of `t` (points matched by their local `x / L`), so that points move at most
    /// `V |t - t'|` between `t` and `t'`.
    ///
    /// A point is `p0 + R(theta) (L u, delta f1(u) + tan(phi) L f2(u))`. Its velocity is
    /// bounded by the sum of: the clamp's `|dp|`; `|dtheta|` times its distance from the
    /// clamp (at most the length, or `L + |delta| + |tan phi| L max|f2|` when extensible);
    /// `|dL/dt|`; `|d delta|` (`max f1 = 1`); and `(L |d tan phi| + |tan phi| |dL/dt|) max|f2|`.
    /// Along the motion `|delta| <= delta_m` and `|phi| <= phi_m` (the larger ends), so
    /// `|d tan phi / dt| <= |dphi| (1 + tan^2 phi_m)`. For an inextensible object the span
    /// follows from `arc(L, delta, s) = length`: `|d arc / d delta| <= integral |f1'| = 1`,
    /// `|d arc / ds| <= L integral |f2'|`, and `d arc / dL >= (length - |delta|) / L` by
    /// convexity, so `|dL/dt| <= (|d delta| + length integral |f2'| |ds/dt|) length /
    /// (length - delta_m)`. (`tests/motion_validity.rs` checks the bound against dense
    /// sampling of random motions.)
    pub fn displacement_bound(&self, a: &Config, b: &Config) -> f64 {
        let object = &self.scene.object;
        let l = object.length;
        let translation = (b.x - a.x).hypot(b.y - a.y);
        let turn = wrap_angle(b.theta - a.theta).abs();
        let d_delta = (b.delta - a.delta).abs();
        let delta_max = a.delta.abs().max(b.delta.abs());
        let slope_max = a.phi.abs().max(b.phi.abs()).tan();
        let d_slope = (b.phi - a.phi).abs() * (1.0 + slope_max * slope_max);
        let (f2_max, f2_variation) = object.model.slope_basis_bounds();
        let (reach, d_span) = if object.extensible {
            (l + delta_max + slope_max * l * f2_max, 0.0)
        } else {
            (
                l,
                (d_delta + l * f2_variation * d_slope) * l / (l - delta_max),
            )
        };
        translation + turn * reach + d_span + d_delta + (l * d_slope + slope_max * d_span) * f2_max
    }

    fn state_at(&self, a: &Config, b: &Config, t: f64) -> Config {
        self.space.interpolate(a, b, t)
    }

    /// States `i / n` for `n = ceil(V / resolution)`: the end first, then in bisection
    /// order; on a failure, the first failing state is found by a forward scan.
    fn check_discrete(&mut self, a: &Config, b: &Config) -> MotionOutcome {
        let n = ((self.displacement_bound(a, b) / self.resolution).ceil() as usize).max(1);
        let mut failed = None;
        if self.check_state(b).is_err() {
            failed = Some(n);
        } else {
            self.queue.clear();
            if n > 1 {
                self.queue.push_back((1, n - 1));
            }
            while let Some((low, high)) = self.queue.pop_front() {
                let mid = low + (high - low) / 2;
                let q = self.state_at(a, b, mid as f64 / n as f64);
                if self.check_state(&q).is_err() {
                    failed = Some(mid);
                    break;
                }
                if low < mid {
                    self.queue.push_back((low, mid - 1));
                }
                if mid < high {
                    self.queue.push_back((mid + 1, high));
                }
            }
        }
        match failed {
            None => MotionOutcome {
                valid: true,
                last_valid: 1.0,
            },
            Some(k) => {
                let first = (1..k)
                    .find(|&i| {
                        let q = self.state_at(a, b, i as f64 / n as f64);
                        self.check_state(&q).is_err()
                    })
                    .unwrap_or(k);
                MotionOutcome {
                    valid: false,
                    last_valid: (first - 1) as f64 / n as f64,
                }
            }
        }
    }

    /// Conservative advancement: at a checked `t` with margin `m`, every point of the
    /// curve is clear until it could have moved `m`, i.e. up to `t + m / V`.
    fn check_certified(&mut self, a: &Config, b: &Config) -> MotionOutcome {
        let speed = self.displacement_bound(a, b);
        let end_valid = self.check_state(b).is_ok();
        // Grazing contacts would need ever smaller steps; past this many, give up.
        let budget = 4 * (speed / self.resolution).ceil() as u64 + 64;
        let mut t = 0.0;
        let mut last_valid = 0.0;
        for _ in 0..budget {
            let q = self.state_at(a, b, t);
            let Ok(margin) = self.margin(&q, speed * (1.0 - t)) else {
                break;
            };
            last_valid = t;
            let next = if speed > 0.0 { t + margin / speed } else { 1.0 };
            if next >= 1.0 {
                return MotionOutcome {
                    valid: end_valid,
                    last_valid: if end_valid { 1.0 } else { t },
                };
            }
            t = next;
        }
        MotionOutcome {
            valid: false,
            last_valid,
        }
    }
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

/// Squared Euclidean distance between the box `[mins, maxs]` and `b` (0 when they overlap):
/// no point of one is nearer the other. Squared, as the hot loop only compares it.
#[inline]
fn box_gap_sq(mins: &Point, maxs: &Point, b: &Aabb) -> f64 {
    let dx = (mins.x - b.maxs.x).max(b.mins.x - maxs.x).max(0.0);
    let dy = (mins.y - b.maxs.y).max(b.mins.y - maxs.y).max(0.0);
    dx * dx + dy * dy
}

/// Where a path failed an independent recheck.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathFault {
    #[error("the path is empty")]
    Empty,
    #[error("the path starts at {0:?}, not at the start")]
    WrongStart([f64; 5]),
    #[error("the path ends at {0:?}, not at the goal")]
    WrongGoal([f64; 5]),
    #[error("motion {motion}, state {state} of {states}: {why}")]
    Invalid {
        motion: usize,
        state: usize,
        states: usize,
        why: Invalidity,
    },
}

/// An independent, brute-force recheck of a planned path: it starts at `start`, ends at
/// `goal`, and every state along every motion is valid when the states are spaced so that
/// no point of the curve moves more than `spacing` between two of them (by
/// [`ValidityChecker::displacement_bound`]). Use a spacing finer than the scene's
/// resolution (benches and tests use a tenth).
///
/// # Errors
/// The first fault found.
pub fn recheck_path(scene: &Scene, path: &[Config], spacing: f64) -> Result<(), PathFault> {
    let (Some(first), Some(last)) = (path.first(), path.last()) else {
        return Err(PathFault::Empty);
    };
    if *first != scene.start {
        return Err(PathFault::WrongStart(first.to_array()));
    }
    if *last != scene.goal {
        return Err(PathFault::WrongGoal(last.to_array()));
    }
    let mut checker = ValidityChecker::new(scene).map_err(|e| PathFault::Invalid {
        motion: 0,
        state: 0,
        states: 0,
        why: Invalidity::from(e),
    })?;
    let space = ConfigSpace::new(scene);
    if path.len() == 1 {
        return checker
            .check_state(first)
            .map_err(|why| PathFault::Invalid {
                motion: 0,
                state: 0,
                states: 1,
                why,
            });
    }
    for (motion, w) in path.windows(2).enumerate() {
        let states = (checker.displacement_bound(&w[0], &w[1]) / spacing)
            .ceil()
            .max(1.0) as usize;
        for state in 0..=states {
            let q = space.interpolate(&w[0], &w[1], state as f64 / states as f64);
            checker.check_state(&q).map_err(|why| PathFault::Invalid {
                motion,
                state,
                states,
                why,
            })?;
        }
    }
    Ok(())
}
