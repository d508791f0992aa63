//! A solved elastica: sampled points, dense output, energy, curvature bound, loads.

use nalgebra::{Point2, Vector2};

use crate::loads::Loads;
use crate::taylor::{self, DenseStep, K, T, X, Y};

/// Which end conditions an [`Elastica`] satisfies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Variant {
    /// Clamped at the origin; free end at lateral position `delta` with tangent angle
    /// `phi`, its position along x free (zero end force along x).
    FreeEnd {
        /// Requested lateral position of the free end.
        delta: f64,
        /// Requested tangent angle of the free end (radians, any value).
        phi: f64,
    },
    /// Both ends held: far end at `(span, delta)` with tangent angle `phi`.
    Held {
        /// Requested local x of the far end.
        span: f64,
        /// Requested local y of the far end.
        delta: f64,
        /// Requested tangent angle of the far end (radians).
        phi: f64,
    },
}

/// The state of the curve at one arc length, from the dense output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    /// Position in the local frame.
    pub position: Point2<f64>,
    /// Tangent angle (radians, continuous along the curve, 0 at the clamp).
    pub angle: f64,
    /// Signed curvature `d angle / ds` (1 / length units).
    pub curvature: f64,
}

/// An equilibrium of the inextensible planar rod (the Euler elastica) of arc length
/// `length` and unit bending stiffness `EI`, clamped at the origin along +x.
///
/// Built by [`free_end`](crate::free_end) or [`held`](crate::held). Internally the
/// shape is the Taylor-series solution of the unit-length rod with base-wrench
/// coordinates `a = (a1, a2, a3)` (curvature at the clamp, and the clamp's reaction force),
/// scaled by `length`.
#[derive(Clone, Debug, PartialEq)]
pub struct Elastica {
    pub(crate) length: f64,
    pub(crate) variant: Variant,
    pub(crate) wrench: [f64; 3],
    pub(crate) steps: Vec<DenseStep>,
    /// End state of the unit rod `[x, y, c, s, k, theta]`.
    pub(crate) end: [f64; 6],
    pub(crate) points: Vec<Point2<f64>>,
    pub(crate) max_curvature: f64,
    pub(crate) iterations: usize,
    pub(crate) residual: f64,
}

/// [`taylor::horner`] of two series at the same `t`, side by side.
#[inline]
fn horner2(a: &taylor::Series, b: &taylor::Series, t: f64) -> [f64; 2] {
    let mut v = [a[taylor::ORDER], b[taylor::ORDER]];
    for n in (0..taylor::ORDER).rev() {
        v = [v[0] * t + a[n], v[1] * t + b[n]];
    }
    v
}

impl Elastica {
    /// Assembles a shape from a converged integration (`steps` on the unit rod).
    pub(crate) fn build(
        length: f64,
        variant: Variant,
        wrench: [f64; 3],
        mut steps: Vec<DenseStep>,
        end: [f64; 6],
        samples: usize,
        (iterations, residual): (usize, f64),
    ) -> Elastica {
        steps.shrink_to_fit();
        let mut points = Vec::with_capacity(samples);
        let last = (samples - 1) as f64;
        let mut j = 0;
        for i in 0..samples - 1 {
            let s = i as f64 / last;
            while j + 1 < steps.len() && steps[j + 1].s0 <= s {
                j += 1;
            }
            let st = &steps[j];
            let [x, y] = horner2(&st.series[0], &st.series[1], s - st.s0);
            points.push(Point2::new(length * x, length * y));
        }
        points.push(Point2::new(length * end[X], length * end[Y]));
        points[0] = Point2::origin();
        let force = wrench[1].hypot(wrench[2]);
        let mut sampled: f64 = 0.0;
        for st in &steps {
            // |kappa| at t = h q / 8, q = 0..=8 (Horner side by side for q = 1..=8).
            let k = &st.series[3];
            let ts: [f64; 8] = std::array::from_fn(|q| st.h * (q + 1) as f64 / 8.0);
            let mut v = [k[taylor::ORDER]; 8];
            for n in (0..taylor::ORDER).rev() {
                for (v, &t) in v.iter_mut().zip(&ts) {
                    *v = *v * t + k[n];
                }
            }
            sampled = v
                .iter()
                .fold(sampled.max(k[0].abs()), |m, v| m.max(v.abs()));
        }
        let between = sampled + steps.iter().fold(0.0f64, |m, st| m.max(st.h)) / 16.0 * force;
        let first_integral = (wrench[0] * wrench[0] - 2.0 * wrench[1] + 2.0 * force)
            .max(0.0)
            .sqrt();
        Elastica {
            length,
            variant,
            wrench,
            steps,
            end,
            points,
            max_curvature: between.min(first_integral) / length,
            iterations,
            residual,
        }
    }

