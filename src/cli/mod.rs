//! The `beamplan` command line (see `docs/SCENES.md` for the contract).

mod bench;
mod check;
mod ik;
mod plan;
mod render;
mod shape;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Exit status for bad input (the contract's 2).
pub const EXIT_BAD_INPUT: u8 = 2;

/// Everything a command can fail with; each message says what to fix.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A shape that cannot be computed.
    #[error(transparent)]
    Shape(#[from] crate::model::ShapeError),
    /// A shape of the named flags that cannot be computed.
    #[error("{0}: {1}")]
    ShapeFlags(String, crate::model::ShapeError),
    /// Flags (named) whose values cannot be used, and why.
    #[error("{0}: {1}")]
    Flags(String, String),
    /// A scene file that cannot be used.
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    /// A motion check that certifies, for a model that bounds no motion.
    #[error(transparent)]
    Uncertifiable(#[from] crate::planning::Uncertifiable),
    /// Standard output cannot be written (a reader that went away, a broken pipe, is not
    /// a failure).
    #[error("cannot write to standard output: {0}")]
    Output(#[from] std::io::Error),
    /// Standard error cannot be written (the message cannot be shown either: exit 2).
    #[error("cannot write to standard error: {0}")]
    Stderr(std::io::Error),
    /// A flag's value that cannot be used.
    #[error("{0} {1}")]
    Flag(&'static str, crate::scene::BadValue),
    /// An output file that cannot be written (the earlier file is untouched).
    #[error("cannot write {}: {}; any earlier file there is untouched", .0.display(), .1)]
    Write(std::path::PathBuf, std::io::Error),
    /// An output refused before any work: what stands at its path, or it names an input
    /// or another output.
    #[error(transparent)]
    OutputPath(#[from] crate::output::OutputError),
    /// An output that could not be written into place.
    #[error(transparent)]
    Commit(#[from] crate::output::CommitError),
    /// A path file that cannot be read or used.
    #[error("cannot use the path file {}: {}", .0.display(), .1)]
    PathFile(std::path::PathBuf, String),
    /// A path file with a state that cannot be drawn (which motion, where along it).
    #[error("cannot use the path file {}: {}", .0.display(), .1)]
    PathFileRender(std::path::PathBuf, crate::output::svg::RenderError),
    /// A scene whose start or goal cannot be drawn.
    #[error("{}: {}", .0.display(), .1)]
    SceneRender(std::path::PathBuf, crate::output::svg::RenderError),
    /// A path file that is not read: missing, unreadable, not a regular file, or larger
    /// than [`crate::scene::MAX_INPUT_BYTES`].
    #[error("cannot use the path file {}: {}", .0.display(), .1)]
    PathFileUnread(std::path::PathBuf, crate::scene::InputError),
    /// A recording that cannot be made or kept.
    #[error(transparent)]
    Recording(#[from] crate::output::recording::RecordingError),
    /// A bench scene whose start or goal is invalid.
    #[error("{}: the scene's start or goal is invalid: {}", .0.display(), .1)]
    InvalidEnds(std::path::PathBuf, crate::validity::Invalidity),
    /// A scene whose start or goal is invalid.
    #[error("{}: the {end} {q:?} is invalid: {why}", .path.display())]
    InvalidEnd {
        /// The scene file.
        path: std::path::PathBuf,
        /// `start` or `goal`.
        end: &'static str,
        /// Its numbers.
        q: Vec<f64>,
        /// Why it is invalid.
        why: crate::validity::Invalidity,
    },
    #[error(
        "{} exists and is not a Rerun recording; beamplan will not overwrite it: move it away, or run `beamplan plan SCENE --rrd FILE` with another FILE", .0.display()
    )]
    /// The quick start's recording path holds a file that is not a recording.
    WouldOverwrite(std::path::PathBuf),
}

#[derive(Debug, Parser)]
#[command(
    name = "beamplan",
    version,
    about = "Plan quasi-static motions of planar elastic linear objects with the optimal beam"
)]
struct Cli {
    /// Without a command: plan the built-in default scene (scenes/wall-gap.toml) and
    /// record it to beamplan-wall-gap.rrd.
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Compute one beam shape in its local frame.
    Shape(shape::ShapeArgs),
    /// Plan a motion from the scene's start to its goal (exit 0 solved, 1 not in time, 2 bad input).
    Plan(plan::PlanArgs),
    /// Benchmark planners on scenes over many seeds, rechecking every path (exit 0, or 1
    /// when a path fails its recheck).
    Bench(bench::BenchArgs),
    /// Draw a scene, and a planned path, as an SVG picture (exit 0, 1 when the time limit
    /// passes first, 2 bad input).
    Render(render::RenderArgs),
    /// Load a scene, describe it, and check its start and goal (exit 0 valid, 2 not).
    Check(check::CheckArgs),
    /// Fit a chain of rigid modules onto the optimal curve: inverse kinematics of a planar
    /// hyper-redundant robot.
    Ik(ik::IkArgs),
}

/// The refusal of a motion check that certifies for a model that bounds no motion (a
/// robot, an object resting on pegs: the model says why), naming the scene and the mode.
fn refuse_uncertifiable(
    scene: &crate::scene::Scene,
    mode: crate::planning::MotionCheck,
) -> Result<(), CliError> {
    if mode == crate::planning::MotionCheck::Discrete {
        return Ok(());
    }
    crate::model::motion_bounds(&scene.model, &scene.start).map_err(|why| {
        CliError::Flags(
            format!(
                "{} with --motion-check {}",
                scene.path.display(),
                mode.name()
            ),
            format!("{why}: use --motion-check discrete"),
        )
    })
}

/// The default shipped scene, built in so that `beamplan` works from any directory.
pub const DEFAULT_SCENE: (&str, &str) = (
    "scenes/wall-gap.toml",
    include_str!("../../scenes/wall-gap.toml"),
);

/// Where `beamplan` with no arguments records its run (in the working directory).
pub const QUICK_START_RECORDING: &str = "beamplan-wall-gap.rrd";

/// `beamplan` with no arguments: plans the default scene and records the run, replacing
/// an earlier recording but never another kind of file.
fn quick_start() -> Result<ExitCode, CliError> {
    let (name, text) = DEFAULT_SCENE;
    let rrd = std::path::Path::new(QUICK_START_RECORDING);
    let args = plan::PlanArgs::quick_start(std::path::Path::new(name), rrd);
    let outputs = args.outputs(&[])?;
    if let Some(file) = &outputs.rrd
        && file.replaces_a_file()
        && !crate::output::recording::is_recording(file.target())
    {
        return Err(CliError::WouldOverwrite(rrd.to_path_buf()));
    }
    let scene = crate::scene::Scene::parse(std::path::Path::new(name), text)?;
    note(format_args!(
        "beamplan: planning the built-in scene {name} (see `beamplan --help` for the commands)"
    ))?;
    plan::run_scene(&scene, &args, outputs)
}

/// Writes `line` and a newline to standard output and flushes it: every failure is an
/// error ([`CliError::Output`]), never a panic.
fn say(line: std::fmt::Arguments<'_>) -> Result<(), CliError> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    writeln!(out, "{line}").and_then(|()| out.flush())?;
    Ok(())
}

/// Writes `line` and a newline to standard error (notes and warnings): a failure is an
/// error ([`CliError::Stderr`]), a reader that went away (a broken pipe) is not.
fn note(line: std::fmt::Arguments<'_>) -> Result<(), CliError> {
    use std::io::Write;
    let mut err = std::io::stderr().lock();
    match writeln!(err, "{line}").and_then(|()| err.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Stderr(e)),
        _ => Ok(()),
    }
}

/// The one output file of a command (`flag`, `path`), refused before any work as
/// [`crate::output::prepare`] says, `inputs` being the command's input files.
fn one_output(
    flag: &'static str,
    path: &std::path::Path,
    inputs: &[(&'static str, &std::path::Path)],
) -> Result<crate::output::OutputFile, CliError> {
    let mut files = crate::output::prepare(&[(flag, path)], inputs)?;
    Ok(files.remove(0))
}

/// What a command ended with: its exit status, and the error message it prints (if any).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ended {
    /// 0 success, 1 no path, 2 bad input.
    pub code: u8,
    /// The message to print (on stdout for help and version, else on stderr).
    pub message: Option<String>,
}

/// Runs the command line `args` (the first is the program's name) in this process.
pub fn run<I, T>(args: I) -> Ended
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { EXIT_BAD_INPUT } else { 0 };
            return Ended {
                code,
                message: Some(e.render().to_string()),
            };
        }
    };
    let result = match cli.command {
        None => quick_start(),
        Some(Command::Shape(args)) => shape::run(&args),
        Some(Command::Check(args)) => check::run(&args),
        Some(Command::Plan(args)) => plan::run(&args),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Render(args)) => render::run(&args),
        Some(Command::Ik(args)) => ik::run(&args),
    };
    match result {
        Ok(code) => Ended {
            code: if code == ExitCode::SUCCESS {
                0
            } else {
                code_of(code)
            },
            message: None,
        },
        // A reader that stopped early (`| head`) is not a failure.
        Err(CliError::Output(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => Ended {
            code: 0,
            message: None,
        },
        // Standard error is where the message would go: exit 2 without one.
        Err(CliError::Stderr(_)) => Ended {
            code: EXIT_BAD_INPUT,
            message: None,
        },
        Err(error) => Ended {
            code: EXIT_BAD_INPUT,
            message: Some(format!("error: {error}")),
        },
    }
}

/// The exit statuses commands return besides success.
fn code_of(code: ExitCode) -> u8 {
    if code == ExitCode::from(1) {
        1
    } else {
        EXIT_BAD_INPUT
    }
}

/// Prints what a command ended with (help and version on standard output, an error
/// message on standard error); returns the exit status. A failed write is never a panic:
/// help or version that cannot be written is exit 2 with a message on standard error
/// (a broken pipe is not a failure), and a message that cannot be written leaves the
/// status as it was (2, silently).
pub fn deliver(ended: &Ended) -> u8 {
    use std::io::Write;
    let Some(message) = &ended.message else {
        return ended.code;
    };
    if ended.code == 0 {
        let mut out = std::io::stdout().lock();
        match out.write_all(message.as_bytes()).and_then(|()| out.flush()) {
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                let _ = writeln!(std::io::stderr().lock(), "error: {}", CliError::Output(e));
                EXIT_BAD_INPUT
            }
            _ => 0,
        }
    } else {
        let mut err = std::io::stderr().lock();
        let _ = writeln!(err, "{}", message.trim_end()).and_then(|()| err.flush());
        ended.code
    }
}

/// The program: runs the command line, prints the error message, exits with the status.
pub fn main() -> ExitCode {
    crate::output::staging::install_signal_cleanup();
    ExitCode::from(deliver(&run(std::env::args_os())))
}
