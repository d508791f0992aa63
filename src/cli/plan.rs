use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Args;

use super::CliError;
use crate::output::path_file::PathFile;
use crate::output::recording::{DEFAULT_VIEWER_URL, Destinations, PlanLog, Recording, how_to_open};
use crate::output::{OutputFile, Outputs, Placement, prepare};
use crate::planning::{
    Algorithm, MotionCheck, ObjectiveKind, Outcome, PlanRequest, Planned, SearchObserver, plan,
};
use crate::scene::{BadValue, Scene};

#[derive(Debug, Args)]
pub struct PlanArgs {
    /// The scene file (TOML, see docs/SCENES.md; a regular file of at most 64 MiB).
    scene: PathBuf,
    /// The planner; overrides the scene's [planner] algorithm [default: rrt-connect].
    #[arg(long)]
    planner: Option<Algorithm>,
    /// Random seed; overrides the scene's.
    #[arg(long)]
    seed: Option<u64>,
    /// Seconds for the whole run (search, certification, post-processing); overrides the
    /// scene's. When it cuts work short, the output says so.
    #[arg(long, allow_hyphen_values = true)]
    time_limit: Option<f64>,
    /// How motions are checked; overrides the scene's [planner] motion_check [default: lazy].
    #[arg(long)]
    motion_check: Option<MotionCheck>,
    /// Write the path file (JSON) here. (A regular file is replaced atomically, a
    /// character device written in place, a symbolic link followed; anything else, the
    /// scene or another output's file is refused before any work.)
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write a Rerun recording of the scene, the search and the solution here (open it
    /// with `rerun FILE`; the same rules as --json).
    #[arg(long, value_name = "FILE")]
    rrd: Option<PathBuf>,
    /// Stream the recording to a new Rerun viewer (`rerun` must be on PATH).
    #[arg(long)]
    spawn: bool,
    /// Stream the recording to a running Rerun viewer (default address: the viewer's own).
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = DEFAULT_VIEWER_URL)]
    connect: Option<String>,
    /// What rrt-star minimises and the energy pass lowers: length (configuration path
    /// length), deformation (curvature energy along the path) or weighted:W (W * length +
    /// (1 - W) * deformation) [default: deformation for two-stage, else length].
    #[arg(long)]
    objective: Option<ObjectiveKind>,
    /// After shortcutting, re-choose delta and phi along the path for lower curvature
    /// energy (never adds a collision).
    #[arg(long)]
    lower_energy: bool,
    /// The extension step of the tree planners, in configuration distance [default: the
    /// scene's].
    #[arg(long)]
    range: Option<f64>,
    /// Record a hyper-redundant robot of N equal modules fitted onto the curve at every
    /// step of the solution (`world/solution/chain`; with a robot scene, N modules on the
    /// curve its robot is fitted onto).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=10_000))]
    record_chain: Option<u64>,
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
            motion_check: None,
            json: None,
            rrd: Some(rrd.to_path_buf()),
            spawn: false,
            connect: None,
            objective: None,
            lower_energy: false,
            range: None,
            record_chain: None,
        }
    }
}

/// The output files of a run, as [`prepare`] decided them.
#[derive(Debug, Default)]
pub struct PlanOutputs {
    /// `--json`.
    pub json: Option<OutputFile>,
    /// `--rrd` (or the quick start's recording).
    pub rrd: Option<OutputFile>,
}

