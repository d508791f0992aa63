//! Motion validators: discrete (as OMPL's, on measured displacements) and certified
//! (conservative advancement on the model's motion bounds).

use std::time::Instant;

use super::{Invalidity, StateChecker};
use crate::geometry::{Point, wrap_angle};
use crate::model::ShapeModel;
use crate::space::{Config, ConfigSpace, StateSpace};

/// Motions of more steps than this are checked in order, keeping only the last shape.
const MAX_POOLED_STEPS: usize = 256;
/// Halvings of one step after which shapes still more than a resolution apart are a jump
/// (a shape model whose solution changes branch along the motion): the motion is invalid.
const MAX_REFINEMENTS: u32 = 30;

/// A certified motion: the whole continuous curve keeps clearance > radius all along.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Certificate {
    /// The least clearance margin (clearance minus the radius and the chord gap) of the
    /// states the certification checked, each looked for up to the larger of the
    /// resolution and the rest of the motion's travel.
    pub margin: f64,
    /// States checked.
    pub states: u64,
}

/// Why a motion could not be certified.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Uncertified {
    /// A state along the motion is invalid.
    #[error("the state at t = {t:.6} is invalid: {why}")]
    Invalid {
        /// Where along the motion, in `[0, 1]`.
        t: f64,
        /// Why.
        why: Invalidity,
    },
    /// Near a grazing contact the steps shrink; past the budget the motion is given up.
    #[error("clearance too thin to certify past t = {t:.6} within {states} states")]
    Budget {
        /// How far the certification got.
        t: f64,
        /// The states it checked.
        states: u64,
    },
    /// The run's time limit passed.
    #[error("the time limit passed at t = {t:.6}")]
    Deadline {
        /// How far the certification got.
        t: f64,
    },
    /// The model has no bound for this motion (a robot, an object resting on pegs, or an
    /// elastica change with no equilibrium along it).
    #[error(
        "no displacement bound for this motion (a robot, an object resting on pegs, or an elastica change with no equilibrium along it)"
    )]
    Unbounded,
    /// A model whose states can lose their shape between checked ones (stability):
    /// its states along the motion are checked at the resolution first.
    #[error(
        "a state along the motion, checked at the resolution, is invalid (no stable equilibrium, or a collision)"
    )]
    InvalidAlong,
}

/// The rigid motion's lever at a state `q` of the motion `a -> b`: the largest `|dp +
/// dtheta J (W_k - p)|` over `q`'s placed points `W_k`, with `dp` and `dtheta` the whole
/// motion's (a part `h` of it has `h` times both).
#[derive(Debug, Clone, Copy)]
struct Lever {
    per_unit: f64,
    chord_gap: f64,
}

impl Lever {
    fn of(world: &[Point], q: &Config, a: &Config, b: &Config, chord_gap: f64) -> Lever {
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let turn = wrap_angle(b.theta - a.theta);
        let most = world
            .iter()
            .map(|w| {
                let (u, v) = (dx - turn * (w.y - q.y), dy + turn * (w.x - q.x));
                u * u + v * v
            })
            .fold(0.0, |most, d| if d > most { d } else { most });
        Lever {
            per_unit: most.sqrt(),
            chord_gap,
        }
    }
}

/// Largest displacement between matching points of two placed polylines.
fn displacement(a: &[Point], b: &[Point]) -> f64 {
    // A comparison rather than `f64::max`, whose NaN rule costs several instructions (the
    // points are finite).
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm_squared())
        .fold(0.0, |most, d| if d > most { d } else { most })
        .sqrt()
}

