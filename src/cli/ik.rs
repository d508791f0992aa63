//! `beamplan ik`: a chain of equal rigid modules fitted onto the optimal curve
//! (Andersson's fitting, as the paper's Fig. 10): inverse kinematics of a planar
//! hyper-redundant robot.

use std::io::Write;
use std::process::ExitCode;

use chainfit::{Curve, Fit, FitOptions, JointLimit, LimitViolation, ModuleLength, Overrun, Reach};
use clap::Args;
use serde::Serialize;

use super::CliError;
use crate::model::{ModelKind, ObjectDescription, ObjectModel};
use crate::num::Num;
use crate::space::Config;

/// Points the elastica is solved at (its branch following depends on the count; the
/// scenes' default).
const ELASTICA_SAMPLES: usize = 64;
/// How close (relative to the length) the end of an object of fixed length must come to
/// a target's x.
const REACH_TOLERANCE: f64 = 1e-9;

#[derive(Debug, Args)]
pub struct IkArgs {
    /// Modules of the chain (1 to 100000).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=100_000))]
    modules: u64,
    /// Lateral position of the curve's free end (with --phi).
    #[arg(long, allow_hyphen_values = true)]
    delta: Option<f64>,
    /// Tangent angle of the curve's free end, radians (with --delta).
    #[arg(long, allow_hyphen_values = true)]
    phi: Option<f64>,
    /// The end effector's target pose X,Y,HEADING relative to the base, instead of --delta
    /// and --phi: the curve ending at (X, Y) with tangent angle HEADING (with --extensible
    /// the span is X; otherwise X must be where an object of --length ends).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y,HEADING")]
    target: Option<String>,
    /// Arc length of the curve (its span with --extensible).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    length: f64,
    /// The curve's model: koh-liu, cubic or elastica.
    #[arg(long, default_value = "koh-liu")]
    model: ModelKind,
    /// Take --length as the span (the beam models).
    #[arg(long)]
    extensible: bool,
    /// The modules' length; by default the one that puts the last joint on the free end.
    #[arg(long, allow_hyphen_values = true)]
    module_length: Option<f64>,
    /// Joint limit, radians: every relative joint angle within [-B, B]; a chain beyond it
    /// is reported and exits with 1.
    #[arg(long, allow_hyphen_values = true, value_name = "B")]
    joint_limit: Option<f64>,
    /// Print one JSON object instead of the readable report.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct IkReport {
    model: &'static str,
    /// The curve's free end `[delta, phi]` and span.
    delta: f64,
    phi: f64,
    span: f64,
    modules: usize,
    module_length: f64,
    /// N + 1 joints `[x, y]` from the base, in the curve's local frame.
    joints: Vec<[f64; 2]>,
    /// N relative angles: the first against the base's +x, each next against the module
    /// before.
    joint_angles: Vec<f64>,
    /// `[dx, dy, dheading]` of the end effector against the curve's free end.
    end_error: [f64; 3],
    end_effector: [f64; 3],
    /// "at-end", "short" (the chain ends before the free end) or "overrun" (its last
    /// joints are on the end tangent's extension).
    reach: &'static str,
    /// Joints beyond `--joint-limit` (empty without one).
    limit_violations: Vec<Violation>,
}

#[derive(Serialize)]
struct Violation {
    joint: usize,
    angle: f64,
    excess: f64,
}

fn error(flags: &str, message: impl ToString) -> CliError {
    CliError::Flags(flags.to_string(), message.to_string())
}

/// The curve's end conditions from the flags: `(delta, phi, the flags that gave them, a
/// target x to reach)`.
fn end_conditions(args: &IkArgs) -> Result<(f64, f64, String, Option<f64>), CliError> {
    match (&args.target, args.delta, args.phi) {
        (Some(target), None, None) => {
            let flags = format!("--target {target}");
            let numbers: Vec<f64> = target
                .split(',')
                .map(|v| v.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|e| error(&flags, format!("{e}: give X,Y,HEADING")))?;
            let [x, y, heading] = numbers[..] else {
                return Err(error(&flags, "give three numbers X,Y,HEADING"));
            };
            if let Some((name, v)) = [("X", x), ("Y", y), ("HEADING", heading)]
                .into_iter()
                .find(|(_, v)| !v.is_finite())
            {
                return Err(error(
                    &flags,
                    format!("{name} is {}: give finite numbers", Num(v)),
                ));
            }
            Ok((y, heading, flags, Some(x)))
        }
        (None, Some(delta), Some(phi)) => Ok((
            delta,
            phi,
            format!("--delta {} --phi {}", Num(delta), Num(phi)),
            None,
        )),
        _ => Err(error(
            "--delta, --phi, --target",
            "give either --delta and --phi, or --target X,Y,HEADING",
        )),
    }
}

