//! The one error type of the crate.

use crate::num::Num;
use thiserror::Error;

/// Why a beam, a shape or a polyline energy could not be computed. Every variant names the
/// offending value and says what would be accepted.
///
/// The messages of the variants beamplan's `ShapeError` had before this crate existed
/// (every one but [`BeamError::SpanOutOfRange`] and [`BeamError::NullSpaceOfCubic`]) are
/// its texts, word for word.
///
/// # Example
/// ```
/// use beam::{Beam, BeamError, BeamModel};
/// let error = Beam::new(BeamModel::KohLiu, -1.0, false).unwrap_err();
/// assert_eq!(error, BeamError::NonPositiveLength(-1.0));
/// assert_eq!(error.to_string(), "length = -1 must be greater than 0");
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BeamError {
    /// An input is NaN or infinite.
    #[error("{name} = {} is not a finite number: give a finite value", Num(*.value))]
    NonFinite {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The object's length is zero or negative.
    #[error("length = {} must be greater than 0", Num(*.0))]
    NonPositiveLength(f64),
    /// The end tangent angle is not within a quarter turn of +x.
    #[error(
        "phi = {} rad is out of range: beam models need |phi| < pi/2 (the free end's \
         tangent may not turn back past the vertical); use a smaller |phi|",
        Num(*.phi)
    )]
    SlopeOutOfRange {
        /// The requested end angle (radians).
        phi: f64,
    },
    /// An inextensible object cannot reach the requested deflection.
    #[error(
        "delta = {} is unreachable for an inextensible object of length {}: the \
         free end can deflect at most |delta| < length; reduce |delta| or make the object \
         extensible",
        Num(*.delta), Num(*.length)
    )]
    DeflectionUnreachable {
        /// The requested deflection.
        delta: f64,
        /// The object's arc length.
        length: f64,
    },
    /// A length, deflection or `L tan(phi)` beyond what the integrals handle.
    #[error(
        "the shape's size ({size:e}) is beyond what double precision can integrate; rescale \
         so lengths and deflections stay between 1e-100 and 1e100"
    )]
    OutOfScale {
        /// The offending size.
        size: f64,
    },
    /// Fewer than two sample points asked for.
    #[error("samples = {0} is too few: a curve needs at least 2 sample points")]
    TooFewSamples(usize),
    /// The inextensible span solve did not converge (never observed).
    #[error(
        "the span solve for delta = {}, phi = {} did not converge in {iterations} \
         iterations (residual {residual:e}); please report this input",
        Num(*.delta), Num(*.phi)
    )]
    SpanSolveFailed {
        /// The requested deflection.
        delta: f64,
        /// The requested end angle.
        phi: f64,
        /// Iterations used.
        iterations: usize,
        /// The last residual `arc length - length`.
        residual: f64,
    },
    /// Two consecutive points of a polyline coincide.
    #[error(
        "polyline points {index} and {next} coincide: the turning angle there is undefined",
        next = index + 1
    )]
    DegeneratePolyline {
        /// The first of the two points.
        index: usize,
    },
    /// A [`NullSpaceBeam`](crate::NullSpaceBeam)'s span is not a positive finite number
    /// between 1e-100 and 1e100.
    #[error("span = {} is out of range: give a finite span between 1e-100 and 1e100", Num(*.span))]
    SpanOutOfRange {
        /// The requested span.
        span: f64,
    },
    /// A cubic [`NullSpaceBeam`](crate::NullSpaceBeam) with a null-space term.
    #[error("lambda = {} must be 0 for the cubic: it has no null-space term", Num(*.lambda))]
    NullSpaceOfCubic {
        /// The requested amplitude.
        lambda: f64,
    },
}

/// `Err(NonFinite)` unless `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, BeamError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(BeamError::NonFinite { name, value })
    }
}
