//! The test curves themselves: the trait contract (on which the fitter's guarantees rest).

mod common;

use std::f64::consts::PI;

use chainfit::{CircularArc, Curve, Polyline, curve::MONOTONE_TURN};
use common::*;
use nalgebra::Point2;

fn check_contract<C: Curve + ?Sized>(curve: &C, name: &str) {
    let n = 4000;
    let mut prev_angle = curve.tangent_angle(0.0);
    for i in 0..=n {
        let u = i as f64 / n as f64;
        let d = curve.derivative(u);
        let (p, d2) = curve.point_and_derivative(u);
        assert_eq!(p, curve.point(u), "{name}");
        assert_eq!(d, d2, "{name}");
        assert!(
            d.norm() > 0.0 && d.norm() <= curve.speed_bound(),
            "{name}: speed at {u}"
        );
        let angle = curve.tangent_angle(u);
        assert!(
            (angle - prev_angle).abs() < 0.5,
            "{name}: angle not unwrapped at {u}"
        );
        prev_angle = angle;
        let a = d.y.atan2(d.x);
        let wrapped = (angle - a + PI).rem_euclid(2.0 * PI) - PI;
        assert!(wrapped.abs() < 1e-12, "{name}: angle vs derivative at {u}");
    }
    // turn_limit: the tangent turns at most the budget before the limit.
    for start in [0.0, 0.1, 0.37, 0.8] {
        for turn in [0.1, MONOTONE_TURN] {
            let limit = curve.turn_limit(start, turn);
            assert!(limit > start && limit <= 1.0, "{name}");
            let steps = 500;
            let mut total = 0.0;
            let mut a = curve.tangent_angle(start);
            for i in 1..steps {
                let u = start + (limit - start) * i as f64 / steps as f64;
                let b = curve.tangent_angle(u);
                total += (b - a).abs();
                a = b;
            }
            assert!(
                total <= turn + 1e-9,
                "{name}: turns {total} > {turn} before {limit}"
            );
        }
    }
    let arc = simpson_arc_length(curve, 200_000);
    assert!(
        (curve.arc_length() - arc).abs() <= 1e-9 * arc,
        "{name}: arc {} vs {arc}",
        curve.arc_length()
    );
}

#[test]
fn beams_satisfy_the_contract() {
    for model in [BeamModel::KohLiu, BeamModel::Cubic] {
        for &(d, s) in &[
            (0.0, 0.0),
            (-0.2, -2.0),
            (0.5, 3.0),
            (0.9, 20.0),
            (-1.0, 0.3),
        ] {
            let b = beam(model, 1.5, 1.5 * d, s);
            check_contract(&b, &format!("{model:?} {d} {s}"));
            let shape = b.shape();
            for x in [0.0, 0.3, 1.5] {
                // P(u) = (u L, v(u L)).
                let p = b.point(x / 1.5);
                assert_eq!(p.x, x / 1.5 * 1.5);
                assert_eq!(p.y, shape.deflection(p.x));
            }
            let end = b.point(1.0);
            assert!((end.x - 1.5).abs() < 1e-15 && (end.y - 1.5 * d).abs() < 1e-14);
            let slope_at = |x| shape.derivatives(x)[1];
            assert!((slope_at(1.5) - s).abs() < 1e-12 * s.abs().max(1.0));
            assert!(slope_at(0.0).abs() < 1e-15 && shape.deflection(0.0).abs() < 1e-15);
        }
    }
}

#[test]
fn arcs_and_polylines_satisfy_the_contract() {
    for turn in [0.0, 1e-6, 1.0, -4.0, 3.0 * PI] {
        let arc = CircularArc::new(2.0, turn).unwrap();
        check_contract(&arc, &format!("arc {turn}"));
        if turn != 0.0 {
            let r = arc.radius();
            let c = Point2::new(0.0, r * turn.signum());
            for u in [0.1, 0.5, 1.0] {
                assert!(((arc.point(u) - c).norm() - r).abs() < 1e-14);
            }
        }
    }
    let poly = sampled(&fig10b(), 64);
    check_contract(&poly, "polyline");
    let square = Polyline::new(vec![
        Point2::new(0.0, 0.0),
        Point2::new(1.0, 0.0),
        Point2::new(1.0, 1.0),
        Point2::new(0.0, 1.0),
        Point2::new(0.0, 0.0),
    ])
    .unwrap();
    assert_eq!(square.tangent_angle(1.0), 1.5 * PI);
    assert_eq!(square.turn_limit(0.0, 1.0), 0.25);
    assert_eq!(square.turn_limit(0.0, 1.6), 0.5);
    assert_eq!(square.turn_limit(0.25, 1.6), 0.75);
    assert_eq!(square.turn_limit(0.3, 10.0), 1.0);
}
