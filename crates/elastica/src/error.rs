//! The one error type of the crate.

use beam::num::Num;
use thiserror::Error;

/// Why a shape, a bound or a closed form could not be computed. Every variant names the
/// offending value and says what would be accepted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ElasticaError {
    /// An input is NaN or infinite.
    #[error("{name} = {} is not a finite number: give a finite value", Num(*.value))]
    NonFinite {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The rod's length is zero or negative.
    #[error("length = {} must be greater than 0", Num(*.0))]
    NonPositiveLength(f64),
    /// Lengths or loads so large (or small) that double precision cannot integrate them.
    #[error("{name} = {value:e} is out of the supported range: {accepted}")]
    OutOfRange {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is accepted.
        accepted: &'static str,
    },
    /// Fewer than two output points asked for.
    #[error("samples = {0} is too few: a curve needs at least 2 sample points")]
    TooFewSamples(usize),
    /// More output points than the crate allocates.
    #[error("samples = {0} is too many: at most 10 000 000 sample points")]
    TooManySamples(usize),
    /// The free end's lateral position cannot be reached by an inextensible rod.
    #[error(
        "delta = {} is unreachable for a rod of length {}: an inextensible rod \
         clamped at the origin reaches only |delta| < length",
        Num(*.delta), Num(*.length)
    )]
    DeflectionUnreachable {
        /// The requested lateral position.
        delta: f64,
        /// The rod's arc length.
        length: f64,
    },
    /// The far end of a held rod is at or beyond the rod's reach.
    #[error(
        "the far end (span {}, delta {}) is {} from the clamp, not less than \
         the length {}: a held inextensible rod needs |(span, delta)| < length",
        Num(*.span), Num(*.delta), Num(*.distance), Num(*.length)
    )]
    HeldUnreachable {
        /// Requested span.
        span: f64,
        /// Requested lateral position.
        delta: f64,
        /// `|(span, delta)|`.
        distance: f64,
        /// The rod's arc length.
        length: f64,
    },
    /// Continuation from the straight rod along the ray `t (delta, phi)` stopped at a fold:
    /// no equilibrium on the branch continuous with the straight rod for these end
    /// conditions.
    #[error(
        "no equilibrium on the branch continuous with the straight rod for delta = {}, \
         phi = {}: the branch folds at {reached:.4} of the way along (delta, phi) from the \
         straight rod (the end conditions are beyond the branch's fold); reduce |phi| or |delta|",
        Num(*.delta), Num(*.phi)
    )]
    NoEquilibriumOnBranch {
        /// Requested lateral position.
        delta: f64,
        /// Requested end angle.
        phi: f64,
        /// Fraction `t` of the ray that was reached.
        reached: f64,
    },
    /// Newton's method (and its fallback) did not converge.
    #[error(
        "the {problem} solve did not converge (residual {residual:e} after {iterations} \
         iterations); the requested end conditions may have no equilibrium nearby"
    )]
    NotConverged {
        /// Which solve.
        problem: &'static str,
        /// Final residual (dimensionless, max norm).
        residual: f64,
        /// Iterations used.
        iterations: usize,
    },
    /// The analytic held model has no member of the requested arc length.
    #[error("the analytic held beam cannot be built: {reason}")]
    NoAnalyticHeld {
        /// Why not.
        reason: String,
    },
    /// The independent held solves at two sample times of a motion
    /// ([`held_displacement_bound`](crate::held_displacement_bound)) landed on different
    /// equilibria: the points move farther between them than the motion's speed bound
    /// allows. Splitting the motion does not help (the jump stays); the motion is not
    /// continuous in this model.
    #[error(
        "the solved held equilibrium changes branch between t = {} and t = {} of the \
         motion: a point of the rod moves {gap:e} between the two solves, more than the \
         {allowed:e} the motion's speed bound allows, so held() picks another equilibrium \
         (e.g. the opposite bulge) somewhere in between; the motion is not continuous in \
         this model and splitting it does not help: treat it as a jump (not certifiable), \
         or plan around the poses where the solved branch switches",
        Num(*.from), Num(*.to)
    )]
    BranchChange {
        /// Start of the part of the motion (fraction `t`) where the branch changes.
        from: f64,
        /// Its end.
        to: f64,
        /// Largest distance a grid point moves between the two solves (length units).
        gap: f64,
        /// What the speed bound allows over that part (length units).
        allowed: f64,
    },
    /// An argument outside the domain of a closed form or of an analytic beam.
    #[error("{name} = {} is outside the accepted domain: {accepted}", Num(*.value))]
    Domain {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is accepted.
        accepted: &'static str,
    },
}

/// Returns `Err(NonFinite)` unless `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, ElasticaError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ElasticaError::NonFinite { name, value })
    }
}

/// Checks a rod length: finite, positive, within `[1e-100, 1e100]`.
pub(crate) fn check_length(length: f64) -> Result<f64, ElasticaError> {
    finite("length", length)?;
    if length <= 0.0 {
        return Err(ElasticaError::NonPositiveLength(length));
    }
    if !(1e-100..=1e100).contains(&length) {
        return Err(ElasticaError::OutOfRange {
            name: "length",
            value: length,
            accepted: "lengths between 1e-100 and 1e100",
        });
    }
    Ok(length)
}

/// Checks a sample count: between 2 and 10 000 000.
pub(crate) fn check_samples(samples: usize) -> Result<usize, ElasticaError> {
    if samples < 2 {
        Err(ElasticaError::TooFewSamples(samples))
    } else if samples > 10_000_000 {
        Err(ElasticaError::TooManySamples(samples))
    } else {
        Ok(samples)
    }
}

/// The analytic beams' errors (the `beam` crate's) in this crate's terms.
impl From<beam::BeamError> for ElasticaError {
    fn from(e: beam::BeamError) -> ElasticaError {
        use beam::BeamError as B;
        match e {
            B::NonFinite { name, value } => ElasticaError::NonFinite { name, value },
            B::NonPositiveLength(length) => ElasticaError::NonPositiveLength(length),
            B::SlopeOutOfRange { phi } => ElasticaError::Domain {
                name: "end angle",
                value: phi,
                accepted: "|atan(slope)| < pi/2: a graph has a finite end slope",
            },
            B::DeflectionUnreachable { delta, length } => {
                ElasticaError::DeflectionUnreachable { delta, length }
            }
            B::OutOfScale { size } => ElasticaError::OutOfRange {
                name: "size",
                value: size,
                accepted: "lengths, deflections and L tan(phi) between 1e-100 and 1e100",
            },
            B::TooFewSamples(samples) => ElasticaError::TooFewSamples(samples),
            B::SpanSolveFailed {
                iterations,
                residual,
                ..
            } => ElasticaError::NotConverged {
                problem: "analytic beam span",
                residual,
                iterations,
            },
            B::DegeneratePolyline { index } => ElasticaError::Domain {
                name: "polyline point",
                value: index as f64,
                accepted: "distinct consecutive points",
            },
            B::SpanOutOfRange { span } => ElasticaError::Domain {
                name: "span",
                value: span,
                accepted: "a finite span between 1e-100 and 1e100",
            },
            B::NullSpaceOfCubic { lambda } => ElasticaError::Domain {
                name: "lambda",
                value: lambda,
                accepted: "0 for the cubic (it has no null-space term)",
            },
        }
    }
}
