//! The held elastica and the stability (conjugate-point) test, the latter checked against
//! an independent discretisation of the second variation.
mod common;

use common::{Rng, moment_residual, planner_like_pose, second_variation_min_eigenvalue};
use elastica::{
    ElasticaError, HeldSeed, Stability, analytic_held, analytic_held_seed, free_end,
    free_end_from_loads, from_wrench, held, held_from_seed,
};

#[test]
fn held_bulge_at_sixty_percent() {
    let (e, seed) = held(1.0, 0.6, 0.0, 0.0, 101).unwrap();
    assert_eq!(seed, HeldSeed::Analytic);
    let tip = e.tip();
    assert!((tip.x - 0.6).abs() < 1e-9 && tip.y.abs() < 1e-9 && e.tip_angle().abs() < 1e-9);
    assert!(e.stability().unwrap().is_stable());
    assert!(moment_residual(&e) < 1e-9);
    // The bulge: one-signed y with a single maximum, x monotone (not an S, not a loop),
    // symmetric about the middle.
    let pts = e.points();
    let sign = pts[50].y.signum();
    assert!(pts.iter().all(|p| p.y * sign >= -1e-12));
    assert!(pts.windows(2).all(|w| w[1].x >= w[0].x - 1e-12));
    for i in 0..=50 {
        let (a, b) = (pts[i], pts[100 - i]);
        assert!((a.y - b.y).abs() < 1e-9 && (a.x + b.x - 0.6).abs() < 1e-9);
    }
    // Compressed: the clamp pushes along +x.
    assert!(e.loads().clamp_force.x > 0.0);
}

#[test]
fn held_s_shape_is_unstable_and_bulge_stable() {
    // The inflected (second-mode) equilibrium for the same ends.
    let s = held_from_seed(1.0, 0.6, 0.0, 0.0, 101, [12.0, 80.0, -40.0]).unwrap();
    assert!((s.tip().x - 0.6).abs() < 1e-9 && s.tip().y.abs() < 1e-9);
    let pts = s.points();
    assert!(pts[25].y * pts[75].y < 0.0, "not an S");
    match s.stability().unwrap() {
        Stability::Unstable { conjugate_point } => {
            assert!(conjugate_point > 0.0 && conjugate_point < 1.0)
        }
        other => panic!("S-shape reported {other:?}"),
    }
    assert!(second_variation_min_eigenvalue(&s, true, 400) < 0.0);
    let (b, _) = held(1.0, 0.6, 0.0, 0.0, 101).unwrap();
    assert!(second_variation_min_eigenvalue(&b, true, 400) > 0.0);
    assert!(s.curvature_energy() > b.curvature_energy());
}

#[test]
fn conjugate_point_test_agrees_with_the_second_variation() {
    let mut rng = Rng(11);
    let (mut stable, mut unstable, mut checked) = (0, 0, 0);
    for i in 0..120 {
        let held_case = i % 2 == 0;
        let e = if held_case {
            from_wrench(
                1.0,
                [
                    rng.range(-10.0, 10.0),
                    rng.range(-60.0, 60.0),
                    rng.range(-60.0, 60.0),
                ],
                2,
            )
            .unwrap()
        } else {
            free_end_from_loads(1.0, rng.range(-6.0, 6.0), rng.range(-40.0, 40.0), 2).unwrap()
        };
        let lambda = second_variation_min_eigenvalue(&e, held_case, 600);
        // Skip near-degenerate cases, where the discretisation cannot decide.
        if lambda.abs() < 2e-4 {
            continue;
        }
        checked += 1;
        let s = e.stability().unwrap();
        assert_eq!(
            s.is_stable(),
            lambda > 0.0,
            "case {i} (held {held_case}) a {:?}: {s:?} vs eigenvalue {lambda}",
            e.wrench()
        );
        if s.is_stable() {
            stable += 1
        } else {
            unstable += 1
        }
    }
    assert!(
        checked > 100 && stable > 20 && unstable > 20,
        "{checked} {stable} {unstable}"
    );
}

