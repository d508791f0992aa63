//! Joint angles, end-effector pose, module rectangles, joint limits, inverse kinematics.

mod common;

use std::f64::consts::PI;

use chainfit::*;
use common::*;
use nalgebra::{Point2, Vector2};

#[test]
fn angles_rebuild_the_joints() {
    for curve in [fig10b(), beam(BeamModel::Cubic, 2.0, 0.7, -1.3)] {
        let fit = fit_to_end(&curve, 11).unwrap();
        let c = &fit.chain;
        // Forward kinematics from the relative angles and the module length.
        let mut p = Point2::origin();
        let mut heading = 0.0;
        for (k, a) in c.joint_angles().iter().enumerate() {
            assert!(*a > -PI && *a <= PI);
            heading += a;
            assert!((heading - c.headings()[k]).abs() < 1e-12);
            p += Vector2::new(heading.cos(), heading.sin()) * c.module_length();
            assert!((p - c.joints()[k + 1]).norm() < 1e-12, "joint {}", k + 1);
        }
        let pose = c.end_effector();
        assert_eq!(pose.position, *c.joints().last().unwrap());
        assert_eq!(pose.heading, *c.headings().last().unwrap());
        let e = fit.end_error;
        let end = curve.point(1.0);
        assert_eq!(e.dx, pose.position.x - end.x);
        assert_eq!(e.dy, pose.position.y - end.y);
        assert!((e.dheading - (pose.heading - curve.tangent_angle(1.0))).abs() < 1e-15);
    }
}

#[test]
fn rectangles_cover_the_modules() {
    let fit = fit_to_end(&fig10b(), 11).unwrap();
    let rects = fit.chain.module_rectangles(0.04).unwrap();
    assert_eq!(rects.len(), 11);
    for (k, r) in rects.iter().enumerate() {
        let (a, b) = (fit.chain.joints()[k], fit.chain.joints()[k + 1]);
        assert!((r.center - nalgebra::center(&a, &b)).norm() < 1e-15);
        assert!((r.half_extents.x - 0.5 * fit.chain.module_length()).abs() < 1e-12);
        assert_eq!(r.half_extents.y, 0.02);
        assert_eq!(r.angle, fit.chain.headings()[k]);
        // The module's end points are the midpoints of the rectangle's short sides.
        let c = r.corners();
        assert!((nalgebra::center(&c[0], &c[3]) - a).norm() < 1e-12);
        assert!((nalgebra::center(&c[1], &c[2]) - b).norm() < 1e-12);
        assert!(((c[3] - c[0]).norm() - 0.04).abs() < 1e-12);
    }
    assert!(fit.chain.module_rectangles(0.0).is_ok());
}

#[test]
fn joint_limit_violations() {
    let fit = fit_to_end(&fig10b(), 11).unwrap();
    let angles = fit.chain.joint_angles().to_vec();
    let limit = JointLimit::symmetric(20.0_f64.to_radians()).unwrap();
    let v = fit.chain.uniform_limit_violations(limit);
    let expected: Vec<usize> = (0..11).filter(|&k| angles[k].abs() > limit.max()).collect();
    assert!(!expected.is_empty());
    assert_eq!(v.iter().map(|x| x.joint).collect::<Vec<_>>(), expected);
    for x in &v {
        assert!((x.excess - (x.angle.abs() - limit.max())).abs() < 1e-15);
    }
    // Per-joint optional limits: only joint 6 limited, to a band that excludes its angle.
    let mut limits = vec![None; 11];
    limits[6] = Some(JointLimit::new(angles[6] + 0.1, f64::INFINITY).unwrap());
    let v = fit.chain.limit_violations(&limits).unwrap();
    assert_eq!(v.len(), 1);
    assert_eq!(v[0].joint, 6);
    assert!((v[0].excess - 0.1).abs() < 1e-12);
    let wide = JointLimit::symmetric(PI).unwrap();
    assert!(fit.chain.uniform_limit_violations(wide).is_empty());
}

#[test]
fn fixed_length_reports_reach() {
    let b = fig10b();
    let default = fit_to_end(&b, 11).unwrap().chain.module_length();
    // Shorter: ends on the curve before the free end, the free end still within reach.
    let short = fit_with_module_length(&b, 11, 0.95 * default).unwrap();
    match short.reach {
        Reach::Short {
            remaining,
            end_in_reach,
        } => {
            assert!(remaining > 0.0 && end_in_reach);
            let u = *short.chain.joint_params().last().unwrap();
            assert!((remaining - (1.0 - u)).abs() < 1e-15);
        }
        r => panic!("{r:?}"),
    }
    assert!(short.end_error.distance > 0.01);
    // Much shorter: N l_m below the distance to the free end: out of reach altogether.
    let tiny = fit_with_module_length(&b, 11, 0.05).unwrap();
    assert!(matches!(
        tiny.reach,
        Reach::Short {
            end_in_reach: false,
            ..
        }
    ));
    // Longer, with the tangent extension: the overrun is reported.
    let options = FitOptions {
        module_length: ModuleLength::Fixed(1.05 * default),
        overrun: Overrun::ExtendTangent,
    };
    let long = fit_chain(&b, 11, options).unwrap();
    match long.reach {
        Reach::Overrun {
            first_beyond,
            beyond,
        } => {
            assert_eq!(first_beyond, 11);
            assert!((beyond - long.end_error.distance).abs() < 1e-12);
        }
        r => panic!("{r:?}"),
    }
}

#[test]
fn inverse_kinematics_reaches_targets() {
    for model in [BeamModel::KohLiu, BeamModel::Cubic] {
        for &(x, y, heading) in &[
            (1.0, 0.0, 0.0),
            (0.8, 0.3, 1.0),
            (1.5, -0.6, -1.4),
            (0.5, 0.45, -1.2),
        ] {
            // The extensible beam through the target (span x, delta y, phi heading) and the
            // chain fitted onto it.
            let target = curve(model, x, y, heading);
            let fit = fit_chain(&target, 11, FitOptions::default()).unwrap();
            assert_eq!(target.shape().span(), x);
            assert_eq!(target.shape().delta(), y);
            assert_eq!(target.shape().phi(), heading);
            let pose = fit.chain.end_effector();
            assert!((pose.position - Point2::new(x, y)).norm() < 1e-12);
            // The heading error is the chord-vs-tangent angle of the last module.
            assert!(fit.end_error.dheading.abs() < 0.2);
            assert!((fit.end_error.dheading - (pose.heading - heading)).abs() < 1e-12);
            assert_module_lengths(&fit.chain, 1e-12);
            assert_on_beam(&target, &fit.chain, 1e-9);
        }
    }
}
