//! Planner regression, as OMPL's tests: many seeds per scene, a success rate asserted,
//! every returned path rechecked independently at a finer resolution.

mod common;

use beamplan::planning::{Algorithm, Outcome, Query, Termination, default_step};
use beamplan::scene::{Config, Scene};
use beamplan::space::ConfigSpace;
use beamplan::validity::ValidityChecker;
use common::scenes::shipped;

/// Every state along every motion at resolution / 10 of curve displacement is valid.
fn recheck(scene: &Scene, path: &[Config]) -> Result<(), String> {
    let mut checker = ValidityChecker::new(scene).unwrap();
    let space = ConfigSpace::new(scene);
    let fine = scene.planner.resolution / 10.0;
    for (k, w) in path.windows(2).enumerate() {
        let n = (checker.displacement_bound(&w[0], &w[1]) / fine)
            .ceil()
            .max(1.0) as usize;
        for i in 0..=n {
            let q = space.interpolate(&w[0], &w[1], i as f64 / n as f64);
            checker
                .check_state(&q)
                .map_err(|e| format!("motion {k}, t = {}/{n}: {e}", i))?;
        }
    }
    Ok(())
}

/// Runs `algorithm` on `scene` for seeds 0..10 and returns the number solved.
fn solved_count(scene: &Scene, algorithm: Algorithm) -> usize {
    let space = ConfigSpace::new(scene);
    let step = default_step(scene.object.length, scene.planner.resolution);
    let mut solved = 0;
    for seed in 0..10 {
        let mut checker = ValidityChecker::new(scene).unwrap();
        let mut query = Query::new(&space, &mut checker, scene.start, scene.goal, step, seed);
        let termination = Termination::none()
            .time_limit(scene.planner.time_limit)
            .first_solution();
        let plan = algorithm.solve(&mut query, &termination);
        if plan.outcome == Outcome::Solved {
            solved += 1;
            assert_eq!(
                plan.path.first(),
                Some(&scene.start),
                "{}: path does not start at the start",
                scene.name
            );
            assert_eq!(
                plan.path.last(),
                Some(&scene.goal),
                "{}: path does not end at the goal",
                scene.name
            );
            recheck(scene, &plan.path)
                .unwrap_or_else(|e| panic!("{} {} seed {seed}: {e}", scene.name, algorithm.name()));
        } else {
            assert_eq!(plan.outcome, Outcome::TimedOut);
        }
    }
    solved
}

#[test]
fn rrt_connect_solves_every_shipped_scene() {
    for scene in shipped() {
        let solved = solved_count(&scene, Algorithm::RrtConnect);
        assert!(
            solved >= 9,
            "{}: rrt-connect solved {solved} of 10 within {} s",
            scene.name,
            scene.planner.time_limit
        );
    }
}

/// The slower planners on the scenes they solve within the scenes' limits here; the
/// others (corridor-half-turn, nonconvex-trap) are measured by the benchmark, not asserted.
#[test]
fn rrt_rrt_star_and_prm_solve_the_open_and_gap_scenes() {
    for scene in shipped().into_iter().filter(|s| {
        ["fig11-open", "wall-gap", "extensible-slot", "rotated-posts"].contains(&s.name.as_str())
    }) {
        for algorithm in [Algorithm::Rrt, Algorithm::RrtStar, Algorithm::Prm] {
            let solved = solved_count(&scene, algorithm);
            assert!(
                solved >= 9,
                "{}: {} solved {solved} of 10",
                scene.name,
                algorithm.name()
            );
        }
    }
}

#[test]
fn same_seed_same_path_and_invalid_ends_are_reported() {
    let scene = shipped()
        .into_iter()
        .find(|s| s.name == "cluttered")
        .unwrap();
    let space = ConfigSpace::new(&scene);
    let step = default_step(scene.object.length, scene.planner.resolution);
    let run = |seed: u64, start: Config| {
        let mut checker = ValidityChecker::new(&scene).unwrap();
        let mut query = Query::new(&space, &mut checker, start, scene.goal, step, seed);
        Algorithm::RrtConnect.solve(&mut query, &Termination::none().iterations(100_000))
    };
    let (a, b, c) = (
        run(3, scene.start),
        run(3, scene.start),
        run(4, scene.start),
    );
    assert_eq!(a.outcome, Outcome::Solved);
    assert_eq!(a.path, b.path);
    assert_eq!(a.stats.iterations, b.stats.iterations);
    assert_ne!(a.path, c.path);
    let inside = Config {
        x: 1.6,
        y: 0.6,
        ..scene.start
    };
    assert!(matches!(run(0, inside).outcome, Outcome::InvalidStart(_)));
}
