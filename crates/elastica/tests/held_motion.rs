//! The held displacement bound against dense sampling of random held motions, its branch
//! check, its tightening on short intervals and its behaviour on any input; `held_checked`
//! against `held` and `stability()`.
mod common;

use common::{Rng, planner_like_pose};
use elastica::{
    ElasticaError, HeldBranch, held, held_checked, held_displacement_bound,
    held_displacement_bound_on, held_on,
};
use proptest::prelude::*;

/// A far-end pose `(span, delta, phi)`.
type Pose = (f64, f64, f64);

fn lerp(a: Pose, b: Pose, t: f64) -> Pose {
    (
        a.0 + t * (b.0 - a.0),
        a.1 + t * (b.1 - a.1),
        a.2 + t * (b.2 - a.2),
    )
}

/// Dense measurement of one motion: 48 steps in `t`, 129 points per shape.
struct Measured {
    /// Largest secant speed `|P(s, t + dt) - P(s, t)| / dt`.
    speed: f64,
    /// Largest `|P|`.
    reach: f64,
}

/// `None` when a dense solve fails.
fn measured(length: f64, a: Pose, b: Pose, branch: HeldBranch) -> Option<Measured> {
    let nt = 48;
    let shapes: Option<Vec<_>> = (0..=nt)
        .map(|j| {
            let (x, y, p) = lerp(a, b, j as f64 / nt as f64);
            held_on(length, x, y, p, 129, branch).ok().map(|r| r.0)
        })
        .collect();
    let shapes = shapes?;
    let (mut speed, mut reach) = (0.0f64, 0.0f64);
    for w in shapes.windows(2) {
        for (p, q) in w[0].points().iter().zip(w[1].points()) {
            speed = speed.max((q - p).norm() * nt as f64);
            reach = reach.max(q.coords.norm()).max(p.coords.norm());
        }
    }
    Some(Measured { speed, reach })
}

/// A sub-interval with its bound: (from, to, speed, reach).
type Piece = (Pose, Pose, f64, f64);

/// Splits the motion until the bound accepts each piece; the first error that is not a
/// refusal (`Domain`) ends it, returned with its piece.
fn pieces(
    length: f64,
    (a, b): (Pose, Pose),
    branch: HeldBranch,
    depth: usize,
    out: &mut Vec<Piece>,
) -> Result<(), (Pose, Pose, ElasticaError)> {
    match held_displacement_bound_on(length, a, b, branch) {
        Ok(bound) => {
            out.push((a, b, bound.speed, bound.reach));
            Ok(())
        }
        Err(ElasticaError::Domain { .. }) if depth < 12 => {
            let m = lerp(a, b, 0.5);
            pieces(length, (a, m), branch, depth + 1, out)?;
            pieces(length, (m, b), branch, depth + 1, out)
        }
        Err(e) => Err((a, b, e)),
    }
}

/// Largest distance between two solved shapes' points.
fn distance(length: f64, a: Pose, b: Pose, branch: HeldBranch) -> f64 {
    let (p, _, _) = held_on(length, a.0, a.1, a.2, 129, branch).unwrap();
    let (q, _, _) = held_on(length, b.0, b.1, b.2, 129, branch).unwrap();
    common::max_distance(p.points(), q.points())
}

/// Bisects `[a, b]` towards the larger change of the solved shape; returns the distance
/// between the solved shapes at the ends of an interval of width `2^-40` of `[a, b]`: a
/// real jump keeps it large, a continuous motion drives it to 0.
fn jump_size(length: f64, mut a: Pose, mut b: Pose, branch: HeldBranch) -> f64 {
    for _ in 0..40 {
        let m = lerp(a, b, 0.5);
        if distance(length, a, m, branch) >= distance(length, m, b, branch) {
            b = m;
        } else {
            a = m;
        }
    }
    distance(length, a, b, branch)
}