/// Whether no matching points of two placed polylines are more than `limit` apart (as
/// [`displacement`] `<= limit`, and cheaper). On x86-64 two points at a time in SSE2, with
/// the scalar loop's operations (the same answer, bit for bit): discrete refinement asks
/// it of every pair of consecutive states, a tenth of a search's time.
#[inline]
fn within(a: &[Point], b: &[Point], limit: f64) -> bool {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is part of every x86-64 processor (the target's baseline).
    return unsafe { within_sse2(a, b, limit * limit) };
    #[cfg(not(target_arch = "x86_64"))]
    within_scalar(a, b, limit * limit)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn within_sse2(a: &[Point], b: &[Point], limit_sq: f64) -> bool {
    use std::arch::x86_64::{
        _mm_add_pd, _mm_cvtsd_f64, _mm_max_pd, _mm_mul_pd, _mm_set_pd, _mm_setzero_pd, _mm_sub_pd,
        _mm_unpackhi_pd, _mm_unpacklo_pd,
    };
    let lanes = |p: &Point| _mm_set_pd(p.y, p.x);
    // The squared distances of points 2i and 2i + 1 (the two lanes).
    let pair = |pa: &[Point], pb: &[Point]| {
        let d0 = _mm_sub_pd(lanes(&pa[0]), lanes(&pb[0]));
        let d1 = _mm_sub_pd(lanes(&pa[1]), lanes(&pb[1]));
        let (dx, dy) = (_mm_unpacklo_pd(d0, d1), _mm_unpackhi_pd(d0, d1));
        _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy))
    };
    let n = a.len().min(b.len());
    // Two running maxima, four points a step, so that the maxima do not wait on each
    // other (`maxpd`'s latency bounded the one-maximum loop). Squared distances are never
    // negative: 0 starts them.
    let (mut even, mut odd) = (_mm_setzero_pd(), _mm_setzero_pd());
    let quads = n / 4 * 4;
    for (pa, pb) in a[..quads].chunks_exact(4).zip(b[..quads].chunks_exact(4)) {
        even = _mm_max_pd(pair(&pa[..2], &pb[..2]), even);
        odd = _mm_max_pd(pair(&pa[2..], &pb[2..]), odd);
    }
    let most = _mm_max_pd(even, odd);
    let quads_within = _mm_cvtsd_f64(most).max(_mm_cvtsd_f64(_mm_unpackhi_pd(most, most)));
    quads_within <= limit_sq && within_scalar(&a[quads..n], &b[quads..n], limit_sq)
}

/// [`within`] one point at a time (on x86-64, the last points of a count not a multiple of
/// four, and the reference its test holds the SIMD loop to).
#[inline]
fn within_scalar(a: &[Point], b: &[Point], limit_sq: f64) -> bool {
    a.iter()
        .zip(b)
        .all(|(p, q)| (p - q).norm_squared() <= limit_sq)
}

/// How a [`super::Checker`] checks motions (OMPL's motion validator): given a state
/// checker and the ends of a motion (the first valid), whether the motion is valid.
pub trait MotionValidator {
    /// Whether the motion from a valid `a` to `b` is valid.
    fn check<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        a: &Config,
        b: &Config,
    ) -> bool;

    /// Whether some check gave up at the deadline (answering "invalid" where an unhurried
    /// check might not have): a result that depends on such an answer was cut short.
    fn gave_up(&self) -> bool;
}

/// The discrete check, as OMPL's: states at most the resolution apart in the measured
/// displacement of the curve's sample points.
#[derive(Debug, Clone)]
pub struct DiscreteMotion {
    space: ConfigSpace,
    resolution: f64,
    /// Past it, long motion checks give up (as invalid): the run's time limit.
    deadline: Option<Instant>,
    /// Some check gave up at the deadline.
    gave_up: bool,
    /// Scratch: the placed points of a motion's states, and the bisection queue.
    pool: Vec<Vec<Point>>,
    queue: Vec<(usize, usize)>,
}

impl DiscreteMotion {
    /// Motions in `space` checked at `resolution`.
    pub fn new(space: ConfigSpace, resolution: f64) -> DiscreteMotion {
        DiscreteMotion {
            space,
            resolution,
            deadline: None,
            gave_up: false,
            pool: Vec::new(),
            queue: Vec::new(),
        }
    }

    /// The same validator, giving up long motion checks past `deadline` (a motion given up
    /// is reported invalid, or uncertified: never valid).
    pub fn with_deadline(mut self, deadline: Option<Instant>) -> DiscreteMotion {
        self.deadline = deadline;
        self
    }

    /// Whether the deadline has passed, looked at once every 16 states: a clock read
    /// (~25 ns) is small beside 16 states even of the cheapest model, and a state of a
    /// large robot can take milliseconds (a 10 000-module fit: ~3 ms), so that 256 of them
    /// overran a time limit by most of a second.
    fn past_deadline<M>(&mut self, states: &StateChecker<'_, M>) -> bool {
        let past = states.counts.states.is_multiple_of(16)
            && self.deadline.is_some_and(|d| Instant::now() >= d);
        self.gave_up |= past;
        past
    }

