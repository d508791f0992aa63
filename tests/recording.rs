//! Rerun recordings: the entities a planned scene's log holds, on the right timelines;
//! observing a search does not change it; `.rrd` files are written atomically.

mod common;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::Command;

use beamplan::model::ChainModel;
use beamplan::output::recording::{PlanLog, entity};
use beamplan::planning::PlanRequest;
use common::command::{beamplan_in, scratch};
use common::scenes::shipped_named;
use rerun::log::{Chunk, LogMsg};

/// What the log says about each entity of the recording store: logged statically, and
/// the timelines it was logged on.
#[derive(Debug, Default)]
struct Logged {
    is_static: bool,
    timelines: BTreeSet<String>,
    rows: usize,
}

/// Plans `scene` with a recording to memory; returns the recording's entities and the
/// number of blueprint messages.
fn record(scene_name: &str, planner: &str) -> (BTreeMap<String, Logged>, usize) {
    record_with_chain(scene_name, planner, None)
}

/// As [`record`], also drawing a robot of `chain` modules fitted onto every step.
fn record_with_chain(
    scene_name: &str,
    planner: &str,
    chain: Option<usize>,
) -> (BTreeMap<String, Logged>, usize) {
    let scene = shipped_named(scene_name);
    let (stream, storage) = rerun::RecordingStreamBuilder::new("beamplan-test")
        .memory()
        .unwrap();
    let model = &scene.model;
    let robot = chain.map(|n| ChainModel::new(model.clone(), n, None).unwrap());
    let log = PlanLog::new(&stream, model).with_chain(robot.as_ref());
    log.scene(&scene);
    let mut search = log.search();
    let request = PlanRequest {
        algorithm: planner.parse().unwrap(),
        first_solution: true,
        ..scene.request()
    };
    let planned = scene.plan(&request, Some(&mut search)).unwrap();
    search.finish();
    assert!(planned.solved());
    log.solution(
        &scene.space,
        &planned.raw,
        &planned.path,
        scene.planner.resolution,
    );
    stream.flush_blocking().unwrap();
    let mut entities: BTreeMap<String, Logged> = BTreeMap::new();
    let mut blueprint = 0;
    for msg in storage.take() {
        let LogMsg::ArrowMsg(store, arrow) = msg else {
            continue;
        };
        if store.kind() == rerun::StoreKind::Blueprint {
            blueprint += 1;
            continue;
        }
        let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
        let logged = entities.entry(chunk.entity_path().to_string()).or_default();
        logged.is_static |= chunk.is_static();
        logged.rows += chunk.num_rows();
        logged
            .timelines
            .extend(chunk.timelines().keys().map(|t| t.to_string()));
    }
    (entities, blueprint)
}

#[test]
fn a_planned_scene_logs_scene_search_and_solution_on_their_timelines() {
    for planner in ["rrt-connect", "prm", "rrt-star"] {
        let (entities, blueprint) = record("wall-gap", planner);
        assert!(blueprint > 0, "{planner}: no blueprint");
        for path in [
            entity::WORLD,
            entity::WORKSPACE,
            entity::OBSTACLES,
            entity::START,
            entity::GOAL,
            entity::TRACES,
            "world/raw/traces",
            "world/raw/waypoints",
        ] {
            let logged = entities
                .get(&format!("/{path}"))
                .unwrap_or_else(|| panic!("{planner}: no {path} in {:?}", entities.keys()));
            assert!(logged.is_static, "{planner}: {path} is not static");
        }
        for (path, timeline) in [
            (entity::CURVE, entity::STEP),
            (entity::ENDS, entity::STEP),
            (entity::ENERGY, entity::STEP),
            (entity::SAMPLE_SHAPE, entity::ITERATION),
        ] {
            let logged = entities
                .get(&format!("/{path}"))
                .unwrap_or_else(|| panic!("{planner}: no {path} in {:?}", entities.keys()));
            assert!(
                logged.timelines.contains(timeline) && !logged.is_static,
                "{planner}: {path} is not on the {timeline} timeline: {logged:?}"
            );
        }
        // Every step of the animation has its curve, its ends and its energy.
        let steps = entities[&format!("/{}", entity::CURVE)].rows;
        assert!(steps > 10, "{planner}: only {steps} steps");
        assert_eq!(entities[&format!("/{}", entity::ENERGY)].rows, steps);
        assert_eq!(entities[&format!("/{}", entity::ENDS)].rows, steps);
        for prefix in [entity::SAMPLES, entity::EDGES] {
            let batches: Vec<&Logged> = entities
                .iter()
                .filter(|(k, _)| k.starts_with(&format!("/{prefix}/")))
                .map(|(_, v)| v)
                .collect();
            assert!(!batches.is_empty(), "{planner}: no {prefix} batches");
            assert!(
                batches
                    .iter()
                    .all(|b| b.timelines.contains(entity::ITERATION) && !b.is_static)
            );
        }
    }
}

#[test]
fn observing_a_search_does_not_change_its_path() {
    for planner in ["rrt-connect", "rrt", "prm", "rrt-star", "two-stage"] {
        let scene = shipped_named("cluttered");
        let request = PlanRequest {
            algorithm: planner.parse().unwrap(),
            first_solution: true,
            ..scene.request()
        };
        let stream = rerun::RecordingStream::disabled();
        let model = &scene.model;
        let log = PlanLog::new(&stream, model);
        let mut search = log.search();
        let observed = scene.plan(&request, Some(&mut search)).unwrap();
        let unobserved = scene.plan(&request, None).unwrap();
        assert!(observed.solved(), "{planner}");
        assert_eq!(observed.path, unobserved.path, "{planner}");
        assert_eq!(observed.plan.path, unobserved.plan.path, "{planner}");
    }
}

