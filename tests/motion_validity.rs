//! Motion checks against brute force on the shipped scenes.

mod common;

use beamplan::geometry::{Point, place};
use beamplan::model::{Held, ObjectDescription, ObjectModel, ShapeModel};
use beamplan::scene::Scene;
use beamplan::space::{Config, ConfigSpace, StateSpace};
use beamplan::validity::{CertifiedMotion, Certify, Invalidity, StateChecker, Validity};
use common::scenes::shipped;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A random motion of moderate length from a valid state.
fn random_motion(
    space: &ConfigSpace,
    checker: &mut StateChecker<'_, &ObjectModel>,
    rng: &mut ChaCha8Rng,
) -> (Config, Config) {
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

/// The curve of `q` at `model`'s samples, placed in the world (`None` where it has no
/// shape: a held object between stable states).
fn curve(model: &ObjectModel, q: &Config) -> Option<Vec<Point>> {
    let mut local = Vec::new();
    model.sample_into(q, &mut local).ok()?;
    let frame = q.theta.sin_cos();
    Some(local.iter().map(|p| place(p, q.x, q.y, frame)).collect())
}

fn largest_move(a: &[Point], b: &[Point]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
}

/// No point of the curve moves farther than the bound, over dense sampling of random
/// motions, and the bound of any part of a motion bounds that part.
#[test]
fn displacement_bound_holds_along_random_motions_and_their_parts() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut worst: f64 = 0.0;
    let (mut jumps, mut shapeless) = (0, 0);
    let (mut tightened, mut parts) = (0.0, 0);
    // A robot's chain has no displacement bound (`tests/robot.rs`), nor an object resting
    // on pegs (`tests/contact_planning.rs`).
    for scene in shipped()
        .into_iter()
        .filter(|s| beamplan::model::motion_bounds(&s.model, &s.start).is_ok())
    {
        let mut checker = scene.state_checker();
        let certified = CertifiedMotion::new(scene.space, scene.planner.resolution);
        // Unobstructed, so that the discrete check judges continuity alone.
        let open = Scene::parse(&scene.path, &free_of_obstacles(&scene)).unwrap();
        let mut discrete = open.discrete_checker();
        let space = scene.space;
        let o = &scene.object;
        // The elastica at the scene's own sample count (its branch may depend on it).
        let samples = if o.model == beamplan::model::ModelKind::Elastica {
            o.samples
        } else {
            33
        };
        let model = if o.held == Held::Both {
            scene.model.clone()
        } else {
            ObjectModel::new(&ObjectDescription {
                samples,
                ..ObjectDescription::new(o.model, o.length)
            })
            .unwrap()
        };
        // The elastica's bound is measured, not derived: give it more motions.
        let motions = if o.model == beamplan::model::ModelKind::Elastica {
            800
        } else {
            40
        };
        for _ in 0..motions {
            let (a, b) = random_motion(&space, &mut checker, &mut rng);
            let steps = 400;
            let at = |k: usize| space.interpolate(&a, &b, k as f64 / steps as f64);
            let Some(curves) = (0..=steps)
                .map(|k| curve(&model, &at(k)))
                .collect::<Option<Vec<Vec<Point>>>>()
            else {
                // A held object with no stable equilibrium somewhere along the motion.
                assert_eq!(o.held, Held::Both, "{}: a shapeless state", scene.name);
                shapeless += 1;
                continue;
            };
            // Parts [i, j] of the motion, the whole among them.
            let (i0, j0) = (rng.random_range(0..steps), steps);
            for (i, j) in [(0, steps), (i0, j0), (i0 / 2, i0 / 2 + 1 + i0 / 4)] {
                let bound = checker.displacement_bound(&at(i), &at(j)).unwrap();
                let mut moved: f64 = 0.0;
                for k in i..=j {
                    moved = moved.max(largest_move(&curves[i], &curves[k]));
                }
                // The elastica's solutions can jump between branches along a motion: no
                // bound holds across a jump, and the discrete check must reject it.
                let step = (i..j)
                    .map(|k| largest_move(&curves[k], &curves[k + 1]))
                    .fold(0.0, f64::max);
                if step > 10.0 * bound / (j - i) as f64 {
                    assert!(
                        !discrete.check_motion(&at(i), &at(j)),
                        "{}: a jump of {step} along [{i}, {j}] passed the discrete check",
                        scene.name
                    );
                    jumps += 1;
                    continue;
                }
                assert!(
                    moved <= bound * (1.0 + 1e-9) + 1e-15,
                    "{}: part [{i}, {j}] moved {moved} > {bound}",
                    scene.name
                );
                // Certification's tighter bound of the part, from the state at its start.
                let (ti, tj) = (i as f64 / steps as f64, j as f64 / steps as f64);
                let tighter = certified
                    .part_displacement_bound(&mut checker, &a, &b, ti, tj)
                    .unwrap();
                assert!(
                    moved <= tighter * (1.0 + 1e-9) + 1e-15 && tighter <= bound,
                    "{}: part [{i}, {j}] moved {moved}, tighter bound {tighter} (plain {bound})",
                    scene.name
                );
                tightened += 1.0 - tighter / bound;
                parts += 1;
                if i == 0 && j == steps {
                    worst = worst.max(moved / bound);
                }
            }
        }
    }
    // The bound is conservative but not absurdly so; jumps are rare.
    assert!(worst > 0.05, "bound looser than 20x everywhere: {worst}");
    assert!(jumps < 40, "{jumps} jumps");
    eprintln!("{jumps} jumps; {shapeless} held motions through states with no shape");
    assert!(shapeless < 200, "{shapeless} shapeless held motions");
    // The placed points tighten the bound, on average, by some percent at least.
    let mean = tightened / parts as f64;
    eprintln!(
        "certification's bound {:.1} % tighter on average",
        100.0 * mean
    );
    assert!(mean > 0.02, "tightened by {mean} on average");
}