    /// The rod's arc length.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Which problem this shape solves, with the requested end conditions.
    pub fn variant(&self) -> Variant {
        self.variant
    }

    /// Points uniform in arc length from `(0, 0)` to the tip (the last point is the
    /// integrated tip itself), in the local frame.
    pub fn points(&self) -> &[Point2<f64>] {
        &self.points
    }

    /// The tip's position (the end of the integration).
    pub fn tip(&self) -> Point2<f64> {
        *self.points.last().unwrap_or(&Point2::origin())
    }

    /// The tip's local x: the span (free along x for the free-end variant).
    pub fn span(&self) -> f64 {
        self.length * self.end[X]
    }

    /// The tip's tangent angle (radians).
    pub fn tip_angle(&self) -> f64 {
        self.end[T]
    }

    /// Curvature energy `CE = integral of kappa^2 ds` (strain energy is `EI / 2 * CE`).
    ///
    /// From the first integral `kappa^2 = a1^2 - 2 a2 + 2 (a2 cos theta + a3 sin theta)`
    /// (unit rod), integrated along the rod: `CE = (a1^2 - 2 a2 + 2 (a2 x1 + a3 y1)) /
    /// length`.
    pub fn curvature_energy(&self) -> f64 {
        let [a1, a2, a3] = self.wrench;
        (a1 * a1 - 2.0 * a2 + 2.0 * (a2 * self.end[X] + a3 * self.end[Y])) / self.length
    }

    /// An upper bound of `max |kappa|` along the rod (1 / length units): the largest
    /// `|kappa|` on a grid of 8 intervals per Taylor step plus half an interval times the
    /// bound `|a2, a3|` of `|kappa'|`, capped by the first integral's bound
    /// `sqrt(a1^2 - 2 a2 + 2 |(a2, a3)|)`. Use it for the chord gap `h^2 / 8 * max|kappa|`.
    pub fn max_curvature(&self) -> f64 {
        self.max_curvature
    }

    /// Base-wrench coordinates `a = (a1, a2, a3)` of the unit-length rod: `a1` the
    /// curvature at the clamp (`length * kappa(0)`), `(a2, a3)` the force the clamp exerts
    /// on the rod in units of `EI / length^2`. Bretl and McCarthy's chart.
    pub fn wrench(&self) -> [f64; 3] {
        self.wrench
    }

    /// The end-condition residual of the unit rod (max norm over position / length and
    /// angle) at which Newton's method stopped (at most 1e-12).
    pub fn residual(&self) -> f64 {
        self.residual
    }

    /// Taylor steps of the dense output (order-16 polynomials, one per step).
    pub fn taylor_steps(&self) -> usize {
        self.steps.len()
    }

    /// Newton iterations of the final corrector (the last continuation step).
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// The dense output at arc length `s` (clamped to `[0, length]`; NaN is read as 0):
    /// position, tangent angle and curvature, accurate to about 1e-12 relative to the
    /// length.
    pub fn at(&self, s: f64) -> CurvePoint {
        let u = if s.is_nan() {
            0.0
        } else {
            (s / self.length).clamp(0.0, 1.0)
        };
        let j = self
            .steps
            .partition_point(|st| st.s0 <= u)
            .saturating_sub(1)
            .min(self.steps.len().saturating_sub(1));
        let Some(st) = self.steps.get(j) else {
            return CurvePoint {
                position: Point2::origin(),
                angle: 0.0,
                curvature: 0.0,
            };
        };
        let t = u - st.s0;
        CurvePoint {
            position: Point2::new(
                self.length * taylor::horner(&st.series[0], t),
                self.length * taylor::horner(&st.series[1], t),
            ),
            angle: taylor::horner(&st.series[2], t),
            curvature: taylor::horner(&st.series[3], t) / self.length,
        }
    }

    /// Clamp reaction and far-end load, in units of `EI / length^2` (forces) and
    /// `EI / length` (moments).
    pub fn loads(&self) -> Loads {
        let [a1, a2, a3] = self.wrench;
        Loads {
            clamp_force: Vector2::new(a2, a3),
            clamp_moment: -a1,
            tip_force: Vector2::new(-a2, -a3),
            tip_moment: self.end[K],
        }
    }
}