    /// Discrete check, as OMPL's: the end first, then `n = ceil(D / resolution)` uniform
    /// steps in bisection order (`D` the measured largest displacement of the sample points
    /// between the ends), then any step whose measured displacement exceeds the resolution
    /// is halved until none does. Consecutive checked shapes are then at most `resolution`
    /// apart at every sample point; a feature thinner than that can slip between them.
    fn check_discrete<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        a: &Config,
        b: &Config,
    ) -> bool {
        let mut pool = std::mem::take(&mut self.pool);
        let valid = self.discrete_with(states, &mut pool, a, b);
        self.pool = pool;
        valid
    }

    fn discrete_with<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        pool: &mut Vec<Vec<Point>>,
        a: &Config,
        b: &Config,
    ) -> bool {
        if pool.len() < 2 {
            pool.resize_with(2, Vec::new);
        }
        // Slot 1 holds b's points, slot 0 a's (a is valid: only placed).
        let Ok(sampled) = states.place(b, &mut pool[1]) else {
            return false;
        };
        if !states.collider.clear(&pool[1], states.required(sampled)) {
            return false;
        }
        // Placing `a` (a shape, counted as a state) gives the displacements to measure.
        if states.place(a, &mut pool[0]).is_err() {
            return false;
        }
        let n = (displacement(&pool[0], &pool[1]) / self.resolution).ceil();
        if n <= 1.0 {
            return true;
        }
        if n > MAX_POOLED_STEPS as f64 {
            return self.discrete_in_order(states, pool, a, b, n);
        }
        let n = n as usize;
        // slot[i] for step i: 0 and n are a and b.
        let mut slot = vec![usize::MAX; n + 1];
        (slot[0], slot[n]) = (0, 1);
        if pool.len() < n + 1 {
            pool.resize_with(n + 1, Vec::new);
        }
        self.queue.clear();
        self.queue.push((1, n - 1));
        let mut next_free = 2;
        let mut head = 0;
        while head < self.queue.len() {
            let (low, high) = self.queue[head];
            head += 1;
            let mid = low + (high - low) / 2;
            let q = self.space.interpolate(a, b, mid as f64 / n as f64);
            if !self.check_into(states, &q, &mut pool[next_free]) {
                return false;
            }
            slot[mid] = next_free;
            next_free += 1;
            if low < mid {
                self.queue.push((low, mid - 1));
            }
            if mid < high {
                self.queue.push((mid + 1, high));
            }
        }
        (0..n).all(|i| {
            let (ta, tb) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            self.refine(
                states,
                pool,
                next_free,
                a,
                b,
                (ta, slot[i]),
                (tb, slot[i + 1]),
                0,
            )
        })
    }

    /// Long motions: steps in order, each compared with the one before.
    fn discrete_in_order<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        pool: &mut Vec<Vec<Point>>,
        a: &Config,
        b: &Config,
        n: f64,
    ) -> bool {
        if pool.len() < 4 {
            pool.resize_with(4, Vec::new);
        }
        let steps = n as u64;
        // Slots 2 and 3 alternate as the previous and current step.
        pool.swap(0, 2);
        let mut previous = 0.0;
        for i in 1..steps {
            let t = i as f64 / n;
            let q = self.space.interpolate(a, b, t);
            if !self.check_into(states, &q, &mut pool[3])
                || !self.refine(states, pool, 4, a, b, (previous, 2), (t, 3), 0)
            {
                return false;
            }
            pool.swap(2, 3);
            previous = t;
        }
        pool.swap(1, 3);
        self.refine(states, pool, 4, a, b, (previous, 2), (1.0, 3), 0)
    }

    /// Checks the states between the `(t, slot)` ends until consecutive shapes are at most
    /// the resolution apart; slots from `free` on are scratch (used as a stack).
    #[allow(clippy::too_many_arguments)] // one recursive step of the refinement
    fn refine<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        pool: &mut Vec<Vec<Point>>,
        free: usize,
        a: &Config,
        b: &Config,
        (ta, sa): (f64, usize),
        (tb, sb): (f64, usize),
        depth: u32,
    ) -> bool {
        if within(&pool[sa], &pool[sb], self.resolution) {
            return true;
        }
        if depth >= MAX_REFINEMENTS {
            return false;
        }
        if pool.len() <= free {
            pool.resize_with(free + 1, Vec::new);
        }
        let tm = 0.5 * (ta + tb);
        let q = self.space.interpolate(a, b, tm);
        self.check_into(states, &q, &mut pool[free])
            && self.refine(
                states,
                pool,
                free + 1,
                a,
                b,
                (ta, sa),
                (tm, free),
                depth + 1,
            )
            && self.refine(
                states,
                pool,
                free + 1,
                a,
                b,
                (tm, free),
                (tb, sb),
                depth + 1,
            )
    }

    /// Checks `q`, leaving its placed points in `out` (false past the deadline).
    fn check_into<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        q: &Config,
        out: &mut Vec<Point>,
    ) -> bool {
        !self.past_deadline(states) && states.clear_into(q, out)
    }
}