pub fn run(args: &IkArgs) -> Result<ExitCode, CliError> {
    let limit = match args.joint_limit {
        None => None,
        Some(b) if b > 0.0 && b <= std::f64::consts::PI => Some(
            JointLimit::symmetric(b).map_err(|e| error(&format!("--joint-limit {}", Num(b)), e))?,
        ),
        Some(b) => {
            return Err(error(
                &format!("--joint-limit {}", Num(b)),
                "give the largest joint angle in radians, 0 < B <= pi",
            ));
        }
    };
    let (delta, phi, flags, target_x) = end_conditions(args)?;
    let mut length = args.length;
    if let (Some(x), true) = (target_x, args.extensible) {
        if x <= 0.0 {
            return Err(error(
                &flags,
                format!(
                    "X = {}: the target must lie ahead of the base (X > 0)",
                    Num(x)
                ),
            ));
        }
        length = x;
    }
    let flags = format!("{flags} --length {} --model {}", Num(length), args.model);
    let shape_error = |e| CliError::ShapeFlags(flags.clone(), e);
    let model = ObjectModel::new(&ObjectDescription {
        extensible: args.extensible,
        samples: ELASTICA_SAMPLES,
        ..ObjectDescription::new(args.model, length)
    })
    .map_err(shape_error)?;
    let q = Config::from_array([0.0, 0.0, 0.0, delta, phi]);
    let curve = model.fitting_curve(&q).map_err(shape_error)?;
    let span = curve.point(1.0).x;
    if let (Some(x), false) = (target_x, args.extensible)
        && (span - x).abs() > REACH_TOLERANCE * length
    {
        return Err(error(
            &flags,
            format!(
                "out of reach: an object of length {} ending at lateral position {} with tangent angle {} ends at x = {}, not {} (give X = {}, or --extensible)",
                Num(length),
                Num(delta),
                Num(phi),
                Num(span),
                Num(x),
                Num(span)
            ),
        ));
    }
    let options = FitOptions {
        module_length: match args.module_length {
            None => ModuleLength::FitEnd,
            Some(l) => ModuleLength::Fixed(l),
        },
        overrun: Overrun::ExtendTangent,
    };
    let fit_flags = match args.module_length {
        None => format!("{flags} --modules {}", args.modules),
        Some(l) => format!(
            "{flags} --modules {} --module-length {}",
            args.modules,
            Num(l)
        ),
    };
    let fit = chainfit::fit_chain(&curve, args.modules as usize, options)
        .map_err(|e| error(&fit_flags, e))?;
    let violations = limit.map_or_else(Vec::new, |l| fit.chain.uniform_limit_violations(l));
    let report = report(args.model, (delta, phi, span), &fit, &violations);
    write(&report, args.json)?;
    if violations.is_empty() {
        Ok(ExitCode::SUCCESS)
    } else {
        super::note(format_args!(
            "beamplan: {} joint(s) beyond the limit {} rad (the first: joint {}, angle {:.6})",
            violations.len(),
            Num(args.joint_limit.unwrap_or_default()),
            violations[0].joint,
            violations[0].angle
        ))?;
        Ok(ExitCode::from(1))
    }
}

fn write(report: &IkReport, json: bool) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    if json {
        serde_json::to_writer(&mut out, report).map_err(std::io::Error::from)?;
        writeln!(out)?;
        out.flush()?;
        return Ok(());
    }
    writeln!(
        out,
        "{} modules of length {:.12} on the {} curve (delta {}, phi {}, span {:.12}); end effector at ({:.9}, {:.9}), heading {:.9} rad; {}",
        report.modules,
        report.module_length,
        report.model,
        report.delta,
        report.phi,
        report.span,
        report.end_effector[0],
        report.end_effector[1],
        report.end_effector[2],
        report.reach
    )?;
    writeln!(
        out,
        "end error against the free end: dx {:.3e}, dy {:.3e}, dheading {:.3e} rad",
        report.end_error[0], report.end_error[1], report.end_error[2]
    )?;
    writeln!(
        out,
        "{:>6} {:>16} {:>16} {:>16}",
        "joint", "x", "y", "angle"
    )?;
    for (i, [x, y]) in report.joints.iter().enumerate() {
        let angle = report
            .joint_angles
            .get(i)
            .map_or(String::new(), |a| format!("{a:16.9}"));
        writeln!(out, "{i:>6} {x:16.9} {y:16.9} {angle}")?;
    }
    out.flush()?;
    Ok(())
}

fn report(
    model: ModelKind,
    (delta, phi, span): (f64, f64, f64),
    fit: &Fit,
    violations: &[LimitViolation],
) -> IkReport {
    let chain = &fit.chain;
    let end = chain.end_effector();
    IkReport {
        model: model.name(),
        delta,
        phi,
        span,
        modules: chain.modules(),
        module_length: chain.module_length(),
        joints: chain.joints().iter().map(|p| [p.x, p.y]).collect(),
        joint_angles: chain.joint_angles().to_vec(),
        end_error: [fit.end_error.dx, fit.end_error.dy, fit.end_error.dheading],
        end_effector: [end.position.x, end.position.y, end.heading],
        reach: match fit.reach {
            Reach::AtEnd => "at-end",
            Reach::Short { .. } => "short",
            Reach::Overrun { .. } => "overrun",
        },
        limit_violations: violations
            .iter()
            .map(|v| Violation {
                joint: v.joint,
                angle: v.angle,
                excess: v.excess,
            })
            .collect(),
    }
}
