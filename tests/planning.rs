//! Planner regression, as OMPL's tests: many seeds per scene, a success rate asserted,
//! every returned path rechecked independently at a finer resolution.

mod common;

use beamplan::planning::{Algorithm, Deformation, Outcome, Query, Termination, default_step};
use beamplan::scene::{Config, Scene};
use beamplan::space::ConfigSpace;
use beamplan::validity::{ValidityChecker, recheck_path};
use common::scenes::{shipped, shipped_named};

/// Starts and ends exactly at start and goal, and every state along every motion at
/// resolution / 10 of curve displacement is valid (the library's independent recheck).
fn recheck(scene: &Scene, path: &[Config]) -> Result<(), String> {
    recheck_path(scene, path, scene.planner.resolution / 10.0).map_err(|e| e.to_string())
}

/// Runs `algorithm` on `scene` for seeds 0..10 and returns the number solved.
fn solved_count(scene: &Scene, algorithm: Algorithm) -> usize {
    let space = ConfigSpace::new(scene);
    let step = default_step(scene.object.length, scene.planner.resolution);
    let mut solved = 0;
    for seed in 0..10 {
        let mut checker = ValidityChecker::new(scene).unwrap();
        let mut query = Query::new(&space, &mut checker, scene.start, scene.goal, step, seed)
            .with_deformation(Deformation::for_scene(scene).unwrap());
        let termination = Termination::none()
            .time_limit(scene.planner.time_limit)
            .first_solution();
        let plan = algorithm.solve(&mut query, &termination);
        if plan.outcome == Outcome::Solved {
            solved += 1;
            recheck(scene, &plan.path)
                .unwrap_or_else(|e| panic!("{} {} seed {seed}: {e}", scene.name, algorithm.name()));
        } else {
            assert_eq!(plan.outcome, Outcome::TimedOut);
        }
    }
    solved
}

/// Asserts >= 9 of 10 seeds for `algorithm` on every shipped scene, each within its own
/// time limit (10 s; 30 s for strong-bend and corridor-half-turn, where the one-tree
/// planners need longer: see the scenes' files).
fn assert_solves(algorithm: Algorithm) {
    for scene in shipped() {
        let solved = solved_count(&scene, algorithm);
        assert!(
            solved >= 9,
            "{}: {} solved {solved} of 10 within {} s",
            scene.name,
            algorithm.name(),
            scene.planner.time_limit
        );
    }
}

#[test]
fn rrt_connect_solves_every_shipped_scene() {
    assert_solves(Algorithm::RrtConnect);
}

#[test]
fn prm_solves_every_shipped_scene() {
    assert_solves(Algorithm::Prm);
}

#[test]
fn rrt_solves_every_shipped_scene() {
    assert_solves(Algorithm::Rrt);
}

#[test]
fn rrt_star_solves_every_shipped_scene() {
    assert_solves(Algorithm::RrtStar);
}

#[test]
fn two_stage_solves_every_shipped_scene() {
    assert_solves(Algorithm::TwoStage);
}

