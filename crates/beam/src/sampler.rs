//! Sample points of shapes: uniform in local x from precomputed basis tables (the hot
//! path), or at equal steps of arc length.

use crate::error::BeamError;
use crate::graph::Graph;
use crate::model::BeamModel;
use crate::plane::{Point, place};
use crate::shape::Shape;

/// How sample points are spread along a curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Spacing {
    /// Equal steps in the local x (the fast path: precomputed tables).
    #[default]
    UniformX,
    /// Equal steps of arc length (Newton inversion of the arc length, slower).
    UniformArcLength,
}

/// Samples shapes of one model at `K` points uniform in local x, from tables of the basis
/// functions built once, so that sampling costs two multiply-adds per point.
///
/// # Example
/// ```
/// use beam::{Beam, BeamModel, ShapeSampler};
/// let beam = Beam::new(BeamModel::Cubic, 1.0, true).unwrap();
/// let sampler = ShapeSampler::new(BeamModel::Cubic, 64).unwrap();
/// let mut points = Vec::new();
/// sampler.sample_into(&beam.shape(0.2, 0.1).unwrap(), &mut points);
/// assert_eq!(points.len(), 64);
/// assert_eq!((points[63].x, points[63].y), (1.0, 0.2));
/// ```
#[derive(Debug, Clone)]
pub struct ShapeSampler {
    model: BeamModel,
    u: Vec<f64>,
    f1: Vec<f64>,
    f2: Vec<f64>,
}

impl ShapeSampler {
    /// The sampler of shapes of `model` at `samples` points `u_i = i / (samples - 1)`.
    ///
    /// # Errors
    /// [`BeamError::TooFewSamples`] when `samples < 2`.
    pub fn new(model: BeamModel, samples: usize) -> Result<ShapeSampler, BeamError> {
        if samples < 2 {
            return Err(BeamError::TooFewSamples(samples));
        }
        let last = (samples - 1) as f64;
        let u: Vec<f64> = (0..samples).map(|i| i as f64 / last).collect();
        let (mut f1, mut f2): (Vec<f64>, Vec<f64>) = u
            .iter()
            .map(|&u| {
                let b = model.basis(u);
                (b.deflection[0], b.slope[0])
            })
            .unzip();
        // The free end exactly at (L, delta), whatever the rounding of sin(2 pi).
        f1[samples - 1] = 1.0;
        f2[samples - 1] = 0.0;
        Ok(ShapeSampler { model, u, f1, f2 })
    }

    /// The model whose shapes it samples.
    pub fn model(&self) -> BeamModel {
        self.model
    }

    /// The number of sample points.
    pub fn samples(&self) -> usize {
        self.u.len()
    }

    /// Replaces `out` with the shape's points in its local frame, first `(0, 0)`, last
    /// `(L, delta)`.
    ///
    /// # Panics
    /// If the shape is of another model than the sampler (a programming error).
    #[inline]
    pub fn sample_into(&self, shape: &Shape, out: &mut Vec<Point>) {
        out.clear();
        out.extend(self.local_points(shape));
    }

    /// [`ShapeSampler::sample_into`] placed in the world with the clamp at `(x, y)`, turned
    /// by the angle whose `(sin, cos)` is `frame` ([`place`] of each point, in one pass).
    ///
    /// # Panics
    /// As [`ShapeSampler::sample_into`].
    #[inline]
    pub fn sample_placed_into(
        &self,
        shape: &Shape,
        (x, y): (f64, f64),
        frame: (f64, f64),
        out: &mut Vec<Point>,
    ) {
        out.clear();
        out.extend(self.local_points(shape).map(|p| place(&p, x, y, frame)));
    }

    /// The shape's sample points in its local frame.
    #[inline]
    fn local_points(&self, shape: &Shape) -> impl Iterator<Item = Point> + '_ {
        assert_eq!(shape.model(), self.model, "sampler and shape models differ");
        let (l, d) = (shape.span(), shape.delta());
        let sl = shape.end_slope() * l;
        self.u
            .iter()
            .zip(&self.f1)
            .zip(&self.f2)
            .map(move |((&u, &f1), &f2)| Point::new(l * u, d * f1 + sl * f2))
    }
}

impl Shape {
    /// `samples` points of the curve in its local frame, from `(0, 0)` to `(L, delta)`.
    ///
    /// # Errors
    /// [`BeamError::TooFewSamples`] when `samples < 2`.
    pub fn points(&self, samples: usize, spacing: Spacing) -> Result<Vec<Point>, BeamError> {
        let sampler = ShapeSampler::new(self.model(), samples)?;
        let mut points = Vec::new();
        match spacing {
            Spacing::UniformX => sampler.sample_into(self, &mut points),
            Spacing::UniformArcLength => points = self.points_by_arc_length(samples),
        }
        Ok(points)
    }
}
