use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::CliError;
use crate::model::ShapeModel;
use crate::output::path_file::PathFile;
use crate::output::svg::{Style, render};
use crate::scene::{Scene, read_input};
use crate::space::Config;

#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The scene file (TOML).
    scene: PathBuf,
    /// A path file written by `beamplan plan --json` for this scene (a regular file of at
    /// most 64 MiB).
    #[arg(long)]
    path: Option<PathBuf>,
    /// Write the picture here (SVG). (A regular file is replaced atomically, a character
    /// device written in place, a symbolic link followed; anything else, the scene or the
    /// path file is refused before any work.)
    #[arg(long, value_name = "OUT")]
    svg: PathBuf,
    /// Ghosted curves drawn along the path (0 to 1000).
    #[arg(long, default_value_t = Style::default().ghosts as u64, value_parser = clap::value_parser!(u64).range(0..=1000))]
    ghosts: u64,
}

/// Reads `file`'s waypoints; `None` for an unsolved run's file.
fn read_path(file: &PathBuf, scene: &Scene) -> Result<Option<Vec<Config>>, CliError> {
    let bad = |reason: String| CliError::PathFile(file.clone(), reason);
    let text = read_input(file).map_err(|e| CliError::PathFileUnread(file.clone(), e))?;
    let parsed: PathFile = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
    if parsed.scene != scene.name {
        super::note(format_args!(
            "warning: {} was planned on the scene '{}', not '{}'",
            file.display(),
            parsed.scene,
            scene.name
        ))?;
    }
    if !parsed.solved {
        super::note(format_args!(
            "warning: {} holds no path (solved: false)",
            file.display()
        ))?;
        return Ok(None);
    }
    let model = &scene.model;
    let mut path = Vec::with_capacity(parsed.waypoints.len());
    let expected = scene.space.config_len();
    for (i, w) in parsed.waypoints.iter().enumerate() {
        let Some(q) = Config::from_numbers(w).filter(|_| w.len() == expected) else {
            return Err(bad(format!(
                "waypoint {i} {w:?} has {} numbers; this scene's configurations have {expected}",
                w.len()
            )));
        };
        model.curve(&q, 2).map_err(|e| {
            bad(format!(
                "waypoint {i} {w:?} has no shape for this object: {e}"
            ))
        })?;
        path.push(q);
    }
    if path.is_empty() {
        return Err(bad("\"solved\" is true but \"waypoints\" is empty".into()));
    }
    Ok(Some(path))
}

pub fn run(args: &RenderArgs) -> Result<ExitCode, CliError> {
    let mut inputs = vec![("the scene", args.scene.as_path())];
    inputs.extend(args.path.as_deref().map(|p| ("the path file", p)));
    let svg_file = super::one_output("--svg", &args.svg, &inputs)?;
    let scene = Scene::load(&args.scene)?;
    let path = match &args.path {
        Some(file) => read_path(file, &scene)?,
        None => None,
    };
    let svg = render(
        &scene,
        path.as_deref(),
        Style {
            ghosts: args.ghosts as usize,
        },
    )?;
    crate::output::write_output(&svg_file, svg.as_bytes())?;
    super::note(format_args!("picture: {}", args.svg.display()))?;
    Ok(ExitCode::SUCCESS)
}
