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
    /// The clamped end's x (world).
    pub x: f64,
    /// The clamped end's y (world).
    pub y: f64,
    /// The clamped tangent's direction, radians counter-clockwise from +x.
    pub theta: f64,
    /// The far gripper's position along the first gripper's axis (held at both ends only;
    /// 0 otherwise).
    pub span: f64,
    /// The far end's lateral position in the local frame.
    pub delta: f64,
    /// The far end's tangent angle in the local frame, radians.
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
    /// The span's range (width 0 at 0 when held at one end).
    pub span: Interval,
    /// The delta range.
    pub delta: Interval,
    /// The phi range.
    pub phi: Interval,
}

/// A closed range `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// The least value.
    pub min: f64,
    /// The greatest value.
    pub max: f64,
}

impl Interval {
    /// Whether `v` lies in the range (ends included).
    pub fn contains(self, v: f64) -> bool {
        self.min <= v && v <= self.max
    }
    /// `max - min`.
    pub fn width(self) -> f64 {
        self.max - self.min
    }
}

/// The axis-aligned box the whole object must stay inside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Workspace {
    /// The lower-left corner.
    pub min: Point,
    /// The upper-right corner.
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
    /// A configuration drawn from the space.
    fn sample(&self, rng: &mut ChaCha8Rng) -> Config;
    /// The distance planners measure (see the implementation).
    fn distance(&self, a: &Config, b: &Config) -> f64;
    /// The motion's configuration at `t` in `[0, 1]`: exactly `a` at 0 and `b` at 1.
    fn interpolate(&self, a: &Config, b: &Config, t: f64) -> Config;
    /// A point of R^7 whose Euclidean distances are [`StateSpace::distance`].
    fn embed(&self, q: &Config) -> [f64; EMBEDDING];
}

/// `path` with every motion cut into equal steps of at most `spacing` (configuration
/// distance); the waypoints themselves are kept exactly.
pub fn densify(space: &impl StateSpace, path: &[Config], spacing: f64) -> Vec<Config> {
    let mut dense: Vec<Config> = path.first().copied().into_iter().collect();
    for w in path.windows(2) {
        let steps = (space.distance(&w[0], &w[1]) / spacing).ceil().max(1.0) as usize;
        dense.extend((1..=steps).map(|i| space.interpolate(&w[0], &w[1], i as f64 / steps as f64)));
    }
    dense
}