#[test]
fn free_end_branch_is_stable_and_off_branch_can_be_unstable() {
    let mut rng = Rng(3);
    for _ in 0..100 {
        let e = free_end(1.0, rng.range(-0.5, 0.5), rng.range(-2.5, 2.5), 2);
        if let Ok(e) = e {
            assert!(
                e.stability().unwrap().is_stable(),
                "branch solution unstable: {:?}",
                e.wrench()
            );
        }
    }
    // Zero clamp curvature, large vertical load: the rod folds under it (unstable).
    let u = free_end_from_loads(1.0, 0.0, 40.0, 2).unwrap();
    assert!(!u.stability().unwrap().is_stable());
    assert!(second_variation_min_eigenvalue(&u, false, 600) < 0.0);
}

#[test]
fn seeded_newton_on_random_stable_held_configurations() {
    // Generator (independent of the solvers): random base wrenches, kept when stable and
    // the far end is planner-like.
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let mut configs = Vec::new();
    while configs.len() < 1000 {
        let a = [
            rng.range(-10.0, 10.0),
            rng.range(-60.0, 60.0),
            rng.range(-60.0, 60.0),
        ];
        let e = from_wrench(1.0, a, 2).unwrap();
        let (x, y, p) = (e.tip().x, e.tip().y, e.tip_angle());
        if x < 0.2
            || y.abs() > 0.6
            || p.abs() > 1.2
            || x.hypot(y) > 0.99
            || !e.stability().unwrap().is_stable()
        {
            continue;
        }
        configs.push((x, y, p));
    }
    let (mut seeded, mut with_seed, mut solved, mut stable) = (0, 0, 0, 0);
    for &(x, y, p) in &configs {
        if let Ok(a0) = analytic_held_seed(1.0, x, y, p) {
            with_seed += 1;
            if held_from_seed(1.0, x, y, p, 8, a0).is_ok() {
                seeded += 1;
            }
        }
        let (e, _) = held(1.0, x, y, p, 8).unwrap();
        solved += 1;
        assert!(
            moment_residual(&e) < 1e-9,
            "moment residual {}",
            moment_residual(&e)
        );
        assert!(
            (e.tip().x - x).abs() < 1e-9
                && (e.tip().y - y).abs() < 1e-9
                && (e.tip_angle() - p).abs() < 1e-9
        );
        if e.stability().unwrap().is_stable() {
            stable += 1;
        }
    }
    eprintln!("seed exists {with_seed}, seeded Newton {seeded}, held() {solved}, stable {stable}");
    assert!(solved >= 990, "held() solved {solved} / 1000");
    assert!(
        seeded as f64 >= 0.95 * with_seed as f64,
        "seeded Newton {seeded} / {with_seed}"
    );
    assert!(stable >= 900, "stable {stable}");
}

#[test]
fn held_planner_like_poses() {
    // Poses in the planner's range: the seeded Newton alone must converge on >= 99 %.
    let mut rng = Rng(5);
    let (mut n, mut seeded, mut stable) = (0, 0, 0);
    while n < 1000 {
        let (x, y, p) = planner_like_pose(&mut rng, 1.0);
        let Ok(a0) = analytic_held_seed(1.0, x, y, p) else {
            continue;
        };
        n += 1;
        if let Ok(e) = held_from_seed(1.0, x, y, p, 8, a0) {
            seeded += 1;
            if e.stability().unwrap().is_stable() {
                stable += 1;
            }
        }
    }
    eprintln!("planner-like: seeded Newton {seeded} / {n}, stable {stable}");
    assert!(seeded >= 990, "seeded Newton {seeded} / 1000");
}

#[test]
fn held_reaches_free_end_shapes_and_agrees_with_them() {
    // A free-end shape is a held equilibrium with its own span.
    for &(d, p) in &[(0.2, 0.3), (-0.4, 0.9), (0.3, 2.0)] {
        let f = free_end(1.0, d, p, 33).unwrap();
        let (h, _) = held(1.0, f.span(), d, p, 33).unwrap();
        if h.stability().unwrap().is_stable() {
            for (u, v) in f.points().iter().zip(h.points()) {
                assert!((u - v).norm() < 1e-8, "{d} {p}");
            }
            assert!(h.wrench()[1].abs() < 1e-8);
        }
    }
}

