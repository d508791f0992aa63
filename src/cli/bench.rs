//! `beamplan bench`: OMPL-style benchmark of planners on scenes, many seeds each, with a
//! strict recheck of every path and a summary table.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

use super::CliError;
use crate::output::{Outputs, prepare};
use crate::planning::{Algorithm, MotionCheck, Outcome, PlanRequest, plan};
use crate::scene::{BadValue, Scene};

/// Most runs per scene and planner.
const MAX_RUNS: u64 = 100_000;
/// Most runs at once.
const MAX_JOBS: u64 = 256;

#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Scene files (TOML).
    #[arg(required = true)]
    scenes: Vec<PathBuf>,
    /// Comma-separated planners [default: every planner].
    #[arg(long, value_delimiter = ',')]
    planners: Option<Vec<Algorithm>>,
    /// Runs per scene and planner (1 to 100000), with seeds SEED, SEED + 1, ...
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u64).range(1..=MAX_RUNS))]
    runs: u64,
    /// The first run's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Seconds per run; overrides each scene's.
    #[arg(long, allow_hyphen_values = true)]
    time_limit: Option<f64>,
    /// Write one row per run here (CSV). (A regular file is replaced atomically, a
    /// character device written in place, a symbolic link followed; anything else, a
    /// scene or the other output's file is refused before any work.)
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Write the runs and the summary here (JSON; the same rules as --csv).
    #[arg(long)]
    json: Option<PathBuf>,
    /// Runs at once (1 to 256) [default: one per core]. Each run is deterministic either
    /// way; times are most faithful with 1.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=MAX_JOBS))]
    jobs: Option<u64>,
    /// How motions are checked; overrides each scene's [default: the scene's, lazy].
    #[arg(long)]
    motion_check: Option<MotionCheck>,
    /// Re-choose delta and phi along every final path for lower curvature energy.
    #[arg(long)]
    lower_energy: bool,
    /// The extension step of the tree planners, in configuration distance [default: the
    /// scene's].
    #[arg(long)]
    range: Option<f64>,
}

/// One run, as the CSV and JSON files report it.
#[derive(Debug, Clone, Serialize)]
struct Run {
    scene: String,
    planner: &'static str,
    seed: u64,
    solved: bool,
    motion_check: &'static str,
    /// The least clearance margin certified along the final path.
    certified_margin: Option<f64>,
    /// The time limit cut work short.
    cut_short: bool,
    /// Planner time to the (first) solution, or to the time limit.
    time_s: f64,
    /// Of the post-processed path (as `beamplan plan` returns it); null when unsolved.
    path_length: Option<f64>,
    energy: Option<f64>,
    waypoints: usize,
    iterations: u64,
    states_checked: u64,
    motions_checked: u64,
    graph_size: usize,
    /// Whether the path passed the strict recheck at a tenth of the scene's resolution;
    /// null when unsolved.
    recheck: Option<bool>,
    recheck_error: Option<String>,
}

/// Lower quartile, median and upper quartile.
#[derive(Debug, Clone, Copy, Serialize)]
struct Quartiles {
    q1: f64,
    median: f64,
    q3: f64,
}

impl Quartiles {
    /// `None` for no values; linear interpolation between order statistics.
    fn of(mut values: Vec<f64>) -> Option<Quartiles> {
        if values.is_empty() {
            return None;
        }
        values.sort_by(f64::total_cmp);
        let at = |p: f64| {
            let x = p * (values.len() - 1) as f64;
            let (i, f) = (x.floor() as usize, x.fract());
            let next = values[(i + 1).min(values.len() - 1)];
            values[i] + f * (next - values[i])
        };
        Some(Quartiles {
            q1: at(0.25),
            median: at(0.5),
            q3: at(0.75),
        })
    }
}

/// One scene and planner over all its runs: time over all runs, length and energy over
/// solved runs.
#[derive(Debug, Serialize)]
struct Summary {
    scene: String,
    planner: &'static str,
    runs: usize,
    solved: usize,
    success_rate: f64,
    time_s: Option<Quartiles>,
    path_length: Option<Quartiles>,
    energy: Option<Quartiles>,
    recheck_failures: usize,
}

#[derive(Serialize)]
struct Report<'a> {
    runs_per_pair: u64,
    first_seed: u64,
    jobs: usize,
    cores: usize,
    time_limit_s: Option<f64>,
    runs: &'a [Run],
    summary: &'a [Summary],
}

/// What one run of a bench does besides the scene, planner and seed.
#[derive(Debug, Clone, Copy)]
struct Options {
    time_limit: Option<f64>,
    motion_check: Option<MotionCheck>,
    lower_energy: bool,
    range: Option<f64>,
}

