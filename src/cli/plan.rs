use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::{CliError, EXIT_BAD_INPUT};
use crate::beam::BeamModel;
use crate::planning::{
    Algorithm, Deformation, Objective, Outcome, Query, SHORTCUT_ATTEMPTS, Termination,
    default_step, path_energy, path_length, shortcut,
};
use crate::scene::{Problem, Scene};
use crate::validity::ValidityChecker;

#[derive(Debug, Args)]
pub struct PlanArgs {
    /// The scene file (TOML, see shared/spec/SCENES.md).
    scene: PathBuf,
    /// prm, rrt, rrt-connect (default), rrt-star or two-stage; overrides the scene's [planner].
    #[arg(long)]
    planner: Option<Algorithm>,
    /// Random seed; overrides the scene's.
    #[arg(long)]
    seed: Option<u64>,
    /// Seconds; overrides the scene's.
    #[arg(long, allow_negative_numbers = true)]
    time_limit: Option<f64>,
    /// Write the path file (JSON) here.
    #[arg(long)]
    json: Option<PathBuf>,
    /// What rrt-star minimises: length (configuration path length), deformation (curvature
    /// energy along the path) or weighted:W (W * length + (1 - W) * deformation).
    #[arg(long, default_value = "length")]
    objective: Objective,
    /// After shortcutting, re-choose delta and phi along the path for lower curvature
    /// energy (what the two-stage planner does; never adds a collision).
    #[arg(long)]
    lower_energy: bool,
}

#[derive(Serialize)]
struct ObjectReport {
    length: f64,
    radius: f64,
    model: BeamModel,
    extensible: bool,
}

/// The contract's path file, with statistics after its fields.
#[derive(Serialize)]
struct PathFile {
    scene: String,
    algorithm: &'static str,
    seed: u64,
    solved: bool,
    time_s: f64,
    object: ObjectReport,
    waypoints: Vec<[f64; 5]>,
    iterations: u64,
    states_checked: u64,
    motions_checked: u64,
    graph_size: usize,
    path_length: f64,
    energy: f64,
    raw_waypoints: Vec<[f64; 5]>,
}

pub fn run(args: &PlanArgs) -> Result<ExitCode, CliError> {
    let scene = Scene::load(&args.scene)?;
    let algorithm = args.planner.unwrap_or(scene.planner.algorithm);
    let seed = args.seed.unwrap_or(scene.planner.seed);
    let time_limit = match args.time_limit {
        None => scene.planner.time_limit,
        Some(t) => Problem::positive(t).map_err(|p| CliError::Flag("--time-limit", p))?,
    };

    let mut checker = ValidityChecker::new(&scene)?;
    let space = crate::space::ConfigSpace::new(&scene);
    let step = default_step(scene.object.length, scene.planner.resolution);
    let deformation = Deformation::for_scene(&scene)?;
    let mut query = Query::new(&space, &mut checker, scene.start, scene.goal, step, seed)
        .with_deformation(deformation)
        .with_objective(args.objective);
    let plan = algorithm.solve(&mut query, &Termination::none().time_limit(time_limit));
    let mut path = plan.path.clone();
    // Two-stage shortcuts and lowers the energy itself. Shortcutting only shortens, so it
    // would undo an energy objective's work.
    if algorithm != Algorithm::TwoStage {
        let energy_objective =
            algorithm == Algorithm::RrtStar && args.objective != Objective::PathLength;
        if !energy_objective {
            let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed_5407);
            shortcut(&mut checker, &mut path, &mut rng, SHORTCUT_ATTEMPTS);
        }
        if args.lower_energy {
            path = deformation.lower_energy(&space, &mut checker, &path);
        }
    }

    let solved = plan.outcome == Outcome::Solved;
    let report = PathFile {
        scene: scene.name.clone(),
        algorithm: algorithm.name(),
        seed,
        solved,
        time_s: plan.stats.time_s,
        object: ObjectReport {
            length: scene.object.length,
            radius: scene.object.radius,
            model: scene.object.model,
            extensible: scene.object.extensible,
        },
        waypoints: path.iter().map(|q| q.to_array()).collect(),
        iterations: plan.stats.iterations,
        states_checked: plan.stats.states_checked,
        motions_checked: plan.stats.motions_checked,
        graph_size: plan.stats.graph_size,
        path_length: path_length(&space, &path),
        energy: path_energy(&space, &deformation.beam, &path, scene.planner.resolution),
        raw_waypoints: plan.path.iter().map(|q| q.to_array()).collect(),
    };
    if let Some(file) = &args.json {
        let mut text = serde_json::to_vec_pretty(&report).map_err(std::io::Error::from)?;
        text.push(b'\n');
        crate::output::write_atomically(file, &text)
            .map_err(|e| CliError::Write(file.clone(), e))?;
    }
    match &plan.outcome {
        Outcome::Solved => {
            println!(
                "{}: solved by {} (seed {seed}) in {:.3} s: {} waypoints ({} before shortcutting), length {:.4}, energy {:.4}; {} iterations, {} states and {} motions checked, graph of {}",
                scene.name,
                algorithm.name(),
                report.time_s,
                report.waypoints.len(),
                report.raw_waypoints.len(),
                report.path_length,
                report.energy,
                report.iterations,
                report.states_checked,
                report.motions_checked,
                report.graph_size
            );
            Ok(ExitCode::SUCCESS)
        }
        Outcome::TimedOut => {
            println!(
                "{}: no path found by {} within {time_limit} s ({} iterations, graph of {})",
                scene.name,
                algorithm.name(),
                report.iterations,
                report.graph_size
            );
            Ok(ExitCode::from(1))
        }
        Outcome::InvalidStart(why) | Outcome::InvalidGoal(why) => {
            let (end, q) = match &plan.outcome {
                Outcome::InvalidStart(_) => ("start", scene.start),
                _ => ("goal", scene.goal),
            };
            eprintln!(
                "error: {}: the {end} {:?} is invalid: {why}",
                args.scene.display(),
                q.to_array()
            );
            Ok(ExitCode::from(EXIT_BAD_INPUT))
        }
    }
}