/// A motion from a planner-like pose by `scale` times the pose range (clamped to it).
fn motion(rng: &mut Rng, length: f64, scale: f64) -> (Pose, Pose) {
    let a = planner_like_pose(rng, length);
    loop {
        let b = (
            (a.0 + scale * 0.45 * length * rng.range(-1.0, 1.0)).clamp(0.5 * length, 0.95 * length),
            (a.1 + scale * 0.6 * length * rng.range(-1.0, 1.0)).clamp(-0.3 * length, 0.3 * length),
            (a.2 + scale * 1.6 * rng.range(-1.0, 1.0)).clamp(-0.8, 0.8),
        );
        if b.0.hypot(b.1) < 0.98 * length {
            return (a, b);
        }
    }
}

#[test]
fn held_bound_is_never_below_the_measured_speed() {
    bound_against_dense_sampling(HeldBranch::LeastEnergy, 77, 1200);
}

/// The same on the upper branch (the planner's default), which follows one bulge across
/// phi = 0: there, motions crossing it are bounded, not branch changes.
#[test]
fn held_bound_on_the_upper_branch_is_never_below_the_measured_speed() {
    bound_against_dense_sampling(HeldBranch::Upper, 78, 400);
}

fn bound_against_dense_sampling(branch: HeldBranch, seed: u64, motions: usize) {
    let mut rng = Rng(seed);
    let mut ratios = Vec::new();
    let (mut intervals, mut failed, mut refused_deep) = (0, 0, 0);
    // Motions whose phi crosses 0, and branch changes among them and among the others.
    let (mut crossing, mut branch_crossing, mut branch_other) = (0, 0, 0);
    for k in 0..motions {
        let length = if k % 3 == 0 { 2.0 } else { 1.0 };
        let scale = [0.02, 0.1, 0.3, 1.0][k % 4];
        let (a, b) = motion(&mut rng, length, scale);
        let crosses = a.2 * b.2 <= 0.0;
        crossing += usize::from(crosses);
        let mut out = Vec::new();
        match pieces(length, (a, b), branch, 0, &mut out) {
            Ok(()) => {}
            Err((pa, pb, ElasticaError::BranchChange { from, to, .. })) => {
                // A real discontinuity of the solved equilibrium: it survives bisection.
                let jump = jump_size(length, lerp(pa, pb, from), lerp(pa, pb, to), branch);
                assert!(
                    jump > 0.05 * length,
                    "branch change on {pa:?} -> {pb:?} (t {from} .. {to}) bisects to a \
                     gap of only {jump}"
                );
                if crosses {
                    branch_crossing += 1;
                } else {
                    branch_other += 1;
                }
                continue;
            }
            Err((_, _, ElasticaError::Domain { .. })) => {
                refused_deep += 1;
                continue;
            }
            Err(_) => {
                failed += 1;
                continue;
            }
        }
        for (pa, pb, speed, reach) in out {
            let m = measured(length, pa, pb, branch).expect("the bound's own solves succeeded");
            intervals += 1;
            assert!(
                speed >= m.speed,
                "bound {speed} below measured {} on {pa:?} -> {pb:?} (length {length})",
                m.speed
            );
            assert!(
                reach >= m.reach * (1.0 - 1e-12) && reach <= length * (1.0 + 1e-15),
                "reach {reach} vs {}",
                m.reach
            );
            if m.speed > 1e-9 {
                ratios.push(speed / m.speed);
            }
        }
    }
    ratios.sort_by(f64::total_cmp);
    eprintln!(
        "{branch:?}: {intervals} intervals from {motions} held motions: bound / measured min {:.3}, \
         median {:.3}, max {:.3}; skipped: {} branch changes ({branch_crossing} of the \
         {crossing} motions whose phi crosses 0, {branch_other} others), {failed} solve \
         failures, {refused_deep} still refused after 12 splits",
        ratios[0],
        ratios[ratios.len() / 2],
        ratios[ratios.len() - 1],
        branch_crossing + branch_other,
    );
    let skipped = branch_crossing + branch_other + failed + refused_deep;
    assert!(skipped <= motions / 5, "{skipped} skipped motions");
    if branch == HeldBranch::LeastEnergy {
        assert!(intervals >= 1000);
        assert!(
            branch_other + failed + refused_deep <= motions / 100,
            "{} skipped motions that do not cross phi = 0",
            branch_other + failed + refused_deep
        );
    } else {
        // Measured (400 motions): no branch change at all, 70 motions through poses
        // where Newton from the upper member's seed does not converge (no shape there).
        assert_eq!(branch_crossing + branch_other + refused_deep, 0);
        assert!(intervals >= motions * 3 / 4, "{intervals} intervals");
    }
}

