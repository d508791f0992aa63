use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Args;
use serde::Serialize;

use super::{CliError, EXIT_BAD_INPUT, write_output};
use crate::beam::BeamModel;
use crate::planning::{
    Algorithm, Objective, Outcome, PlanRequest, Planned, SearchObserver, plan_scene,
};
use crate::recording::{DEFAULT_VIEWER_URL, Destinations, PlanLog, Recording, how_to_open};
use crate::scene::{Problem, Scene};
use crate::space::ConfigSpace;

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
    /// Write a Rerun recording of the scene, the search and the solution here (open it
    /// with `rerun FILE`).
    #[arg(long, value_name = "FILE")]
    rrd: Option<PathBuf>,
    /// Stream the recording to a new Rerun viewer (`rerun` must be on PATH).
    #[arg(long)]
    spawn: bool,
    /// Stream the recording to a running Rerun viewer (default address: the viewer's own).
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = DEFAULT_VIEWER_URL)]
    connect: Option<String>,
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

impl PlanArgs {
    /// What `beamplan` with no arguments does: plan `scene` with its own settings and
    /// record the run to `rrd`.
    pub fn quick_start(scene: &Path, rrd: &Path) -> PlanArgs {
        PlanArgs {
            scene: scene.to_path_buf(),
            planner: None,
            seed: None,
            time_limit: None,
            json: None,
            rrd: Some(rrd.to_path_buf()),
            spawn: false,
            connect: None,
            objective: Objective::PathLength,
            lower_energy: false,
        }
    }
}

pub fn run(args: &PlanArgs) -> Result<ExitCode, CliError> {
    run_scene(&Scene::load(&args.scene)?, args)
}

/// Plans `scene` (already loaded) as `args` say.
pub fn run_scene(scene: &Scene, args: &PlanArgs) -> Result<ExitCode, CliError> {
    let algorithm = args.planner.unwrap_or(scene.planner.algorithm);
    let seed = args.seed.unwrap_or(scene.planner.seed);
    let time_limit = match args.time_limit {
        None => scene.planner.time_limit,
        Some(t) => Problem::positive(t).map_err(|p| CliError::Flag("--time-limit", p))?,
    };

    let recording = Recording::open(&Destinations {
        file: args.rrd.clone(),
        spawn: args.spawn,
        connect: args.connect.clone(),
    })?;
    let log = PlanLog::new(recording.stream(), scene)?;
    let recorded = recording.stream().is_enabled();
    let mut search = log.search();
    if recorded {
        log.scene(scene);
    }
    let request = PlanRequest {
        algorithm,
        seed,
        time_limit,
        objective: args.objective,
        lower_energy: args.lower_energy,
        first_solution: false,
    };
    let observer: Option<&mut dyn SearchObserver> = if recorded { Some(&mut search) } else { None };
    let Planned {
        plan,
        raw,
        path,
        length,
        energy,
    } = plan_scene(scene, &request, observer)?;
    search.finish();
    let solved = plan.outcome == Outcome::Solved;
    if solved && recorded {
        let space = ConfigSpace::new(scene);
        log.solution(&space, &raw, &path, scene.planner.resolution);
    }
    // The recording is finished before the outcome is reported, so a failure to write it
    // is reported (exit 2) instead of a success with a missing file.
    let recorded_file = recording.finish()?;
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
        path_length: length,
        energy,
        raw_waypoints: raw.iter().map(|q| q.to_array()).collect(),
    };
    if let Some(file) = &args.json {
        let mut text = serde_json::to_vec_pretty(&report).map_err(std::io::Error::from)?;
        text.push(b'\n');
        write_output(file, &text)?;
    }
    let code = report_outcome(scene, &plan.outcome, algorithm, &report, time_limit);
    if let Some(file) = recorded_file {
        eprintln!("{}", how_to_open(&file));
    }
    Ok(code)
}

/// Prints how the run ended; returns the exit status.
fn report_outcome(
    scene: &Scene,
    outcome: &Outcome,
    algorithm: Algorithm,
    report: &PathFile,
    time_limit: f64,
) -> ExitCode {
    match outcome {
        Outcome::Solved => {
            println!(
                "{}: solved by {} (seed {}) in {:.3} s: {} waypoints ({} as the search found them), length {:.4}, energy {:.4}; {} iterations, {} states and {} motions checked, graph of {}",
                scene.name,
                algorithm.name(),
                report.seed,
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
            ExitCode::SUCCESS
        }
        Outcome::TimedOut => {
            println!(
                "{}: no path found by {} within {time_limit} s ({} iterations, graph of {})",
                scene.name,
                algorithm.name(),
                report.iterations,
                report.graph_size
            );
            ExitCode::from(1)
        }
        Outcome::InvalidStart(why) | Outcome::InvalidGoal(why) => {
            let (end, q) = match outcome {
                Outcome::InvalidStart(_) => ("start", scene.start),
                _ => ("goal", scene.goal),
            };
            eprintln!(
                "error: {}: the {end} {:?} is invalid: {why}",
                scene.path.display(),
                q.to_array()
            );
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}
