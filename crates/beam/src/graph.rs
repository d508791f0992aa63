//! What the analytic graphs ([`Shape`](crate::Shape), [`NullSpaceBeam`](crate::NullSpaceBeam))
//! share: the arc length between two abscissae, its inversion, and points at equal steps
//! of arc length.

use crate::plane::Point;
use crate::quadrature;

/// A graph `y = v(x)` on `[0, span]` from `(0, 0)` to `(span, delta)`.
pub(crate) trait Graph {
    /// `L`.
    fn span(&self) -> f64;
    /// `v(L)`.
    fn end_deflection(&self) -> f64;
    /// The level of the composite rule that integrates the whole curve's arc length.
    fn level(&self) -> usize;
    /// `v(x)`.
    fn deflection_at(&self, x: f64) -> f64;
    /// `v'(x)`.
    fn slope_at(&self, x: f64) -> f64;
    /// The whole curve's arc length.
    fn whole_arc_length(&self) -> f64;

    /// Arc length from `x = a` to `x = b`, with panels as fine as the whole-curve rule.
    fn arc_length_between(&self, a: f64, b: f64) -> f64 {
        let panels = (((b - a).abs() / self.span()) * (1u64 << self.level()) as f64)
            .ceil()
            .max(1.0);
        let mut total = 0.0;
        quadrature::for_each_node(a, b, panels as usize, |x, w| {
            let slope = self.slope_at(x);
            total += w * (1.0 + slope * slope).sqrt();
        });
        total
    }

    /// The local x at which the arc length from the clamped end is `s` (clamped to the
    /// curve), starting from a known point `(x0, s0)` before `s`, by Newton's method on
    /// `s(x)`, whose derivative `sqrt(1 + v'^2) >= 1`.
    fn x_at_arc_length_from(&self, x0: f64, s0: f64, s: f64) -> f64 {
        let span = self.span();
        let mut x = x0 + (s - s0);
        for _ in 0..60 {
            x = x.clamp(x0, span);
            let slope = self.slope_at(x);
            let step = (s0 + self.arc_length_between(x0, x) - s) / (1.0 + slope * slope).sqrt();
            x -= step;
            if step.abs() <= 1e-15 * span {
                break;
            }
        }
        x.clamp(x0, span)
    }

    /// `samples >= 2` points at equal steps of arc length, from `(0, 0)` to `(L, delta)`.
    fn points_by_arc_length(&self, samples: usize) -> Vec<Point> {
        let mut points = Vec::with_capacity(samples);
        let step = self.whole_arc_length() / (samples - 1) as f64;
        let (mut x, mut s) = (0.0, 0.0);
        points.push(Point::origin());
        for i in 1..samples - 1 {
            let target = step * i as f64;
            x = self.x_at_arc_length_from(x, s, target);
            s = target;
            points.push(Point::new(x, self.deflection_at(x)));
        }
        points.push(Point::new(self.span(), self.end_deflection()));
        points
    }
}