impl MotionValidator for DiscreteMotion {
    fn check<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        a: &Config,
        b: &Config,
    ) -> bool {
        self.check_discrete(states, a, b)
    }

    fn gave_up(&self) -> bool {
        self.gave_up
    }
}

/// Certification by conservative advancement on the model's motion bounds: the whole
/// continuous motion of the whole continuous curve keeps clearance > radius.
#[derive(Debug, Clone)]
pub struct CertifiedMotion {
    /// The discrete check that comes first (it rejects most invalid motions in a few
    /// states), with the space, resolution and deadline.
    discrete: DiscreteMotion,
    /// The least margin of every motion certified so far.
    least: f64,
}

impl CertifiedMotion {
    /// Motions in `space` certified, with `resolution` setting the state budget and the
    /// least margin looked for.
    pub fn new(space: ConfigSpace, resolution: f64) -> CertifiedMotion {
        CertifiedMotion {
            discrete: DiscreteMotion::new(space, resolution),
            least: f64::INFINITY,
        }
    }

    /// The least margin of every motion this validator has certified (`None` before the
    /// first): a lower bound of the least margin along any path made of such motions or
    /// parts of them, known without certifying them again.
    pub fn least_certified(&self) -> Option<f64> {
        self.least.is_finite().then_some(self.least)
    }

    /// The same validator, giving up past `deadline` (a motion given up is uncertified).
    pub fn with_deadline(mut self, deadline: Option<Instant>) -> CertifiedMotion {
        self.discrete.deadline = deadline;
        self
    }

    /// The bound certification uses for the part `[t, u]` of the motion `a -> b`: at most
    /// [`StateChecker::displacement_bound`]'s, tightened with the state at `t`'s placed
    /// points. `None` when that state has no shape. (Counts the state.)
    pub fn part_displacement_bound<M: ShapeModel>(
        &self,
        states: &mut StateChecker<'_, M>,
        a: &Config,
        b: &Config,
        t: f64,
        u: f64,
    ) -> Option<f64> {
        let space = &self.discrete.space;
        let q = space.interpolate(a, b, t);
        let mut world = std::mem::take(&mut states.world);
        let bound = states.place(&q, &mut world).ok().map(|sampled| {
            let lever = Lever::of(&world, &q, a, b, sampled.chord_gap);
            states.part_bound(&lever, &q, &space.interpolate(a, b, u), u - t)
        });
        states.world = world;
        bound
    }

    /// A state `q` of the advancement along `a -> b`, with `rest` of the motion after it:
    /// its margin (looked for no farther than `farthest`), the bound on the rest, and its
    /// lever. `Err(None)`: no finite bound.
    fn advancement_state<M: ShapeModel>(
        &self,
        states: &mut StateChecker<'_, M>,
        q: &Config,
        (a, b): (&Config, &Config),
        rest: f64,
        farthest: f64,
    ) -> Result<(f64, f64, Lever), Option<Invalidity>> {
        let mut world = std::mem::take(&mut states.world);
        let placed = states.place(q, &mut world).map_err(|why| {
            // A state with no shape, on a motion with no bound, is reported as the latter.
            states
                .displacement_bound(q, b)
                .is_some_and(f64::is_finite)
                .then_some(why)
        });
        let result = placed.and_then(|sampled| {
            let lever = Lever::of(&world, q, a, b, sampled.chord_gap);
            let bound = states.part_bound(&lever, q, b, rest);
            if !bound.is_finite() {
                return Err(None);
            }
            // Clearance beyond the rest of the motion's travel is not needed, but is looked
            // for up to the resolution, so that the least margin reported means something.
            let cutoff = bound.min(farthest).max(self.discrete.resolution);
            let margin = states
                .collider
                .margin(&world, states.required(sampled), cutoff)
                .map_err(Some)?;
            Ok((margin, bound, lever))
        });
        states.world = world;
        result
    }

