//! The `beamplan` command line (see `shared/spec/SCENES.md` for the contract).

mod check;
mod plan;
mod shape;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Exit status for bad input (the contract's 2).
pub const EXIT_BAD_INPUT: u8 = 2;

/// Everything a command can fail with; each message says what to fix.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Shape(#[from] crate::beam::ShapeError),
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    #[error("cannot write the output: {0}")]
    Output(#[from] std::io::Error),
    #[error("{0} {1}")]
    Flag(&'static str, crate::scene::Problem),
    #[error("cannot write {0}: {1}; any earlier file there is untouched")]
    Write(std::path::PathBuf, std::io::Error),
}

#[derive(Debug, Parser)]
#[command(
    name = "beamplan",
    version,
    about = "Plan quasi-static motions of planar elastic linear objects with the optimal beam"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Compute one beam shape in its local frame.
    Shape(shape::ShapeArgs),
    /// Plan a motion from the scene's start to its goal (exit 0 solved, 1 not in time, 2 bad input).
    Plan(plan::PlanArgs),
    /// Load a scene, describe it, and check its start and goal (exit 0 valid, 2 not).
    Check(check::CheckArgs),
}

/// Parses the arguments, runs the command, and maps its outcome to the exit status.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Shape(args) => shape::run(&args),
        Command::Check(args) => check::run(&args),
        Command::Plan(args) => plan::run(&args),
    };
    match result {
        Ok(code) => code,
        // A reader that stopped early (`| head`) is not a failure.
        Err(CliError::Output(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}
