//! `beamplan shape --support X,Y[,SIDE] ... | --surface flat|circle:R`: the beam through
//! frictionless roller supports, or lying on a flat or circular surface from the clamp
//! (the paper's Sections 3-4 and Fig. 2), from `crates/contacts`. Koh-Liu maps to the
//! paper's Fourier families, cubic to the clamped cubic spline (the exact small-deflection
//! optimum through the supports) and the cubic free part on a surface.

use beamplan_contacts::{
    ContactError, Family, ObstacleSide, Shape, SupportedBeam, Surface, SurfaceBeam, SurfaceFamily,
};
use nalgebra::Point2;
use serde::Serialize;

use super::{LoadReport, ShapeArgs, ShapeReport};
use crate::cli::CliError;
use crate::model::ModelKind;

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

/// The supports of `--support X,Y[,SIDE]` flags and the sides given with them.
type Supports = (Vec<Point2<f64>>, Vec<Option<ObstacleSide>>);

/// The supports `X,Y[,SIDE]` of `--support` flags.
fn supports(args: &ShapeArgs) -> Result<Supports, CliError> {
    let mut points = Vec::new();
    let mut sides = Vec::new();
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
        points.push(Point2::new(number(parts[0])?, number(parts[1])?));
        sides.push(match parts.get(2) {
            None => None,
            Some(s) => Some(side(s).ok_or_else(|| bad("SIDE is below or above"))?),
        });
    }
    Ok((points, sides))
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

/// `[v, v', v'', v''']` at both ends → the clamp's and the free end's loads (unit EI,
/// small-deflection reading, as the beams'); reactions are reported apart.
fn loads(at0: [f64; 4], at_l: [f64; 4]) -> LoadReport {
    LoadReport {
        clamp_force: [0.0, at0[3]],
        clamp_moment: -at0[2],
        tip_force: [0.0, -at_l[3]],
        tip_moment: at_l[2],
    }
}

/// The report of a shape in contact (`args.support` or `args.surface` given).
pub fn report(args: &ShapeArgs) -> Result<ShapeReport, CliError> {
    let model_flags = format!("--model {}", args.model);
    let (family, surface_family) = match args.model {
        ModelKind::KohLiu => (Family::Fourier, SurfaceFamily::Fourier),
        ModelKind::Cubic => (Family::Spline, SurfaceFamily::Cubic),
        ModelKind::Elastica => {
            return Err(CliError::Flags(
                model_flags,
                "contacts are modelled for the beams: use --model koh-liu or cubic".into(),
            ));
        }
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
        args.length, args.delta, args.phi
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
    let base = |span: f64, arc: f64, energy: f64, points: Vec<Point2<f64>>, loads| ShapeReport {
        model: args.model,
        extensible: args.extensible,
        held: "one",
        length: args.length,
        delta: args.delta,
        phi: args.phi,
        span,
        arc_length: arc,
        energy,
        points: points.iter().map(|p| [p.x, p.y]).collect(),
        loads,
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
            let beam = SurfaceBeam::new(kind, on, surface_family, args.length, args.extensible)
                .map_err(contact)?;
            let shape = beam.shape(args.delta, args.phi).map_err(contact)?;
            let l = shape.span();
            let point = shape.contact_point();
            let mut report = base(
                l,
                shape.arc_length(),
                shape.curvature_energy(),
                shape.points(samples).map_err(contact)?,
                loads(shape.derivatives4(0.0), shape.derivatives4(l)),
            );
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
                contact_x: shape.contact_x(),
                contact_point: [point.x, point.y],
                wrapped_length: shape.wrapped_length(),
                free_span: shape.free_span(),
                contact_force: shape.contact_force(),
                contact_pushes: shape.contact_pushes(),
                feasible: shape.feasible(),
            });
            Ok(report)
        }
        None => {
            let (points, sides) = supports(args)?;
            let beam = SupportedBeam::new(family, args.length, args.extensible, &points)
                .map_err(contact)?;
            let shape = beam.shape(args.delta, args.phi).map_err(contact)?;
            let l = shape.span();
            let mut report = base(
                l,
                shape.arc_length(),
                shape.curvature_energy(),
                shape.points(samples).map_err(contact)?,
                loads(shape.derivatives4(0.0), shape.derivatives4(l)),
            );
            // The library sorts the supports by x (distinct: it refuses near-coincident
            // ones) and reports them off its curve: match each to the given one by x.
            let sorted: Vec<usize> = shape
                .supports()
                .iter()
                .map(|p| {
                    (0..points.len())
                        .min_by(|&i, &j| {
                            (points[i].x - p.x)
                                .abs()
                                .total_cmp(&(points[j].x - p.x).abs())
                        })
                        .unwrap_or(0)
                })
                .collect();
            let given = |i: &usize| sides[*i];
            // The library classifies every contact; a support given no side is classified
            // against the side its reaction needs (so it pushes) and reported as unknown.
            let reactions = shape.reactions();
            let sides: Vec<ObstacleSide> = sorted
                .iter()
                .zip(reactions)
                .map(|(i, &r)| {
                    given(i).unwrap_or(ObstacleSide::required_for(r).unwrap_or(ObstacleSide::Below))
                })
                .collect();
            let classified = shape.contacts(&sides).map_err(contact)?;
            let all_given = sorted.iter().all(|i| given(i).is_some());
            let valid = all_given.then_some(classified.valid);
            report.supports = Some(
                sorted
                    .iter()
                    .zip(&classified.contacts)
                    .map(|(i, c)| SupportReport {
                        x: points[*i].x,
                        y: points[*i].y,
                        reaction: c.reaction,
                        pushes_from: ObstacleSide::required_for(c.reaction)
                            .filter(|_| c.reaction.abs() > classified.tolerance)
                            .map(ObstacleSide::name),
                        side: given(i).map(ObstacleSide::name),
                        pushes: given(i).map(|_| c.pushes),
                    })
                    .collect(),
            );
            report.contact_valid = valid;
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
