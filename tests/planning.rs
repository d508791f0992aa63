//! Planner regression, as OMPL's tests: many seeds per scene, a success rate asserted,
//! every returned path rechecked independently at a finer resolution.

mod common;

use beamplan::model::Held;
use beamplan::planning::{Algorithm, MotionCheck, ObjectiveKind};
use beamplan::planning::{
    AnyPlanner, Objective, Outcome, PlanRequest, Planned, Query, Stop, Termination, default_step,
    solve,
};
use beamplan::scene::Scene;
use beamplan::space::Config;
use common::contact::recheck_contact_state;
use common::held::recheck_held_state;
use common::scenes::{shipped, shipped_named};

/// Starts and ends exactly at start and goal, and every state along every motion at
/// resolution / 10 of curve displacement is valid (the library's independent recheck).
fn recheck(scene: &Scene, path: &[Config]) -> Result<(), String> {
    scene
        .recheck_path(path, scene.planner.resolution / 10.0)
        .map_err(|e| e.to_string())
}

fn request(scene: &Scene, algorithm: Algorithm, seed: u64) -> PlanRequest {
    PlanRequest {
        algorithm,
        seed,
        first_solution: true,
        ..scene.request()
    }
}

/// Runs `algorithm` on `scene` as `beamplan plan` does for seeds 0..10 and returns the
/// number solved; every solved run's final and search paths pass the recheck and carry a
/// positive certified margin, and for an object held at both ends every state along the
/// path (0.05 apart) is rechecked stable and clear by an independent solve, and for an
/// object that may rest on pegs every state (0.01 apart) meets the contact conditions.
fn solved_count(scene: &Scene, algorithm: Algorithm) -> usize {
    let mut solved = 0;
    for seed in 0..10 {
        let planned = scene.plan(&request(scene, algorithm, seed), None).unwrap();
        let name = format!("{} {} seed {seed}", scene.name, algorithm.name());
        if planned.solved() {
            solved += 1;
            recheck(scene, &planned.path).unwrap_or_else(|e| panic!("{name}: {e}"));
            recheck(scene, &planned.raw).unwrap_or_else(|e| panic!("{name} (search): {e}"));
            if scene.object.held == Held::Both {
                let dense = beamplan::space::densify(&scene.space, &planned.path, 0.05);
                for q in &dense {
                    recheck_held_state(scene, q).unwrap_or_else(|e| panic!("{name} {q:?}: {e}"));
                }
            }
            if scene.problem.obstacles.iter().any(|o| o.contact) {
                let dense = beamplan::space::densify(&scene.space, &planned.path, 0.01);
                for q in &dense {
                    recheck_contact_state(scene, q).unwrap_or_else(|e| panic!("{name} {q:?}: {e}"));
                }
            }
            // A robot's motions are checked discretely (its scenes' default): no margin.
            if scene.planner.motion_check != MotionCheck::Discrete {
                let margin = planned.certified_margin.expect("lazy paths are certified");
                assert!(margin > 0.0, "{name}: margin {margin}");
            }
        } else {
            assert_eq!(
                planned.plan.outcome,
                Outcome::Unsolved(Stop::Deadline),
                "{name}"
            );
        }
    }
    solved
}

/// Asserts >= 9 of 10 seeds for `algorithm` on every shipped scene, each within its own
/// time limit.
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

/// RRT-Connect (the default) on the scenes written independently of this project: at
/// least 9 of 10 seeds within each scene's limit, every path certified and rechecked.
#[test]
fn rrt_connect_solves_the_untuned_scenes() {
    let mut paths: Vec<_> = std::fs::read_dir("scenes/untuned")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    assert_eq!(paths.len(), 9);
    for path in paths {
        let scene = Scene::load(&path).unwrap();
        let solved = solved_count(&scene, Algorithm::RrtConnect);
        assert!(
            solved >= 9,
            "{}: rrt-connect solved {solved} of 10",
            scene.name
        );
    }
}