    /// Certifies the motion `a -> b` (`a` valid) by conservative advancement: a state at
    /// `t` with margin `m` is clear of everything until its points could have moved `m`,
    /// by the displacement bound of the part of the motion that follows it. The bound of
    /// a part shrinks with the part, so each step is the longest the margin allows,
    /// found with a few bound evaluations (no extra shapes). The whole continuous motion of
    /// the whole continuous curve then keeps clearance > radius.
    ///
    /// A model whose states can lose their shape between checked ones
    /// ([`ShapeModel::shapes_checked_along_motions`]: stability) has its states along the
    /// motion checked at the resolution first, as the discrete check does: clearance is
    /// then certified all along, the shape's existence at the resolution.
    ///
    /// # Errors
    /// No motion bound (a robot; an object resting on pegs; an elastica change with no
    /// equilibrium along it), the first invalid state found, or a budget of
    /// `8 ceil(V / resolution) + 64` states (`V` the motion's displacement bound) spent
    /// before the end: a grazing contact.
    pub fn certify<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        a: &Config,
        b: &Config,
    ) -> Result<Certificate, Uncertified> {
        if states.model.shapes_checked_along_motions()
            && !self.discrete.check_discrete(states, a, b)
        {
            // The discrete check also gives up past the deadline.
            if self.discrete.deadline.is_some_and(|d| Instant::now() >= d) {
                self.discrete.gave_up = true;
                return Err(Uncertified::Deadline { t: 0.0 });
            }
            return Err(Uncertified::InvalidAlong);
        }
        let before = states.counts.states;
        states
            .check_state(b)
            .map_err(|why| Uncertified::Invalid { t: 1.0, why })?;
        let Some(whole) = states.displacement_bound(a, b).filter(|w| w.is_finite()) else {
            return Err(Uncertified::Unbounded);
        };
        let resolution = self.discrete.resolution;
        let budget = 8 * (whole / resolution).ceil() as u64 + 64;
        let mut least = f64::INFINITY;
        // The margin is 1-Lipschitz in displacement, and each step moves the curve less than
        // the margin it started from: the next margin is below twice it, so looking farther
        // than that finds nothing.
        let mut farthest = f64::INFINITY;
        let mut t = 0.0;
        let space = self.discrete.space;
        loop {
            let spent = states.counts.states - before;
            if spent > budget {
                return Err(Uncertified::Budget { t, states: spent });
            }
            if self.discrete.past_deadline(states) {
                return Err(Uncertified::Deadline { t });
            }
            let q = space.interpolate(a, b, t);
            let (margin, rest, lever) = self
                .advancement_state(states, &q, (a, b), 1.0 - t, farthest)
                .map_err(|why| match why {
                    Some(why) => Uncertified::Invalid { t, why },
                    None => Uncertified::Unbounded,
                })?;
            least = least.min(margin);
            farthest = 2.0 * margin * (1.0 + 1e-9);
            // A hair under the margin, so that the clearance stays strictly above.
            let allowed = margin * (1.0 - 1e-9);
            if rest <= allowed {
                self.least = self.least.min(least);
                return Ok(Certificate {
                    margin: least,
                    states: states.counts.states - before,
                });
            }
            // The part [t, 1] moves at most `rest`; its sub-part [t, t + h] at most
            // `rest h / (1 - t)`. A shorter part's own bound may allow a longer step.
            let mut h = (1.0 - t) * allowed / rest;
            let rate = states.part_bound(&lever, &q, &space.interpolate(a, b, t + h), h) / h;
            if rate > 0.0 {
                let longer = (allowed / rate).min(1.0 - t);
                let reach =
                    states.part_bound(&lever, &q, &space.interpolate(a, b, t + longer), longer);
                if reach <= allowed {
                    h = longer;
                }
            }
            t += h;
        }
    }
}

