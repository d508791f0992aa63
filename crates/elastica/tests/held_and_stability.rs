//! The held elastica and the stability (conjugate-point) test, the latter checked against
//! an independent discretisation of the second variation.
mod common;

use common::{
    Rng, max_distance, moment_residual, planner_like_pose, second_variation_min_eigenvalue,
};
use elastica::{
    Elastica, ElasticaError, HeldSeed, Stability, analytic_held, analytic_held_seed, free_end,
    free_end_from_loads, from_wrench, held, held_from_seed,
};
use nalgebra::Point2;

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

/// The span at which the symmetric bulge between parallel grippers (`delta = phi = 0`)
/// touches itself, in closed form (crates/elastica/NOTES.md, section 11): the bulge is one
/// period of the inflectional elastica, `sin(theta / 2) = p sn(u, p)`, `u = 4 K s / L`,
/// `x = L (2 E(am u, p) - u) / (4 K)`, span `L (2 E / K - 1)`; its strands meet on the
/// symmetry line where the tangent first turns vertical (`sin am u1 = 1 / (sqrt 2 p)`):
/// `2 E(am u1, p) - F(am u1, p) = 4 E(p) - 2 K(p)`, solved for `p` by bisection.
fn parallel_self_contact_span() -> f64 {
    use elastica::elliptic::{elliptic_e, elliptic_e_incomplete, elliptic_f, elliptic_k};
    let g = |p: f64| {
        let phi1 = (1.0 / (std::f64::consts::SQRT_2 * p)).asin();
        2.0 * elliptic_e_incomplete(phi1, p).unwrap()
            - elliptic_f(phi1, p).unwrap()
            - 4.0 * elliptic_e(p).unwrap()
            + 2.0 * elliptic_k(p).unwrap()
    };
    let (mut lo, mut hi) = (0.7072, 0.99);
    assert!(g(lo) < 0.0 && g(hi) > 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if g(mid) < 0.0 { lo = mid } else { hi = mid }
    }
    let p = 0.5 * (lo + hi);
    2.0 * elliptic_e(p).unwrap() / elliptic_k(p).unwrap() - 1.0
}

/// The rod's curve on a fine grid (its dense output): whether two non-adjacent segments
/// cross, and the smallest distance between points at least a quarter of the length apart
/// along it (the two strands of the bulge's neck).
fn crossing_and_gap(e: &Elastica) -> (bool, f64) {
    let n = 1201;
    let p: Vec<_> = (0..n)
        .map(|i| e.at(e.length() * i as f64 / (n - 1) as f64).position)
        .collect();
    let side = |o: Point2<f64>, a: Point2<f64>, b: Point2<f64>| (a - o).perp(&(b - o)) > 0.0;
    let mut crossing = false;
    let mut gap = f64::INFINITY;
    for i in 0..n - 1 {
        for j in i + 2..n - 1 {
            let (a, b, c, d) = (p[i], p[i + 1], p[j], p[j + 1]);
            crossing |= side(c, d, a) != side(c, d, b) && side(a, b, c) != side(a, b, d);
            if j - i >= (n - 1) / 4 {
                gap = gap.min((p[i] - p[j]).norm());
            }
        }
    }
    (crossing, gap)
}

