mod contact;

use std::io::Write;
use std::process::ExitCode;

use clap::Args;
use serde::Serialize;

use super::CliError;
use crate::model::{
    BRANCHES, Held, ModelKind, ObjectDescription, ObjectModel, ShapeError, ShapeModel, Stability,
    branch_named,
};
use crate::num::Num;
use crate::space::Config;
use beam::Spacing;

#[derive(Debug, Args)]
pub struct ShapeArgs {
    /// Arc length of the object (its span L with --extensible), > 0.
    #[arg(long, allow_hyphen_values = true)]
    length: f64,
    /// Lateral position of the free end in the local frame (+ to the left).
    #[arg(long, allow_hyphen_values = true)]
    delta: f64,
    /// Tangent angle of the free end in radians (|phi| < pi/2 for the beam models).
    #[arg(long, allow_hyphen_values = true)]
    phi: f64,
    /// Shape model: koh-liu (the paper's Eq. 18), cubic (exact small-deflection optimum)
    /// or elastica (exact large deflection; inextensible; points equally spaced in arc
    /// length).
    #[arg(long, default_value = "koh-liu")]
    model: ModelKind,
    /// Take --length as the span L instead of the arc length.
    #[arg(long)]
    extensible: bool,
    /// Hold the far end too (two grippers) at local (SPAN, DELTA) with tangent angle PHI:
    /// the held elastica (needs --model elastica).
    #[arg(long, allow_hyphen_values = true)]
    span: Option<f64>,
    /// With --span: which equilibrium, where there are two (as a scene's object.branch):
    /// upper (default), lower or least-energy.
    #[arg(long, value_parser = BRANCHES.map(|(name, _)| name))]
    branch: Option<String>,
    /// Number of points along the curve (2 to 100000).
    #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u64).range(2..=100_000))]
    samples: u64,
    /// Space the points equally in arc length instead of in local x.
    #[arg(long)]
    uniform_arc_length: bool,
    /// A frictionless roller support at local (X, Y), 0 < X < span; repeat for more. With
    /// SIDE (below or above: where the obstacle is) the JSON says whether its reaction
    /// pushes. Koh-Liu: the paper's Eq. 21 family; cubic: the clamped cubic spline.
    #[arg(long, value_name = "X,Y[,SIDE]", allow_hyphen_values = true)]
    support: Vec<String>,
    /// The object lies on a surface from the clamp on, then leaves it: flat (the local x
    /// axis) or circle:R (a circle of radius R tangent to it at the clamp).
    #[arg(long, value_name = "flat|circle:R")]
    surface: Option<String>,
    /// Which side of the object the surface is on: below (default) or above.
    #[arg(long, value_name = "SIDE")]
    surface_side: Option<String>,
    /// Print one JSON object instead of the readable report.
    #[arg(long)]
    json: bool,
}

/// The loads holding the shape (unit bending stiffness EI): what the clamp exerts on the
/// object and what acts at the free end. The beams' are the small-deflection reading
/// (moment `EI v''`, shear `EI v'''`); the elastica's are exact.
#[derive(Serialize)]
struct LoadReport {
    clamp_force: [f64; 2],
    clamp_moment: f64,
    tip_force: [f64; 2],
    tip_moment: f64,
}

/// Whether the equilibrium is stable (the elastica only).
#[derive(Serialize)]
struct StabilityReport {
    stable: bool,
    /// Arc length of the first conjugate point, when unstable.
    conjugate_point: Option<f64>,
}

