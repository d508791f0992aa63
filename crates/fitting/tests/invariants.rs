//! Module lengths, joints on the curve, first crossings: for every curve family.

mod common;

use chainfit::{
    CircularArc, Curve, FitOptions, ModuleLength, Overrun, Polyline, fit_chain, fit_to_end,
    fit_with_module_length,
};
use common::*;
use nalgebra::Point2;
use proptest::prelude::*;

fn check_all<C: Curve + ?Sized>(curve: &C, modules: usize) {
    let fit = match fit_to_end(curve, modules) {
        Ok(fit) => fit,
        Err(e) => {
            assert_genuine_no_fit(curve, modules, &e);
            return;
        }
    };
    assert_eq!(fit.chain.joints().len(), modules + 1);
    assert_eq!(fit.chain.joint_angles().len(), modules);
    assert_module_lengths(&fit.chain, 1e-12);
    assert_on_curve(curve, &fit.chain, 1e-9);
    assert_first_crossings(curve, &fit.chain, 400);
    // A fixed length a little shorter than the default stays on the curve too.
    let short = fit_with_module_length(curve, modules, 0.97 * fit.chain.module_length()).unwrap();
    assert_module_lengths(&short.chain, 1e-12);
    assert_on_curve(curve, &short.chain, 1e-9);
    assert_first_crossings(curve, &short.chain, 400);
}

#[test]
fn koh_liu_and_cubic_beams() {
    for model in [BeamModel::KohLiu, BeamModel::Cubic] {
        for &(delta, slope) in &[
            (0.0, 0.0),
            (0.2, 2.0),
            (-0.2, -2.0),
            (0.5, -1.0),
            (-0.7, 5.0),
            (0.1, 0.1),
            (0.9, 20.0),
        ] {
            let b = beam(model, 1.0, delta, slope);
            for n in [1, 2, 3, 11, 40] {
                check_all(&b, n);
                if let Ok(fit) = fit_to_end(&b, n) {
                    assert_on_beam(&b, &fit.chain, 1e-9);
                }
            }
            // The 11-module chain (Fig. 10(b)'s count) fits all but the extreme S shape
            // (end slope 20 with the graph dipping to about -3.6 L first).
            assert_eq!(fit_to_end(&b, 11).is_ok(), slope < 20.0);
        }
    }
}

#[test]
fn arcs_including_curls() {
    for &turn in &[0.0, 0.3, -1.0, 3.0, -6.0, 3.0 * std::f64::consts::PI] {
        let arc = CircularArc::new(2.0, turn).unwrap();
        for n in [4, 7, 11, 30] {
            check_all(&arc, n);
        }
    }
}

#[test]
fn polylines() {
    let b = fig10b();
    let poly = sampled(&b, 64);
    for n in [1, 5, 11, 63, 64, 200] {
        check_all(&poly, n);
    }
    let zigzag = Polyline::new(
        (0..20)
            .map(|i| Point2::new(i as f64 * 0.1, if i % 2 == 0 { 0.0 } else { 0.08 }))
            .collect(),
    )
    .unwrap();
    for n in [3, 9, 19, 25] {
        check_all(&zigzag, n);
    }
}

#[test]
fn joints_on_the_extension_follow_the_tangent() {
    let b = fig10b();
    let options = FitOptions {
        module_length: ModuleLength::Fixed(b.arc_length() / 5.0),
        overrun: Overrun::ExtendTangent,
    };
    let fit = fit_chain(&b, 5, options).unwrap();
    assert_module_lengths(&fit.chain, 1e-12);
    let end = b.point(1.0);
    let d = b.derivative(1.0);
    for (p, &u) in fit.chain.joints().iter().zip(fit.chain.joint_params()) {
        if u > 1.0 {
            assert!((p - (end + (u - 1.0) * d)).norm() < 1e-12);
        }
    }
}

proptest! {
    #![proptest_config(proptest_config(200))]

    #[test]
    fn random_beams(
        cubic in any::<bool>(),
        span in 0.1f64..10.0,
        d in -1.0f64..1.0,
        phi in -1.5f64..1.5,
        n in 1usize..40,
    ) {
        let model = if cubic { BeamModel::Cubic } else { BeamModel::KohLiu };
        let b = curve(model, span, d * span, phi);
        let fit = match fit_to_end(&b, n) {
            Ok(fit) => fit,
            Err(e) => {
                assert_genuine_no_fit(&b, n, &e);
                return Ok(());
            }
        };
        let scale = span.max(b.arc_length());
        assert_module_lengths(&fit.chain, 1e-12 * scale);
        assert_on_curve(&b, &fit.chain, 1e-9 * scale);
        assert_on_beam(&b, &fit.chain, 1e-9 * scale);
        assert_first_crossings(&b, &fit.chain, 200);
        prop_assert!(fit.end_error.distance <= 1e-12 * scale);
    }

    #[test]
    fn random_arcs(length in 0.1f64..10.0, turn in -12.0f64..12.0, n in 1usize..40, frac in 0.3f64..1.0) {
        let arc = CircularArc::new(length, turn).unwrap();
        // A fixed length below the curve's: placeable iff the chord fits the circle
        // (x = l / 2R <= 1) and the chain's angular span 2 n asin(x) fits the arc.
        let l = frac * length / n as f64;
        let x = 0.5 * l * turn.abs() / length;
        let fits = x < 1.0 - 1e-9 && 2.0 * n as f64 * x.asin() < turn.abs() * (1.0 - 1e-9);
        let off = x > 1.0 + 1e-9 || 2.0 * n as f64 * x.min(1.0).asin() > turn.abs() * (1.0 + 1e-9);
        match fit_with_module_length(&arc, n, l) {
            Ok(fit) => {
                prop_assert!(!off || turn == 0.0);
                assert_module_lengths(&fit.chain, 1e-12 * length);
                assert_on_curve(&arc, &fit.chain, 1e-9 * length);
                assert_first_crossings(&arc, &fit.chain, 200);
            }
            Err(e) => {
                prop_assert!(!fits || turn == 0.0, "{e}");
                prop_assert!(matches!(e, chainfit::FitError::ChainOffCurve { .. }), "{e}");
            }
        }
    }
}
