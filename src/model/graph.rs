//! The analytic beams (Koh-Liu and cubic) as a [`ShapeModel`]: graphs `y = v(x)` over the
//! local x axis, sampled at points uniform in x from precomputed tables.

use std::f64::consts::FRAC_PI_2;

use super::{MotionBound, Sampled, ShapeModel};
use crate::beam::{Beam, BeamModel, Shape, ShapeError, ShapeSampler, Spacing};
use crate::geometry::Point;
use crate::space::{Config, Interval};

/// A graph beam of one object: its [`Beam`] and a sampler of its sample count.
#[derive(Debug, Clone)]
pub struct GraphModel {
    beam: Beam,
    sampler: ShapeSampler,
}

impl GraphModel {
    /// # Errors
    /// An unusable `length`, or fewer than 2 `samples`.
    pub fn new(
        model: BeamModel,
        length: f64,
        extensible: bool,
        samples: usize,
    ) -> Result<GraphModel, ShapeError> {
        // Builds the model's quadrature tables now (once per process, on first use), so
        // that no check pays for them.
        crate::beam::quadrature::rule(model, 0);
        Ok(GraphModel {
            beam: Beam::new(model, length, extensible)?,
            sampler: ShapeSampler::new(model, samples)?,
        })
    }

    pub fn beam(&self) -> &Beam {
        &self.beam
    }

    /// `shape`'s sample points (one of this model's shapes), as
    /// [`ShapeModel::sample_into`] gives them.
    pub fn sample_shape(&self, shape: &Shape, out: &mut Vec<Point>) {
        self.sampler.sample_into(shape, out);
    }

    /// How far `shape`'s curve strays from the polyline through its samples: the chord
    /// gap `dx^2 / 8 max|v''|`.
    fn sampled(&self, shape: &Shape) -> Sampled {
        let dx = shape.span() / (self.sampler.samples() - 1) as f64;
        Sampled {
            chord_gap: dx * dx / 8.0 * shape.max_second_derivative(),
        }
    }
}

impl ShapeModel for GraphModel {
    fn samples(&self) -> usize {
        self.sampler.samples()
    }

    /// Points uniform in x; the chord gap is `dx^2 / 8 max|v''|` (the error of linear
    /// interpolation of `v`, which bounds the distance to the chord).
    #[inline]
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError> {
        let shape = self.beam.shape(q.delta, q.phi)?;
        self.sampler.sample_into(&shape, out);
        Ok(self.sampled(&shape))
    }

    /// Sampled and placed in one pass (the hot path of every state check).
    fn sample_placed_into(
        &self,
        q: &Config,
        _local: &mut Vec<Point>,
        world: &mut Vec<Point>,
    ) -> Result<Sampled, ShapeError> {
        let shape = self.beam.shape(q.delta, q.phi)?;
        self.sampler
            .sample_placed_into(&shape, (q.x, q.y), q.theta.sin_cos(), world);
        Ok(self.sampled(&shape))
    }

    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError> {
        self.beam
            .shape(q.delta, q.phi)?
            .points(points, Spacing::UniformArcLength)
    }

    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        Ok(self.beam.shape(q.delta, q.phi)?.curvature_energy())
    }

    /// A point is `(L u, delta f1(u) + tan(phi) L f2(u))` for its `u = x / L`. Over the
    /// change it moves at most `|dL| + |d delta| (max f1 = 1) + (L |d tan phi| + |tan phi|
    /// |dL|) max|f2|`. Along it `|delta| <= delta_m` and `|phi| <= phi_m` (the larger
    /// ends: both change linearly), so `|d tan phi| <= |dphi| (1 + tan^2 phi_m)`. For an
    /// inextensible object the span follows from `arc(L, delta, s) = length`:
    /// `|d arc / d delta| <= integral |f1'| = 1`, `|d arc / ds| <= L integral |f2'|`, and
    /// `d arc / dL >= (length - |delta|) / L` by convexity, so `|dL| <= (|d delta| +
    /// length integral |f2'| |ds|) length / (length - delta_m)`. The reach is the arc
    /// length, or `L + delta_m + tan(phi_m) L max|f2|` when extensible.
    /// (`tests/motion_validity.rs` checks the bound against dense sampling.)
    #[inline]
    fn motion_bound(&self, a: &Config, b: &Config) -> MotionBound {
        let l = self.beam.length();
        let d_delta = (b.delta - a.delta).abs();
        let delta_max = a.delta.abs().max(b.delta.abs());
        let slope_max = a.phi.abs().max(b.phi.abs()).tan();
        let d_slope = (b.phi - a.phi).abs() * (1.0 + slope_max * slope_max);
        let (f2_max, f2_variation) = self.beam.model().slope_basis_bounds();
        let (reach, d_span) = if self.beam.extensible() {
            (l + delta_max + slope_max * l * f2_max, 0.0)
        } else {
            (
                l,
                (d_delta + l * f2_variation * d_slope) * l / (l - delta_max),
            )
        };
        MotionBound {
            reach,
            travel: d_span + d_delta + (l * d_slope + slope_max * d_span) * f2_max,
        }
    }

    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError> {
        for phi in [phi.min, phi.max] {
            if phi.abs() >= FRAC_PI_2 {
                return Err(ShapeError::SlopeOutOfRange { phi });
            }
        }
        if !self.beam.extensible() {
            for delta in [delta.min, delta.max] {
                if delta.abs() >= self.beam.length() {
                    return Err(ShapeError::DeflectionUnreachable {
                        delta,
                        length: self.beam.length(),
                    });
                }
            }
        }
        Ok(())
    }
}