#[derive(Serialize)]
struct ShapeReport {
    #[serde(serialize_with = "model_name")]
    model: ModelKind,
    extensible: bool,
    /// "one" (the far end free) or "both" (`--span`: held by two grippers).
    held: &'static str,
    length: f64,
    delta: f64,
    phi: f64,
    span: f64,
    arc_length: f64,
    energy: f64,
    points: Vec<[f64; 2]>,
    loads: LoadReport,
    stability: Option<StabilityReport>,
    /// With `--support`: each support's reaction and contact state.
    #[serde(skip_serializing_if = "Option::is_none")]
    supports: Option<Vec<contact::SupportReport>>,
    /// With a SIDE for every support: whether every reaction pushes.
    #[serde(skip_serializing_if = "Option::is_none")]
    contact_valid: Option<bool>,
    /// With `--surface`: where and how the object lies on it.
    #[serde(skip_serializing_if = "Option::is_none")]
    surface: Option<contact::SurfaceReport>,
}

fn model_name<S: serde::Serializer>(model: &ModelKind, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(model.name())
}

pub fn run(args: &ShapeArgs) -> Result<ExitCode, CliError> {
    let flags = |e: ShapeError| {
        let span = args
            .span
            .map_or(String::new(), |s| format!(" --span {}", Num(s)));
        CliError::ShapeFlags(
            format!(
                "--length {}{span} --delta {} --phi {} --model {}",
                Num(args.length),
                Num(args.delta),
                Num(args.phi),
                args.model
            ),
            e,
        )
    };
    if args.span.is_some() && (!args.support.is_empty() || args.surface.is_some()) {
        return Err(CliError::Flags(
            "--span".into(),
            "holds the far end; contacts (--support, --surface) are modelled for an object \
             with a free end: drop one of them"
                .into(),
        ));
    }
    if args.branch.is_some() && args.span.is_none() {
        return Err(CliError::Flags(
            "--branch".into(),
            "chooses between the equilibria of an object held at both ends: give --span too".into(),
        ));
    }
    if args.span.is_some() && args.model != ModelKind::Elastica {
        return Err(CliError::Flags(
            "--span".into(),
            "holds the far end too: the held object is the exact rod, give --model elastica".into(),
        ));
    }
    if args.surface_side.is_some() && args.surface.is_none() {
        return Err(CliError::Flags(
            "--surface-side".into(),
            "says which side a surface is on: give --surface too".into(),
        ));
    }
    let in_contact = !args.support.is_empty() || args.surface.is_some();
    let (report, spacing) = if in_contact {
        (contact::report(args)?, Spacing::UniformX)
    } else {
        model_report(args).map_err(flags)?
    };
    // Every number printed is finite, or the input is an error.
    let l = &report.loads;
    let numbers = [
        report.span,
        report.arc_length,
        report.energy,
        l.clamp_moment,
        l.tip_moment,
    ];
    if let Some(&bad) = numbers
        .iter()
        .chain(&l.clamp_force)
        .chain(&l.tip_force)
        .chain(report.points.iter().flatten())
        .find(|v| !v.is_finite())
    {
        return Err(flags(ShapeError::Beam(beam::BeamError::OutOfScale {
            size: bad,
        })));
    }
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer(&mut out, &report).map_err(std::io::Error::from)?;
        writeln!(out)?;
    } else {
        print_report(&mut out, &report, spacing)?;
    }
    out.flush()?;
    Ok(ExitCode::SUCCESS)
}