/// Issue 25, item 7: between parallel grippers (`delta = phi = 0`) the default branch
/// (`Upper`) follows its stable bulge, a loop with a narrowing neck at small spans, down
/// to where the neck closes (the rod must touch itself: 0.1513 of the length, in closed
/// form), instead of failing below about 0.2 or returning an unstable figure-eight. At
/// every span from 0.25 down to just above that: a stable equilibrium (the full
/// conjugate-point test), bulging to +y, not touching itself (its neck's width shrinks
/// in proportion to the distance from the contact span), close to the previous span's,
/// the mirror of `Lower`'s, and the bulge `least-energy` finds where it finds that one.
/// Below it: an error or a stable shape whose strands cross (which
/// `HeldModel::forbid_self_contact` rejects, `tests/held.rs`), never an unstable one.
#[test]
fn the_default_branch_holds_the_stable_bulge_down_to_self_contact() {
    use elastica::{BRANCH_FOLLOW_BELOW, HeldBranch, held_on};
    let contact = parallel_self_contact_span();
    assert!((contact - 0.151348).abs() < 1e-5, "{contact}");
    let step = 0.0025;
    let (mut previous, mut worst_step, mut agreed): (Option<Elastica>, f64, usize) = (None, 0.0, 0);
    let mut span = BRANCH_FOLLOW_BELOW;
    while span > contact + 0.001 {
        let (e, seed, screened) = held_on(1.0, span, 0.0, 0.0, 64, HeldBranch::Upper)
            .unwrap_or_else(|err| panic!("span {span}: {err}"));
        assert!(screened, "span {span}: screened unstable");
        assert!(e.stability().unwrap().is_stable(), "span {span}");
        let tip = e.tip();
        assert!((tip.x - span).abs() < 1e-9 && tip.y.abs() < 1e-9 && e.tip_angle().abs() < 1e-9);
        // The upper bulge: nowhere below the grippers' axis, 0.39 to 0.41 high.
        let pts = e.points();
        assert!(pts.iter().all(|p| p.y >= -1e-9), "span {span}");
        let top = pts.iter().map(|p| p.y).fold(f64::MIN, f64::max);
        assert!((0.39..0.41).contains(&top), "span {span}: height {top}");
        let (crossing, gap) = crossing_and_gap(&e);
        assert!(!crossing, "span {span}: the curve crosses itself");
        assert!(gap > 0.5 * (span - contact), "span {span}: neck {gap}");
        // Lower is the mirror image.
        let (lower, _, lower_stable) = held_on(1.0, span, 0.0, 0.0, 64, HeldBranch::Lower).unwrap();
        assert!(lower_stable);
        let mirrored: Vec<_> = pts.iter().map(|p| Point2::new(p.x, -p.y)).collect();
        assert!(
            max_distance(lower.points(), &mirrored) < 1e-9,
            "span {span}"
        );
        // Least energy finds one of the two bulges (its fallbacks land on either).
        if let Ok((least, _, true)) = held_on(1.0, span, 0.0, 0.0, 64, HeldBranch::LeastEnergy) {
            let d = max_distance(least.points(), pts).min(max_distance(least.points(), &mirrored));
            assert!(d < 1e-9, "span {span}: least-energy's bulge is {d} away");
            agreed += 1;
        }
        if let Some(p) = &previous {
            worst_step = worst_step.max(max_distance(p.points(), pts));
        }
        let expected = if span < BRANCH_FOLLOW_BELOW {
            HeldSeed::SpanContinuation
        } else {
            HeldSeed::Analytic
        };
        assert_eq!(seed, expected, "span {span}");
        previous = Some(e);
        span -= step;
    }
    eprintln!(
        "self-contact span {contact:.6}; spans 0.25 down to {:.4}: largest change between \
         consecutive shapes {worst_step:.4} (span step {step}); least-energy agreed at {agreed}",
        span + step
    );
    // Consecutive shapes 0.0025 apart in the span: points move by about the change of
    // the span (measured 0.0025), nothing jumps.
    assert!(worst_step < 2.0 * step, "{worst_step}");
    assert!(agreed >= 20, "{agreed}");
    // Just across the boundary of the continuation: the same shape.
    let above = held_on(1.0, BRANCH_FOLLOW_BELOW, 0.0, 0.0, 64, HeldBranch::Upper).unwrap();
    let below = held_on(
        1.0,
        BRANCH_FOLLOW_BELOW - 1e-9,
        0.0,
        0.0,
        64,
        HeldBranch::Upper,
    )
    .unwrap();
    assert!(max_distance(above.0.points(), below.0.points()) < 1e-8);
    // Below the contact span the strands cross: stable shapes that touch themselves, or
    // no shape; never an unstable one.
    let mut crossed = 0;
    for span in [contact - 0.001, 0.14, 0.12, 0.1, 0.08, 0.05, 0.02] {
        if let Ok((e, _, screened)) = held_on(1.0, span, 0.0, 0.0, 64, HeldBranch::Upper) {
            assert!(
                screened && e.stability().unwrap().is_stable(),
                "span {span}"
            );
            assert!(crossing_and_gap(&e).0, "span {span}: no crossing");
            crossed += 1;
        }
    }
    assert!(crossed > 0);
}

/// Below `BRANCH_FOLLOW_BELOW` the chosen branches are the equilibria a fine continuation
/// in the span reaches from the branch's solve at half the length (Newton from the
/// previous span's wrench, steps of 0.005), off the symmetric poses too; deterministic.
#[test]
fn the_followed_branch_is_the_fine_continuation_of_the_bulge() {
    use elastica::{HeldBranch, held_on};
    let spans = [0.24, 0.2, 0.16, 0.12];
    let mut compared = 0;
    for branch in [HeldBranch::Upper, HeldBranch::Lower] {
        for delta in [-0.2, 0.0, 0.2] {
            for phi in [-0.4, 0.0, 0.4] {
                let (start, _, stable) = held_on(1.0, 0.5, delta, phi, 64, branch).unwrap();
                assert!(stable);
                let mut a = start.wrench();
                let mut fine = Vec::new();
                for k in 1..=76 {
                    let span = 0.5 - 0.005 * k as f64;
                    let Ok(e) = held_from_seed(1.0, span, delta, phi, 64, a) else {
                        break;
                    };
                    a = e.wrench();
                    if let Some(&s) = spans.iter().find(|&&s| (s - span).abs() < 1e-9) {
                        fine.push((s, e));
                    }
                }
                for (span, e) in &fine {
                    let (ours, _, screened) = held_on(1.0, *span, delta, phi, 64, branch)
                        .unwrap_or_else(|err| panic!("{branch:?} {span} {delta} {phi}: {err}"));
                    assert!(screened && ours.stability().unwrap().is_stable());
                    let d = max_distance(ours.points(), e.points());
                    assert!(d < 1e-8, "{branch:?} {span} {delta} {phi}: {d}");
                    let again = held_on(1.0, *span, delta, phi, 64, branch).unwrap();
                    assert_eq!(again.0, ours);
                    compared += 1;
                }
            }
        }
    }
    // Measured: every (delta, phi) reaches every span on both branches.
    assert_eq!(compared, 2 * 9 * spans.len());
    // Lengths scale: a rod twice as long at twice the span and offset.
    let (unit, _, _) = held_on(1.0, 0.18, 0.05, 0.1, 64, HeldBranch::Upper).unwrap();
    let (long, _, _) = held_on(2.0, 0.36, 0.1, 0.1, 64, HeldBranch::Upper).unwrap();
    let scaled: Vec<_> = unit
        .points()
        .iter()
        .map(|p| Point2::new(2.0 * p.x, 2.0 * p.y))
        .collect();
    assert!(max_distance(long.points(), &scaled) < 1e-9);
}
