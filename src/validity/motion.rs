//! Motion checks: discrete (as OMPL's, on measured displacements) and certified
//! (conservative advancement on the model's motion bounds).

use super::{Invalidity, ValidityChecker};
use crate::geometry::{Point, wrap_angle};
use crate::model::ShapeModel;
use crate::space::{Config, StateSpace};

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
    #[error("the state at t = {t:.6} is invalid: {why}")]
    Invalid { t: f64, why: Invalidity },
    /// Near a grazing contact the steps shrink; past the budget the motion is given up.
    #[error("clearance too thin to certify past t = {t:.6} within {states} states")]
    Budget { t: f64, states: u64 },
    #[error("the time limit passed at t = {t:.6}")]
    Deadline { t: f64 },
    /// A robot's chain, or an elastica motion through deformations with no equilibrium.
    #[error(
        "no displacement bound for this motion (a robot, or an elastica change with no equilibrium along it)"
    )]
    Unbounded,
    /// A model whose states can lose their shape between checked ones (stability):
    /// its states along the motion are checked at the resolution first.
    #[error(
        "a state along the motion, checked at the resolution, is invalid (no stable equilibrium, or a collision)"
    )]
    InvalidAlong,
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
/// [`displacement`] `<= limit`, and cheaper: the comparisons do not wait on each other).
fn within(a: &[Point], b: &[Point], limit: f64) -> bool {
    let limit_sq = limit * limit;
    a.iter()
        .zip(b)
        .all(|(p, q)| (p - q).norm_squared() <= limit_sq)
}