fn run_one(
    scene: &Scene,
    algorithm: Algorithm,
    seed: u64,
    options: Options,
) -> Result<Run, CliError> {
    let defaults = scene.request();
    let request = PlanRequest {
        algorithm,
        seed,
        time_limit: options.time_limit.unwrap_or(defaults.time_limit),
        first_solution: true,
        motion_check: options.motion_check.unwrap_or(defaults.motion_check),
        lower_energy: options.lower_energy,
        range: options.range,
        ..defaults
    };
    super::refuse_uncertifiable(scene, request.motion_check)?;
    let planned = plan(&scene.planning_problem(), &request, None)?;
    if let Outcome::InvalidStart(why) | Outcome::InvalidGoal(why) = &planned.plan.outcome {
        return Err(CliError::InvalidEnds(scene.path.clone(), why.clone()));
    }
    let solved = planned.solved();
    let fault = solved.then(|| {
        scene
            .recheck_path(&planned.path, scene.planner.resolution / 10.0)
            .err()
    });
    let stats = planned.plan.stats;
    Ok(Run {
        scene: scene.name.clone(),
        planner: algorithm.name(),
        seed,
        solved,
        motion_check: request.motion_check.name(),
        certified_margin: planned.certified_margin.filter(|m| m.is_finite()),
        cut_short: planned.cut_short,
        time_s: stats.time_s,
        path_length: solved.then_some(planned.length),
        energy: solved.then_some(planned.energy),
        waypoints: planned.path.len(),
        iterations: stats.iterations,
        states_checked: stats.states_checked,
        motions_checked: stats.motions_checked,
        graph_size: stats.graph_size,
        recheck: fault.as_ref().map(Option::is_none),
        recheck_error: fault.flatten().map(|f| f.to_string()),
    })
}

fn summarise(runs: &[Run]) -> Vec<Summary> {
    let mut summaries: Vec<Summary> = Vec::new();
    for chunk in runs.chunk_by(|a, b| a.scene == b.scene && a.planner == b.planner) {
        let solved: Vec<&Run> = chunk.iter().filter(|r| r.solved).collect();
        let over = |f: fn(&Run) -> Option<f64>| {
            Quartiles::of(solved.iter().filter_map(|r| f(r)).collect())
        };
        summaries.push(Summary {
            scene: chunk[0].scene.clone(),
            planner: chunk[0].planner,
            runs: chunk.len(),
            solved: solved.len(),
            success_rate: solved.len() as f64 / chunk.len() as f64,
            // Over all runs, as OMPL does: an unsolved run took its whole limit.
            time_s: Quartiles::of(chunk.iter().map(|r| r.time_s).collect()),
            path_length: over(|r| r.path_length),
            energy: over(|r| r.energy),
            recheck_failures: chunk.iter().filter(|r| r.recheck == Some(false)).count(),
        });
    }
    summaries
}

/// `value` with three significant digits (at most three decimals).
fn significant(value: f64) -> String {
    let digits = match value.abs() {
        v if v >= 100.0 => 0,
        v if v >= 10.0 => 1,
        v if v >= 1.0 => 2,
        _ => 3,
    };
    format!("{value:.digits$}")
}

/// The summary as a Markdown table (medians with quartiles in brackets).
fn table(summaries: &[Summary]) -> String {
    let cell = |q: &Option<Quartiles>, scale: f64| match q {
        None => "-".to_string(),
        Some(q) => format!(
            "{} [{}, {}]",
            significant(q.median * scale),
            significant(q.q1 * scale),
            significant(q.q3 * scale)
        ),
    };
    let mut out = String::from(
        "| scene | planner | solved | time ms | path length | energy | recheck failures |\n|---|---|---|---|---|---|---|\n",
    );
    for s in summaries {
        out.push_str(&format!(
            "| {} | {} | {}/{} | {} | {} | {} | {} |\n",
            s.scene,
            s.planner,
            s.solved,
            s.runs,
            cell(&s.time_s, 1e3),
            cell(&s.path_length, 1.0),
            cell(&s.energy, 1.0),
            s.recheck_failures
        ));
    }
    out
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

fn csv(runs: &[Run]) -> String {
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    let mut out = String::from(
        "scene,planner,seed,solved,time_s,path_length,energy,waypoints,iterations,states_checked,motions_checked,graph_size,recheck,recheck_error,motion_check,certified_margin,cut_short\n",
    );
    for r in runs {
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            csv_field(&r.scene),
            r.planner,
            r.seed,
            r.solved,
            r.time_s,
            opt(r.path_length),
            opt(r.energy),
            r.waypoints,
            r.iterations,
            r.states_checked,
            r.motions_checked,
            r.graph_size,
            r.recheck.map_or(String::new(), |ok| ok.to_string()),
            csv_field(r.recheck_error.as_deref().unwrap_or("")),
            r.motion_check,
            opt(r.certified_margin),
            r.cut_short
        ));
    }
    out
}

