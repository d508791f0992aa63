//! The free-end elastica: end conditions, equilibrium, arc length, small deflections,
//! determinism, infeasible requests.
mod common;

use common::{Rng, max_distance, moment_residual};
use elastica::{BeamModel, ElasticaError, NullSpaceBeam, free_end};
use proptest::prelude::*;

fn check_shape(length: f64, delta: f64, phi: f64, samples: usize) -> elastica::Elastica {
    let e = free_end(length, delta, phi, samples).unwrap();
    let tip = e.tip();
    assert!(
        (tip.y - delta).abs() <= 1e-9 * length,
        "delta missed: {} vs {delta}",
        tip.y
    );
    assert!(
        (e.tip_angle() - phi).abs() <= 1e-9,
        "phi missed: {} vs {phi}",
        e.tip_angle()
    );
    assert!(e.residual() <= 1e-12, "residual {}", e.residual());
    assert_eq!(e.points().len(), samples);
    assert_eq!(e.points()[0], nalgebra::Point2::origin());
    assert_eq!(e.span(), tip.x, "span is the tip's x");
    // Zero end force along x: the free-end variant.
    assert_eq!(e.wrench()[1], 0.0);
    assert!(
        moment_residual(&e) <= 1e-9,
        "moment residual {}",
        moment_residual(&e)
    );
    e
}

#[test]
fn end_conditions_and_equilibrium_on_random_requests() {
    let mut rng = Rng(7);
    for _ in 0..300 {
        let (d, p) = (rng.range(-0.5, 0.5), rng.range(-1.0, 1.0));
        check_shape(1.0, d, p, 64);
    }
    for _ in 0..200 {
        let (d, p) = (rng.range(-0.5, 0.5), rng.range(-2.5, 2.5));
        if let Ok(e) = free_end(1.0, d, p, 33) {
            assert!((e.tip().y - d).abs() <= 1e-9 && (e.tip_angle() - p).abs() <= 1e-9);
            assert!(moment_residual(&e) <= 1e-9);
        }
    }
}

#[test]
fn small_rods_and_large_angles() {
    // Once found by the property test below (with a mutated load sign).
    check_shape(0.01, 0.0, -2.196553306448032, 16);
    check_shape(1e-6, 3e-7, 2.0, 16);
    check_shape(1e3, -400.0, -1.5, 16);
}

#[test]
fn scales_with_length() {
    let a = check_shape(1.0, 0.3, 0.7, 17);
    let b = check_shape(2.5, 0.75, 0.7, 17);
    for (p, q) in a.points().iter().zip(b.points()) {
        assert!((p * 2.5 - q).norm() <= 1e-12);
    }
    assert!((a.curvature_energy() / 2.5 - b.curvature_energy()).abs() <= 1e-12);
    assert!((a.max_curvature() / 2.5 - b.max_curvature()).abs() <= 1e-12);
}

#[test]
fn arc_length_is_exact_and_points_are_uniform() {
    let e = check_shape(1.3, 0.4, 1.7, 65);
    // |dP/ds| = 1 along the dense output (fourth-order central differences).
    let h = 1e-3;
    for i in 1..200 {
        let s = 1.3 * i as f64 / 200.0;
        let p = |t: f64| e.at(t).position;
        let d = (p(s - 2.0 * h) - p(s + 2.0 * h) + (p(s + h) - p(s - h)) * 8.0) / (12.0 * h);
        assert!((d.norm() - 1.0).abs() < 1e-10, "speed {} at {s}", d.norm());
        let angle = e.at(s).angle;
        assert!((d.x - angle.cos()).abs() < 1e-10 && (d.y - angle.sin()).abs() < 1e-10);
    }
    // Consecutive points are at most the arc step apart (chords), and close to it.
    let step = 1.3 / 64.0;
    for w in e.points().windows(2) {
        let c = (w[1] - w[0]).norm();
        assert!(
            c <= step * (1.0 + 1e-12)
                && c >= step * (1.0 - e.max_curvature().powi(2) * step * step / 24.0 - 1e-12)
        );
    }
}