/// The elastica plans on the shipped scenes of inextensible objects too (its shapes differ
/// from the beams', so a start or goal may become invalid: then exit 2's outcome), every
/// path certified and rechecked.
#[test]
fn rrt_connect_plans_with_the_elastica_on_the_shipped_scenes() {
    let mut planned = 0;
    for scene in shipped() {
        // (A robot on the elastica is checked discretely, not certified: `tests/robot.rs`;
        // contact pegs need the cubic.)
        if scene.object.extensible
            || scene.object.model == beamplan::model::ModelKind::Elastica
            || beamplan::model::motion_bounds(&scene.model, &scene.start).is_err()
        {
            continue;
        }
        let text = std::fs::read_to_string(&scene.path).unwrap();
        let text = match text.find("model = ") {
            Some(_) => text.replace("model = \"cubic\"", "model = \"elastica\""),
            None => text.replacen("[object]", "[object]\nmodel = \"elastica\"", 1),
        };
        let scene = Scene::parse(&scene.path, &text).unwrap();
        for seed in 0..3 {
            let planned_run = scene
                .plan(&request(&scene, Algorithm::RrtConnect, seed), None)
                .unwrap();
            match &planned_run.plan.outcome {
                Outcome::Solved => {
                    recheck(&scene, &planned_run.path)
                        .unwrap_or_else(|e| panic!("{} elastica seed {seed}: {e}", scene.name));
                    planned += 1;
                }
                Outcome::InvalidStart(_) | Outcome::InvalidGoal(_) => break,
                other => panic!("{} elastica seed {seed}: {other:?}", scene.name),
            }
        }
    }
    assert!(planned >= 9, "only {planned} elastica plans");
}

/// The same request gives the same result, whatever planner; another seed another path.
#[test]
fn same_seed_same_path_for_every_planner() {
    let scene = shipped_named("cluttered");
    for algorithm in Algorithm::ALL {
        let full = |seed| PlanRequest {
            first_solution: false,
            ..request(&scene, algorithm, seed)
        };
        let (a, b, c): (Planned, Planned, Planned) = (
            scene.plan(&full(3), None).unwrap(),
            scene.plan(&full(3), None).unwrap(),
            scene.plan(&full(4), None).unwrap(),
        );
        let name = algorithm.name();
        assert!(a.solved() && !a.cut_short, "{name}");
        assert_eq!(a.path, b.path, "{name}");
        assert_eq!(a.raw, b.raw, "{name}");
        assert_eq!(a.plan.stats.iterations, b.plan.stats.iterations, "{name}");
        assert_eq!(
            a.plan.stats.states_checked, b.plan.stats.states_checked,
            "{name}"
        );
        assert_ne!(a.raw, c.raw, "{name}");
    }
}

#[test]
fn invalid_ends_are_reported() {
    let scene = shipped_named("cluttered");
    let space = scene.space;
    let step = default_step(scene.object.length, scene.planner.resolution);
    let inside = Config {
        x: 1.6,
        y: 0.6,
        ..scene.start
    };
    for (start, goal, start_bad) in [(inside, scene.goal, true), (scene.start, inside, false)] {
        let mut checker = scene.discrete_checker();
        let mut query = Query::new(&space, &mut checker, start, goal, step, 0);
        let mut planner = AnyPlanner::new(Algorithm::RrtConnect, space.deformation_ranges());
        let plan = solve(
            &mut planner,
            &mut query,
            &Termination::none().iterations(10),
        );
        match plan.outcome {
            Outcome::InvalidStart(_) => assert!(start_bad),
            Outcome::InvalidGoal(_) => assert!(!start_bad),
            other => panic!("{other:?}"),
        }
    }
}

/// Two-stage and the energy pass: valid paths with exact ends, and the pass never raises
/// the deformation energy of the path it is given.
#[test]
fn two_stage_and_the_energy_pass_lower_the_deformation_of_valid_paths() {
    for scene in shipped().into_iter().filter(|s| {
        ["fig11-open", "wall-gap", "extensible-slot", "cluttered"].contains(&s.name.as_str())
    }) {
        for seed in 0..5 {
            let two_stage = scene
                .plan(&request(&scene, Algorithm::TwoStage, seed), None)
                .unwrap();
            assert!(two_stage.solved(), "{} seed {seed}", scene.name);
            recheck(&scene, &two_stage.path)
                .unwrap_or_else(|e| panic!("{} two-stage seed {seed}: {e}", scene.name));
            let plain = scene
                .plan(&request(&scene, Algorithm::RrtConnect, seed), None)
                .unwrap();
            let lowered = scene
                .plan(
                    &PlanRequest {
                        lower_energy: true,
                        ..request(&scene, Algorithm::RrtConnect, seed)
                    },
                    None,
                )
                .unwrap();
            recheck(&scene, &lowered.path)
                .unwrap_or_else(|e| panic!("{} energy pass seed {seed}: {e}", scene.name));
            // The same search and shortcutting, then the pass.
            assert_eq!(plain.raw, lowered.raw);
            assert!(
                lowered.energy <= plain.energy * (1.0 + 1e-9) + 1e-12,
                "{} seed {seed}: energy {} -> {}",
                scene.name,
                plain.energy,
                lowered.energy
            );
        }
    }
}

