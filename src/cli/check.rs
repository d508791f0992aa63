use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::CliError;
use crate::model::{Held, ShapeModel, branch_name};
use crate::scene::Scene;
use crate::space::Config;

#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The scene file (TOML, see docs/SCENES.md; a regular file of at most 64 MiB).
    scene: PathBuf,
}

/// Loads the scene, describes it, and checks its start and goal: exit 0 when both are
/// valid, 2 when the file is bad or either is invalid.
pub fn run(args: &CheckArgs) -> Result<ExitCode, CliError> {
    let scene = Scene::load(&args.scene)?;
    let mut out = std::io::stdout().lock();
    describe(&mut out, &scene)?;
    let mut checker = scene.state_checker();
    let mut invalid = None;
    for (name, q) in [("start", scene.start), ("goal", scene.goal)] {
        match checker.check_state(&q) {
            Ok(()) => writeln!(
                out,
                "{name} {}: valid{}",
                format_config(&scene.numbers(&q)),
                resting(checker.model(), &q)
            )?,
            Err(why) => {
                writeln!(
                    out,
                    "{name} {}: INVALID: {why}",
                    format_config(&scene.numbers(&q))
                )?;
                invalid = invalid.or(Some((name, q, why)));
            }
        }
    }
    out.flush()?;
    drop(out);
    match invalid {
        None => Ok(ExitCode::SUCCESS),
        Some((end, q, why)) => Err(CliError::InvalidEnd {
            path: scene.path.clone(),
            end,
            q: scene.numbers(&q),
            why,
        }),
    }
}

/// For an object that may rest on pegs: which one a valid state rests on.
fn resting(model: &impl ShapeModel, q: &Config) -> String {
    let Some(contacts) = model.contacts(q) else {
        return String::new();
    };
    match contacts.first() {
        Some(c) => format!(
            ", resting on obstacle {} at local ({:.6}, {:.6}), reaction {:.6} per unit EI",
            c.obstacle, c.point.x, c.point.y, c.reaction
        ),
        _ => ", free (touching no contact peg)".into(),
    }
}

fn format_config(numbers: &[f64]) -> String {
    let numbers: Vec<String> = numbers.iter().map(f64::to_string).collect();
    format!("[{}]", numbers.join(", "))
}

fn describe(out: &mut impl Write, scene: &Scene) -> std::io::Result<()> {
    writeln!(out, "scene \"{}\" ({})", scene.name, scene.path.display())?;
    if let Some(d) = &scene.description {
        writeln!(out, "  {d}")?;
    }
    let w = &scene.problem.workspace;
    writeln!(
        out,
        "workspace [{}, {}] x [{}, {}]",
        w.min.x, w.max.x, w.min.y, w.max.y
    )?;
    let o = &scene.object;
    let ranges = scene.space.deformation_ranges();
    writeln!(
        out,
        "object: {} {}, length {}, radius {}, {} samples, delta in [{}, {}], phi in [{}, {}]",
        if o.extensible {
            "extensible"
        } else {
            "inextensible"
        },
        o.model,
        o.length,
        o.radius,
        o.samples,
        ranges.delta.min,
        ranges.delta.max,
        ranges.phi.min,
        ranges.phi.max
    )?;
    if o.held == Held::Both {
        writeln!(
            out,
            "held at both ends: span in [{}, {}], {} branch; unstable equilibria are invalid{}",
            ranges.span.min,
            ranges.span.max,
            branch_name(o.branch),
            if o.forbid_self_contact {
                ", and so are curves that touch themselves"
            } else {
                ""
            }
        )?;
    }
    if o.require_stable && o.held != Held::Both {
        writeln!(
            out,
            "stability: unstable equilibria are invalid (require_stable)"
        )?;
    }
    if let Some(r) = &o.robot {
        let limit = r.joint_limit.map_or("no joint limit".to_string(), |b| {
            format!("joints within +-{b} rad")
        });
        writeln!(
            out,
            "robot: {} modules fitted onto the curve, width {}, {limit}",
            r.modules,
            2.0 * o.radius
        )?;
    }
    writeln!(out, "obstacles: {}", scene.problem.obstacles.len())?;
    for obstacle in &scene.problem.obstacles {
        let contact = if obstacle.contact {
            ", contact peg (the object may rest on it)"
        } else {
            ""
        };
        writeln!(out, "  [{}] {}{contact}", obstacle.index, obstacle.kind)?;
    }
    let p = &scene.planner;
    writeln!(
        out,
        "planner: {}, seed {}, time limit {} s, resolution {}, motion check {}",
        p.algorithm.name(),
        p.seed,
        p.time_limit,
        p.resolution,
        p.motion_check
    )?;
    Ok(())
}