/// Exit 0 when every solved path passed the recheck, 1 when one did not, 2 on bad input.
pub fn run(args: &BenchArgs) -> Result<ExitCode, CliError> {
    let time_limit = args
        .time_limit
        .map(BadValue::positive)
        .transpose()
        .map_err(|p| CliError::Flag("--time-limit", p))?;
    // A long benchmark should not end in an unwritable output: checked before any work.
    let flagged: Vec<(&'static str, &std::path::Path)> = [
        ("--csv", args.csv.as_deref()),
        ("--json", args.json.as_deref()),
    ]
    .into_iter()
    .filter_map(|(flag, path)| path.map(|p| (flag, p)))
    .collect();
    let inputs: Vec<(&'static str, &std::path::Path)> = args
        .scenes
        .iter()
        .map(|p| ("the scene", p.as_path()))
        .collect();
    let mut files = prepare(&flagged, &inputs)?.into_iter();
    let csv_file = args.csv.as_ref().and_then(|_| files.next());
    let json_file = args.json.as_ref().and_then(|_| files.next());
    let scenes = args
        .scenes
        .iter()
        .map(|p| Scene::load(p))
        .collect::<Result<Vec<_>, _>>()?;
    let last_seed = args.seed.checked_add(args.runs - 1).ok_or(CliError::Flag(
        "--seed",
        BadValue::SeedOverflow {
            seed: args.seed,
            runs: args.runs,
        },
    ))?;
    let options = Options {
        time_limit,
        motion_check: args.motion_check,
        lower_energy: args.lower_energy,
        range: args.range,
    };
    if let Some(r) = args.range {
        for scene in &scenes {
            super::plan::range_for(scene, r)?;
        }
    }
    let planners = args
        .planners
        .clone()
        .unwrap_or_else(|| Algorithm::ALL.to_vec());
    let tasks: Vec<(&Scene, Algorithm, u64)> = scenes
        .iter()
        .flat_map(|scene| {
            planners
                .iter()
                .flat_map(move |&a| (args.seed..=last_seed).map(move |seed| (scene, a, seed)))
        })
        .collect();
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let jobs = args.jobs.map_or(cores, |j| j as usize);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| {
            CliError::Flags("--jobs".into(), format!("cannot start {jobs} threads: {e}"))
        })?;
    // Drawn on stderr, and only when it is a terminal.
    let progress = ProgressBar::new(tasks.len() as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} (about {eta} left)")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let runs: Vec<Run> = pool.install(|| {
        tasks
            .par_iter()
            .map(|&(scene, algorithm, seed)| {
                let run = run_one(scene, algorithm, seed, options);
                progress.inc(1);
                run
            })
            .collect::<Result<_, _>>()
    })?;
    progress.finish_and_clear();
    let summary = summarise(&runs);
    // Both files are committed together.
    let mut staged = Outputs::default();
    if let Some(file) = &csv_file {
        staged.stage(file, csv(&runs).as_bytes())?;
    }
    if let Some(file) = &json_file {
        let report = Report {
            runs_per_pair: args.runs,
            first_seed: args.seed,
            jobs,
            cores,
            time_limit_s: time_limit,
            runs: &runs,
            summary: &summary,
        };
        let mut text = serde_json::to_vec_pretty(&report)
            .map_err(|e| CliError::Write(file.path().to_path_buf(), e.into()))?;
        text.push(b'\n');
        staged.stage(file, &text)?;
    }
    staged.commit()?;
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{} runs ({} per scene and planner, seeds {}..{}), {jobs} at a time on {cores} cores; median [quartiles] of time over all runs, of length and energy over solved runs\n",
        runs.len(),
        args.runs,
        args.seed,
        last_seed
    )?;
    write!(out, "{}", table(&summary))?;
    out.flush()?;
    drop(out);
    let failures: usize = summary.iter().map(|s| s.recheck_failures).sum();
    if failures > 0 {
        for r in runs.iter().filter(|r| r.recheck == Some(false)) {
            super::note(format_args!(
                "recheck failed: {} {} seed {}: {}",
                r.scene,
                r.planner,
                r.seed,
                r.recheck_error.as_deref().unwrap_or("")
            ))?;
        }
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}