/// The shape of the flags' object, from its model: the model's own sample points (the
/// beams' uniform in x, the elastica's in arc length) or, with `--uniform-arc-length`,
/// points uniform in arc length.
fn model_report(args: &ShapeArgs) -> Result<(ShapeReport, Spacing), ShapeError> {
    let samples = args.samples as usize;
    let object = ObjectDescription {
        extensible: args.extensible,
        samples,
        held: if args.span.is_some() {
            Held::Both
        } else {
            Held::One
        },
        // `shape` shows an unstable equilibrium too, with its stability.
        require_stable: false,
        // clap accepts only the names of BRANCHES.
        branch: args
            .branch
            .as_deref()
            .and_then(branch_named)
            .unwrap_or(crate::model::HeldBranch::Upper),
        ..ObjectDescription::new(args.model, args.length)
    };
    let model = ObjectModel::new(&object)?;
    let q = Config {
        span: args.span.unwrap_or(0.0),
        ..Config::from_array([0.0, 0.0, 0.0, args.delta, args.phi])
    };
    let equilibrium = model.equilibrium(&q)?;
    // The elastica's samples are equally spaced in arc length already.
    let arc_spaced = args.model == ModelKind::Elastica;
    let (points, spacing) = if args.uniform_arc_length && !arc_spaced {
        (model.curve(&q, samples)?, Spacing::UniformArcLength)
    } else {
        let mut points = Vec::with_capacity(samples);
        model.sample_into(&q, &mut points)?;
        let spacing = if arc_spaced {
            Spacing::UniformArcLength
        } else {
            Spacing::UniformX
        };
        (points, spacing)
    };
    let l = equilibrium.loads;
    let report = ShapeReport {
        model: args.model,
        extensible: args.extensible,
        held: object.held.name(),
        length: args.length,
        delta: args.delta,
        phi: args.phi,
        span: equilibrium.span,
        arc_length: equilibrium.arc_length,
        energy: equilibrium.energy,
        points: points.iter().map(|p| [p.x, p.y]).collect(),
        loads: LoadReport {
            clamp_force: l.clamp_force,
            clamp_moment: l.clamp_moment,
            tip_force: l.tip_force,
            tip_moment: l.tip_moment,
        },
        stability: equilibrium.stability.map(|s| StabilityReport {
            stable: matches!(s, Stability::Stable { .. }),
            conjugate_point: match s {
                Stability::Unstable { conjugate_point } => Some(conjugate_point),
                Stability::Stable { .. } => None,
            },
        }),
        supports: None,
        contact_valid: None,
        surface: None,
    };
    Ok((report, spacing))
}

fn print_report(out: &mut impl Write, r: &ShapeReport, spacing: Spacing) -> std::io::Result<()> {
    let kind = if r.extensible {
        "extensible (length is the span)"
    } else {
        "inextensible (length is the arc length)"
    };
    writeln!(out, "{} model, {kind}, length {}", r.model, r.length)?;
    if r.held == "both" {
        writeln!(
            out,
            "  held end     span = {}, delta = {}, phi = {} rad (two grippers)",
            r.span, r.delta, r.phi
        )?;
    } else {
        writeln!(
            out,
            "  free end     delta = {}, phi = {} rad",
            r.delta, r.phi
        )?;
    }
    writeln!(out, "  span L       {:.15}", r.span)?;
    writeln!(out, "  arc length   {:.15}", r.arc_length)?;
    writeln!(
        out,
        "  energy CE    {:.15}  (strain energy = EI/2 * CE)",
        r.energy
    )?;
    let l = &r.loads;
    writeln!(
        out,
        "  clamp        force ({:.6}, {:.6}), moment {:.6}  (on the object, unit EI)",
        l.clamp_force[0], l.clamp_force[1], l.clamp_moment
    )?;
    writeln!(
        out,
        "  free end     force ({:.6}, {:.6}), moment {:.6}",
        l.tip_force[0], l.tip_force[1], l.tip_moment
    )?;
    contact::print(out, r)?;
    if let Some(st) = &r.stability {
        match st.conjugate_point {
            None => writeln!(out, "  stability    stable (no conjugate point)")?,
            Some(s) => writeln!(
                out,
                "  stability    UNSTABLE: conjugate point at arc length {s:.6}"
            )?,
        }
    }
    let spacing = match spacing {
        Spacing::UniformX => "uniform in x",
        Spacing::UniformArcLength => "uniform in arc length",
    };
    writeln!(out, "  {} points, {spacing}, local frame:", r.points.len())?;
    writeln!(out, "  {:>20} {:>20}", "x", "y")?;
    for [x, y] in &r.points {
        writeln!(out, "  {x:>20.15} {y:>20.15}")?;
    }
    Ok(())
}
