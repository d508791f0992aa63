//! The default module length: joint N on the free end, and its well-posedness.

mod common;

use chainfit::{Certification, CircularArc, Curve, Reach, fit_to_end, fit_with_module_length};
use common::*;

#[test]
fn joint_n_on_the_free_end() {
    let curves: Vec<Box<dyn Curve>> = vec![
        Box::new(fig10b()),
        Box::new(beam(BeamModel::Cubic, 1.0, 0.3, -0.8)),
        Box::new(beam(BeamModel::KohLiu, 3.0, 0.0, 0.0)),
        Box::new(CircularArc::new(1.0, 2.5).unwrap()),
        Box::new(sampled(&fig10b(), 64)),
    ];
    for curve in &curves {
        for n in [1, 2, 5, 11, 50, 400] {
            let fit = fit_to_end(curve.as_ref(), n).unwrap();
            let end = curve.point(1.0);
            let last = *fit.chain.joints().last().unwrap();
            assert!((last - end).norm() <= 1e-12, "N = {n}: {last} vs {end}");
            assert_eq!(fit.reach, Reach::AtEnd);
            assert_eq!(*fit.chain.joint_params().last().unwrap(), 1.0);
            assert_module_lengths(&fit.chain, 1e-12);
            // The chain is shorter than the curve, and at least the chord.
            let total = n as f64 * fit.chain.module_length();
            assert!(total <= curve.arc_length() * (1.0 + 1e-12));
            assert!(total >= (end - curve.point(0.0)).norm() * (1.0 - 1e-12));
        }
    }
}

#[test]
fn printed_default_length_reproduces_the_chain() {
    let b = fig10b();
    let fit = fit_to_end(&b, 11).unwrap();
    let again = fit_with_module_length(&b, 11, fit.chain.module_length()).unwrap();
    assert_eq!(again.reach, Reach::AtEnd);
    for (p, q) in fit.chain.joints().iter().zip(again.chain.joints()) {
        assert!((p - q).norm() < 1e-12);
    }
}

/// u_N(l) sampled over the bracket [chord / N, arc / N] is increasing, and the solved
/// length is where it crosses 1 (checked against a bisection on the sampled function).
#[test]
fn last_joint_parameter_is_monotone_in_the_module_length() {
    for curve in [fig10b(), beam(BeamModel::Cubic, 1.0, -0.5, 1.2)] {
        for n in [3, 11] {
            let chord = (curve.point(1.0) - curve.point(0.0)).norm();
            let (lo, hi) = (chord / n as f64, curve.arc_length() / n as f64);
            let mut previous = f64::NEG_INFINITY;
            for i in 0..=200 {
                let l = lo + (hi - lo) * i as f64 / 200.0;
                let u = last_param(&curve, n, l);
                assert!(u > previous, "u_N not increasing at l = {l}");
                previous = u;
            }
            assert!(last_param(&curve, n, lo) <= 1.0 && last_param(&curve, n, hi) >= 1.0);
            let (mut a, mut b) = (lo, hi);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if !(m > a && m < b) {
                    break;
                }
                if last_param(&curve, n, m) < 1.0 {
                    a = m
                } else {
                    b = m
                }
            }
            let solved = fit_to_end(&curve, n).unwrap().chain.module_length();
            assert!((solved - a).abs() <= 1e-13, "{solved} vs bisection {a}");
        }
    }
}

#[test]
fn certification_levels() {
    // Gentle curve: the whole beam turns through less than 1.5 rad.
    let gentle = beam(BeamModel::KohLiu, 1.0, 0.1, 0.1);
    assert_eq!(
        fit_to_end(&gentle, 11).unwrap().certification,
        Certification::Global
    );
    // Fig. 10(b): the tangent swings through more than a quarter turn, each module less.
    assert_eq!(
        fit_to_end(&fig10b(), 11).unwrap().certification,
        Certification::Local
    );
    // A 1.5-turn arc with 4 modules: each spans 3 pi / 4 of turning, found by scanning.
    let arc = CircularArc::new(1.0, 3.0 * std::f64::consts::PI).unwrap();
    assert_eq!(
        fit_to_end(&arc, 4).unwrap().certification,
        Certification::ScanResolution
    );
}

#[test]
fn iterations_are_few() {
    let fit = fit_to_end(&fig10b(), 11).unwrap();
    assert!(fit.iterations <= 4, "{} chains laid", fit.iterations);
    let straight = beam(BeamModel::KohLiu, 1.0, 0.0, 0.0);
    let fit = fit_to_end(&straight, 11).unwrap();
    assert!(fit.iterations <= 2);
    assert!((fit.chain.module_length() - 1.0 / 11.0).abs() < 1e-15);
}
