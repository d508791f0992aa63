//! The paper's Fig. 11(b): the local planner between two configurations. Eq. (38)
//! interpolates every parameter of q = [x0, y0, theta0, delta, phi] linearly (theta0 along
//! the shorter arc) and the optimal beam gives the curve of each intermediate q.
//!
//! Uses the shipped scene `scenes/fig11-open.toml` (its start and goal). Prints the
//! intermediate configurations with their span, curvature energy and clearance, checks the
//! whole motion, and writes `fig11_local_planner.rrd` (or the first argument): the scene,
//! the intermediate curves (static, `world/local_planner/t_<t>`) and the motion animated on
//! the `step` timeline with its energy.
//!
//! Run: `cargo run --release --example fig11_local_planner [-- OUT.rrd]`

use std::path::{Path, PathBuf};

use beamplan::model::{ShapeModel, world_curve};
use beamplan::output::recording::{PlanLog, Recording, how_to_open};
use beamplan::scene::Scene;
use beamplan::space::StateSpace;
use beamplan::validity::Certify;

/// Intermediate configurations drawn between the two ends (the paper draws about this many).
const INTERMEDIATE: usize = 7;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("fig11_local_planner.rrd"), PathBuf::from);
    let scene = Scene::load(Path::new("scenes/fig11-open.toml"))?;
    let space = scene.space;
    let beam = &scene.model;
    let mut checker = scene.certified_checker();
    let recording = Recording::create(&path)?;
    let log = PlanLog::new(recording.stream(), beam);
    log.scene(&scene);

    let (start, goal) = (scene.start, scene.goal);
    println!(
        "Fig. 11(b): Eq. (38) from {:?} to {:?}",
        start.to_array(),
        goal.to_array()
    );
    println!(
        "{:>6} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>10}",
        "t", "x0", "y0", "theta0", "delta", "phi", "span", "CE", "clearance"
    );
    for i in 0..=INTERMEDIATE + 1 {
        let t = i as f64 / (INTERMEDIATE + 1) as f64;
        let q = space.interpolate(&start, &goal, t);
        let shape = beam.equilibrium(&q)?;
        let margin = checker.states.margin(&q, f64::INFINITY)?;
        println!(
            "{t:>6.3} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.5} {:>8.4} {:>10.4}",
            q.x, q.y, q.theta, q.delta, q.phi, shape.span, shape.energy, margin
        );
        let curve: Vec<[f32; 2]> = world_curve(beam, &q, 64)?
            .iter()
            .map(|p| [p.x as f32, p.y as f32])
            .collect();
        recording.stream().log_static(
            format!("world/local_planner/t_{t:.3}"),
            &rerun::LineStrips2D::new([curve]).with_colors([[90u8, 130, 200, 160]]),
        )?;
    }
    match checker.certify(&start, &goal) {
        Ok(c) => println!(
            "the motion is certified valid ({} states, least margin {:.4})",
            c.states, c.margin
        ),
        Err(why) => println!("the motion is not certified: {why}"),
    }
    log.solution(
        &space,
        &[start, goal],
        &[start, goal],
        scene.planner.resolution,
    );
    recording.finish_alone()?;
    println!("{}", how_to_open(&path));
    Ok(())
}
