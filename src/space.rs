//! The configuration space `q = [x0, y0, theta0, delta, phi]` of one scene: sampling,
//! interpolation (the paper's Eq. 38) and distance.

use std::f64::consts::{PI, TAU};

use rand::Rng;

use crate::scene::{Config, Interval, Scene, Workspace};

/// `angle` wrapped into `[-pi, pi)`.
pub fn wrap_angle(angle: f64) -> f64 {
    (angle + PI).rem_euclid(TAU) - PI
}

/// Sampling ranges and metric weights of one scene's configurations.
#[derive(Debug, Clone, Copy)]
pub struct ConfigSpace {
    workspace: Workspace,
    delta: Interval,
    phi: Interval,
    length: f64,
}

impl ConfigSpace {
    pub fn new(scene: &Scene) -> ConfigSpace {
        ConfigSpace {
            workspace: scene.workspace,
            delta: scene.object.delta,
            phi: scene.object.phi,
            length: scene.object.length,
        }
    }

    /// A configuration uniform over the workspace (for the clamped end), the full circle
    /// (theta0, in `[-pi, pi)`) and the scene's delta and phi ranges.
    pub fn sample(&self, rng: &mut impl Rng) -> Config {
        let range = |i: Interval, rng: &mut dyn rand::RngCore| {
            if i.width() > 0.0 {
                rng.random_range(i.min..=i.max)
            } else {
                i.min
            }
        };
        let (min, max) = (self.workspace.min, self.workspace.max);
        Config {
            x: rng.random_range(min.x..max.x),
            y: rng.random_range(min.y..max.y),
            theta: rng.random_range(-PI..PI),
            delta: range(self.delta, rng),
            phi: range(self.phi, rng),
        }
    }

    /// The motion's configuration at `t` in `[0, 1]`: linear in every coordinate except
    /// theta0, which turns along the shorter arc. Exactly `a` at `t = 0` and `b` at `t = 1`.
    pub fn interpolate(&self, a: &Config, b: &Config, t: f64) -> Config {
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
            delta: lerp(a.delta, b.delta),
            phi: lerp(a.phi, b.phi),
        }
    }

    /// The Euclidean distance of [`ConfigSpace::embed`]: a measure, in scene units, of how
    /// far the curve moves. Translation moves every point by `|dp|`; a turn of theta0 moves
    /// the point one length out by the chord `2 l sin(dtheta / 2)`; delta moves the free
    /// end laterally; phi bends the interior, whose points move at most about
    /// `0.18 l dtan(phi)` (max |f2|), weighted here as `l / 4` per radian.
    pub fn distance(&self, a: &Config, b: &Config) -> f64 {
        let (ea, eb) = (self.embed(a), self.embed(b));
        ea.iter()
            .zip(&eb)
            .map(|(u, v)| (u - v) * (u - v))
            .sum::<f64>()
            .sqrt()
    }

    /// `[x0, y0, l cos theta0, l sin theta0, delta, l phi / 4]`: a point of R^6 whose
    /// Euclidean distances are [`ConfigSpace::distance`] (for nearest-neighbour trees),
    /// with the wrap-around of theta0 built in.
    pub fn embed(&self, q: &Config) -> [f64; 6] {
        let l = self.length;
        let (sin, cos) = q.theta.sin_cos();
        [q.x, q.y, l * cos, l * sin, q.delta, 0.25 * l * q.phi]
    }
}
