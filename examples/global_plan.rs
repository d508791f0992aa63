//! A global plan among obstacles (the paper's Section 5.2): the same scene planned by
//! RRT-Connect on the whole configuration and by the two-stage planner (the clamped end's
//! trajectory first, then the deformation along it for low curvature energy).
//!
//! Prints length, energy and time for each and writes one recording per planner,
//! `global_plan_<planner>.rrd` (scene, search, raw and final path, energy plot).
//!
//! Run: `cargo run --release --example global_plan [-- SCENE.toml [OUT_DIR]]`
//! (default `scenes/cluttered.toml`, the working directory).

use std::path::PathBuf;

use beamplan::output::recording::{PlanLog, Recording, how_to_open};
use beamplan::planning::Algorithm;
use beamplan::planning::PlanRequest;
use beamplan::scene::Scene;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args_os().skip(1);
    let scene_path = args
        .next()
        .map_or_else(|| PathBuf::from("scenes/cluttered.toml"), PathBuf::from);
    let out_dir = args
        .next()
        .map_or_else(|| PathBuf::from("."), PathBuf::from);
    let scene = Scene::load(&scene_path)?;
    println!(
        "{}: {}",
        scene.name,
        scene.description.as_deref().unwrap_or("")
    );
    println!(
        "{:>12} {:>7} {:>9} {:>10} {:>10} {:>9} {:>8}",
        "planner", "solved", "time ms", "length", "energy", "waypoints", "recheck"
    );
    for algorithm in [Algorithm::RrtConnect, Algorithm::TwoStage] {
        let file = out_dir.join(format!("global_plan_{}.rrd", algorithm.name()));
        let recording = Recording::create(&file)?;
        let model = &scene.model;
        let log = PlanLog::new(recording.stream(), model);
        log.scene(&scene);
        let mut search = log.search();
        let request = PlanRequest {
            algorithm,
            ..scene.request()
        };
        let planned = scene.plan(&request, Some(&mut search))?;
        search.finish();
        let recheck = if planned.solved() {
            log.solution(
                &scene.space,
                &planned.raw,
                &planned.path,
                scene.planner.resolution,
            );
            scene
                .recheck_path(&planned.path, scene.planner.resolution / 10.0)
                .map_or_else(|e| e.to_string(), |()| "ok".into())
        } else {
            "-".into()
        };
        println!(
            "{:>12} {:>7} {:>9.1} {:>10.4} {:>10.4} {:>9} {:>8}",
            algorithm.name(),
            planned.solved(),
            planned.plan.stats.time_s * 1e3,
            planned.length,
            planned.energy,
            planned.path.len(),
            recheck
        );
        recording.finish_alone()?;
        println!("{:>12} {}", "", how_to_open(&file));
    }
    Ok(())
}