/// Whether the rod at `phi` bulges to +y (its middle above the chord).
fn bulges_up(span: f64, delta: f64, phi: f64) -> bool {
    let (e, _) = held(1.0, span, delta, phi, 129).unwrap();
    e.at(0.5).position.y > 0.5 * delta
}

#[test]
fn a_branch_change_is_detected() {
    // At span 0.6, delta 0 the solver's bulge flips where phi crosses 0: up for phi < 0,
    // down for phi > 0 (the two bulges have equal energy at phi = 0 and held() prefers
    // the lower one). A motion across it is discontinuous.
    assert!(bulges_up(0.6, 0.0, -0.02) && !bulges_up(0.6, 0.0, 0.03));
    let (a, b) = ((0.6, 0.0, -0.02), (0.6, 0.0, 0.03));
    let err = held_displacement_bound(1.0, a, b).unwrap_err();
    match &err {
        ElasticaError::BranchChange {
            from,
            to,
            gap,
            allowed,
        } => {
            assert!(*from == 0.0 && *to == 0.5, "{err}");
            assert!(*gap > 0.5 && *gap > 10.0 * allowed, "{err}");
        }
        other => panic!("not a branch change: {other}"),
    }
    assert!(err.to_string().contains("changes branch"), "{err}");
    // Splitting never helps: every piece containing the flip is a branch change, down
    // to tiny intervals (the pieces on either side are fine).
    let (mut lo, mut hi) = (a, b);
    for _ in 0..30 {
        let m = lerp(lo, hi, 0.5);
        let left = held_displacement_bound(1.0, lo, m);
        let right = held_displacement_bound(1.0, m, hi);
        let left_jumps = matches!(left, Err(ElasticaError::BranchChange { .. }));
        let right_jumps = matches!(right, Err(ElasticaError::BranchChange { .. }));
        assert!(left_jumps != right_jumps, "{left:?} {right:?}");
        if left_jumps {
            right.unwrap();
            hi = m;
        } else {
            left.unwrap();
            lo = m;
        }
    }
    assert!(
        lo.2 <= 0.0 && hi.2 >= 0.0 && hi.2 - lo.2 < 1e-9,
        "{lo:?} {hi:?}"
    );
    // The same change of phi on one side of 0 is certified.
    held_displacement_bound(1.0, (0.6, 0.0, 0.01), (0.6, 0.0, 0.06)).unwrap();
}

#[test]
fn phi_zero_motions_stay_on_one_bulge() {
    // At phi = 0 exactly the two bulges tie (the analytic seed's arc-length roots are
    // +-lambda up to rounding, and their energies are equal by symmetry); the seed takes
    // the positive root, so held() bulges up for every delta (before that tie-break was
    // made exact, the choice followed rounding noise: 191 flips in 400 delta steps at
    // span 0.6), and motions along delta at phi = 0 are continuous.
    for span in [0.5, 0.7, 0.9] {
        let mut d = -0.3;
        while d < 0.3 {
            assert!(bulges_up(span, d, 0.0), "span {span}, delta {d}");
            held_displacement_bound(1.0, (span, d, 0.0), (span, d + 0.01, 0.0)).unwrap();
            d += 0.0125;
        }
    }
}

