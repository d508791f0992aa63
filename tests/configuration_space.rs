//! Conformance of the configuration space: distance, interpolation, sampling.

mod common;

use std::f64::consts::PI;

use beamplan::beam::BeamModel;
use beamplan::geometry::wrap_angle;
use beamplan::space::Config;
use beamplan::space::{ConfigSpace, StateSpace};
use common::scenes::shipped;
use proptest::prelude::*;
use rand::SeedableRng;

fn space() -> ConfigSpace {
    shipped()[0].space
}

fn config() -> impl Strategy<Value = Config> {
    (
        0.0..4.0f64,
        0.0..3.0f64,
        -10.0..10.0f64,
        -0.5..0.5f64,
        -1.0..1.0f64,
    )
        .prop_map(|(x, y, theta, delta, phi)| Config {
            x,
            y,
            theta,
            span: 0.0,
            delta,
            phi,
        })
}

proptest! {
    #[test]
    fn distance_is_a_symmetric_nonnegative_measure(a in config(), b in config(), c in config()) {
        let s = space();
        let (ab, ba) = (s.distance(&a, &b), s.distance(&b, &a));
        prop_assert!(ab >= 0.0);
        prop_assert_eq!(ab, ba);
        prop_assert_eq!(s.distance(&a, &a), 0.0);
        prop_assert!(s.distance(&a, &c) <= ab + s.distance(&b, &c) + 1e-12);
        // Theta is an angle: a full turn is no move.
        let turned = Config { theta: a.theta + 2.0 * PI, ..a };
        prop_assert!(s.distance(&a, &turned) < 1e-12);
        // The embedding's Euclidean distance is the distance.
        let (ea, eb) = (s.embed(&a), s.embed(&b));
        let euclid = ea.iter().zip(&eb).map(|(u, v)| (u - v).powi(2)).sum::<f64>().sqrt();
        prop_assert!((euclid - ab).abs() < 1e-12);
    }

    #[test]
    fn interpolation_hits_both_ends_and_moves_theta_the_short_way(a in config(), b in config(), t in 0.0..1.0f64) {
        let s = space();
        prop_assert_eq!(s.interpolate(&a, &b, 0.0), a);
        prop_assert_eq!(s.interpolate(&a, &b, 1.0), b);
        let m = s.interpolate(&a, &b, t);
        let turn = wrap_angle(b.theta - a.theta);
        prop_assert!(turn.abs() <= PI);
        prop_assert!(wrap_angle(m.theta - a.theta - t * turn).abs() < 1e-9);
        prop_assert!((m.delta - (a.delta + t * (b.delta - a.delta))).abs() < 1e-15);
    }
}

#[test]
fn theta_wraps_across_plus_minus_pi() {
    let s = space();
    let a = Config {
        x: 1.0,
        y: 1.0,
        theta: 3.0,
        span: 0.0,
        delta: 0.0,
        phi: 0.0,
    };
    let b = Config { theta: -3.0, ..a };
    let mid = s.interpolate(&a, &b, 0.5);
    assert!(
        (mid.theta.abs() - PI).abs() < 1e-12,
        "went the long way: {}",
        mid.theta
    );
    let quarter = s.interpolate(&a, &b, 0.25);
    assert!((quarter.theta - (3.0 + 0.25 * (2.0 * PI - 6.0))).abs() < 1e-12);
    // Near-opposite ends are far apart by the chord, not by 6 radians.
    let length = shipped()[0].object.length;
    assert!((s.distance(&a, &b) - 2.0 * length * (PI - 3.0).sin()).abs() < 1e-12);
}

#[test]
fn samples_stay_in_range_and_repeat_with_the_seed() {
    for scene in shipped() {
        let s = scene.space;
        let draw = |seed| {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            (0..500).map(|_| s.sample(&mut rng)).collect::<Vec<_>>()
        };
        let samples = draw(3);
        assert_eq!(samples, draw(3));
        for q in samples {
            let w = scene.problem.workspace;
            assert!(q.x >= w.min.x && q.x < w.max.x && q.y >= w.min.y && q.y < w.max.y);
            assert!((-PI..PI).contains(&q.theta));
            let ranges = scene.space.deformation_ranges();
            assert!(ranges.delta.contains(q.delta) && ranges.phi.contains(q.phi));
        }
    }
}

/// The constants the motion bound uses: max |f2| and integral |f2'|, by dense sampling.
#[test]
fn slope_basis_bounds_hold() {
    for model in BeamModel::ALL {
        let n = 200_000;
        let (mut f2_max, mut variation, mut f1_max) = (0.0f64, 0.0, 0.0f64);
        for i in 0..=n {
            let b = model.basis(i as f64 / n as f64);
            f1_max = f1_max.max(b.deflection[0].abs());
            f2_max = f2_max.max(b.slope[0].abs());
            variation += b.slope[1].abs() / n as f64;
        }
        let (f2_bound, variation_bound) = model.slope_basis_bounds();
        assert!(f1_max <= 1.0 + 1e-15);
        assert!(
            f2_max <= f2_bound && f2_bound < f2_max * 1.01,
            "{model}: {f2_max} vs {f2_bound}"
        );
        assert!(
            variation <= variation_bound && variation_bound < variation * 1.01,
            "{model}: {variation}"
        );
    }
}

fn held_config() -> impl Strategy<Value = Config> {
    (config(), 0.25..0.95f64).prop_map(|(q, span)| Config { span, ..q })
}

proptest! {
    /// Six-number configurations (an object held at both ends): the span is a coordinate
    /// of the metric, the embedding and the interpolation like delta.
    #[test]
    fn held_configurations_are_measured_and_interpolated_with_their_span(
        a in held_config(),
        b in held_config(),
        c in held_config(),
        t in 0.0..1.0f64,
    ) {
        let s = common::scenes::shipped_named("parallel-grippers").space;
        let ab = s.distance(&a, &b);
        prop_assert_eq!(ab, s.distance(&b, &a));
        prop_assert!(s.distance(&a, &c) <= ab + s.distance(&b, &c) + 1e-12);
        let (ea, eb) = (s.embed(&a), s.embed(&b));
        let euclid = ea.iter().zip(&eb).map(|(u, v)| (u - v).powi(2)).sum::<f64>().sqrt();
        prop_assert!((euclid - ab).abs() < 1e-12);
        let only_span = Config { span: b.span, ..a };
        prop_assert!((s.distance(&a, &only_span) - (b.span - a.span).abs()).abs() < 1e-12);
        prop_assert_eq!(s.interpolate(&a, &b, 1.0), b);
        let m = s.interpolate(&a, &b, t);
        prop_assert!((m.span - (a.span + t * (b.span - a.span))).abs() < 1e-15);
    }
}
