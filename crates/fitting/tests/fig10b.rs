//! Koh and Liu's Fig. 10(b): 11 modules on the extensible Koh-Liu beam with
//! delta_F / L = 0.2 and end slope phi_F = 2.0 (small-deflection reading: tan phi = 2),
//! L = 1. Our convention (SCENES.md): delta_F = -delta, phi_F = -tan(phi), so
//! delta = -0.2, phi = -atan(2) (y up; the paper draws the deflection downward).

mod common;

use chainfit::{Curve, FitOptions, Reach, fit_chain, fit_to_end};
use common::*;

#[test]
fn fig10b_eleven_modules() {
    let b = fig10b();
    assert!((b.shape().phi() + 2.0_f64.atan()).abs() < 1e-15);
    assert!((b.shape().phi().to_degrees() + 63.434_948_822_922).abs() < 1e-9);
    let fit = fit_to_end(&b, 11).unwrap();
    let chain = &fit.chain;
    println!("module length {:.15}", chain.module_length());
    for (k, (p, u)) in chain.joints().iter().zip(chain.joint_params()).enumerate() {
        let angle = chain.joint_angles().get(k).map(|a| a.to_degrees());
        println!(
            "joint {k:2}: u {u:.12}  ({:+.12}, {:+.12})  angle {angle:?} deg",
            p.x, p.y
        );
    }
    assert_eq!(chain.joints().len(), 12);
    assert_eq!(chain.joint_angles().len(), 11);
    assert_eq!(fit.reach, Reach::AtEnd);
    assert!(fit.end_error.distance <= 1e-12);
    assert_module_lengths(chain, 1e-12);
    assert_on_beam(&b, chain, 1e-12);
    assert_first_crossings(&b, chain, 1000);
    // Regression values (this implementation, checked by the invariants above).
    assert!((chain.module_length() - 0.113_560_293_420_070).abs() < 1e-13);
    assert!((b.arc_length() - 1.253_437_984_899).abs() < 1e-11);
    // The chain is a little shorter than the curve.
    let deficit = b.arc_length() - 11.0 * chain.module_length();
    assert!(deficit > 0.0 && deficit < 0.005, "{deficit}");
    // The shape rises first (the beam's end slope dominates its small deflection), then
    // dives to the free end: joint 6 is the highest, all x increase.
    let ys: Vec<f64> = chain.joints().iter().map(|p| p.y).collect();
    let top = ys
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap()
        .0;
    assert_eq!(top, 6);
    assert!(chain.joints().windows(2).all(|w| w[1].x > w[0].x));
    // Joint angles sum to the last module's heading, within a degree of the end tangent.
    let sum: f64 = chain.joint_angles().iter().sum();
    assert!((sum - chain.end_effector().heading).abs() < 1e-12);
    assert!(fit.end_error.dheading.abs() < 1.0_f64.to_radians());
    // The mirror image (delta = +0.2, phi = +atan 2) mirrors the joints and angles.
    let up = beam(BeamModel::KohLiu, 1.0, 0.2, 2.0);
    let mirrored = fit_to_end(&up, 11).unwrap();
    for (p, q) in chain.joints().iter().zip(mirrored.chain.joints()) {
        assert!((p.x - q.x).abs() < 1e-12 && (p.y + q.y).abs() < 1e-12);
    }
    for (a, b) in chain
        .joint_angles()
        .iter()
        .zip(mirrored.chain.joint_angles())
    {
        assert!((a + b).abs() < 1e-12);
    }
}

#[test]
fn fig10b_through_inverse_kinematics() {
    // The target pose (1, -0.2, -atan 2) as the extensible beam ending there.
    let target = curve(BeamModel::KohLiu, 1.0, -0.2, -(2.0_f64).atan());
    let ik = fit_chain(&target, 11, FitOptions::default()).unwrap();
    let direct = fit_to_end(&fig10b(), 11).unwrap();
    assert_eq!(ik.chain, direct.chain);
    let end = target.point(1.0);
    assert!((end.x - 1.0).abs() < 1e-15 && (end.y + 0.2).abs() < 1e-15);
}