#[test]
fn the_old_phi_zero_tie_at_span_0_6_is_one_bulge_and_bounded() {
    // The brief's case (span 0.6, phi 0, delta -0.02 .. 0.02): before the seed's tie-break
    // was made exact, held() bulged down at delta -0.02 and up at 0 and 0.02, and the
    // bound returned BranchChange on the first half (a real change: `a_branch_change_is_detected`).
    let poses = [(0.6, -0.02, 0.0), (0.6, 0.0, 0.0), (0.6, 0.02, 0.0)];
    // Now the tie-break is exact: one bulge (up) at all three, and a bound across them.
    for (x, y, p) in poses {
        assert!(bulges_up(x, y, p), "({x}, {y}, {p})");
    }
    held_displacement_bound(1.0, poses[0], poses[2]).unwrap();
}

#[test]
fn held_bound_tightens_as_the_interval_shrinks() {
    let a = (0.7, 0.05, 0.2);
    let mut previous = f64::INFINITY;
    for k in 0..6 {
        let h = 0.2 / (1u32 << k) as f64;
        let b = (a.0 + 0.5 * h, a.1 - h, a.2 + 2.0 * h);
        let bound = held_displacement_bound(1.0, a, b).unwrap();
        let m = measured(1.0, a, b, HeldBranch::LeastEnergy).unwrap();
        let ratio = bound.speed / m.speed;
        assert!(
            ratio >= 1.0 && ratio <= previous + 1e-9,
            "ratio {ratio} at h {h}"
        );
        previous = ratio;
    }
    assert!(previous < 1.3, "short-interval ratio {previous}");
    // No motion: no speed, and the reach is the shape's.
    let still = held_displacement_bound(1.0, a, a).unwrap();
    assert_eq!(still.speed, 0.0);
    assert!(still.reach <= 1.0);
    // Invalid inputs are errors, not panics.
    let nan = (0.7, f64::NAN, 0.0);
    assert!(matches!(
        held_displacement_bound(1.0, a, nan),
        Err(ElasticaError::NonFinite { .. })
    ));
    assert!(matches!(
        held_displacement_bound(1.0, a, (0.9, 0.5, 0.0)),
        Err(ElasticaError::HeldUnreachable { .. })
    ));
    assert!(held_displacement_bound(-1.0, a, a).is_err());
    assert!(held_displacement_bound(1.0, a, (0.7, 0.05, f64::INFINITY)).is_err());
}

