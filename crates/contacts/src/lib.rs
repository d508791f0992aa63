//! Contact models for the Koh-Liu optimal plane beam (the paper's Sections 2-4): a
//! clamped elastic linear object, described in its local frame as the graph `y = v(x)`,
//! `0 <= x <= L`, with `v(0) = v'(0) = 0`, `v(L) = delta`, `v'(L) = tan(phi)`, resting on
//! frictionless roller supports ([`SupportedBeam`]) or lying on a flat or circular
//! surface ([`SurfaceBeam`]).
//!
//! * [`Family::Fourier`] is the paper's Eq. (21) family, [`Family::Spline`] the clamped
//!   interpolating cubic spline (the exact small-deflection optimum through the same
//!   supports).
//! * Reactions are forces on the object per unit `EI`, along local +y; [`ObstacleSide`]
//!   says whether a contact can produce them (an obstacle only pushes).
//! * Every shape implements [`Shape`]: points uniform in x, `max |v''|`, the curvature
//!   energy (exact curvature) and the small-slope energy.
//! * [`rest_on_peg`] rests the object on a round peg or a rounded convex block: one
//!   support where the curve is tangent to its outline.
//!
//! The quadrature and the root finders are the `beam` crate's ([`root`] is its
//! `beam::root`, re-exported).
//!
//! All inputs are validated; every failure is a [`ContactError`] saying what is wrong and
//! what would be accepted. Nothing panics or returns NaN for any input.
#![warn(missing_docs)]

mod contact;
mod curve;
mod error;
mod linalg;
mod peg;
mod sampler;
mod store;
mod supports;
mod surface;
mod trig;
mod validate;

pub use contact::{ContactReport, ObstacleSide, REACTION_TOLERANCE, SupportContact};
pub use error::{ContactError, MAX_SAMPLES};
pub use peg::{MAX_CORE_VERTICES, MIN_END_GAP, Peg, PegShape, rest_on_peg};
pub use sampler::{Sampler, Shape};
pub use supports::{
    Family, INEXTENSIBLE_SAFETY, MIN_RCOND, MIN_RELATIVE_GAP, SpeedBound, SupportedBeam,
    SupportedShape,
};
pub use surface::{
    MAX_WRAP_ANGLE, MIN_FREE_RELATIVE, Surface, SurfaceBeam, SurfaceFamily, SurfaceShape,
};
pub use validate::{MAX_SCALE, MIN_SCALE};

/// The `beam` crate's one-dimensional root finders (Brent, golden section, the model-based
/// span search the inextensible contact models use, ...).
pub use beam::root;