fn scene_path(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenes")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

fn starts_like_a_recording(path: &Path) -> bool {
    std::fs::read(path).is_ok_and(|b| b.starts_with(b"RRF2"))
}

#[test]
fn plan_rrd_writes_a_recording_and_says_how_to_open_it() {
    let dir = scratch("plan_rrd");
    let (code, err) = beamplan_in(
        &dir,
        &[
            "plan",
            &scene_path("wall-gap.toml"),
            "--rrd",
            "wall-gap.rrd",
        ],
    );
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("rerun wall-gap.rrd"), "{err}");
    assert!(starts_like_a_recording(&dir.join("wall-gap.rrd")));
    // Nothing else is left behind (no temporary file).
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}

#[test]
fn beamplan_without_arguments_records_the_default_scene_but_never_over_another_file() {
    let dir = scratch("no_arguments");
    let (code, err) = beamplan_in(&dir, &[]);
    assert_eq!(code, 0, "{err}");
    let rrd = dir.join("beamplan-wall-gap.rrd");
    assert!(starts_like_a_recording(&rrd), "{err}");
    assert!(err.contains("rerun beamplan-wall-gap.rrd"), "{err}");
    // A second run replaces its own recording.
    assert_eq!(beamplan_in(&dir, &[]).0, 0);
    // A file of that name that is not a recording is left alone.
    std::fs::write(&rrd, "my notes").unwrap();
    let (code, err) = beamplan_in(&dir, &[]);
    assert_eq!(code, 2);
    assert!(err.contains("not a Rerun recording"), "{err}");
    assert_eq!(std::fs::read_to_string(&rrd).unwrap(), "my notes");
}

#[test]
fn recordings_and_path_files_survive_failed_and_interrupted_runs() {
    let dir = scratch("atomic");
    let rrd = dir.join("run.rrd");
    let json = dir.join("run.json");
    std::fs::write(&rrd, "earlier recording").unwrap();
    std::fs::write(&json, "earlier path").unwrap();
    let unchanged = || {
        assert_eq!(std::fs::read_to_string(&rrd).unwrap(), "earlier recording");
        assert_eq!(std::fs::read_to_string(&json).unwrap(), "earlier path");
    };
    // Bad input: nothing is written.
    let (code, _) = beamplan_in(
        &dir,
        &[
            "plan",
            &scene_path("wall-gap.toml"),
            "--rrd",
            "run.rrd",
            "--json",
            "run.json",
            "--time-limit",
            "-1",
        ],
    );
    assert_eq!(code, 2);
    unchanged();
    // A viewer address that is not one: a typed error, nothing written.
    let (code, err) = beamplan_in(
        &dir,
        &[
            "plan",
            &scene_path("wall-gap.toml"),
            "--connect",
            "localhost:9876",
        ],
    );
    assert_eq!(code, 2);
    assert!(err.contains("not a viewer address"), "{err}");
    // Interrupted mid-run: the goal is enclosed, so the run would take its whole limit.
    let enclosed = dir.join("enclosed.toml");
    std::fs::write(&enclosed, common::scenes::enclosed_goal_text()).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_beamplan"))
        .current_dir(&dir)
        .args([
            "plan",
            "enclosed.toml",
            "--time-limit",
            "30",
            "--rrd",
            "run.rrd",
            "--json",
            "run.json",
        ])
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(700));
    child.kill().unwrap();
    child.wait().unwrap();
    unchanged();
}

/// `plan --record-chain N`: the fitted robot's modules and joints at every step of the
/// solution, on the step timeline, one row per step like the curve.
#[test]
fn a_recorded_chain_is_drawn_at_every_step() {
    let (entities, _) = record_with_chain("wall-gap", "rrt-connect", Some(11));
    let steps = entities[&format!("/{}", entity::CURVE)].rows;
    assert!(steps > 10);
    for part in ["modules", "joints"] {
        let logged = &entities[&format!("/{}/{part}", entity::CHAIN)];
        assert_eq!(logged.rows, steps, "{part}");
        assert!(
            !logged.is_static && logged.timelines.contains(entity::STEP),
            "{part}"
        );
    }
    let (without, _) = record("wall-gap", "rrt-connect");
    assert!(!without.keys().any(|k| k.contains("chain")));
}

/// An object held at both ends: both grippers drawn at the start and goal (static) and at
/// every step of the solution, and the stability margin plotted at every step. Objects
/// held at one end log neither.
#[test]
fn a_held_object_logs_both_grippers_and_its_stability_at_every_step() {
    let (entities, _) = record("parallel-grippers", "rrt-connect");
    let steps = entities[&format!("/{}", entity::CURVE)].rows;
    assert!(steps > 10);
    for moving in [entity::GRIPPERS, entity::STABILITY] {
        let logged = &entities[&format!("/{moving}")];
        assert_eq!(logged.rows, steps, "{moving}");
        assert!(!logged.is_static && logged.timelines.contains(entity::STEP));
    }
    for end in [entity::START, entity::GOAL] {
        assert!(entities[&format!("/{end}/grippers")].is_static, "{end}");
    }
    let (free, _) = record("wall-gap", "rrt-connect");
    assert!(
        !free
            .keys()
            .any(|k| k.contains("grippers") || k.contains("stability"))
    );
}
