use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use clap::Args;

use super::CliError;
use crate::model::ShapeModel;
use crate::num::Num;
use crate::output::path_file::PathFile;
use crate::output::svg::{RenderError, Style, render_within};
use crate::scene::{BadValue, Scene, read_input};
use crate::space::Config;

/// Seconds `render` takes at most unless `--time-limit` says otherwise (as `plan`'s
/// default).
pub const DEFAULT_TIME_LIMIT: f64 = 10.0;

#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The scene file (TOML; a regular file of at most 64 MiB).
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
    /// Seconds for the whole command (reading and checking the path file, drawing). When
    /// it passes first, nothing is written and the exit status is 1.
    #[arg(long, value_name = "S", default_value_t = DEFAULT_TIME_LIMIT, allow_hyphen_values = true)]
    time_limit: f64,
}

/// Why reading a path file stopped.
enum Unread {
    /// A bad path file (exit 2).
    Bad(CliError),
    /// The deadline passed after this many of the waypoints were checked.
    Deadline { checked: usize, waypoints: usize },
}

impl From<CliError> for Unread {
    fn from(e: CliError) -> Unread {
        Unread::Bad(e)
    }
}

/// Reads `file`'s waypoints; `None` for an unsolved run's file.
fn read_path(
    file: &Path,
    scene: &Scene,
    deadline: Option<Instant>,
) -> Result<Option<Vec<Config>>, Unread> {
    let bad = |reason: String| CliError::PathFile(file.to_path_buf(), reason);
    let text = read_input(file).map_err(|e| CliError::PathFileUnread(file.to_path_buf(), e))?;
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
        if deadline.is_some_and(|d| Instant::now() >= d) {
            return Err(Unread::Deadline {
                checked: i,
                waypoints: parsed.waypoints.len(),
            });
        }
        let Some(q) = Config::from_numbers(w).filter(|_| w.len() == expected) else {
            return Err(bad(format!(
                "waypoint {i} {w:?} has {} numbers; this scene's configurations have {expected}",
                w.len()
            ))
            .into());
        };
        model.curve(&q, 2).map_err(|e| {
            bad(format!(
                "waypoint {i} {w:?} has no shape for this object: {e}"
            ))
        })?;
        path.push(q);
    }
    if path.is_empty() {
        return Err(bad("\"solved\" is true but \"waypoints\" is empty".into()).into());
    }
    Ok(Some(path))
}

/// Exit 0 with the picture written, 1 when the time limit passed first (nothing written:
/// as `plan`'s 1, the input was fine but the command ran out of time), 2 on bad input.
pub fn run(args: &RenderArgs) -> Result<ExitCode, CliError> {
    let time_limit =
        BadValue::positive(args.time_limit).map_err(|p| CliError::Flag("--time-limit", p))?;
    let mut inputs = vec![("the scene", args.scene.as_path())];
    inputs.extend(args.path.as_deref().map(|p| ("the path file", p)));
    let svg_file = super::one_output("--svg", &args.svg, &inputs)?;
    // A limit too large for the clock is no limit.
    let deadline = Duration::try_from_secs_f64(time_limit)
        .ok()
        .and_then(|d| Instant::now().checked_add(d));
    let scene = Scene::load(&args.scene)?;
    let cut = |what: String| -> Result<ExitCode, CliError> {
        super::note(format_args!(
            "beamplan render: the time limit of {} s (--time-limit) passed {what}; nothing was written: give a larger --time-limit",
            Num(time_limit)
        ))?;
        Ok(ExitCode::from(1))
    };
    let path = match &args.path {
        Some(file) => match read_path(file, &scene, deadline) {
            Ok(path) => path,
            Err(Unread::Bad(e)) => return Err(e),
            Err(Unread::Deadline { checked, waypoints }) => {
                return cut(format!(
                    "after checking {checked} of the {waypoints} waypoints of {}",
                    file.display()
                ));
            }
        },
        None => None,
    };
    let style = Style {
        ghosts: args.ghosts as usize,
    };
    let svg = match render_within(&scene, path.as_deref(), style, deadline) {
        Ok(svg) => svg,
        Err(RenderError::Deadline { drawn, states }) => {
            return cut(format!(
                "after drawing {drawn} of the path's {states} states"
            ));
        }
        Err(e @ RenderError::Along { .. }) => {
            // Only a path has motions.
            let file = args.path.clone().unwrap_or_default();
            return Err(CliError::PathFileRender(file, e));
        }
        Err(e) => return Err(CliError::SceneRender(args.scene.clone(), e)),
    };
    crate::output::write_output(&svg_file, svg.as_bytes())?;
    super::note(format_args!("picture: {}", args.svg.display()))?;
    Ok(ExitCode::SUCCESS)
}
