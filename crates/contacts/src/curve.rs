//! The piecewise curve every model here produces, in dimensionless form.
//!
//! With `u = x / L` and `v(x) = L w(u)`, the curve is, on segment `k` (between knots
//! `u_k` and `u_{k+1}`),
//!
//! `w(u) = T(u) + c0 + c1 t + c2 t^2 + c3 t^3`, `t = u - u_k`,
//!
//! where `T(u) = -(A1 sin(2 pi u) + A2 cos(2 pi u)) / (2 pi)^2` is the distributed-moment
//! (Fourier) part, zero for polynomial families. Then `v' = w'(u)`, `v'' = w''(u) / L`,
//! `v''' = w'''(u) / L^2`.

use std::f64::consts::TAU;

use beam::quadrature::{self, NODES_PER_PANEL};

use crate::store::Small;
use crate::trig;

/// Knots stored inline (4 supports plus the two ends) before spilling to the heap.
pub(crate) const INLINE_KNOTS: usize = 6;
/// Knot storage.
pub(crate) type Knots = Small<f64, INLINE_KNOTS>;
/// Segment polynomial storage.
pub(crate) type Polys = Small<[f64; 4], { INLINE_KNOTS - 1 }>;

/// Largest `panel width * max|w''|` (dimensionless) allowed per 16-node panel.
///
/// The integrands here (arc length, curvature energy) are smooth on each segment between
/// supports but, for strongly bent shapes, have complex singularities near the real axis
/// at a distance of about `1 / max|w''|` (w the dimensionless deflection): where the
/// slope `w'` reaches `+-i`. A panel whose width times the segment's `max|w''|` stays
/// below this keeps those singularities outside a Bernstein ellipse of parameter about
/// 3.5, so the 16-node rule errs by about `3.5^-32`, below rounding.
const RATE_PER_PANEL: f64 = 1.2;
/// Most panels per segment (beyond this, slopes are near vertical and the graph
/// description itself is breaking down).
const MAX_PANELS: usize = 512;

/// The number of panels for an interval of width `h` on which `|w''| <= rate`.
fn panels(h: f64, rate: f64) -> usize {
    let p = (h * rate / RATE_PER_PANEL).ceil();
    if p.is_nan() || p <= 1.0 {
        1
    } else if p >= MAX_PANELS as f64 {
        MAX_PANELS
    } else {
        p as usize
    }
}

/// A piecewise curve `w(u)` on `[0, 1]` scaled by the span `L`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Curve {
    /// `L`.
    pub span: f64,
    /// `[A1, A2]`: `w''` contains `A1 sin(2 pi u) + A2 cos(2 pi u)`.
    pub trig: [f64; 2],
    /// Knots `0 = u_0 < u_1 < ... < u_N = 1` (dimensionless).
    pub knots: Knots,
    /// Polynomial part of segment `k` in `t = u - u_k`: `[c0, c1, c2, c3]`.
    pub polys: Polys,
}

/// `[T, T', T'', T''']` at `u` from `sin(2 pi u)`, `cos(2 pi u)`.
#[inline(always)]
pub(crate) fn trig_part(trig: [f64; 2], sin: f64, cos: f64) -> [f64; 4] {
    let [a1, a2] = trig;
    let s = a1 * sin + a2 * cos;
    let c = a1 * cos - a2 * sin;
    [-s / (TAU * TAU), -c / TAU, s, TAU * c]
}

pub(crate) use crate::trig::sin_cos_tau;

impl Curve {
    /// Whether the curve has a distributed-moment (trigonometric) part.
    #[inline]
    pub fn has_trig(&self) -> bool {
        self.trig != [0.0, 0.0]
    }

    /// Number of segments.
    pub fn segments(&self) -> usize {
        self.polys.len()
    }

    /// The segment containing `u` (the right one at an interior knot; the last at `u >= 1`).
    #[inline]
    pub fn segment_of(&self, u: f64) -> usize {
        let inner = &self.knots[1..self.knots.len() - 1];
        inner.partition_point(|&k| k <= u)
    }

    /// `[w, w', w'', w''']` of segment `k`'s formula at `u` (extrapolated outside it).
    #[inline]
    pub fn w_piece(&self, k: usize, u: f64) -> [f64; 4] {
        let (sin, cos) = if self.has_trig() {
            sin_cos_tau(u)
        } else {
            (0.0, 1.0)
        };
        self.w_piece_with(k, u, sin, cos)
    }

