//! The analytic beams (Koh-Liu and cubic) as a [`ShapeModel`]: graphs `y = v(x)` over the
//! local x axis, sampled at points uniform in x from precomputed tables.

use std::f64::consts::FRAC_PI_2;

use super::{Equilibrium, Loads, MotionBound, NoBound, Sampled, ShapeModel};
use crate::geometry::Point;
use crate::model::ShapeError;
use crate::space::{Config, Interval};
use beam::{Beam, BeamModel, Shape, ShapeSampler, Spacing};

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
        beam::quadrature::rule(model, 0);
        Ok(GraphModel {
            beam: Beam::new(model, length, extensible)?,
            sampler: ShapeSampler::new(model, samples)?,
        })
    }

    /// The object's beam (model, length, extensibility).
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
        Ok(self
            .beam
            .shape(q.delta, q.phi)?
            .points(points, Spacing::UniformArcLength)?)
    }

    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        Ok(self.beam.shape(q.delta, q.phi)?.curvature_energy())
    }

    /// A point is `(L u, delta f1(u) + tan(phi) L f2(u))` for its `u = x / L`. Over the
    /// change its x moves at most `|dL|` and its y at most `|d delta| (max f1 = 1) + (L |d
    /// tan phi| + |tan phi| |dL|) max|f2|`, so the point at most the hypotenuse of the
    /// two. Along it `|delta| <= delta_m` and `|phi| <= phi_m` (the larger ends: both
    /// change linearly), so `|d tan phi| <= |dphi| (1 + tan^2 phi_m)`.
    ///
    /// For an inextensible object the span follows from `arc(L, delta, s) = length`, with
    /// `arc = integral sqrt(L^2 + p^2) du` and `p = delta f1' + s L f2'`: `d arc / d delta
    /// = integral f1' p / r` and `d arc / ds = integral L f2' p / r` (`r` the root), where
    /// `|p| / r <= sigma = P / sqrt(L_lo^2 + P^2)`, `P = delta_m max|f1'| + tan(phi_m)
    /// length` (`max|f2'| = 1`, `L <= length`) and `L_lo = (length - delta_m) / (1 +
    /// tan(phi_m) integral |f2'|)` (from `length <= L + |delta| + |s| L integral |f2'|`).
    /// With `integral |f1'| = 1` and `d arc / dL >= (length - |delta|) / L` by convexity,
    /// `|dL| <= sigma (|d delta| + length integral |f2'| |ds|) length / (length -
    /// delta_m)`: a nearly straight object barely changes its span. The reach is the arc
    /// length, or `L + delta_m + tan(phi_m) L max|f2|` when extensible.
    /// (`tests/motion_validity.rs` checks the bound against dense sampling.)
    #[inline]
    fn motion_bound(&self, a: &Config, b: &Config) -> Result<MotionBound, NoBound> {
        let l = self.beam.length();
        let d_delta = (b.delta - a.delta).abs();
        let delta_max = a.delta.abs().max(b.delta.abs());
        let slope_max = a.phi.abs().max(b.phi.abs()).tan();
        let d_slope = (b.phi - a.phi).abs() * (1.0 + slope_max * slope_max);
        let model = self.beam.model();
        let (f2_max, f2_variation) = model.slope_basis_bounds();
        let (reach, d_span) = if self.beam.extensible() {
            (l + delta_max + slope_max * l * f2_max, 0.0)
        } else {
            let p_max = delta_max * model.max_deflection_basis_slope() + slope_max * l;
            let span_low = (l - delta_max) / (1.0 + slope_max * f2_variation);
            let sigma = p_max / span_low.hypot(p_max);
            (
                l,
                sigma * (d_delta + l * f2_variation * d_slope) * l / (l - delta_max),
            )
        };
        Ok(MotionBound {
            reach,
            travel: d_span.hypot(d_delta + (l * d_slope + slope_max * d_span) * f2_max),
        })
    }

    /// The small-deflection loads: moment `EI v''`, shear `EI v'''` at both ends.
    fn equilibrium(&self, q: &Config) -> Result<Equilibrium, ShapeError> {
        let shape = self.beam.shape(q.delta, q.phi)?;
        let l = shape.span();
        let ([_, _, m0], [_, _, m1]) = (shape.derivatives(0.0), shape.derivatives(l));
        let (v0, v1) = (shape.third_derivative(0.0), shape.third_derivative(l));
        Ok(Equilibrium {
            span: l,
            arc_length: shape.arc_length(),
            energy: shape.curvature_energy(),
            loads: Loads {
                clamp_force: [0.0, v0],
                clamp_moment: -m0,
                tip_force: [0.0, -v1],
                tip_moment: m1,
            },
            stability: None,
        })
    }

    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError> {
        for phi in [phi.min, phi.max] {
            if phi.abs() >= FRAC_PI_2 {
                return Err(ShapeError::Beam(beam::BeamError::SlopeOutOfRange { phi }));
            }
        }
        if !self.beam.extensible() {
            for delta in [delta.min, delta.max] {
                if delta.abs() >= self.beam.length() {
                    return Err(ShapeError::Beam(beam::BeamError::DeflectionUnreachable {
                        delta,
                        length: self.beam.length(),
                    }));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Pure deformation changes (the clamp fixed, so local and world displacements are
    /// the same), up to the ranges' limits, for both models and both span rules: no
    /// sample of a dense sampling moves farther than the travel bound over any part.
    #[test]
    fn the_travel_bound_holds_for_deformation_changes_up_to_the_range_limits() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let (mut ratio, mut parts) = (0.0, 0);
        for model in BeamModel::ALL {
            for (length, extensible) in [(1.0, false), (0.8, false), (1.3, true)] {
                let graph = GraphModel::new(model, length, extensible, 257).unwrap();
                let at = |delta: f64, phi: f64| Config {
                    x: 0.3,
                    y: -0.2,
                    theta: 0.7,
                    span: length,
                    delta,
                    phi,
                };
                for _ in 0..150 {
                    let limit = rng.random_range(0.3..0.95) * length;
                    let slope = rng.random_range(0.3..1.45);
                    let a = at(
                        rng.random_range(-limit..limit),
                        rng.random_range(-slope..slope),
                    );
                    // Long changes, and the short ones certification takes steps over.
                    let reach = if rng.random_bool(0.5) { 1.0 } else { 0.05 };
                    let b = at(
                        (a.delta + rng.random_range(-reach..reach) * limit).clamp(-limit, limit),
                        (a.phi + rng.random_range(-reach..reach) * slope).clamp(-slope, slope),
                    );
                    let steps = 200;
                    let lerp = |t: f64| {
                        at(
                            a.delta + t * (b.delta - a.delta),
                            a.phi + t * (b.phi - a.phi),
                        )
                    };
                    let curves: Vec<Vec<Point>> = (0..=steps)
                        .map(|k| {
                            let mut points = Vec::new();
                            graph
                                .sample_into(&lerp(k as f64 / steps as f64), &mut points)
                                .unwrap();
                            points
                        })
                        .collect();
                    let (i, j) = (rng.random_range(0..steps / 2), steps);
                    for (i, j) in [(0, steps), (i, j), (i, i + 1 + i / 3)] {
                        let bound = graph
                            .motion_bound(
                                &lerp(i as f64 / steps as f64),
                                &lerp(j as f64 / steps as f64),
                            )
                            .unwrap()
                            .travel;
                        let moved = (i..=j)
                            .flat_map(|k| curves[i].iter().zip(&curves[k]))
                            .map(|(p, q)| (p - q).norm())
                            .fold(0.0, f64::max);
                        assert!(
                            moved <= bound * (1.0 + 1e-9) + 1e-15,
                            "{model} length {length} extensible {extensible}: {a:?} -> {b:?} \
                             part [{i}, {j}] moved {moved} > {bound}"
                        );
                        if moved > 0.0 {
                            ratio += bound / moved;
                            parts += 1;
                        }
                    }
                }
            }
        }
        println!(
            "travel bound / largest move, mean over {parts} parts: {:.2}",
            ratio / parts as f64
        );
    }
}
