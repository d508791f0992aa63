//! The configuration space `q = [x0, y0, theta0, delta, phi]` (an object held at one
//! end) or `[x0, y0, theta0, span, delta, phi]` (held at both): configurations, their
//! sampling ranges, and the [`StateSpace`] interface the planners use (sampling,
//! distance, interpolation: the paper's Eq. 38).

mod config_space;

pub use config_space::ConfigSpace;

use rand_chacha::ChaCha8Rng;

use crate::geometry::Point;

/// A configuration: the clamped (first gripper's) end's position and tangent direction in
/// the world, and the far end's tangent angle `phi` and position in the local frame:
/// `delta` across the clamp's axis and, for an object held at both ends, `span` along it
/// (for an object held at one end the span follows from the shape, and `span` is 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
    /// The far gripper's position along the first gripper's axis (held at both ends only;
    /// 0 otherwise).
    pub span: f64,
    pub delta: f64,
    pub phi: f64,
}

impl Config {
    /// The configuration `[x0, y0, theta0, delta, phi]` of an object held at one end.
    pub fn from_array([x, y, theta, delta, phi]: [f64; 5]) -> Config {
        Config {
            x,
            y,
            theta,
            span: 0.0,
            delta,
            phi,
        }
    }

    /// The configuration `[x0, y0, theta0, span, delta, phi]` of an object held at both
    /// ends.
    pub fn from_held_array([x, y, theta, span, delta, phi]: [f64; 6]) -> Config {
        Config {
            x,
            y,
            theta,
            span,
            delta,
            phi,
        }
    }

    /// The configuration of five numbers (held at one end) or six (with the span, held at
    /// both), as scene and path files write them; `None` for another count.
    pub fn from_numbers(v: &[f64]) -> Option<Config> {
        match *v {
            [x, y, theta, delta, phi] => Some(Config::from_array([x, y, theta, delta, phi])),
            [x, y, theta, span, delta, phi] => {
                Some(Config::from_held_array([x, y, theta, span, delta, phi]))
            }
            _ => None,
        }
    }

    /// `[x0, y0, theta0, delta, phi]` (the span is left out).
    pub fn to_array(self) -> [f64; 5] {
        [self.x, self.y, self.theta, self.delta, self.phi]
    }

    /// The numbers of the configuration as scene and path files write them: five, or six
    /// (with the span) when `held_both`.
    pub fn numbers(self, held_both: bool) -> Vec<f64> {
        if held_both {
            vec![self.x, self.y, self.theta, self.span, self.delta, self.phi]
        } else {
            self.to_array().to_vec()
        }
    }

    /// `self` with the deformation (`span`, `delta`, `phi`) of `other`.
    pub fn with_deformation_of(self, other: &Config) -> Config {
        Config {
            span: other.span,
            delta: other.delta,
            phi: other.phi,
            ..self
        }
    }
}

/// The sampling ranges of a configuration's deformation coordinates (`span` has width 0,
/// at 0, for an object held at one end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deformations {
    pub span: Interval,
    pub delta: Interval,
    pub phi: Interval,
}

/// A closed range `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    pub min: f64,
    pub max: f64,
}

impl Interval {
    pub fn contains(self, v: f64) -> bool {
        self.min <= v && v <= self.max
    }
    pub fn width(self) -> f64 {
        self.max - self.min
    }
}

/// The axis-aligned box the whole object must stay inside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Workspace {
    pub min: Point,
    pub max: Point,
}

impl Workspace {
    /// The larger side.
    pub fn extent(&self) -> f64 {
        (self.max.x - self.min.x).max(self.max.y - self.min.y)
    }
}

/// Dimensions of [`StateSpace::embed`].
pub const EMBEDDING: usize = 7;

/// Sampling, distance and interpolation of configurations.
pub trait StateSpace {
    fn sample(&self, rng: &mut ChaCha8Rng) -> Config;
    fn distance(&self, a: &Config, b: &Config) -> f64;
    /// The motion's configuration at `t` in `[0, 1]`: exactly `a` at 0 and `b` at 1.
    fn interpolate(&self, a: &Config, b: &Config, t: f64) -> Config;
    /// A point of R^7 whose Euclidean distances are [`StateSpace::distance`].
    fn embed(&self, q: &Config) -> [f64; EMBEDDING];
}