impl MotionValidator for CertifiedMotion {
    /// The discrete check first, which rejects most invalid motions in a few states
    /// (conservative advancement toward an obstacle takes ever smaller steps and spends its
    /// budget before it reaches one), then [`CertifiedMotion::certify`].
    fn check<M: ShapeModel>(
        &mut self,
        states: &mut StateChecker<'_, M>,
        a: &Config,
        b: &Config,
    ) -> bool {
        // Certification itself checks discretely first for such models.
        (states.model.shapes_checked_along_motions() || self.discrete.check_discrete(states, a, b))
            && self.certify(states, a, b).is_ok()
    }

    fn gave_up(&self) -> bool {
        self.discrete.gave_up
    }
}

impl<M: ShapeModel> StateChecker<'_, M> {
    /// An upper bound on how far any point of the continuous curve moves along the motion
    /// `a -> b` (or along any part of a motion: `a` and `b` are then the part's ends), or
    /// `None` when the model has none. A point is `p0 + R(theta) P`, with `P` its place in
    /// the local frame, so it moves at most the clamp's `|dp|`, plus `|dtheta|` times its
    /// distance from the clamp (the model's reach), plus the model's bound on how far `P`
    /// moves.
    pub fn displacement_bound(&self, a: &Config, b: &Config) -> Option<f64> {
        let local = self.model.motion_bound(a, b).ok()?;
        let translation = (b.x - a.x).hypot(b.y - a.y);
        let turn = wrap_angle(b.theta - a.theta).abs();
        Some(translation + turn * local.reach + local.travel)
    }

    /// [`StateChecker::displacement_bound`] of the part `q -> to` of a motion, where `q`'s
    /// placed points give a tighter bound for the rigid part: over the part a point
    /// `p + R P` moves by `dp + (R(dtheta) - I) R P` plus at most the model's travel, and
    /// `(R(dtheta) - I) R P` is `dtheta J R P` within `(dtheta^2 / 2 + |dtheta|^3 / 6)
    /// |P|` (`J` the quarter turn). `|dp + dtheta J R P|` is convex in `P`, so over the
    /// polyline it is largest at a sample point; the curve is within the chord gap of the
    /// polyline. The part is `h` of the motion, whose `lever` is the largest `|dp + dtheta
    /// J R P_k|` per unit of `h` (both are linear in `h`). The smaller of the two bounds;
    /// infinite without a bound.
    fn part_bound(&self, lever: &Lever, q: &Config, to: &Config, h: f64) -> f64 {
        let Ok(local) = self.model.motion_bound(q, to) else {
            return f64::INFINITY;
        };
        let turn = wrap_angle(to.theta - q.theta).abs();
        let plain = (to.x - q.x).hypot(to.y - q.y) + turn * local.reach + local.travel;
        let vector = h * lever.per_unit
            + turn * lever.chord_gap
            + turn * turn * (0.5 + turn / 6.0) * local.reach
            + local.travel;
        plain.min(vector)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn within_answers_as_the_scalar_loop() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut answers = [0; 2];
        for n in 1..=9 {
            for _ in 0..3000 {
                let a: Vec<Point> = (0..n)
                    .map(|_| Point::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0)))
                    .collect();
                let b: Vec<Point> = a
                    .iter()
                    .map(|p| {
                        p + nalgebra::Vector2::new(
                            rng.random_range(-0.009..0.009),
                            rng.random_range(-0.009..0.009),
                        )
                    })
                    .collect();
                // Limits at and beside the largest displacement itself, where one ulp counts.
                let exact = displacement(&a, &b);
                for limit in [exact, exact.next_down(), exact.next_up(), 0.01, 0.0] {
                    assert_eq!(
                        within(&a, &b, limit),
                        within_scalar(&a, &b, limit * limit),
                        "{a:?} {b:?} {limit}"
                    );
                }
                answers[usize::from(within(&a, &b, 0.01))] += 1;
            }
        }
        // Both answers were asked for often.
        assert!(answers.iter().all(|&n| n > 1000), "{answers:?}");
    }
}