/// Far beyond any time limit these tests set: a run that ignored its limit would not end
/// (no path exists) or would take the whole unhurried search; this only catches that, and
/// no load makes a run that heeds its limit take this long.
const FAR_CAP_S: f64 = 60.0;

/// A planner that cannot solve stops because of its time limit, and says so.
#[test]
fn planners_stop_at_their_time_limit_on_an_enclosed_goal() {
    let text = common::scenes::enclosed_goal_text();
    let scene = Scene::parse(std::path::Path::new("enclosed.toml"), &text).unwrap();
    for algorithm in Algorithm::ALL {
        let started = std::time::Instant::now();
        let planned = scene
            .plan(
                &PlanRequest {
                    time_limit: 0.2,
                    ..request(&scene, algorithm, 1)
                },
                None,
            )
            .unwrap();
        let elapsed = started.elapsed().as_secs_f64();
        assert_eq!(
            planned.plan.outcome,
            Outcome::Unsolved(Stop::Deadline),
            "{}",
            algorithm.name()
        );
        assert!(
            elapsed < FAR_CAP_S,
            "{} took {elapsed} s for a 0.2 s limit",
            algorithm.name()
        );
    }
}

/// The whole run (search, certification, post-processing) heeds the time limit, says when
/// the limit cut it short, and gives a valid path either way.
#[test]
fn two_stage_keeps_within_its_time_limit() {
    let scene = shipped_named("held-transfer");
    let unhurried = std::time::Instant::now();
    let full = scene
        .plan(&request(&scene, Algorithm::TwoStage, 0), None)
        .unwrap();
    let full_s = unhurried.elapsed().as_secs_f64();
    assert!(full.solved() && !full.cut_short);
    recheck(&scene, &full.path).unwrap();
    let limit = 0.05;
    let started = std::time::Instant::now();
    let cut = scene
        .plan(
            &PlanRequest {
                time_limit: limit,
                ..request(&scene, Algorithm::TwoStage, 0)
            },
            None,
        )
        .unwrap();
    let elapsed = started.elapsed().as_secs_f64();
    assert!(
        elapsed < FAR_CAP_S,
        "two-stage took {elapsed} s for {limit} s"
    );
    // A run that differs from the unhurried one was cut short, and says so; one given a
    // small share of the unhurried run's time always is (or found nothing in time).
    if cut.solved() {
        recheck(&scene, &cut.path).unwrap();
        if cut.path != full.path {
            assert!(cut.cut_short, "a different path without cut_short");
        }
    }
    if full_s > 4.0 * limit {
        assert!(
            cut.cut_short || cut.plan.outcome == Outcome::Unsolved(Stop::Deadline),
            "the limit cut nothing: {:?}",
            cut.plan.outcome
        );
    }
}

/// The objective's path cost is the sum of its motion costs, and the deformation of a path
/// that keeps one shape is that shape's energy times the distance travelled.
#[test]
fn the_objective_integrates_the_energy_along_the_path() {
    let scene = shipped_named("fig11-open");
    let space = scene.space;
    let model = &scene.model;
    let objective = Objective::new(ObjectiveKind::Deformation, &space, &model, 0.05);
    use beamplan::model::ShapeModel;
    use beamplan::planning::OptimizationObjective;
    use beamplan::space::StateSpace;
    let a = scene.start;
    let b = Config { x: a.x + 1.0, ..a };
    let energy = model.energy(&a).unwrap();
    let cost = objective.path_cost(&[a, b]);
    assert!((cost - energy * space.distance(&a, &b)).abs() < 1e-12 * cost.max(1.0));
    let length = objective.with_kind(ObjectiveKind::PathLength);
    assert_eq!(length.path_cost(&[a, b, a]), 2.0 * space.distance(&a, &b));
}
