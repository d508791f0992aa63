//! `beamplan shape --support X,Y[,SIDE] ... | --surface flat|circle:R`: the beam through
//! frictionless roller supports, or lying on a flat or circular surface from the clamp
//! (the paper's Sections 3-4 and Fig. 2), from [`crate::model::supports`].

use serde::Serialize;

use super::{LoadReport, ShapeArgs, ShapeReport};
use crate::cli::CliError;
use crate::geometry::Point;
use crate::model::Equilibrium;
use crate::model::supports::{ContactError, ObstacleSide, Surface, on_supports, on_surface};
use crate::num::Num;

/// One support's contact state in the JSON.
#[derive(Serialize)]
pub struct SupportReport {
    x: f64,
    y: f64,
    /// The force on the object per unit EI along local +y.
    reaction: f64,
    /// Where an obstacle must lie for the reaction to be a push ("below" for an upward
    /// reaction, "above" for a downward one, null when it is zero).
    pushes_from: Option<&'static str>,
    /// The side given with the support, if any.
    side: Option<&'static str>,
    /// Whether the obstacle on `side` can produce the reaction (null without a side).
    pushes: Option<bool>,
}

/// The surface contact in the JSON.
#[derive(Serialize)]
pub struct SurfaceReport {
    kind: &'static str,
    radius: Option<f64>,
    side: &'static str,
    /// Where the object leaves the surface (`contact_x` 0: it does not lie on it).
    contact_x: f64,
    contact_point: [f64; 2],
    wrapped_length: f64,
    free_span: f64,
    /// The point force at the contact's end, per unit EI, and whether it pushes.
    contact_force: f64,
    contact_pushes: bool,
    /// The free part keeps to the free side of the surface.
    feasible: bool,
}

fn side(text: &str) -> Option<ObstacleSide> {
    match text.trim() {
        "below" => Some(ObstacleSide::Below),
        "above" => Some(ObstacleSide::Above),
        _ => None,
    }
}

/// The supports `X,Y[,SIDE]` of `--support` flags.
fn supports(args: &ShapeArgs) -> Result<Vec<(Point, Option<ObstacleSide>)>, CliError> {
    let mut supports = Vec::new();
    for text in &args.support {
        let bad = |why: &str| CliError::Flags(format!("--support {text}"), why.to_string());
        let parts: Vec<&str> = text.split(',').collect();
        if !(2..=3).contains(&parts.len()) {
            return Err(bad(
                "give X,Y or X,Y,SIDE (SIDE: below or above, where the obstacle is)",
            ));
        }
        let number = |s: &str| {
            s.trim()
                .parse::<f64>()
                .map_err(|e| bad(&format!("{e}: X and Y are numbers")))
        };
        let at = Point::new(number(parts[0])?, number(parts[1])?);
        let given = match parts.get(2) {
            None => None,
            Some(s) => Some(side(s).ok_or_else(|| bad("SIDE is below or above"))?),
        };
        supports.push((at, given));
    }
    Ok(supports)
}

fn surface(text: &str) -> Result<Surface, CliError> {
    let bad = || {
        CliError::Flags(
            format!("--surface {text}"),
            "give flat or circle:R (R the circle's radius, > 0)".into(),
        )
    };
    match text.trim() {
        "flat" => Ok(Surface::Flat),
        other => {
            let radius = other.strip_prefix("circle:").ok_or_else(bad)?;
            Ok(Surface::Circle {
                radius: radius.trim().parse().map_err(|_| bad())?,
            })
        }
    }
}

