//! Typed errors: each says what is wrong and what is accepted.

use beam::num::Num;

/// An invalid description of one of the curves ([`crate::CircularArc`],
/// [`crate::Polyline`]; a [`crate::BeamCurve`]'s shape is checked by the `beam` crate).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CurveError {
    /// A parameter is NaN or infinite.
    #[error("{name} is {}: accepted values are finite", Num(*.value))]
    NonFinite {
        /// Which parameter.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A length is zero or negative.
    #[error("{name} is {}: accepted values are > 0", Num(*.value))]
    NonPositive {
        /// Which parameter.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A size is too large or too small to compute with safely.
    #[error("{name} is {}: accepted magnitudes are {min:e} to {max:e}", Num(*.value))]
    OutOfScale {
        /// Which parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Smallest accepted magnitude.
        min: f64,
        /// Largest accepted magnitude.
        max: f64,
    },
    /// A polyline needs at least two points.
    #[error("a polyline needs at least 2 points, got {count}")]
    TooFewPoints {
        /// How many were given.
        count: usize,
    },
    /// Two consecutive polyline points coincide.
    #[error("polyline points {index} and {} coincide: consecutive points must differ", index + 1)]
    RepeatedPoint {
        /// Index of the first of the two points.
        index: usize,
    },
}

/// Why a chain could not be fitted, or a fitting input is invalid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// N = 0.
    #[error("the chain needs at least 1 module, got 0")]
    NoModules,
    /// N beyond [`crate::MAX_MODULES`].
    #[error("{modules} modules requested: accepted are 1 to {max}")]
    TooManyModules {
        /// Requested count.
        modules: usize,
        /// Largest accepted count.
        max: usize,
    },
    /// An input is NaN or infinite.
    #[error("{name} is {}: accepted values are finite", Num(*.value))]
    NonFinite {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The given module length is zero or negative.
    #[error("module length {}: accepted values are > 0", Num(*.value))]
    NonPositiveModuleLength {
        /// The rejected length.
        value: f64,
    },
    /// The given module length is too small or too large for the curve.
    #[error(
        "module length {value:e} is outside {min:e} to {max:e} (1e-12 to 1e12 times the curve's \
         speed bound): joints closer than that cannot be told apart"
    )]
    ModuleLengthOutOfScale {
        /// The rejected length.
        value: f64,
        /// Smallest accepted.
        min: f64,
        /// Largest accepted.
        max: f64,
    },
    /// The curve returned something unusable.
    #[error("invalid curve: {0}")]
    InvalidCurve(String),
    /// The chain is longer than the curve ahead of one of its joints.
    #[error(
        "joint {joint} cannot be placed: no point of the curve after u = {} lies at \
         distance {} from joint {} (the closest miss leaves the free end \
         {gap:e} inside that circle); the chain of {modules} modules runs off the free end: \
         use a shorter module length, fewer modules, or Overrun::ExtendTangent",
        Num(*.from_u), Num(*.module_length), joint - 1
    )]
    ChainOffCurve {
        /// Index of the joint that could not be placed (1..=N).
        joint: usize,
        /// Modules in the chain.
        modules: usize,
        /// The module length.
        module_length: f64,
        /// Parameter of the previous joint.
        from_u: f64,
        /// `module_length - |P(1) - previous joint|`.
        gap: f64,
    },
    /// No module length puts joint N exactly on the free end.
    #[error(
        "no module length puts joint {modules} of {modules} on the free end: {reason} \
         (the closest chain, l_m = {}, ends {best_distance:e} from it)",
        Num(*.best_length)
    )]
    NoExactFit {
        /// Modules in the chain.
        modules: usize,
        /// What went wrong.
        reason: String,
        /// Module lengths `(lo, hi)`, adjacent floating-point numbers or nearly, between
        /// which `u_N(l)` jumps over 1 (`u_N(lo) < 1 < u_N(hi)`), when one was found.
        jump: Option<(f64, f64)>,
        /// The module length of the closest chain found.
        best_length: f64,
        /// Its end-effector distance from the free end.
        best_distance: f64,
    },
    /// A scan needed more steps than [`crate::MAX_SCAN_STEPS`].
    #[error(
        "placing joint {joint} needed more than {max} scan steps: the curve turns too much \
         (or its turn_limit advances too little); accepted are curves that turn through at \
         most about {max} x 0.25 rad between joints"
    )]
    ScanLimit {
        /// The joint being placed.
        joint: usize,
        /// The step limit.
        max: usize,
    },
    /// Joint limits given for the wrong number of joints.
    #[error("{got} joint limits given for a chain of {expected} joints: give one per joint")]
    LimitCount {
        /// How many were given.
        got: usize,
        /// How many joints the chain has.
        expected: usize,
    },
    /// A joint limit with min > max or a NaN bound.
    #[error("joint limit [{}, {}]: accepted are min <= max, neither NaN", Num(*.min), Num(*.max))]
    InvalidLimit {
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
    },
    /// A module width that is negative or non-finite.
    #[error("module width {}: accepted values are finite and >= 0", Num(*.width))]
    InvalidWidth {
        /// The rejected width.
        width: f64,
    },
}