    /// As [`Curve::w_piece`] with `sin(2 pi u)`, `cos(2 pi u)` given.
    #[inline(always)]
    pub fn w_piece_with(&self, k: usize, u: f64, sin: f64, cos: f64) -> [f64; 4] {
        let [c0, c1, c2, c3] = self.polys[k];
        let t = u - self.knots[k];
        let p = [
            c0 + t * (c1 + t * (c2 + t * c3)),
            c1 + t * (2.0 * c2 + 3.0 * c3 * t),
            2.0 * c2 + 6.0 * c3 * t,
            6.0 * c3,
        ];
        if self.has_trig() {
            let q = trig_part(self.trig, sin, cos);
            [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3]]
        } else {
            p
        }
    }

    /// `[v, v', v'', v''']` of segment `k`'s formula at local `x`.
    pub fn v_piece(&self, k: usize, x: f64) -> [f64; 4] {
        let l = self.span;
        let [w0, w1, w2, w3] = self.w_piece(k, x / l);
        [l * w0, w1, w2 / l, w3 / (l * l)]
    }

    /// `[v, v', v'', v''']` at local `x` (right limits at supports).
    pub fn v_at(&self, x: f64) -> [f64; 4] {
        self.v_piece(self.segment_of(x / self.span), x)
    }

    /// A cheap upper bound of `|w''|` on segment `k`. With a trigonometric part, the
    /// smaller of `max|linear part| + amplitude` and `max(|w''(ends)|) + h^2 / 8 *
    /// (2 pi)^2 amplitude` (the linear part has no second derivative, so `w''`'s second
    /// derivative is bounded by `(2 pi)^2` times the amplitude).
    #[inline]
    pub fn w2_bound(&self, k: usize) -> f64 {
        let [_, _, c2, c3] = self.polys[k];
        let (lo, hi) = (self.knots[k], self.knots[k + 1]);
        let h = hi - lo;
        let linear = (2.0 * c2).abs().max((2.0 * c2 + 6.0 * c3 * h).abs());
        if !self.has_trig() {
            return linear;
        }
        let amplitude = (self.trig[0] * self.trig[0] + self.trig[1] * self.trig[1]).sqrt();
        let ends = self.w_piece(k, lo)[2]
            .abs()
            .max(self.w_piece(k, hi)[2].abs());
        (linear + amplitude).min(ends + h * h / 8.0 * TAU * TAU * amplitude)
    }

    /// The exact maximum of `|w''|` on segment `k` (ends and interior critical points).
    pub fn w2_max(&self, k: usize) -> f64 {
        let (lo, hi) = (self.knots[k], self.knots[k + 1]);
        let mut best = self.w_piece(k, lo)[2]
            .abs()
            .max(self.w_piece(k, hi)[2].abs());
        let [a1, a2] = self.trig;
        let amplitude = a1.hypot(a2);
        let c3 = self.polys[k][3];
        if amplitude > 0.0 {
            // w''' = 2 pi amplitude cos(theta + psi) + 6 c3 = 0 with theta = 2 pi u.
            let c = -6.0 * c3 / (TAU * amplitude);
            if c.abs() <= 1.0 {
                let psi = a2.atan2(a1);
                let (t_lo, t_hi) = (TAU * lo, TAU * hi);
                for root in [c.acos(), -c.acos()] {
                    let theta0 = root - psi;
                    let first = ((t_lo - theta0) / TAU).ceil() as i64;
                    let last = ((t_hi - theta0) / TAU).floor() as i64;
                    for m in first..=last.min(first + 2) {
                        let u = ((theta0 + TAU * m as f64) / TAU).clamp(lo, hi);
                        best = best.max(self.w_piece(k, u)[2].abs());
                    }
                }
            }
        }
        best
    }

    /// `integral over segment k of f(w', w'')`, with panels fine enough for the arc length
    /// and curvature energy integrands.
    ///
    /// The trigonometric part needs `sin, cos(2 pi u)` at every node. With the nodes in
    /// pairs `c +- h d_j` about each panel centre `c`, the angle-addition formulas give
    /// them from `sin, cos(2 pi h d_j)` (8 per segment) and `sin, cos(2 pi c)` (advanced
    /// from panel to panel by a rotation through `2 pi h`): 10 evaluations per segment
    /// instead of 16 per panel. Fixed order of operations: deterministic.
    #[inline]
    fn integrate_segment(&self, k: usize, f: impl Fn(f64, f64) -> f64) -> f64 {
        let (lo, hi) = (self.knots[k], self.knots[k + 1]);
        let panels = panels(hi - lo, self.w2_bound(k));
        let (nodes, weights) = quadrature::unit_rule();
        let [_, c1, c2, c3] = self.polys[k];
        let uk = self.knots[k];
        if !self.has_trig() {
            // w' and w'' are polynomials in t = u - u_k.
            let h = (hi - lo) / panels as f64;
            let mut total = 0.0;
            for p in 0..panels {
                let start = lo + h * p as f64 - uk;
                let mut sum = 0.0;
                for (&x, &w) in nodes.iter().zip(weights) {
                    let t = start + h * x;
                    sum += w * f(c1 + t * (2.0 * c2 + 3.0 * c3 * t), 2.0 * c2 + 6.0 * c3 * t);
                }
                total += h * sum;
            }
            return total;
        }
        let h = (hi - lo) / panels as f64;
        let mut offsets = [(0.0, 0.0, 0.0, 0.0); NODES_PER_PANEL / 2];
        for (i, o) in offsets.iter_mut().enumerate() {
            let d = h * (0.5 - nodes[i]);
            let (s, c) = trig::sin_cos(TAU * d);
            *o = (d, s, c, weights[i]);
        }
        let (step_sin, step_cos) = trig::sin_cos(TAU * h);
        let (mut sc, mut cc) = sin_cos_tau(lo + 0.5 * h);
        let mut total = 0.0;
        for p in 0..panels {
            let centre = lo + h * (p as f64 + 0.5);
            let mut sum = 0.0;
            for &(d, sd, cd, w) in &offsets {
                for (u, sin, cos) in [
                    (centre - d, sc * cd - cc * sd, cc * cd + sc * sd),
                    (centre + d, sc * cd + cc * sd, cc * cd - sc * sd),
                ] {
                    let t = u - uk;
                    let q = trig_part(self.trig, sin, cos);
                    let w1 = c1 + t * (2.0 * c2 + 3.0 * c3 * t) + q[1];
                    let w2 = 2.0 * c2 + 6.0 * c3 * t + q[2];
                    sum += w * f(w1, w2);
                }
            }
            total += h * sum;
            (sc, cc) = (sc * step_cos + cc * step_sin, cc * step_cos - sc * step_sin);
        }
        total
    }

    /// Arc length `integral_0^L sqrt(1 + v'^2) dx`.
    pub fn arc_length(&self) -> f64 {
        let sum: f64 = (0..self.segments())
            .map(|k| self.integrate_segment(k, |w1, _| (1.0 + w1 * w1).sqrt()))
            .sum();
        self.span * sum
    }

    /// Curvature energy `integral kappa^2 ds = integral v''^2 / (1 + v'^2)^(5/2) dx`.
    pub fn curvature_energy(&self) -> f64 {
        let sum: f64 = (0..self.segments())
            .map(|k| {
                self.integrate_segment(k, |w1, w2| {
                    let r = 1.0 + w1 * w1;
                    w2 * w2 / (r * r * r.sqrt())
                })
            })
            .sum();
        sum / self.span
    }

    /// Small-slope energy `integral v''^2 dx`: exact (up to rounding) with one 16-node
    /// panel per segment, as `w''^2` is a polynomial of degree 2 plus trigonometric terms
    /// of frequency at most `4 pi` on segments no longer than 1.
    pub fn small_slope_energy(&self) -> f64 {
        let sum: f64 = (0..self.segments())
            .map(|k| {
                let (lo, hi) = (self.knots[k], self.knots[k + 1]);
                quadrature::integrate(lo, hi, 1, |u| self.w_piece(k, u)[2].powi(2))
            })
            .sum();
        sum / self.span
    }

    /// Exact `max |v''|` over the curve.
    pub fn max_second_derivative(&self) -> f64 {
        (0..self.segments())
            .map(|k| self.w2_max(k))
            .fold(0.0, f64::max)
            / self.span
    }

    /// A rigorous upper bound of `max |w|` over `[0, 1]`: the largest `|w|` on a grid of
    /// `m` steps per segment plus `h^2 / 8 max|w''|` (how far a function can exceed the
    /// chord of two grid points).
    pub fn w_abs_bound(&self, m: usize) -> f64 {
        self.grid_bound(m, |p| p[0].abs(), |k, h| h * h / 8.0 * self.w2_max(k))
    }

    /// A rigorous upper bound of `max |w'|` over `[0, 1]`: grid maximum plus
    /// `h / 2 max|w''|`.
    pub fn w1_abs_bound(&self, m: usize) -> f64 {
        self.grid_bound(m, |p| p[1].abs(), |k, h| h / 2.0 * self.w2_max(k))
    }

    fn grid_bound(
        &self,
        m: usize,
        value: impl Fn([f64; 4]) -> f64,
        slack: impl Fn(usize, f64) -> f64,
    ) -> f64 {
        let mut best: f64 = 0.0;
        for k in 0..self.segments() {
            let (lo, hi) = (self.knots[k], self.knots[k + 1]);
            let h = (hi - lo) / m as f64;
            let grid = (0..=m)
                .map(|i| value(self.w_piece(k, lo + h * i as f64)))
                .fold(0.0, f64::max);
            best = best.max(grid + slack(k, h));
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_follow_the_rate() {
        assert_eq!(panels(1.0, 0.0), 1);
        assert_eq!(panels(1.0, f64::NAN), 1);
        assert_eq!(panels(1.0, f64::INFINITY), MAX_PANELS);
        assert_eq!(panels(1.0, 2.5), 3);
        assert_eq!(panels(0.5, 2.5), 2);
    }
}