/// The report of a shape in contact (`args.support` or `args.surface` given).
pub fn report(args: &ShapeArgs) -> Result<ShapeReport, CliError> {
    let model_flags = format!("--model {}", args.model);
    let Some(beam) = args.model.beam() else {
        return Err(CliError::Flags(
            model_flags,
            "contacts are modelled for the beams: use --model koh-liu or cubic".into(),
        ));
    };
    if args.uniform_arc_length {
        return Err(CliError::Flags(
            "--uniform-arc-length".into(),
            "shapes in contact are sampled uniformly in x: drop the flag".into(),
        ));
    }
    // Every contact error names all the flags that shape it (a support too close to
    // another shows only when the shape is solved).
    let mut flags = format!(
        "--length {} --delta {} --phi {} {model_flags}",
        Num(args.length),
        Num(args.delta),
        Num(args.phi)
    );
    for support in &args.support {
        flags += &format!(" --support {support}");
    }
    if let Some(surface) = &args.surface {
        flags += &format!(" --surface {surface}");
    }
    if let Some(side) = &args.surface_side {
        flags += &format!(" --surface-side {side}");
    }
    let contact = |e: ContactError| CliError::Flags(flags.clone(), e.to_string());
    let samples = args.samples as usize;
    let object = (args.length, args.extensible);
    let end = (args.delta, args.phi);
    let base = |e: &Equilibrium, points: &[Point]| ShapeReport {
        model: args.model,
        extensible: args.extensible,
        held: "one",
        length: args.length,
        delta: args.delta,
        phi: args.phi,
        span: e.span,
        arc_length: e.arc_length,
        energy: e.energy,
        points: points.iter().map(|p| [p.x, p.y]).collect(),
        loads: LoadReport {
            clamp_force: e.loads.clamp_force,
            clamp_moment: e.loads.clamp_moment,
            tip_force: e.loads.tip_force,
            tip_moment: e.loads.tip_moment,
        },
        stability: None,
        supports: None,
        contact_valid: None,
        surface: None,
    };
    match &args.surface {
        Some(text) => {
            if !args.support.is_empty() {
                return Err(CliError::Flags(
                    "--support, --surface".into(),
                    "give roller supports or a surface, not both".into(),
                ));
            }
            let kind = surface(text)?;
            let side_text = args.surface_side.as_deref().unwrap_or("below");
            let on = side(side_text).ok_or_else(|| {
                CliError::Flags(
                    format!("--surface-side {side_text}"),
                    "below or above".into(),
                )
            })?;
            let lying = on_surface(beam, object, (kind, on), end, samples).map_err(contact)?;
            let mut report = base(&lying.equilibrium, &lying.points);
            report.surface = Some(SurfaceReport {
                kind: if matches!(kind, Surface::Flat) {
                    "flat"
                } else {
                    "circle"
                },
                radius: match kind {
                    Surface::Flat => None,
                    Surface::Circle { radius } => Some(radius),
                },
                side: on.name(),
                contact_x: lying.contact_x,
                contact_point: [lying.contact_point.x, lying.contact_point.y],
                wrapped_length: lying.wrapped_length,
                free_span: lying.free_span,
                contact_force: lying.contact_force,
                contact_pushes: lying.contact_pushes,
                feasible: lying.feasible,
            });
            Ok(report)
        }
        None => {
            let supported =
                on_supports(beam, object, &supports(args)?, end, samples).map_err(contact)?;
            let mut report = base(&supported.equilibrium, &supported.points);
            report.supports = Some(
                supported
                    .supports
                    .iter()
                    .map(|s| SupportReport {
                        x: s.at.x,
                        y: s.at.y,
                        reaction: s.reaction,
                        pushes_from: s.pushes_from.map(ObstacleSide::name),
                        side: s.side.map(ObstacleSide::name),
                        pushes: s.pushes,
                    })
                    .collect(),
            );
            report.contact_valid = supported.valid;
            Ok(report)
        }
    }
}

/// The readable lines of the contact state.
pub fn print(out: &mut impl std::io::Write, report: &ShapeReport) -> std::io::Result<()> {
    for (i, s) in report.supports.iter().flatten().enumerate() {
        let state = match (s.side, s.pushes) {
            (Some(side), Some(true)) => format!("obstacle {side}: pushes"),
            (Some(side), _) => format!("obstacle {side}: would pull (the contact releases)"),
            _ => format!(
                "pushes if the obstacle is {}",
                s.pushes_from.unwrap_or("on either side")
            ),
        };
        writeln!(
            out,
            "  support {i}    ({}, {}): reaction {:.6} (unit EI, + up); {state}",
            s.x, s.y, s.reaction
        )?;
    }
    if let Some(valid) = report.contact_valid {
        let verdict = if valid { "valid" } else { "not valid" };
        writeln!(out, "  contact      {verdict}")?;
    }
    if let Some(s) = &report.surface {
        writeln!(
            out,
            "  surface      {}{} {}: leaves it at x = {:.9} ({:.9} lying on it), point force {:.6} ({})",
            s.kind,
            s.radius
                .map_or(String::new(), |r| format!(" of radius {r}")),
            s.side,
            s.contact_x,
            s.wrapped_length,
            s.contact_force,
            if s.contact_pushes {
                "pushes"
            } else {
                "pulls: the contact releases"
            }
        )?;
    }
    Ok(())
}