#[test]
fn energy_and_curvature_bound() {
    for &(d, p) in &[(0.3, 0.8), (-0.45, 1.0), (0.2, 2.5), (0.0, -3.0)] {
        let e = check_shape(1.0, d, p, 64);
        // Gauss-Legendre (8 points) on 256 panels of kappa^2 from the dense output.
        let (x, w) = (
            [
                0.0198550717512319,
                0.1016667612931866,
                0.2372337950418355,
                0.4082826787521751,
                0.591_717_321_247_825,
                0.7627662049581645,
                0.8983332387068134,
                0.9801449282487681,
            ],
            [
                0.0506142681451881,
                0.1111905172266872,
                0.1568533229389436,
                0.181_341_891_689_181,
                0.181_341_891_689_181,
                0.1568533229389436,
                0.1111905172266872,
                0.0506142681451881,
            ],
        );
        let mut ce = 0.0;
        let mut kmax: f64 = 0.0;
        for p in 0..256 {
            for (xi, wi) in x.iter().zip(w) {
                let k = e.at((p as f64 + xi) / 256.0).curvature;
                ce += wi / 256.0 * k * k;
                kmax = kmax.max(k.abs());
            }
        }
        assert!(
            (ce - e.curvature_energy()).abs() < 1e-10 * (1.0 + ce),
            "{ce} vs {}",
            e.curvature_energy()
        );
        assert!(
            e.max_curvature() >= kmax,
            "bound {} below sampled {kmax}",
            e.max_curvature()
        );
        assert!(
            e.max_curvature() <= kmax * 1.2 + 1e-9,
            "bound {} loose against {kmax}",
            e.max_curvature()
        );
    }
}

#[test]
fn loads_balance_and_free_end_force_is_vertical() {
    let e = check_shape(2.0, 0.6, 1.2, 9);
    let l = e.loads();
    assert_eq!(l.tip_force.x, 0.0);
    assert!((l.clamp_force + l.tip_force).norm() == 0.0);
    let tip = e.tip() / 2.0;
    let balance = l.clamp_moment + l.tip_moment + tip.x * l.tip_force.y - tip.y * l.tip_force.x;
    assert!(balance.abs() < 1e-12, "moment balance {balance}");
    assert!((l.clamp_moment + 2.0 * e.at(0.0).curvature).abs() < 1e-12);
    assert!((l.tip_moment - 2.0 * e.at(2.0).curvature).abs() < 1e-12);
}

#[test]
fn small_deflections_agree_with_the_cubic_to_second_order() {
    // The cubic (constant length, true slope) differs by O(eps^3): halving eps shrinks
    // the curve difference (equal arc-length fractions) about 8 times.
    let diff = |eps: f64| {
        let (d, p) = (0.3 * eps, 0.5 * eps);
        let e = free_end(1.0, d, p, 101).unwrap();
        let cubic = NullSpaceBeam::inextensible(BeamModel::Cubic, 1.0, d, p.tan()).unwrap();
        max_distance(e.points(), &cubic.points_by_arc_length(101).unwrap())
    };
    let mut previous = diff(0.4);
    for k in 1..5 {
        let eps = 0.4 / (1u32 << k) as f64;
        let now = diff(eps);
        let ratio = previous / now;
        assert!((7.0..9.0).contains(&ratio), "ratio {ratio} at eps {eps}");
        previous = now;
    }
}

#[test]
fn straight_rod_and_symmetry() {
    let e = free_end(1.0, 0.0, 0.0, 5).unwrap();
    assert_eq!(e.wrench(), [0.0; 3]);
    assert_eq!(e.tip(), nalgebra::Point2::new(1.0, 0.0));
    assert_eq!(e.curvature_energy(), 0.0);
    let (a, b) = (
        free_end(1.0, 0.37, -1.1, 20).unwrap(),
        free_end(1.0, -0.37, 1.1, 20).unwrap(),
    );
    for (p, q) in a.points().iter().zip(b.points()) {
        assert!((p.x - q.x).abs() < 1e-12 && (p.y + q.y).abs() < 1e-12);
    }
}

#[test]
fn same_input_same_bits() {
    let cases = [(0.1, 0.2), (0.45, -0.9), (-0.2, 2.4), (0.3, 0.8)];
    let first: Vec<_> = cases
        .iter()
        .map(|&(d, p)| free_end(1.0, d, p, 64).unwrap())
        .collect();
    // Interleave other solves: no state carries over between calls.
    for _ in 0..3 {
        for (i, &(d, p)) in cases.iter().enumerate().rev() {
            let _ = free_end(1.0, -d, 0.5 * p, 8);
            let again = free_end(1.0, d, p, 64).unwrap();
            assert_eq!(again, first[i]);
            for (u, v) in again.points().iter().zip(first[i].points()) {
                assert_eq!(u.x.to_bits(), v.x.to_bits());
                assert_eq!(u.y.to_bits(), v.y.to_bits());
            }
        }
    }
}