impl PlanArgs {
    /// The run's output files, refused before any work when what stands at a path cannot
    /// be written, when one names one of `inputs` or both name one file.
    pub fn outputs(&self, inputs: &[(&'static str, &Path)]) -> Result<PlanOutputs, CliError> {
        let flagged: Vec<(&'static str, &Path)> = [
            ("--json", self.json.as_deref()),
            ("--rrd", self.rrd.as_deref()),
        ]
        .into_iter()
        .filter_map(|(flag, path)| path.map(|p| (flag, p)))
        .collect();
        let mut files = prepare(&flagged, inputs)?.into_iter();
        Ok(PlanOutputs {
            json: self.json.as_ref().and_then(|_| files.next()),
            rrd: self.rrd.as_ref().and_then(|_| files.next()),
        })
    }
}

pub fn run(args: &PlanArgs) -> Result<ExitCode, CliError> {
    let outputs = args.outputs(&[("the scene", &args.scene)])?;
    run_scene(&Scene::load(&args.scene)?, args, outputs)
}

/// Plans `scene` (already loaded) as `args` say, into `outputs` (from
/// [`PlanArgs::outputs`]). Its outputs (path file, recording) are committed together, and
/// only when the run produced them (exit 0 or 1): an invalid start or goal, or any
/// failure (exit 2), leaves earlier files untouched.
pub fn run_scene(
    scene: &Scene,
    args: &PlanArgs,
    outputs: PlanOutputs,
) -> Result<ExitCode, CliError> {
    let time_limit = match args.time_limit {
        None => scene.planner.time_limit,
        Some(t) => BadValue::positive(t).map_err(|p| CliError::Flag("--time-limit", p))?,
    };
    let request = PlanRequest {
        algorithm: args.planner.unwrap_or(scene.planner.algorithm),
        seed: args.seed.unwrap_or(scene.planner.seed),
        time_limit,
        objective: args.objective,
        lower_energy: args.lower_energy,
        first_solution: false,
        motion_check: args.motion_check.unwrap_or(scene.planner.motion_check),
        range: args.range.map(|r| range_for(scene, r)).transpose()?,
    };
    super::refuse_uncertifiable(scene, request.motion_check)?;
    if args.record_chain.is_some() && args.rrd.is_none() && !args.spawn && args.connect.is_none() {
        return Err(CliError::Flags(
            "--record-chain".into(),
            "draws into a recording: give --rrd FILE, --spawn or --connect too".into(),
        ));
    }
    let model = &scene.model;
    let recording = Recording::open(&Destinations {
        file: outputs.rrd.clone(),
        spawn: args.spawn,
        connect: args.connect.clone(),
    })?;
    let chain = args
        .record_chain
        .map(|n| model.robot_on_curve(n as usize))
        .transpose()?;
    let log = PlanLog::new(recording.stream(), model).with_chain(chain.as_ref());
    let recorded = recording.stream().is_enabled();
    let mut search = log.search();
    if recorded {
        log.scene(scene);
    }
    let observer: Option<&mut dyn SearchObserver> = if recorded { Some(&mut search) } else { None };
    let planned = plan(&scene.planning_problem(), &request, observer)?;
    search.finish();
    if let Outcome::InvalidStart(why) | Outcome::InvalidGoal(why) = &planned.plan.outcome {
        let (end, q) = match planned.plan.outcome {
            Outcome::InvalidStart(_) => ("start", scene.start),
            _ => ("goal", scene.goal),
        };
        // Nothing is committed: the recording's temporary file goes with it.
        return Err(CliError::InvalidEnd {
            path: scene.path.clone(),
            end,
            q: scene.numbers(&q),
            why: why.clone(),
        });
    }
    if planned.solved() && recorded {
        log.solution(
            &scene.space,
            &planned.raw,
            &planned.path,
            scene.planner.resolution,
        );
    }
    let report = PathFile::of(scene, &request, &planned);
    // A run that found no path (exit 1) has still produced its answer: its path file says
    // `solved: false` and why, as the contract's readers expect.
    let mut staged = Outputs::default();
    if let Some(file) = &outputs.json {
        let mut text = serde_json::to_vec_pretty(&report)
            .map_err(|e| CliError::Write(file.path().to_path_buf(), e.into()))?;
        text.push(b'\n');
        staged.stage(file, &text)?;
    }
    // The recording is finished before the outcome is reported, so a failure to write it
    // is reported (exit 2) instead of a success with a missing file.
    let recorded_file = recording.finish()?;
    if let Some((temporary, file)) = &recorded_file {
        staged.adopt(temporary.clone(), file);
    }
    staged.commit()?;
    // Reported once the outputs are in place: a failure to write one is an error (exit 2),
    // not a success line followed by an error.
    let code = report_outcome(scene, &planned, &report)?;
    // A device's recording (written in place) is not a file to open later.
    if let Some((_, file)) = recorded_file
        && file.placement() == Placement::Replace
    {
        super::note(format_args!("{}", how_to_open(file.path())))?;
    }
    Ok(code)
}

/// `range` when it is a usable extension step for `scene`: finite and at least its
/// resolution (a shorter step could never move a checked shape by a resolution).
pub(super) fn range_for(scene: &Scene, range: f64) -> Result<f64, CliError> {
    let range = BadValue::positive(range).map_err(|p| CliError::Flag("--range", p))?;
    let min = scene.planner.resolution;
    if range < min {
        return Err(CliError::Flag(
            "--range",
            BadValue::TooSmall { value: range, min },
        ));
    }
    Ok(range)
}

/// Prints how the run ended; returns the exit status.
fn report_outcome(
    scene: &Scene,
    planned: &Planned,
    report: &PathFile,
) -> Result<ExitCode, CliError> {
    let cut = if report.cut_short {
        " (the time limit cut the work short: the path is valid, but a run with more time may differ)"
    } else {
        ""
    };
    if planned.solved() {
        let certified = match report.certified_margin {
            Some(m) => format!("certified (least margin {m:.3e})"),
            None => "checked at the resolution only (discrete)".into(),
        };
        super::say(format_args!(
            "{}: solved by {} (seed {}) in {:.3} s: {} waypoints ({} as the search found them), length {:.4}, energy {:.4}, {certified}; {} iterations, {} states and {} motions checked, graph of {}{cut}",
            scene.name,
            report.algorithm,
            report.seed,
            report.time_s,
            report.waypoints.len(),
            report.raw_waypoints.len(),
            report.path_length.unwrap_or(0.0),
            report.energy.unwrap_or(0.0),
            report.iterations,
            report.states_checked,
            report.motions_checked,
            report.graph_size
        ))?;
        Ok(ExitCode::SUCCESS)
    } else {
        super::say(format_args!(
            "{}: {} found no certified path: {} ({} iterations, graph of {})",
            scene.name,
            report.algorithm,
            report.reason.as_deref().unwrap_or("unsolved"),
            report.iterations,
            report.graph_size
        ))?;
        Ok(ExitCode::from(1))
    }
}
