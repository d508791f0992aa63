//! Fitting a chain of N equal modules onto a curve: the public entry points and reports.

use crate::chain::{Chain, wrap_angle};
use crate::crossing::Precision;
use crate::curve::Curve;
use crate::error::FitError;
use crate::probe::{Eval, Probe};
use crate::solve::{END_TOLERANCE, solve_end_length};
use crate::walk::{Guess, walk};

/// Largest accepted number of modules.
pub const MAX_MODULES: usize = 100_000;

/// How the module length is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum ModuleLength {
    /// Solve for the length that puts joint N exactly on the free end (the default). The
    /// chain is then a little shorter than the curve.
    #[default]
    FitEnd,
    /// Use this length; the report says how far joint N ends from the free end.
    Fixed(f64),
}

/// What to do when a chain of fixed module length is longer than the curve ahead.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Overrun {
    /// Fail with [`FitError::ChainOffCurve`] (the default).
    #[default]
    Error,
    /// Continue on the free end's tangent line, `P(1) + (u - 1) P'(1)` for `u > 1`, and
    /// report [`Reach::Overrun`].
    ExtendTangent,
}

/// Options of [`fit_chain`].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct FitOptions {
    /// How the module length is chosen.
    pub module_length: ModuleLength,
    /// What to do when the chain runs past the free end (fixed module length only).
    pub overrun: Overrun,
}

/// The end effector against the curve's free end: `(dx, dy) = joint N - P(1)`, `distance =
/// |(dx, dy)|`, `dheading` = last module's heading minus the free end's tangent angle,
/// wrapped into `(-pi, pi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndError {
    /// x error.
    pub dx: f64,
    /// y error.
    pub dy: f64,
    /// Position error.
    pub distance: f64,
    /// Heading error (radians).
    pub dheading: f64,
}

/// Where the chain ends relative to the curve's free end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reach {
    /// Joint N is on the free end (within [`END_TOLERANCE`]).
    AtEnd,
    /// The chain ends on the curve before the free end.
    Short {
        /// `1 - u_N`: how much of the curve's parameter range is left.
        remaining: f64,
        /// Whether N l_m is at least the distance from the base to the free end. When
        /// false, no configuration of this chain reaches the free end at all.
        end_in_reach: bool,
    },
    /// The chain is longer than the curve: joints from `first_beyond` on lie on the tangent
    /// extension ([`Overrun::ExtendTangent`]).
    Overrun {
        /// Index of the first joint past the free end.
        first_beyond: usize,
        /// Distance of joint N along the extension past the free end.
        beyond: f64,
    },
}

/// How far the "first crossing ahead" and the module length are certified.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Certification {
    /// The whole curve turns through less than [`crate::curve::MONOTONE_TURN`]: every
    /// crossing is the only one in reach, and `u_N(l)` is increasing for every `l`, so the
    /// default module length is unique.
    Global,
    /// Every module spans less than [`crate::curve::MONOTONE_TURN`] of turning: each
    /// crossing is certainly the first, and the default module length is locally unique.
    Local,
    /// Some crossing lies beyond its joint's monotone range and was found by scanning:
    /// first up to the scan resolution (a curve that leaves and re-enters the circle within
    /// one [`crate::curve::SCAN_TURN`] step, i.e. nearly grazes it, can be missed).
    ScanResolution,
}

/// A fitted chain and how it meets the curve's free end.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The chain.
    pub chain: Chain,
    /// End effector against the free end.
    pub end_error: EndError,
    /// Where the chain ends.
    pub reach: Reach,
    /// What the result is certified to be.
    pub certification: Certification,
    /// Chains laid to solve for the module length (0 for a fixed length).
    pub iterations: usize,
}

