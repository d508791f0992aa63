//! The analytic beams of beamplan (Koh and Liu's optimal plane beam and the cubic) and the
//! numerical pieces every crate of the workspace builds on.
//!
//! The object is described in its local frame as the graph `y = v(x)`, `0 <= x <= L`,
//! clamped at the origin (`v(0) = 0`, `v'(0) = 0`) with the free end at `v(L) = delta`,
//! `v'(L) = tan(phi)` (the conventions of beamplan's `docs/SCENES.md`).
//!
//! Modules:
//!
//! * `model`: [`BeamModel`] (`KohLiu`, `Cubic`), its basis `f1`, `f2` ([`Basis`]) and
//!   the Koh-Liu null-space shape `w = 1 - cos(2 pi u)`, the bounds the planner's
//!   certificates use, [`SlopeConvention`], [`UnknownModel`].
//! * [`quadrature`]: the one Gauss-Legendre node and weight computation
//!   ([`quadrature::gauss_legendre`], [`quadrature::legendre`]), the 16-node unit rule,
//!   composite integration over equal panels, and the per-model rule tables
//!   ([`quadrature::Rule`]) with the levels the arc length and the energy need.
//! * [`root`]: safeguarded one-dimensional solvers (Newton with bisection, Newton,
//!   bisection, Brent, golden section, and the model-based span search of the contact
//!   models).
//! * `span`: the inextensible span solve (Eqs. 19-20): a table of starting spans,
//!   Chebyshev steps from it, and Newton's method safeguarded by bisection.
//! * `shape`: [`Beam`] (a model, a length, extensible or not) and [`Shape`] (one solved
//!   shape: points, derivatives, curvature, arc length, energies).
//! * `null_space`: [`NullSpaceBeam`], the Koh-Liu family with its null-space term (the
//!   analytic held beam's shape).
//! * [`num`]: [`num::Num`], how every crate's messages print numbers (shortest round-trip
//!   form, an exponent for very large and very small magnitudes).
//! * `sampler`: [`ShapeSampler`] (fast uniform-x sampling from tables), [`Spacing`],
//!   [`Shape::points`].
//! * `polyline`: [`discrete_curvature_energy`] (the paper's Eq. 36).
//! * `plane`: [`Point`] and [`place`] (a local frame placed in the world).
//! * `error`: [`BeamError`].
//!
//! # Example
//! ```
//! use beam::{Beam, BeamModel, Spacing, discrete_curvature_energy};
//! let beam = Beam::new(BeamModel::KohLiu, 1.0, false)?;
//! let shape = beam.shape(0.3, 0.5)?;
//! assert!((shape.arc_length() - 1.0).abs() < 1e-12);
//! let points = shape.points(400, Spacing::UniformArcLength)?;
//! let discrete = discrete_curvature_energy(&points)?;
//! assert!((discrete - shape.curvature_energy()).abs() < 1e-2 * shape.curvature_energy());
//! # Ok::<(), beam::BeamError>(())
//! ```

#![warn(missing_docs)]

mod error;
mod graph;
mod model;
mod null_space;
pub mod num;
mod plane;
mod polyline;
pub mod quadrature;
pub mod root;
mod sampler;
mod shape;
mod span;

pub use error::BeamError;
pub use model::{Basis, BeamModel, SlopeConvention, UnknownModel};
pub use null_space::NullSpaceBeam;
pub use plane::{Point, place};
pub use polyline::discrete_curvature_energy;
pub use sampler::{ShapeSampler, Spacing};
pub use shape::{Beam, Shape};