/// `scene`'s file without its obstacles, in a workspace large enough for any motion.
fn free_of_obstacles(scene: &Scene) -> String {
    let text = std::fs::read_to_string(&scene.path).unwrap();
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| {
            !(l.starts_with("[[obstacles]]")
                || l.starts_with("circle")
                || l.starts_with("rectangle")
                || l.starts_with("polygon"))
        })
        .collect();
    kept.join("\n").replacen(
        "bounds = [[",
        "bounds = [[-1e3, -1e3], [1e3, 1e3]]\n# [[",
        1,
    )
}

/// What a brute-force check at resolution / 20 says of the motion: the first invalid
/// state's reason.
fn brute_force(
    checker: &mut StateChecker<'_, &ObjectModel>,
    space: &ConfigSpace,
    a: &Config,
    b: &Config,
    resolution: f64,
) -> Result<(), Invalidity> {
    let n = (checker.displacement_bound(a, b).unwrap() / (resolution / 20.0))
        .ceil()
        .max(1.0) as usize;
    (0..=n).try_for_each(|i| checker.check_state(&space.interpolate(a, b, i as f64 / n as f64)))
}

/// Certified motions are never found in collision by brute force; discrete checks can pass
/// a motion brute force rejects (a feature thinner than the resolution between checked
/// shapes), but rarely, and never one that certification passes.
#[test]
fn certified_motions_are_never_found_in_collision_by_brute_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let (mut passed, mut rejected, mut discrete_passed, mut discrete_misses) = (0, 0, 0, 0);
    let mut islands = 0;
    // A robot's motions are never certified (`tests/robot.rs`), nor those of an object
    // resting on pegs (`tests/contact_planning.rs`).
    for scene in shipped()
        .into_iter()
        .filter(|s| beamplan::model::motion_bounds(&s.model, &s.start).is_ok())
    {
        let resolution = scene.planner.resolution;
        let space = scene.space;
        let mut certified = scene.certified_checker();
        let mut discrete = scene.discrete_checker();
        let mut brute = scene.state_checker();
        for _ in 0..60 {
            let (a, b) = random_motion(&space, &mut brute, &mut rng);
            let outcome = certified.certify(&a, &b);
            let found = brute_force(&mut brute, &space, &a, &b, resolution);
            // A held object's stability is checked at the resolution along a certified
            // motion, not continuously: brute force may find a thinner gap in it.
            let island =
                matches!(found, Err(Invalidity::Shape(_))) && scene.object.held == Held::Both;
            let truth = found.is_ok();
            if let Ok(certificate) = outcome {
                passed += 1;
                if island {
                    islands += 1;
                } else {
                    assert!(
                        truth,
                        "{}: certified a motion brute force rejects ({found:?}): {a:?} -> {b:?}",
                        scene.name
                    );
                }
                assert!(certificate.margin > 0.0 && certificate.states >= 2);
            } else {
                rejected += 1;
            }
            if discrete.check_motion(&a, &b) {
                discrete_passed += 1;
                if !truth {
                    discrete_misses += 1;
                    assert!(
                        outcome.is_err() || island,
                        "{}: certified and missed",
                        scene.name
                    );
                }
            } else {
                // A state discrete rejects is invalid, so is the motion.
                assert!(
                    outcome.is_err(),
                    "{}: discrete rejects a certified motion",
                    scene.name
                );
            }
        }
    }
    eprintln!(
        "certified {passed}, rejected {rejected}; held motions certified across an unstable \
         gap thinner than the resolution: {islands}"
    );
    assert!(
        passed > 50 && rejected > 50,
        "passed {passed}, rejected {rejected}"
    );
    assert!(
        islands * 50 <= passed,
        "{islands} unstable gaps in {passed} motions"
    );
    assert!(
        discrete_misses * 20 <= discrete_passed,
        "discrete passed {discrete_misses} of {discrete_passed} motions brute force rejects"
    );
}

