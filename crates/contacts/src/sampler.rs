//! Points of a shape at uniform steps of the local x, and the interface every shape here
//! shares.

use std::f64::consts::TAU;

use nalgebra::Point2;

use crate::curve::{Curve, sin_cos_tau};
use crate::error::{ContactError, MAX_SAMPLES};

/// What every contact shape provides (supported beams and surface contacts alike).
pub trait Shape {
    /// `L`: the local x of the free end.
    fn span(&self) -> f64;
    /// `[v, v', v'']` at local `x` (right limits at supports and contact points; `x` is
    /// clamped to `[0, L]`, NaN read as 0).
    fn derivatives(&self, x: f64) -> [f64; 3];
    /// Arc length `integral_0^L sqrt(1 + v'^2) dx`.
    fn arc_length(&self) -> f64;
    /// Curvature energy `CE = integral kappa^2 ds`, exact curvature.
    fn curvature_energy(&self) -> f64;
    /// Small-slope energy `integral_0^L v''^2 dx`.
    fn small_slope_energy(&self) -> f64;
    /// `max |v''|` over the curve (exact up to rounding): the chord of two samples `dx`
    /// apart strays at most `dx^2 / 8 * max|v''|` from the curve.
    fn max_second_derivative(&self) -> f64;
    /// Replaces `out` with the sampler's points of the curve, first `(0, 0)`, last
    /// `(L, delta)`.
    fn sample_into(&self, sampler: &Sampler, out: &mut Vec<Point2<f64>>);

    /// `samples` points uniform in x from `(0, 0)` to `(L, delta)`.
    ///
    /// # Errors
    /// [`ContactError::TooFewSamples`] when `samples < 2`, [`ContactError::TooManySamples`]
    /// above [`MAX_SAMPLES`].
    fn points(&self, samples: usize) -> Result<Vec<Point2<f64>>, ContactError> {
        let sampler = Sampler::new(samples)?;
        let mut out = Vec::with_capacity(samples);
        self.sample_into(&sampler, &mut out);
        Ok(out)
    }
}

/// Tables for sampling shapes at `n` points uniform in x: `u_i = i / (n - 1)` and
/// `sin(2 pi u_i)`, `cos(2 pi u_i)` (the Fourier family's period is the span, so the
/// trigonometric values do not depend on `L`, only on `n`).
#[derive(Debug, Clone, PartialEq)]
pub struct Sampler {
    u: Vec<f64>,
    sin: Vec<f64>,
    cos: Vec<f64>,
}

impl Sampler {
    /// # Errors
    /// [`ContactError::TooFewSamples`] when `samples < 2`, [`ContactError::TooManySamples`]
    /// above [`MAX_SAMPLES`].
    pub fn new(samples: usize) -> Result<Sampler, ContactError> {
        if samples < 2 {
            return Err(ContactError::TooFewSamples(samples));
        }
        if samples > MAX_SAMPLES {
            return Err(ContactError::TooManySamples(samples));
        }
        let last = (samples - 1) as f64;
        let u: Vec<f64> = (0..samples).map(|i| i as f64 / last).collect();
        let (sin, cos) = u.iter().map(|&u| sin_cos_tau(u)).unzip();
        Ok(Sampler { u, sin, cos })
    }

    /// Number of points.
    pub fn samples(&self) -> usize {
        self.u.len()
    }

    /// The abscissae `u_i = x_i / L`.
    pub fn abscissae(&self) -> &[f64] {
        &self.u
    }

    /// Samples `curve` (whose trigonometric period is its span) into `out`, the last
    /// point exactly `(L, delta)`. Segment by segment, so the inner loop is a plain
    /// polynomial (plus table-driven trigonometric) evaluation.
    #[inline]
    pub(crate) fn sample_curve(&self, curve: &Curve, delta: f64, out: &mut Vec<Point2<f64>>) {
        out.clear();
        out.reserve(self.u.len());
        let l = curve.span;
        let knots: &[f64] = &curve.knots;
        let polys: &[[f64; 4]] = &curve.polys;
        let segments = polys.len();
        let [a1, a2] = curve.trig;
        let (b1, b2) = (a1 / (TAU * TAU), a2 / (TAU * TAU));
        let mut start = 0;
        for (k, &[c0, c1, c2, c3]) in polys.iter().enumerate() {
            let end = if k + 1 == segments {
                self.u.len()
            } else {
                start + self.u[start..].partition_point(|&u| u < knots[k + 1])
            };
            let uk = knots[k];
            let range = start..end;
            let points = self.u[range.clone()].iter().map(move |&u| {
                let t = u - uk;
                (u, c0 + t * (c1 + t * (c2 + t * c3)))
            });
            if curve.has_trig() {
                out.extend(
                    points
                        .zip(&self.sin[range.clone()])
                        .zip(&self.cos[range])
                        .map(|(((u, w), &s), &c)| Point2::new(l * u, l * (w - b1 * s - b2 * c))),
                );
            } else {
                out.extend(points.map(|(u, w)| Point2::new(l * u, l * w)));
            }
            start = end;
        }
        if let Some(p) = out.last_mut() {
            *p = Point2::new(l, delta);
        }
    }
}
