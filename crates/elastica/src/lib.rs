//! The exact planar elastica (inextensible Kirchhoff rod) for beamplan.
//!
//! See NOTES.md for the derivations. Conventions (beamplan's `SCENES.md`): the rod is
//! clamped at the origin with tangent along +x, has arc length `length` and unit bending
//! stiffness `EI`; `delta` is the far end's lateral position (local y), `phi` its tangent
//! angle (radians, not limited to a quarter turn). Curvature energy
//! `CE = integral of kappa^2 ds`; strain energy `EI / 2 * CE`.
//!
//! Entry points: [`free_end`], [`held`] (and [`held_checked`], [`held_from_seed`],
//! [`analytic_held_seed`]), [`Elastica::stability`], [`Elastica::loads`], [`cubic_loads`],
//! [`analytic_held`] (a [`NullSpaceBeam`] of the `beam` crate, whose types are re-exported
//! here), the elliptic integrals in [`elliptic`], the closed forms in [`cantilever`],
//! [`discrete_refinement`], and the motion bounds [`displacement_bound`] and
//! [`held_displacement_bound`]. The analytic beams, their quadrature and the
//! one-dimensional root finders are the `beam` crate's.

#![warn(missing_docs)]

mod discrete;
mod error;
mod free_end;
mod held;
mod held_seed;
mod loads;
mod motion;
mod newton;
mod shape;
mod stability;
mod taylor;

pub use beam::{BeamModel, NullSpaceBeam, SlopeConvention};
pub use discrete::{DiscreteCurve, DiscreteEnds, discrete_refinement};
pub use error::ElasticaError;
pub use free_end::{free_end, free_end_from_loads};
pub use held::{
    BRANCH_FOLLOW_BELOW, HeldSeed, analytic_held_seed, from_wrench, held, held_checked,
    held_from_seed, held_on,
};
pub use held_seed::{HeldBranch, analytic_held};
pub use loads::{Loads, cubic_loads};
pub use motion::{
    MotionBound, SAFETY, displacement_bound, held_displacement_bound, held_displacement_bound_on,
};
pub use shape::{CurvePoint, Elastica, Variant};
pub use stability::Stability;
pub mod cantilever;
pub mod elliptic;