/// Scene with a wall thinner than the resolution across the path of a sliding object.
fn thin_wall_scene() -> Scene {
    let text = r#"
name = "thin-wall"
[workspace]
bounds = [[0.0, 0.0], [4.0, 3.0]]
[object]
length = 1.0
delta = [-0.5, 0.5]
phi = [-1.0, 1.0]
samples = 16
[[obstacles]]
rectangle = { center = [1.0, 2.0], half_extents = [0.7, 0.001] }
[query]
start = [0.5, 1.5, 0.0, 0.0, 0.0]
goal = [0.5, 2.5, 0.0, 0.0, 0.0]
[planner]
resolution = 0.05
"#;
    Scene::parse(std::path::Path::new("thin-wall.toml"), text).unwrap()
}

/// The discrete check passes a motion through a wall thinner than the resolution when no
/// checked state lands on it (the straight object moves across the wall, parallel to it);
/// certification rejects it.
#[test]
fn a_wall_thinner_than_the_resolution_slips_past_discrete_checks_only() {
    let scene = thin_wall_scene();
    let mut discrete = scene.discrete_checker();
    // From y = 1.5 to y = 2.02 + ...: find an end whose discrete states all miss the wall
    // at y = 2 (they are about 0.05 apart).
    let a = scene.start;
    let slipped = (0..400)
        .map(|i| Config {
            y: 2.02 + i as f64 * 0.001,
            ..a
        })
        .find(|b| discrete.check_state(b).is_ok() && discrete.check_motion(&a, b));
    let b = slipped.expect("some motion's states straddle the wall");
    assert!(scene.certified_checker().certify(&a, &b).is_err());
}

/// An elastica motion through end conditions with no equilibrium has an infinite bound:
/// certification once divided by it and looped without advancing (only a deadline ended
/// it). It now ends at once, uncertified, and the recheck does not try `inf / spacing`
/// states.
#[test]
fn certify_ends_on_an_infinite_bound() {
    let text = "name = \"open\"\n[workspace]\nbounds = [[-5, -5], [5, 5]]\n[object]\nlength = 1\nmodel = \"elastica\"\ndelta = [-0.9, 0.9]\nphi = [-3, 3]\n[query]\nstart = [0, 0, 0, -0.85, 0.1]\ngoal = [0, 0, 0, -0.85, 0.1]\n";
    let scene = Scene::parse(std::path::Path::new("open.toml"), text).unwrap();
    let model = &scene.model;
    let space = scene.space;
    let a = scene.start;
    // A valid end whose motion from `a` crosses end conditions with no equilibrium.
    let b = (0..40)
        .map(|k| Config {
            delta: -0.8 + 0.01 * (k % 8) as f64,
            phi: 1.0 + 0.1 * (k / 8) as f64,
            ..a
        })
        .find(|b| {
            model.energy(b).is_ok()
                && (1..8).any(|i| {
                    model
                        .energy(&space.interpolate(&a, b, i as f64 / 8.0))
                        .is_err()
                })
        })
        .expect("a motion through a gap in the branch");
    let mut checker = scene.certified_checker();
    assert!(checker.states.displacement_bound(&a, &b).is_none());
    assert!(checker.certify(&a, &b).is_err());
    let fault = scene.recheck_path(&[a, b, a], 0.001).unwrap_err();
    assert!(fault.to_string().contains("motion 0"), "{fault}");
}