impl<M: ShapeModel> ValidityChecker<'_, M> {
    /// An upper bound on how far any point of the continuous curve moves along the motion
    /// `a -> b` (or along any part of a motion: `a` and `b` are then the part's ends).
    /// A point is `p0 + R(theta) P`, with `P` its place in the local frame, so it moves at
    /// most the clamp's `|dp|`, plus `|dtheta|` times its distance from the clamp (the
    /// model's reach), plus the model's bound on how far `P` moves.
    pub fn displacement_bound(&self, a: &Config, b: &Config) -> f64 {
        let local = self.model.motion_bound(a, b);
        let translation = (b.x - a.x).hypot(b.y - a.y);
        let turn = wrap_angle(b.theta - a.theta).abs();
        translation + turn * local.reach + local.travel
    }

    /// Discrete check, as OMPL's: the end first, then `n = ceil(D / resolution)` uniform
    /// steps in bisection order (`D` the measured largest displacement of the sample points
    /// between the ends), then any step whose measured displacement exceeds the resolution
    /// is halved until none does. Consecutive checked shapes are then at most `resolution`
    /// apart at every sample point; a feature thinner than that can slip between them.
    pub(super) fn check_discrete(&mut self, a: &Config, b: &Config) -> bool {
        let mut pool = std::mem::take(&mut self.pool);
        let valid = self.discrete_with(&mut pool, a, b);
        self.pool = pool;
        valid
    }

    fn discrete_with(&mut self, pool: &mut Vec<Vec<Point>>, a: &Config, b: &Config) -> bool {
        if pool.len() < 2 {
            pool.resize_with(2, Vec::new);
        }
        // Slot 1 holds b's points, slot 0 a's (a is valid: only placed).
        let Ok(required) = self.place(b, &mut pool[1]) else {
            return false;
        };
        if !self.collider.clear(&pool[1], required) {
            return false;
        }
        // Placing `a` (a shape, counted as a state) gives the displacements to measure.
        if self.place(a, &mut pool[0]).is_err() {
            return false;
        }
        let n = (displacement(&pool[0], &pool[1]) / self.resolution).ceil();
        if n <= 1.0 {
            return true;
        }
        if n > MAX_POOLED_STEPS as f64 {
            return self.discrete_in_order(pool, a, b, n);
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
            if !self.check_into(&q, &mut pool[next_free]) {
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
            self.refine(pool, next_free, a, b, (ta, slot[i]), (tb, slot[i + 1]), 0)
        })
    }

    /// Long motions: steps in order, each compared with the one before.
    fn discrete_in_order(
        &mut self,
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
            if !self.check_into(&q, &mut pool[3])
                || !self.refine(pool, 4, a, b, (previous, 2), (t, 3), 0)
            {
                return false;
            }
            pool.swap(2, 3);
            previous = t;
        }
        pool.swap(1, 3);
        self.refine(pool, 4, a, b, (previous, 2), (1.0, 3), 0)
    }

    /// Checks the states between the `(t, slot)` ends until consecutive shapes are at most
    /// the resolution apart; slots from `free` on are scratch (used as a stack).
    #[allow(clippy::too_many_arguments)] // one recursive step of the refinement
    fn refine(
        &mut self,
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
        self.check_into(&q, &mut pool[free])
            && self.refine(pool, free + 1, a, b, (ta, sa), (tm, free), depth + 1)
            && self.refine(pool, free + 1, a, b, (tm, free), (tb, sb), depth + 1)
    }

    /// Checks `q`, leaving its placed points in `out` (false past the deadline).
    fn check_into(&mut self, q: &Config, out: &mut Vec<Point>) -> bool {
        !self.past_deadline() && self.clear_into(q, out)
    }

    /// Whether the motion `a -> b` (`a` valid) is certified valid: the discrete check first,
    /// which rejects most invalid motions in a few states (conservative advancement
    /// toward an obstacle takes ever smaller steps and spends its budget before it reaches
    /// one), then [`ValidityChecker::certify`].
    pub fn check_certified(&mut self, a: &Config, b: &Config) -> bool {
        // Certification itself checks discretely first for such models.
        (self.model.shapes_checked_along_motions() || self.check_discrete(a, b))
            && self.certify(a, b).is_ok()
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
    /// No finite motion bound (a robot; an elastica change with no equilibrium along it),
    /// the first invalid state found, or a budget of `8 ceil(V / resolution) + 64` states
    /// (`V` the motion's displacement bound) spent before the end: a grazing contact.
    pub fn certify(&mut self, a: &Config, b: &Config) -> Result<Certificate, Uncertified> {
        if !self.model.certifiable() {
            return Err(Uncertified::Unbounded);
        }
        if self.model.shapes_checked_along_motions() && !self.check_discrete(a, b) {
            // The discrete check also gives up past the deadline.
            if self
                .deadline
                .is_some_and(|d| std::time::Instant::now() >= d)
            {
                return Err(Uncertified::Deadline { t: 0.0 });
            }
            return Err(Uncertified::InvalidAlong);
        }
        let before = self.counts.states;
        self.check_state(b)
            .map_err(|why| Uncertified::Invalid { t: 1.0, why })?;
        let whole = self.displacement_bound(a, b);
        if !whole.is_finite() {
            return Err(Uncertified::Unbounded);
        }
        let budget = 8 * (whole / self.resolution).ceil() as u64 + 64;
        let mut least = f64::INFINITY;
        // The margin is 1-Lipschitz in displacement, and each step moves the curve less than
        // the margin it started from: the next margin is below twice it, so looking farther
        // than that finds nothing.
        let mut farthest = f64::INFINITY;
        let mut t = 0.0;
        loop {
            let states = self.counts.states - before;
            if states > budget {
                return Err(Uncertified::Budget { t, states });
            }
            if self.past_deadline() {
                return Err(Uncertified::Deadline { t });
            }
            let q = self.space.interpolate(a, b, t);
            let rest = self.displacement_bound(&q, b);
            if !rest.is_finite() {
                return Err(Uncertified::Unbounded);
            }
            // Clearance beyond the rest of the motion's travel is not needed, but is looked
            // for up to the resolution, so that the least margin reported means something.
            let margin = self
                .margin(&q, rest.min(farthest).max(self.resolution))
                .map_err(|why| Uncertified::Invalid { t, why })?;
            least = least.min(margin);
            farthest = 2.0 * margin * (1.0 + 1e-9);
            // A hair under the margin, so that the clearance stays strictly above.
            let allowed = margin * (1.0 - 1e-9);
            if rest <= allowed {
                return Ok(Certificate {
                    margin: least,
                    states: self.counts.states - before,
                });
            }
            // The part [t, 1] moves at most `rest`; its sub-part [t, t + h] at most
            // `rest h / (1 - t)`. A shorter part's own bound may allow a longer step.
            let mut h = (1.0 - t) * allowed / rest;
            let rate = self.displacement_bound(&q, &self.space.interpolate(a, b, t + h)) / h;
            if rate > 0.0 {
                let longer = (allowed / rate).min(1.0 - t);
                let reach = self.displacement_bound(&q, &self.space.interpolate(a, b, t + longer));
                if reach <= allowed {
                    h = longer;
                }
            }
            t += h;
        }
    }
}