#[test]
fn branch_is_continuous_in_phi() {
    let mut previous = free_end(1.0, 0.2, 0.0, 2).unwrap().wrench();
    for k in 1..=300 {
        let phi = 2.9 * k as f64 / 300.0;
        let a = free_end(1.0, 0.2, phi, 2).unwrap().wrench();
        let jump = (a[0] - previous[0]).abs().max((a[2] - previous[2]).abs());
        assert!(jump < 0.5, "jump {jump} at phi {phi}");
        previous = a;
    }
}

#[test]
fn infeasible_requests_are_errors() {
    assert!(matches!(
        free_end(1.0, 1.0, 0.0, 8),
        Err(ElasticaError::DeflectionUnreachable { .. })
    ));
    assert!(matches!(
        free_end(1.0, -1.5, 0.0, 8),
        Err(ElasticaError::DeflectionUnreachable { .. })
    ));
    assert!(matches!(
        free_end(0.0, 0.0, 0.0, 8),
        Err(ElasticaError::NonPositiveLength(_))
    ));
    assert!(matches!(
        free_end(-1.0, 0.0, 0.0, 8),
        Err(ElasticaError::NonPositiveLength(_))
    ));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(
            free_end(bad, 0.0, 0.0, 8),
            Err(ElasticaError::NonFinite { .. })
        ));
        assert!(matches!(
            free_end(1.0, bad, 0.0, 8),
            Err(ElasticaError::NonFinite { .. })
        ));
        assert!(matches!(
            free_end(1.0, 0.0, bad, 8),
            Err(ElasticaError::NonFinite { .. })
        ));
    }
    assert!(matches!(
        free_end(1.0, 0.0, 0.0, 1),
        Err(ElasticaError::TooFewSamples(1))
    ));
    // Beyond the branch's fold: a full turn and more with the end back at y = 0.
    let fold = free_end(1.0, 0.0, 4.0, 8);
    assert!(
        matches!(fold, Err(ElasticaError::NoEquilibriumOnBranch { .. })),
        "{fold:?}"
    );
    assert!(free_end(1.0, 0.0, 1e9, 8).is_err());
    // Messages say what is wrong and what is accepted.
    let msg = free_end(1.0, 2.0, 0.0, 8).unwrap_err().to_string();
    assert!(
        msg.contains("delta = 2") && msg.contains("|delta| < length"),
        "{msg}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    #[test]
    fn any_request_is_an_equilibrium_or_an_error(d in -1.2f64..1.2, p in -6.0f64..6.0, l in 0.01f64..100.0) {
        match free_end(l, d * l, p, 16) {
            Ok(e) => {
                prop_assert!((e.tip().y - d * l).abs() <= 1e-9 * l);
                prop_assert!((e.tip_angle() - p).abs() <= 1e-9);
                prop_assert!(moment_residual(&e) <= 1e-9);
                prop_assert!(e.points().iter().all(|q| q.x.is_finite() && q.y.is_finite()));
                prop_assert!(e.curvature_energy().is_finite() && e.max_curvature().is_finite());
            }
            Err(err) => prop_assert!(!err.to_string().is_empty()),
        }
    }
}

#[test]
fn pure_moment_is_a_circle_to_machine_precision() {
    // a = (a1, 0, 0): constant curvature a1 / length.
    for &(l, a1) in &[(1.0, 0.5), (2.0, 3.0), (1.0, 6.0), (0.5, 12.0)] {
        let e = elastica::free_end_from_loads(l, a1, 0.0, 9).unwrap();
        let k = a1 / l;
        for i in 0..=97 {
            let s = l * i as f64 / 97.0;
            let c = e.at(s);
            let exact = nalgebra::Point2::new((k * s).sin() / k, (1.0 - (k * s).cos()) / k);
            assert!((c.position - exact).norm() < 1e-13 * l, "{l} {a1} {s}");
            assert!((c.angle - k * s).abs() < 1e-13 && (c.curvature - k).abs() < 1e-12);
        }
        assert!((e.curvature_energy() - k * k * l).abs() < 1e-12 * k * k * l);
        // Its end conditions, solved for, give back the same loads.
        let f = free_end(l, e.tip().y, e.tip_angle(), 9);
        if let Ok(f) = f {
            assert!((f.wrench()[0] - a1).abs() < 1e-9 && f.wrench()[2].abs() < 1e-9);
        }
    }
}