#[test]
fn held_infeasible_and_invalid() {
    assert!(matches!(
        held(1.0, 1.0, 0.0, 0.0, 8),
        Err(ElasticaError::HeldUnreachable { .. })
    ));
    assert!(matches!(
        held(1.0, 0.8, 0.6, 0.0, 8),
        Err(ElasticaError::HeldUnreachable { .. })
    ));
    assert!(matches!(
        held(1.0, f64::NAN, 0.0, 0.0, 8),
        Err(ElasticaError::NonFinite { .. })
    ));
    assert!(matches!(
        held(1.0, 0.5, 0.0, f64::INFINITY, 8),
        Err(ElasticaError::NonFinite { .. })
    ));
    assert!(matches!(
        held(-2.0, 0.5, 0.0, 0.0, 8),
        Err(ElasticaError::NonPositiveLength(_))
    ));
    assert!(matches!(
        held(1.0, 0.5, 0.0, 0.0, 0),
        Err(ElasticaError::TooFewSamples(0))
    ));
    let msg = held(2.0, 1.5, 1.5, 0.0, 8).unwrap_err().to_string();
    assert!(msg.contains("less than the length"), "{msg}");
    // Newton that cannot converge says so.
    assert!(matches!(
        held_from_seed(1.0, 0.6, 0.0, 0.0, 8, [1e3, -1e3, 1e3]),
        Err(ElasticaError::NotConverged { .. }) | Err(ElasticaError::OutOfRange { .. })
    ));
}

#[test]
fn analytic_held_beam_meets_its_conditions() {
    for &(span, d, p) in &[
        (0.6, 0.0, 0.0),
        (0.8, 0.2, -0.3),
        (0.9, 0.1, 0.2),
        (0.5, -0.3, 0.6),
    ] {
        let b = analytic_held(1.0, span, d, p).unwrap();
        assert!(
            (b.arc_length() - 1.0).abs() < 1e-12,
            "arc {}",
            b.arc_length()
        );
        let [v0, s0, _] = b.derivatives(0.0);
        let [v1, s1, _] = b.derivatives(span);
        assert!(v0.abs() < 1e-15 && s0.abs() < 1e-15);
        assert!((v1 - d).abs() < 1e-12 && (s1 - p.tan()).abs() < 1e-12);
        // The other root has the larger |lambda| (higher small-slope energy).
        assert!(b.lambda().abs() < 1.0);
    }
    assert!(
        analytic_held(1.0, 0.6, 0.0, 0.0).unwrap().lambda() > 0.0,
        "tie goes to +y"
    );
    assert!(matches!(
        analytic_held(1.0, 0.99, 0.1, 0.8),
        Err(ElasticaError::NoAnalyticHeld { .. })
    ));
    assert!(matches!(
        analytic_held(1.0, -0.2, 0.0, 0.0),
        Err(ElasticaError::NoAnalyticHeld { .. })
    ));
    assert!(matches!(
        analytic_held(1.0, 0.5, 0.0, 1.6),
        Err(ElasticaError::NoAnalyticHeld { .. })
    ));
}

#[test]
fn held_same_input_same_bits() {
    let cases = [(0.6, 0.0, 0.0), (0.8, 0.2, -0.3), (0.4, -0.2, 0.9)];
    let first: Vec<_> = cases
        .iter()
        .map(|&(x, y, p)| held(1.0, x, y, p, 32).unwrap())
        .collect();
    for _ in 0..2 {
        for (i, &(x, y, p)) in cases.iter().enumerate().rev() {
            let _ = held(1.0, 0.5 * x, -y, p, 8);
            assert_eq!(held(1.0, x, y, p, 32).unwrap(), first[i]);
        }
    }
}
