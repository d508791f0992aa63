//! Solve times (std::time::Instant, no criterion). Each case is timed individually, in
//! 5 passes over the case set; reported: the median over all timings, and the median of
//! the per-case minima over the passes (less sensitive to the shared machine's load).
//! `cargo run --release --example elastica_timing`
use std::time::Instant;

use elastica::{
    HeldBranch, displacement_bound, free_end, from_wrench, held, held_checked,
    held_displacement_bound, held_on,
};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

fn time<T, E>(name: &str, cases: &[T], f: impl Fn(&T) -> Result<(), E>) {
    let passes = 5;
    let mut all = Vec::new();
    let mut best = vec![f64::INFINITY; cases.len()];
    let mut failures = 0;
    for _ in 0..passes {
        for (i, c) in cases.iter().enumerate() {
            let t0 = Instant::now();
            let r = f(c);
            let us = t0.elapsed().as_secs_f64() * 1e6;
            if r.is_err() {
                failures += 1;
            }
            all.push(us);
            best[i] = best[i].min(us);
        }
    }
    all.sort_by(f64::total_cmp);
    best.sort_by(f64::total_cmp);
    println!(
        "{name:<58} median {:>7.1} us (p10 {:>6.1}, p90 {:>7.1}); median of per-case minima {:>6.1} us; errors {}",
        all[all.len() / 2],
        all[all.len() / 10],
        all[9 * all.len() / 10],
        best[best.len() / 2],
        failures / passes
    );
}