#[test]
fn held_checked_is_held_with_its_screen() {
    // On 1000 planner-like poses the screen agrees with the accurate test every time.
    let mut rng = Rng(5);
    let mut disagree = 0;
    for _ in 0..1000 {
        let (x, y, p) = planner_like_pose(&mut rng, 1.0);
        let (e, seed) = held(1.0, x, y, p, 64).unwrap();
        let (f, seed2, screened) = held_checked(1.0, x, y, p, 64).unwrap();
        assert_eq!(e, f);
        assert_eq!(seed, seed2);
        if screened != e.stability().unwrap().is_stable() {
            disagree += 1;
        }
    }
    assert_eq!(
        disagree, 0,
        "screen and stability() disagree on {disagree} poses"
    );
    assert!(held_checked(1.0, 1.0, 0.0, 0.0, 64).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Any finite input gives a finite bound or an error, never a panic.
    #[test]
    fn any_motion_is_bounded_or_an_error(
        l in 0.01f64..100.0,
        x0 in -1.2f64..1.2, y0 in -1.2f64..1.2, p0 in -4.0f64..4.0,
        x1 in -1.2f64..1.2, y1 in -1.2f64..1.2, p1 in -4.0f64..4.0,
    ) {
        match held_displacement_bound(l, (x0 * l, y0 * l, p0), (x1 * l, y1 * l, p1)) {
            Ok(b) => {
                prop_assert!(b.speed.is_finite() && b.speed >= 0.0);
                prop_assert!(b.reach.is_finite() && b.reach >= 0.0 && b.reach <= l);
            }
            // Finite inputs and a positive length: never an input error.
            Err(err) => prop_assert!(
                !matches!(
                    err,
                    ElasticaError::NonFinite { .. }
                        | ElasticaError::NonPositiveLength(_)
                        | ElasticaError::TooFewSamples(_)
                        | ElasticaError::TooManySamples(_)
                ),
                "{err}"
            ),
        }
    }
}

/// The upper branch follows one bulge across phi = 0, where the lower-energy choice
/// jumps: the same motions are bounded on it.
#[test]
fn upper_branch_crosses_phi_zero_without_a_jump() {
    use elastica::{HeldBranch, held_displacement_bound_on};
    for &(span, delta) in &[(0.6, 0.0), (0.8, 0.1), (0.4, -0.1)] {
        let (from, to) = ((span, delta, -0.1), (span, delta, 0.15));
        assert!(matches!(
            held_displacement_bound(1.0, from, to),
            Err(ElasticaError::BranchChange { .. })
        ));
        let upper = held_displacement_bound_on(1.0, from, to, HeldBranch::Upper).unwrap();
        assert!(upper.speed > 0.0 && upper.speed < 0.1, "{upper:?}");
        let wide = held_displacement_bound_on(
            1.0,
            (span, delta, -0.6),
            (span, delta, 0.6),
            HeldBranch::Upper,
        );
        assert!(wide.is_ok(), "{wide:?}");
    }
}

/// The upper branch's seed (the analytic held beam's larger root) on planner-like poses:
/// how often Newton from it alone converges, and how often the result is stable.
#[test]
fn upper_branch_seeded_newton_on_planner_like_poses() {
    use elastica::{HeldBranch, HeldSeed, held_on};
    let mut rng = common::Rng(11);
    let (mut n, mut analytic, mut stable, mut failed) = (0, 0, 0, 0);
    let mut times = Vec::new();
    while n < 1000 {
        let (x, y, p) = planner_like_pose(&mut rng, 1.0);
        n += 1;
        let start = std::time::Instant::now();
        match held_on(1.0, x, y, p, 64, HeldBranch::Upper) {
            Ok((e, seed, screened)) => {
                times.push(start.elapsed().as_secs_f64());
                if seed == HeldSeed::Analytic {
                    analytic += 1;
                }
                if screened {
                    stable += 1;
                    assert!(e.stability().unwrap().is_stable());
                }
            }
            Err(_) => failed += 1,
        }
    }
    times.sort_by(f64::total_cmp);
    eprintln!(
        "upper branch: seeded Newton {analytic} / {n}, stable {stable}, failed {failed}, median {:.1} us",
        1e6 * times[times.len() / 2]
    );
    // Measured: 917 solved (every one by Newton from the seed: a chosen branch has no
    // fallbacks), all stable, 83 with no shape (where the upper member is the
    // higher-energy bulge its seed is poorer, or that bulge has snapped).
    assert!(analytic >= 900, "seeded Newton {analytic} / {n}");
    assert_eq!(analytic + failed, n);
    assert_eq!(stable, analytic);
}

/// Below `BRANCH_FOLLOW_BELOW` (the continuation in the span, issue 25) the upper branch
/// is one branch for the motion bound too: motions of the tight bulge between parallel
/// grippers, across the boundary of the continuation and down to near self-contact, are
/// bounded (split where refused), with no branch change, and never below the dense
/// measurement.
#[test]
fn the_followed_upper_branch_is_bounded_without_branch_changes() {
    let motions = [
        ((0.27, 0.0, 0.0), (0.23, 0.0, 0.0)),
        ((0.2, 0.0, -0.05), (0.2, 0.0, 0.05)),
        ((0.2, -0.02, 0.0), (0.2, 0.02, 0.0)),
        ((0.18, 0.01, -0.02), (0.16, -0.01, 0.03)),
    ];
    for (a, b) in motions {
        let mut out = Vec::new();
        pieces(1.0, (a, b), HeldBranch::Upper, 0, &mut out)
            .unwrap_or_else(|(p, q, e)| panic!("{p:?} -> {q:?}: {e}"));
        for (p, q, speed, _) in out {
            let m = measured(1.0, p, q, HeldBranch::Upper).unwrap();
            assert!(
                speed >= m.speed,
                "{p:?} -> {q:?}: bound {speed} < measured {}",
                m.speed
            );
        }
    }
}
