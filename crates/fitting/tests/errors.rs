//! Invalid inputs give typed errors, never panics or NaN.

mod common;

use beam::BeamError;
use chainfit::*;
use common::*;
use nalgebra::{Point2, Vector2};
use proptest::prelude::*;

#[test]
fn no_modules() {
    let b = fig10b();
    assert_eq!(fit_to_end(&b, 0).unwrap_err(), FitError::NoModules);
    assert_eq!(
        fit_with_module_length(&b, 0, 0.1).unwrap_err(),
        FitError::NoModules
    );
    assert!(matches!(
        fit_to_end(&b, MAX_MODULES + 1).unwrap_err(),
        FitError::TooManyModules { .. }
    ));
}

#[test]
fn bad_module_lengths() {
    let b = fig10b();
    for l in [0.0, -0.1, -0.0] {
        assert!(matches!(
            fit_with_module_length(&b, 3, l).unwrap_err(),
            FitError::NonPositiveModuleLength { .. }
        ));
    }
    for l in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(
            fit_with_module_length(&b, 3, l).unwrap_err(),
            FitError::NonFinite { .. }
        ));
    }
    for l in [1e-300, 1e300] {
        assert!(matches!(
            fit_with_module_length(&b, 3, l).unwrap_err(),
            FitError::ModuleLengthOutOfScale { .. }
        ));
    }
    // Too long for the curve: the chain runs off the free end.
    let err = fit_with_module_length(&b, 11, 0.2).unwrap_err();
    assert!(matches!(err, FitError::ChainOffCurve { .. }), "{err}");
    let text = err.to_string();
    assert!(text.contains("runs off the free end"), "{text}");
}

#[test]
fn bad_curves() {
    assert!(try_curve(BeamModel::KohLiu, f64::NAN, 0.0, 0.0).is_err());
    assert!(try_curve(BeamModel::KohLiu, 0.0, 0.0, 0.0).is_err());
    assert!(try_curve(BeamModel::KohLiu, -1.0, 0.0, 0.0).is_err());
    assert!(try_curve(BeamModel::KohLiu, 1.0, 0.0, 1.6).is_err());
    assert!(try_curve(BeamModel::KohLiu, 1.0, f64::INFINITY, 0.0).is_err());
    assert!(try_curve(BeamModel::Cubic, 1e200, 0.0, 0.0).is_err());
    assert!(CircularArc::new(0.0, 1.0).is_err());
    assert!(CircularArc::new(1.0, f64::NAN).is_err());
    assert!(Polyline::new(vec![Point2::new(0.0, 0.0)]).is_err());
    assert!(Polyline::new(vec![Point2::new(0.0, 0.0), Point2::new(0.0, 0.0)]).is_err());
    assert!(Polyline::new(vec![Point2::new(0.0, 0.0), Point2::new(f64::NAN, 0.0)]).is_err());
}

/// A curve whose methods can be made to misbehave.
struct Broken {
    nan_at: Option<f64>,
    speed: f64,
    arc: f64,
    stuck: bool,
}

impl Curve for Broken {
    fn point(&self, u: f64) -> Point2<f64> {
        match self.nan_at {
            Some(v) if u >= v => Point2::new(f64::NAN, 0.0),
            _ => Point2::new(u, 0.0),
        }
    }
    fn tangent_angle(&self, _: f64) -> f64 {
        0.0
    }
    fn derivative(&self, _: f64) -> Vector2<f64> {
        Vector2::new(1.0, 0.0)
    }
    fn speed_bound(&self) -> f64 {
        self.speed
    }
    fn arc_length(&self) -> f64 {
        self.arc
    }
    fn turn_limit(&self, u: f64, _: f64) -> f64 {
        if self.stuck { u } else { 1.0 }
    }
}

#[test]
fn misbehaving_curves_are_reported() {
    let good = Broken {
        nan_at: None,
        speed: 1.0,
        arc: 1.0,
        stuck: false,
    };
    assert!(fit_to_end(&good, 4).is_ok());
    for curve in [
        Broken {
            nan_at: Some(0.5),
            ..good
        },
        Broken {
            nan_at: Some(0.0),
            ..good
        },
        Broken {
            speed: f64::NAN,
            ..good
        },
        Broken {
            speed: -1.0,
            ..good
        },
        Broken { arc: 0.0, ..good },
        Broken {
            arc: f64::INFINITY,
            ..good
        },
        Broken {
            stuck: true,
            ..good
        },
    ] {
        for result in [
            fit_to_end(&curve, 4),
            fit_with_module_length(&curve, 4, 0.2),
        ] {
            let err = result.unwrap_err();
            assert!(matches!(err, FitError::InvalidCurve(_)), "{err}");
        }
    }
}

/// A target pose relative to the base: position `(x, y)`, heading of the last module.
#[derive(Clone, Copy)]
struct Target {
    x: f64,
    y: f64,
    heading: f64,
}

fn t(x: f64, y: f64, heading: f64) -> Target {
    Target { x, y, heading }
}

/// Why inverse kinematics failed: no beam ends at the target, or no chain fits it.
#[derive(Debug)]
enum Ik {
    Beam(BeamError),
    Fit(FitError),
}