#[test]
fn same_seed_same_path_and_invalid_ends_are_reported() {
    let scene = shipped_named("cluttered");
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

/// The two-stage planner and the energy pass: valid paths, exact ends, and no more
/// deformation energy than the path they start from.
#[test]
fn two_stage_and_the_energy_pass_lower_the_deformation_of_valid_paths() {
    use beamplan::planning::{SHORTCUT_ATTEMPTS, path_energy, shortcut};
    use rand::SeedableRng;
    for scene in shipped().into_iter().filter(|s| {
        ["fig11-open", "wall-gap", "extensible-slot", "cluttered"].contains(&s.name.as_str())
    }) {
        let space = ConfigSpace::new(&scene);
        let step = default_step(scene.object.length, scene.planner.resolution);
        let deformation = Deformation::for_scene(&scene).unwrap();
        for seed in 0..5 {
            let mut checker = ValidityChecker::new(&scene).unwrap();
            let mut query = Query::new(&space, &mut checker, scene.start, scene.goal, step, seed)
                .with_deformation(deformation);
            let termination = Termination::none().time_limit(scene.planner.time_limit);
            let plan = Algorithm::TwoStage.solve(&mut query, &termination);
            assert_eq!(plan.outcome, Outcome::Solved, "{} seed {seed}", scene.name);
            assert_eq!(
                (plan.path[0], *plan.path.last().unwrap()),
                (scene.start, scene.goal)
            );
            recheck(&scene, &plan.path)
                .unwrap_or_else(|e| panic!("{} two-stage seed {seed}: {e}", scene.name));

            // The pass alone, on an RRT-Connect path.
            let mut checker = ValidityChecker::new(&scene).unwrap();
            let mut query = Query::new(&space, &mut checker, scene.start, scene.goal, step, seed);
            let mut path = Algorithm::RrtConnect.solve(&mut query, &termination).path;
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            shortcut(
                &mut checker,
                &mut path,
                &mut rng,
                SHORTCUT_ATTEMPTS,
                &Termination::none(),
            );
            let lowered =
                deformation.lower_energy(&space, &mut checker, &path, &Termination::none());
            recheck(&scene, &lowered)
                .unwrap_or_else(|e| panic!("{} energy pass seed {seed}: {e}", scene.name));
            let (before, after) = (
                path_energy(&space, &deformation.beam, &path, scene.planner.resolution),
                path_energy(
                    &space,
                    &deformation.beam,
                    &lowered,
                    scene.planner.resolution,
                ),
            );
            assert!(
                after <= before * 1.02 + 1e-9,
                "{} seed {seed}: energy {before} -> {after}",
                scene.name
            );
        }
    }
}

/// A planner that cannot solve stops at its time limit, give or take scheduling.
#[test]
fn planners_stop_at_their_time_limit_on_an_enclosed_goal() {
    let text = common::scenes::enclosed_goal_text();
    let scene = Scene::parse(std::path::Path::new("enclosed.toml"), &text).unwrap();
    let space = ConfigSpace::new(&scene);
    let step = default_step(scene.object.length, scene.planner.resolution);
    for algorithm in Algorithm::ALL {
        let mut checker = ValidityChecker::new(&scene).unwrap();
        let mut query = Query::new(&space, &mut checker, scene.start, scene.goal, step, 1);
        let started = std::time::Instant::now();
        let plan = algorithm.solve(&mut query, &Termination::none().time_limit(0.2));
        let elapsed = started.elapsed().as_secs_f64();
        assert_eq!(plan.outcome, Outcome::TimedOut, "{}", algorithm.name());
        assert!(
            elapsed < 0.2 + 0.25,
            "{} took {elapsed} s for a 0.2 s limit",
            algorithm.name()
        );
        assert!(plan.stats.iterations > 0 && plan.stats.graph_size > 1);
    }
}

#[test]
fn rrt_star_objectives_parse_and_give_valid_paths() {
    use beamplan::planning::Objective;
    assert_eq!("length".parse::<Objective>(), Ok(Objective::PathLength));
    assert_eq!(
        "deformation".parse::<Objective>(),
        Ok(Objective::Deformation)
    );
    assert_eq!(
        "weighted:0.25".parse::<Objective>(),
        Ok(Objective::Weighted(0.25))
    );
    for bad in ["weighted:1.5", "weighted:x", "energy", ""] {
        assert!(bad.parse::<Objective>().is_err(), "{bad}");
    }
    let scene = shipped_named("wall-gap");
    let space = ConfigSpace::new(&scene);
    let step = default_step(scene.object.length, scene.planner.resolution);
    for objective in [
        Objective::PathLength,
        Objective::Deformation,
        Objective::Weighted(0.5),
    ] {
        let mut checker = ValidityChecker::new(&scene).unwrap();
        let mut query = Query::new(&space, &mut checker, scene.start, scene.goal, step, 2)
            .with_deformation(Deformation::for_scene(&scene).unwrap())
            .with_objective(objective);
        let plan = Algorithm::RrtStar.solve(&mut query, &Termination::none().iterations(3000));
        assert_eq!(plan.outcome, Outcome::Solved, "{objective:?}");
        assert_eq!(
            (plan.path[0], *plan.path.last().unwrap()),
            (scene.start, scene.goal)
        );
        recheck(&scene, &plan.path).unwrap();
    }
}

/// PRM's roadmap persists: a second query on the same scene reuses it, so it needs far
/// fewer new samples than the first.
#[test]
fn prm_roadmap_serves_a_second_query() {
    use beamplan::planning::Prm;
    let scene = shipped_named("cluttered");
    let space = ConfigSpace::new(&scene);
    let step = default_step(scene.object.length, scene.planner.resolution);
    let mut roadmap = Prm::new();
    let termination = Termination::none().time_limit(scene.planner.time_limit);
    let mut checker = ValidityChecker::new(&scene).unwrap();
    let mut first = Query::new(&space, &mut checker, scene.start, scene.goal, step, 1);
    let plan = roadmap.solve(&mut first, &termination);
    assert_eq!(plan.outcome, Outcome::Solved);
    let size = roadmap.size();
    // The reverse query, from a fresh random stream.
    let mut checker = ValidityChecker::new(&scene).unwrap();
    let mut second = Query::new(&space, &mut checker, scene.goal, scene.start, step, 2);
    let again = roadmap.solve(&mut second, &termination);
    assert_eq!(again.outcome, Outcome::Solved);
    assert_eq!(
        (again.path[0], *again.path.last().unwrap()),
        (scene.goal, scene.start)
    );
    // The recheck wants start to goal: the same motions, walked back.
    let back: Vec<Config> = again.path.iter().rev().copied().collect();
    recheck(&scene, &back).unwrap();
    assert!(
        again.stats.iterations * 10 < plan.stats.iterations.max(10),
        "second query took {} iterations, the first {}",
        again.stats.iterations,
        plan.stats.iterations
    );
    assert!(roadmap.size() >= size + 2);
}

/// Two-stage's deformation pass counts against the time limit: when the limit falls in
/// the middle of it, the planner returns the (valid) trajectory as searched, on time.
/// Its search path is kept apart from the final path.
#[test]
fn two_stage_returns_within_its_time_limit_and_keeps_its_search_path() {
    use beamplan::planning::{Algorithm, PlanRequest, plan_scene};
    // strong-bend: the search takes tens of milliseconds, the pass seconds.
    let scene = shipped_named("strong-bend");
    let request = PlanRequest {
        algorithm: Algorithm::TwoStage,
        time_limit: 0.5,
        ..PlanRequest::for_scene(&scene)
    };
    let started = std::time::Instant::now();
    let cut = plan_scene(&scene, &request, None).unwrap();
    let elapsed = started.elapsed().as_secs_f64();
    assert!(cut.solved());
    assert!(elapsed < 0.5 + 0.25, "two-stage took {elapsed} s for 0.5 s");
    recheck(&scene, &cut.path).unwrap();

    let full = plan_scene(
        &scene,
        &PlanRequest {
            time_limit: 30.0,
            ..request
        },
        None,
    )
    .unwrap();
    assert!(full.solved());
    recheck(&scene, &full.path).unwrap();
    recheck(&scene, &full.raw).unwrap();
    assert_ne!(full.raw, full.path, "the search path was not kept");
    assert!(
        full.energy < cut.energy,
        "{} vs {}",
        full.energy,
        cut.energy
    );
}
