//! Fitting a chain of N equal rigid modules onto a planar curve, after Andersson's method
//! as Koh and Liu use it for their Fig. 10(b): joint 0 at the curve's clamped end, each
//! next joint the first point ahead on the curve at distance `l_m` from the previous one.
//!
//! * [`Curve`]: the interface to a curve in its local frame, `u` in `[0, 1]`.
//! * [`fit_chain`] / [`fit_to_end`] / [`fit_with_module_length`]: the fit, with the module
//!   length solved so that joint N lands on the free end (the default) or given.
//! * [`Chain`]: joints, relative joint angles, end-effector pose, module rectangles, joint
//!   limit checks.
//! * Curves: [`BeamCurve`] (a `beam::Shape`, Koh-Liu or cubic: what robots are fitted
//!   onto), [`CircularArc`], [`Polyline`].
//!
//! Inverse kinematics is the fit itself: a chain fitted onto the beam that ends at the
//! target (beamplan's `ik` command fits it onto its object model's curve).
//!
//! # Example
//! ```
//! use beam::{Beam, BeamModel};
//! use chainfit::{BeamCurve, fit_to_end};
//! // Fig. 10(b)'s beam in beamplan's convention: L = 1, delta = -0.2, tan(phi) = -2.
//! let shape = Beam::new(BeamModel::KohLiu, 1.0, true)?.shape(-0.2, -(2.0_f64).atan())?;
//! let fit = fit_to_end(&BeamCurve::new(shape), 11).unwrap();
//! assert_eq!(fit.chain.joints().len(), 12);
//! assert!(fit.end_error.distance < 1e-12);
//! # Ok::<(), beam::BeamError>(())
//! ```

#![deny(missing_docs)]

mod chain;
mod crossing;
pub mod curve;
mod curves;
mod error;
mod fit;
mod limits;
mod probe;
mod solve;
mod walk;

pub use chain::{Chain, ModuleRect, Pose};
pub use crossing::MAX_SCAN_STEPS;
pub use curve::Curve;
pub use curves::{BeamCurve, CircularArc, Polyline};
pub use error::{CurveError, FitError};
pub use fit::{
    Certification, EndError, Fit, FitOptions, MAX_MODULES, ModuleLength, Overrun, Reach, fit_chain,
    fit_to_end, fit_with_module_length,
};
pub use limits::{JointLimit, LimitViolation};
pub use solve::END_TOLERANCE;
