//! Motion checks against brute force on the shipped scenes.

mod common;

use beamplan::beam::{Point, ShapeSampler};
use beamplan::scene::{Config, Scene};
use beamplan::space::ConfigSpace;
use beamplan::validity::{MotionCheck, ValidityChecker};
use common::scenes::shipped;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A random motion of moderate length from a valid state.
fn random_motion(
    scene: &Scene,
    checker: &mut ValidityChecker,
    rng: &mut ChaCha8Rng,
) -> (Config, Config) {
    let space = ConfigSpace::new(scene);
    loop {
        let a = space.sample(rng);
        if checker.check_state(&a).is_err() {
            continue;
        }
        let toward = space.sample(rng);
        let t = rng.random_range(0.05..0.4);
        return (a, space.interpolate(&a, &toward, t));
    }
}

fn curve(scene: &Scene, q: &Config, out: &mut Vec<Point>) {
    let beam = scene.object.beam().unwrap();
    let sampler = ShapeSampler::new(scene.object.model, 33).unwrap();
    let shape = beam.shape(q.delta, q.phi).unwrap();
    sampler.sample_into(&shape, out);
    let (s, c) = q.theta.sin_cos();
    for p in out.iter_mut() {
        *p = Point::new(q.x + c * p.x - s * p.y, q.y + s * p.x + c * p.y);
    }
}

/// No point of the curve moves faster than the bound, over dense sampling of random motions.
#[test]
fn displacement_bound_holds_along_random_motions() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut worst: f64 = 0.0;
    for scene in shipped() {
        let mut checker = ValidityChecker::new(&scene).unwrap();
        let space = ConfigSpace::new(&scene);
        for _ in 0..40 {
            let (a, b) = random_motion(&scene, &mut checker, &mut rng);
            let bound = checker.displacement_bound(&a, &b);
            let steps = 400;
            let (mut previous, mut current) = (Vec::new(), Vec::new());
            curve(&scene, &a, &mut previous);
            for k in 1..=steps {
                curve(
                    &scene,
                    &space.interpolate(&a, &b, k as f64 / steps as f64),
                    &mut current,
                );
                let moved = previous
                    .iter()
                    .zip(&current)
                    .map(|(p, q)| (p - q).norm())
                    .fold(0.0, f64::max);
                let allowed = bound / steps as f64;
                assert!(
                    moved <= allowed * (1.0 + 1e-9),
                    "{}: moved {moved} > {allowed}",
                    scene.name
                );
                worst = worst.max(moved / allowed);
                std::mem::swap(&mut previous, &mut current);
            }
        }
    }
    // The bound is conservative but not absurdly so.
    assert!(worst > 0.05, "bound looser than 20x everywhere: {worst}");
}

/// What a brute-force check at resolution / 20 says of the motion.
fn brute_force_valid(
    checker: &mut ValidityChecker,
    space: &ConfigSpace,
    a: &Config,
    b: &Config,
    resolution: f64,
) -> bool {
    let n = (checker.displacement_bound(a, b) / (resolution / 20.0))
        .ceil()
        .max(1.0) as usize;
    (0..=n).all(|i| {
        checker
            .check_state(&space.interpolate(a, b, i as f64 / n as f64))
            .is_ok()
    })
}

#[test]
fn certified_motions_are_never_found_in_collision_by_brute_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let (mut passed, mut rejected, mut discrete_misses) = (0, 0, 0);
    for scene in shipped() {
        let resolution = scene.planner.resolution;
        let space = ConfigSpace::new(&scene);
        let mut certified = ValidityChecker::new(&scene).unwrap();
        let mut discrete = ValidityChecker::new(&scene)
            .unwrap()
            .with_mode(MotionCheck::Discrete);
        let mut brute = ValidityChecker::new(&scene).unwrap();
        for _ in 0..60 {
            let (a, b) = random_motion(&scene, &mut brute, &mut rng);
            let outcome = certified.check_motion(&a, &b);
            let truth = brute_force_valid(&mut brute, &space, &a, &b, resolution);
            if outcome.valid {
                passed += 1;
                assert!(
                    truth,
                    "{}: certified a motion brute force rejects: {a:?} -> {b:?}",
                    scene.name
                );
                assert_eq!(outcome.last_valid, 1.0);
            } else {
                rejected += 1;
                let last = space.interpolate(&a, &b, outcome.last_valid);
                assert!(
                    brute.check_state(&last).is_ok(),
                    "last valid state is invalid"
                );
            }
            let d = discrete.check_motion(&a, &b);
            if d.valid && !truth {
                discrete_misses += 1;
            }
            if !d.valid {
                assert!(
                    brute
                        .check_state(&space.interpolate(&a, &b, d.last_valid))
                        .is_ok()
                );
            }
        }
    }
    assert!(
        passed > 50 && rejected > 50,
        "passed {passed}, rejected {rejected}"
    );
    println!(
        "certified: {passed} passed, {rejected} rejected; discrete mode passed {discrete_misses} that brute force rejects"
    );
}
