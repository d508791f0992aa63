//! Fitting a chain of N equal rigid modules onto a planar curve, after Andersson's method
//! as Koh and Liu use it for their Fig. 10(b): joint 0 at the curve's clamped end, each
//! next joint the first point ahead on the curve at distance `l_m` from the previous one.
//!
//! * [`Curve`]: the interface to a curve in its local frame, `u` in `[0, 1]`.
//! * [`fit_chain`] / [`fit_to_end`] / [`fit_with_module_length`]: the fit, with the module
//!   length solved so that joint N lands on the free end (the default) or given.
//! * [`Chain`]: joints, relative joint angles, end-effector pose, module rectangles, joint
//!   limit checks.
//! * [`solve_ik`]: inverse kinematics through the extensible analytic beam.
//! * Test curves: [`AnalyticBeam`] (Koh-Liu, cubic), [`CircularArc`], [`Polyline`].
//!
//! # Example
//! ```
//! use chainfit::{AnalyticBeam, BeamModel, fit_to_end};
//! let beam = AnalyticBeam::new(BeamModel::KohLiu, 1.0, -0.2, -(2.0_f64).atan()).unwrap();
//! let fit = fit_to_end(&beam, 11).unwrap();
//! assert_eq!(fit.chain.joints().len(), 12);
//! assert!(fit.end_error.distance < 1e-12);
//! ```

#![deny(missing_docs)]

mod chain;
mod crossing;
pub mod curve;
mod curves;
mod error;
mod fit;
mod ik;
mod limits;
mod probe;
mod solve;
mod walk;

pub use chain::{Chain, ModuleRect, Pose};
pub use crossing::MAX_SCAN_STEPS;
pub use curve::Curve;
pub use curves::{AnalyticBeam, BeamModel, CircularArc, Polyline};
pub use error::{CurveError, FitError};
pub use fit::{
    Certification, EndError, Fit, FitOptions, MAX_MODULES, ModuleLength, Overrun, Reach,
    fit_chain, fit_to_end, fit_with_module_length,
};
pub use ik::{IkSolution, Target, beam_for_target, solve_ik};
pub use limits::{JointLimit, LimitViolation};
pub use solve::END_TOLERANCE;
