use std::f64::consts::PI;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::{Config, Deformations, EMBEDDING, Interval, StateSpace, Workspace};
use crate::geometry::wrap_angle;

/// Sampling ranges and metric weights of one scene's configurations.
#[derive(Debug, Clone, Copy)]
pub struct ConfigSpace {
    workspace: Workspace,
    deformations: Deformations,
    length: f64,
    /// Configurations of an object held at both ends have six numbers (the span among
    /// them), others five.
    held_both: bool,
}

impl ConfigSpace {
    /// The space of an object of `length` held at one end, whose clamped end stays in
    /// `workspace`, with the given deformation ranges (all finite; the scene loader
    /// guarantees it).
    pub fn new(workspace: Workspace, delta: Interval, phi: Interval, length: f64) -> ConfigSpace {
        let span = Interval { min: 0.0, max: 0.0 };
        ConfigSpace::with_deformations(workspace, Deformations { span, delta, phi }, length)
    }

    /// The space of an object of `length` with the given deformation ranges (a span range
    /// of width 0 at 0 for an object held at one end).
    pub fn with_deformations(
        workspace: Workspace,
        deformations: Deformations,
        length: f64,
    ) -> ConfigSpace {
        ConfigSpace {
            workspace,
            deformations,
            length,
            held_both: false,
        }
    }

    /// The same space for an object held at both ends: its configurations are written
    /// with six numbers, the span among them.
    pub fn held_at_both_ends(self) -> ConfigSpace {
        ConfigSpace {
            held_both: true,
            ..self
        }
    }

    /// How many numbers a configuration has: 6 held at both ends, else 5.
    pub fn config_len(&self) -> usize {
        if self.held_both { 6 } else { 5 }
    }

    /// `q` as scene and path files write it: five numbers, or six with the span.
    pub fn numbers(&self, q: &Config) -> Vec<f64> {
        q.numbers(self.held_both)
    }

    /// The object's length (it weighs turns and bends in the metric).
    pub fn length(&self) -> f64 {
        self.length
    }
    /// Where the clamped end is sampled.
    pub fn workspace(&self) -> &Workspace {
        &self.workspace
    }
    /// The sampling ranges of span, delta and phi.
    pub fn deformation_ranges(&self) -> Deformations {
        self.deformations
    }
}

impl StateSpace for ConfigSpace {
    /// A configuration uniform over the workspace (for the clamped end), the full circle
    /// (theta0, in `[-pi, pi)`) and the scene's span, delta and phi ranges.
    fn sample(&self, rng: &mut ChaCha8Rng) -> Config {
        let range = |i: Interval, rng: &mut ChaCha8Rng| {
            if i.width() > 0.0 {
                rng.random_range(i.min..=i.max)
            } else {
                i.min
            }
        };
        let (min, max) = (self.workspace.min, self.workspace.max);
        let d = self.deformations;
        let (x, y, theta) = (
            rng.random_range(min.x..max.x),
            rng.random_range(min.y..max.y),
            rng.random_range(-PI..PI),
        );
        // A span of width 0 draws nothing: one-end scenes sample the same stream as
        // before there was a span.
        let span = range(d.span, rng);
        Config {
            x,
            y,
            theta,
            span,
            delta: range(d.delta, rng),
            phi: range(d.phi, rng),
        }
    }

    /// The Euclidean distance of [`ConfigSpace::embed`]: a measure, in scene units, of how
    /// far the curve moves. Translation moves every point by `|dp|`; a turn of theta0 moves
    /// the point one length out by the chord `2 l sin(dtheta / 2)`; delta moves the free
    /// end laterally and span along the clamp's axis; phi bends the interior, whose points
    /// move at most about `0.18 l dtan(phi)` (max |f2|), weighted here as `l / 4` per
    /// radian.
    fn distance(&self, a: &Config, b: &Config) -> f64 {
        let (ea, eb) = (self.embed(a), self.embed(b));
        ea.iter()
            .zip(&eb)
            .map(|(u, v)| (u - v) * (u - v))
            .sum::<f64>()
            .sqrt()
    }

    /// Linear in every coordinate except theta0, which turns along the shorter arc.
    fn interpolate(&self, a: &Config, b: &Config, t: f64) -> Config {
        if t <= 0.0 {
            return *a;
        }
        if t >= 1.0 {
            return *b;
        }
        let lerp = |u: f64, v: f64| u + t * (v - u);
        Config {
            x: lerp(a.x, b.x),
            y: lerp(a.y, b.y),
            theta: wrap_angle(a.theta + t * wrap_angle(b.theta - a.theta)),
            span: lerp(a.span, b.span),
            delta: lerp(a.delta, b.delta),
            phi: lerp(a.phi, b.phi),
        }
    }

    /// `[x0, y0, l cos theta0, l sin theta0, span, delta, l phi / 4]`, with the
    /// wrap-around of theta0 built in. A deformation range of zero width (the span of an
    /// object held at one end) would make its coordinate the same for every
    /// configuration, which a k-d tree cannot split on; such a coordinate is replaced by a
    /// vanishing multiple of x0 or y0 (it moves no distance by more than 1e-9 of itself).
    fn embed(&self, q: &Config) -> [f64; EMBEDDING] {
        let l = self.length;
        let (sin, cos) = q.theta.sin_cos();
        let d = self.deformations;
        let or_vanishing = |range: Interval, v: f64, fallback: f64| {
            if range.width() > 0.0 {
                v
            } else {
                1e-9 * fallback
            }
        };
        [
            q.x,
            q.y,
            l * cos,
            l * sin,
            or_vanishing(d.span, q.span, q.x + q.y),
            or_vanishing(d.delta, q.delta, q.x),
            or_vanishing(d.phi, 0.25 * l * q.phi, q.y),
        ]
    }
}