/// Fits `modules` equal modules onto `curve`: joint 0 at `P(0)`, each next joint the first
/// point ahead on the curve at distance `l_m` from the previous one.
///
/// # Errors
/// [`FitError::NoModules`], [`FitError::TooManyModules`]; for a fixed length
/// [`FitError::NonFinite`], [`FitError::NonPositiveModuleLength`],
/// [`FitError::ModuleLengthOutOfScale`], [`FitError::ChainOffCurve`] (with
/// [`Overrun::Error`]); [`FitError::NoExactFit`] when no module length puts joint N on the
/// free end; [`FitError::InvalidCurve`], [`FitError::ScanLimit`] for unusable curves.
pub fn fit_chain<C: Curve + ?Sized>(
    curve: &C,
    modules: usize,
    options: FitOptions,
) -> Result<Fit, FitError> {
    if modules == 0 {
        return Err(FitError::NoModules);
    }
    if modules > MAX_MODULES {
        return Err(FitError::TooManyModules {
            modules,
            max: MAX_MODULES,
        });
    }
    let probe = Probe::new(curve)?;
    let mut joints = Vec::with_capacity(modules + 1);
    let (length, monotone, iterations) = match options.module_length {
        ModuleLength::FitEnd => {
            let s = solve_end_length(&probe, modules, &mut joints)?;
            (s.length, s.monotone, s.iterations)
        }
        ModuleLength::Fixed(length) => {
            check_length(&probe, length)?;
            let extend = options.overrun == Overrun::ExtendTangent;
            let mut sensitivities = Vec::with_capacity(modules + 1);
            match walk(
                &probe,
                length,
                modules,
                extend,
                Guess::Span,
                Precision::Full,
                &mut joints,
                &mut sensitivities,
            )? {
                Ok(w) => (length, w.monotone, 0),
                Err(off) => {
                    return Err(FitError::ChainOffCurve {
                        joint: off.joint,
                        modules,
                        module_length: length,
                        from_u: joints[off.joint - 1].u,
                        gap: off.gap,
                    });
                }
            }
        }
    };
    let certification = match (monotone, probe.gently_turning) {
        (false, _) => Certification::ScanResolution,
        (true, true) => Certification::Global,
        (true, false) => Certification::Local,
    };
    Ok(report(&probe, &joints, length, certification, iterations))
}

/// [`fit_chain`] with the default module length (joint N on the free end).
///
/// # Errors
/// As [`fit_chain`].
pub fn fit_to_end<C: Curve + ?Sized>(curve: &C, modules: usize) -> Result<Fit, FitError> {
    fit_chain(curve, modules, FitOptions::default())
}

/// [`fit_chain`] with a fixed module length, failing when the chain runs off the curve.
///
/// # Errors
/// As [`fit_chain`].
pub fn fit_with_module_length<C: Curve + ?Sized>(
    curve: &C,
    modules: usize,
    module_length: f64,
) -> Result<Fit, FitError> {
    let options = FitOptions {
        module_length: ModuleLength::Fixed(module_length),
        overrun: Overrun::Error,
    };
    fit_chain(curve, modules, options)
}

fn check_length<C: Curve + ?Sized>(probe: &Probe<'_, C>, length: f64) -> Result<(), FitError> {
    if !length.is_finite() {
        return Err(FitError::NonFinite {
            name: "module length",
            value: length,
        });
    }
    if length <= 0.0 {
        return Err(FitError::NonPositiveModuleLength { value: length });
    }
    let (min, max) = (1e-12 * probe.speed_bound, 1e12 * probe.speed_bound);
    if !(min..=max).contains(&length) {
        return Err(FitError::ModuleLengthOutOfScale {
            value: length,
            min,
            max,
        });
    }
    Ok(())
}

fn report<C: Curve + ?Sized>(
    probe: &Probe<'_, C>,
    joints: &[Eval],
    length: f64,
    certification: Certification,
    iterations: usize,
) -> Fit {
    let chain = Chain::from_joints(length, joints);
    let end = chain.end_effector();
    let d = end.position - probe.end.p;
    let end_error = EndError {
        dx: d.x,
        dy: d.y,
        distance: d.norm(),
        dheading: wrap_angle(end.heading - probe.end_angle),
    };
    let last = joints[joints.len() - 1];
    let reach = if end_error.distance <= END_TOLERANCE * probe.scale {
        Reach::AtEnd
    } else if last.u <= 1.0 {
        let n = chain.modules() as f64;
        Reach::Short {
            remaining: 1.0 - last.u,
            end_in_reach: n * length >= (probe.end.p - probe.start.p).norm(),
        }
    } else {
        Reach::Overrun {
            first_beyond: joints
                .iter()
                .position(|e| e.u > 1.0)
                .unwrap_or(joints.len() - 1),
            beyond: (last.u - 1.0) * probe.end.d.norm(),
        }
    };
    Fit {
        chain,
        end_error,
        reach,
        certification,
        iterations,
    }
}
