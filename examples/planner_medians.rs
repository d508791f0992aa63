//! The planning table of the README: for each planner and shipped scene, the median time
//! to the first solution over seeds 0..N and how many seeds solved within the scene's
//! time limit (unsolved runs count as infinite time).
//!
//! Run: `cargo run --release --example planner_medians [-- RUNS [PLANNER...]]`
//! (default 20 runs, every planner; this takes several minutes).

use beamplan::planning::{Algorithm, Deformation, Outcome, Query, Termination, default_step};
use beamplan::scene::Scene;
use beamplan::space::ConfigSpace;
use beamplan::validity::ValidityChecker;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let runs: u64 = args.next().map_or(Ok(20), |a| a.parse())?;
    let planners: Vec<Algorithm> = args.map(|a| a.parse()).collect::<Result<_, _>>()?;
    let planners = if planners.is_empty() {
        Algorithm::ALL.to_vec()
    } else {
        planners
    };
    let mut paths: Vec<_> = std::fs::read_dir("scenes")?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    paths.retain(|p| p.extension().is_some_and(|e| e == "toml"));
    paths.sort();
    println!(
        "{:12} {:20} {:>8} {:>12}",
        "planner", "scene", "solved", "median"
    );
    for algorithm in planners {
        for path in &paths {
            let scene = Scene::load(path)?;
            let space = ConfigSpace::new(&scene);
            let step = default_step(scene.object.length, scene.planner.resolution);
            let deformation = Deformation::for_scene(&scene)?;
            let mut times = Vec::new();
            for seed in 0..runs {
                let mut checker = ValidityChecker::new(&scene)?;
                let mut query =
                    Query::new(&space, &mut checker, scene.start, scene.goal, step, seed)
                        .with_deformation(deformation);
                let termination = Termination::none()
                    .time_limit(scene.planner.time_limit)
                    .first_solution();
                let plan = algorithm.solve(&mut query, &termination);
                times.push(if plan.outcome == Outcome::Solved {
                    plan.stats.time_s
                } else {
                    f64::INFINITY
                });
            }
            let solved = times.iter().filter(|t| t.is_finite()).count();
            times.sort_by(f64::total_cmp);
            println!(
                "{:12} {:20} {:>8} {:>10.4} s",
                algorithm.name(),
                scene.name,
                format!("{solved}/{runs}"),
                times[times.len() / 2]
            );
        }
    }
    Ok(())
}