/// Inverse kinematics as beamplan does it: the extensible beam ending at the target
/// (span `x`, deflection `y`, end angle `heading`), and the chain fitted onto it.
fn solve_ik(
    model: BeamModel,
    target: Target,
    modules: usize,
    options: FitOptions,
) -> Result<Fit, Ik> {
    let beam = try_curve(model, target.x, target.y, target.heading).map_err(Ik::Beam)?;
    fit_chain(&beam, modules, options).map_err(Ik::Fit)
}

#[test]
fn targets_out_of_reach() {
    let m = BeamModel::KohLiu;
    let options = FitOptions::default();
    assert!(matches!(
        solve_ik(m, t(0.0, 0.2, 0.0), 11, options),
        Err(Ik::Beam(BeamError::NonPositiveLength(_)))
    ));
    assert!(matches!(
        solve_ik(m, t(-1.0, 0.2, 0.0), 11, options),
        Err(Ik::Beam(BeamError::NonPositiveLength(_)))
    ));
    for h in [
        1.58,
        -2.0,
        std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
    ] {
        assert!(matches!(
            solve_ik(m, t(1.0, 0.2, h), 11, options),
            Err(Ik::Beam(BeamError::SlopeOutOfRange { .. }))
        ));
    }
    assert!(matches!(
        solve_ik(m, t(f64::NAN, 0.2, 0.0), 11, options),
        Err(Ik::Beam(BeamError::NonFinite { .. }))
    ));
    assert!(matches!(
        solve_ik(m, t(1.0, f64::INFINITY, 0.0), 11, options),
        Err(Ik::Beam(BeamError::NonFinite { .. }))
    ));
    assert!(matches!(
        solve_ik(m, t(1e200, 0.0, 0.0), 11, options),
        Err(Ik::Beam(BeamError::OutOfScale { .. }))
    ));
    assert!(matches!(
        solve_ik(m, t(1.0, 0.2, 0.3), 0, options),
        Err(Ik::Fit(FitError::NoModules))
    ));
    // A fixed module length too long for the beam through the target.
    let fixed = FitOptions {
        module_length: ModuleLength::Fixed(0.5),
        overrun: Overrun::Error,
    };
    assert!(matches!(
        solve_ik(m, t(1.0, 0.2, 0.3), 11, fixed),
        Err(Ik::Fit(FitError::ChainOffCurve { .. }))
    ));
}

#[test]
fn limits_and_widths() {
    assert!(JointLimit::new(1.0, -1.0).is_err());
    assert!(JointLimit::new(f64::NAN, 1.0).is_err());
    assert!(JointLimit::symmetric(-0.1).is_err());
    assert!(JointLimit::new(f64::NEG_INFINITY, f64::INFINITY).is_ok());
    let fit = fit_to_end(&fig10b(), 11).unwrap();
    assert!(matches!(
        fit.chain.limit_violations(&[None; 3]),
        Err(FitError::LimitCount {
            got: 3,
            expected: 11
        })
    ));
    for w in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            fit.chain.module_rectangles(w),
            Err(FitError::InvalidWidth { .. })
        ));
    }
}

fn finite_fit(fit: &Fit) -> bool {
    let c = &fit.chain;
    c.joints()
        .iter()
        .all(|p| p.x.is_finite() && p.y.is_finite())
        && c.joint_angles().iter().all(|a| a.is_finite())
        && c.module_length().is_finite()
        && fit.end_error.distance.is_finite()
        && fit.end_error.dheading.is_finite()
}

proptest! {
    #![proptest_config(proptest_config(300))]

    /// Any input: an error or a finite result, never a panic.
    #[test]
    fn never_panics_or_nan(
        span in prop_oneof![Just(f64::NAN), Just(0.0), -1.0f64..1e3, Just(1e-90), Just(1e90)],
        delta in prop_oneof![Just(f64::INFINITY), -1e3f64..1e3, Just(1e95)],
        phi in -1.6f64..1.6,
        n in 0usize..60,
        l in prop_oneof![Just(f64::NAN), Just(-1.0), 1e-6f64..10.0, Just(1e-95)],
        turn in -1e3f64..1e3,
    ) {
        if let Ok(b) = try_curve(BeamModel::KohLiu, span, delta, phi) {
            if let Ok(fit) = fit_to_end(&b, n) { prop_assert!(finite_fit(&fit)); }
            if let Ok(fit) = fit_with_module_length(&b, n, l) { prop_assert!(finite_fit(&fit)); }
            let options = FitOptions { module_length: ModuleLength::Fixed(l), overrun: Overrun::ExtendTangent };
            if let Ok(fit) = fit_chain(&b, n, options) { prop_assert!(finite_fit(&fit)); }
        }
        if let Ok(a) = CircularArc::new(span.abs(), turn) {
            if let Ok(fit) = fit_to_end(&a, n) { prop_assert!(finite_fit(&fit)); }
            if let Ok(fit) = fit_with_module_length(&a, n, l) { prop_assert!(finite_fit(&fit)); }
        }
        if let Ok(fit) = solve_ik(BeamModel::Cubic, t(span, delta, phi), n, FitOptions::default()) {
            prop_assert!(finite_fit(&fit));
        }
    }
}