fn main() {
    let mut rng = Rng(2024);
    let small: Vec<(f64, f64)> = (0..2000)
        .map(|_| (rng.range(-0.5, 0.5), rng.range(-1.0, 1.0)))
        .collect();
    let large: Vec<(f64, f64)> = (0..2000)
        .map(|_| (rng.range(-0.5, 0.5), rng.range(-2.5, 2.5)))
        .collect();
    time(
        "free_end, 64 points, delta in [-.5,.5], phi in [-1,1]",
        &small,
        |&(d, p)| free_end(1.0, d, p, 64).map(|_| ()),
    );
    time(
        "free_end, 64 points, delta in [-.5,.5], phi in [-2.5,2.5]",
        &large,
        |&(d, p)| free_end(1.0, d, p, 64).map(|_| ()),
    );
    let shapes: Vec<_> = small
        .iter()
        .take(500)
        .map(|&(d, p)| free_end(1.0, d, p, 64).unwrap())
        .collect();
    let steps = |v: &[elastica::Elastica]| {
        v.iter().map(|e| e.taylor_steps() as f64).sum::<f64>() / v.len() as f64
    };
    let big: Vec<_> = large
        .iter()
        .take(500)
        .filter_map(|&(d, p)| free_end(1.0, d, p, 64).ok())
        .collect();
    println!(
        "Taylor steps per accurate integration (mean): free end |phi| <= 1: {:.1}, |phi| <= 2.5: {:.1}",
        steps(&shapes),
        steps(&big)
    );
    time("stability of a free-end shape", &shapes, |e| {
        e.stability().map(|_| ())
    });

    let mut wrench_set = Vec::new();
    while wrench_set.len() < 1000 {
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
        wrench_set.push((x, y, p));
    }
    let mut poses = Vec::new();
    while poses.len() < 1000 {
        let (x, y, p) = (
            rng.range(0.5, 0.95),
            rng.range(-0.3, 0.3),
            rng.range(-0.8, 0.8),
        );
        if x.hypot(y) < 0.98 {
            poses.push((x, y, p));
        }
    }
    let held_shapes: Vec<_> = wrench_set
        .iter()
        .filter_map(|&(x, y, p)| held(1.0, x, y, p, 64).ok().map(|r| r.0))
        .collect();
    let pose_shapes: Vec<_> = poses
        .iter()
        .filter_map(|&(x, y, p)| held(1.0, x, y, p, 64).ok().map(|r| r.0))
        .collect();
    println!(
        "Taylor steps per accurate integration (mean): held wrench set {:.1}, planner-like poses {:.1}",
        steps(&held_shapes),
        steps(&pose_shapes)
    );
    time(
        "held, 64 points, random stable wrenches (held_study set)",
        &wrench_set,
        |&(x, y, p)| held(1.0, x, y, p, 64).map(|_| ()),
    );
    time(
        "held, 64 points, poses span .5-.95, |delta|<.3, |phi|<.8",
        &poses,
        |&(x, y, p)| held(1.0, x, y, p, 64).map(|_| ()),
    );
    time(
        "held_on(Upper) (the planner's), same poses",
        &poses,
        |&(x, y, p)| held_on(1.0, x, y, p, 64, HeldBranch::Upper).map(|_| ()),
    );
    time(
        "stability() of the held shapes, same poses",
        &pose_shapes,
        |e| e.stability().map(|_| ()),
    );
    // Parallel-ish grippers close together (issue 25): below 0.25 L the upper branch is
    // followed by continuation in the span. Its own generator, so that the other sets
    // stay as they were.
    let mut tight_rng = Rng(25);
    let tight: Vec<_> = (0..500)
        .map(|_| {
            (
                tight_rng.range(0.16, 0.25),
                tight_rng.range(-0.1, 0.1),
                tight_rng.range(-0.2, 0.2),
            )
        })
        .collect();
    time(
        "held_on(Upper), poses span .16-.25, |delta|<.1, |phi|<.2",
        &tight,
        |&(x, y, p)| match held_on(1.0, x, y, p, 64, HeldBranch::Upper) {
            Ok((_, _, true)) => Ok(()),
            Ok(_) => Err(()),
            Err(_) => Err(()),
        },
    );
    for (name, set) in [
        ("planner-like poses", &poses),
        ("random-wrench set", &wrench_set),
    ] {
        let (mut disagree, mut screened_unstable, mut unstable) = (0, 0, 0);
        for &(x, y, p) in set.iter() {
            let Ok((e, _, screened)) = held_checked(1.0, x, y, p, 64) else {
                continue;
            };
            let stable = e.stability().is_ok_and(|s| s.is_stable());
            disagree += usize::from(screened != stable);
            screened_unstable += usize::from(!screened);
            unstable += usize::from(!stable);
        }
        println!(
            "held_checked screen vs stability(), {name}: {disagree} disagreements in {} \
             (screen unstable {screened_unstable}, stability() unstable {unstable})",
            set.len()
        );
    }
    let seeds: Vec<_> = poses
        .iter()
        .map(|&(x, y, p)| (x, y, p, elastica::analytic_held_seed(1.0, x, y, p)))
        .collect();
    time(
        "held_from_seed (Newton only, no stability screen), same poses",
        &seeds,
        |(x, y, p, a)| match a {
            Ok(a) => elastica::held_from_seed(1.0, *x, *y, *p, 64, *a).map(|_| ()),
            Err(e) => Err(e.clone()),
        },
    );
    time(
        "analytic_held_seed alone, same poses",
        &poses,
        |&(x, y, p)| elastica::analytic_held_seed(1.0, x, y, p).map(|_| ()),
    );

    let motions: Vec<_> = (0..500)
        .map(|_| {
            let a = (rng.range(-0.5, 0.5), rng.range(-1.0, 1.0));
            (
                a,
                (
                    (a.0 + rng.range(-0.05, 0.05)).clamp(-0.5, 0.5),
                    (a.1 + rng.range(-0.1, 0.1)).clamp(-1.0, 1.0),
                ),
            )
        })
        .collect();
    time(
        "displacement_bound on a short sub-interval",
        &motions,
        |&(a, b)| displacement_bound(1.0, a, b).map(|_| ()),
    );
    let held_motions: Vec<_> = poses
        .iter()
        .take(500)
        .map(|&(x, y, p)| {
            let b = (
                (x + rng.range(-0.01, 0.01)).clamp(0.5, 0.95),
                (y + rng.range(-0.01, 0.01)).clamp(-0.3, 0.3),
                (p + rng.range(-0.03, 0.03)).clamp(-0.8, 0.8),
            );
            ((x, y, p), b)
        })
        .collect();
    time(
        "held_displacement_bound on a short sub-interval",
        &held_motions,
        |&(a, b)| held_displacement_bound(1.0, a, b).map(|_| ()),
    );
}
