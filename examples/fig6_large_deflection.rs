//! The paper's Fig. 6: an end-loaded cantilever (vertical tip force P down, unit length
//! and EI, `alpha^2 = P L^2 / EI`) for tip angles 5 to 80 deg, by
//! * the Bisshopp-Drucker closed form (elliptic integrals): the exact tip;
//! * this project's elastica model, fed the exact tip's `delta` and tip angle;
//! * both analytic beams of constant length, fed the same `delta` and the tip angle read
//!   two ways: as the angle (`tan phi` the slope, "tan") and, as the paper's
//!   small-deflection reading does, as the slope itself ("ang");
//! * the pseudo-rigid-body model (gamma = 0.85, c_theta = 1.2385), driven by the exact tip
//!   angle ("PRB-a") or by the load ("PRB-P", K_Theta = 2.65).
//!
//! Prints the tip positions and the errors of Eqs. 33-35 (scalar and vector, relative to
//! the exact tip's displacement `|(1 - x, y)|`), and writes `fig6_large_deflection.rrd`
//! (or the path given as the first argument): every model's curve on the `tip_angle_deg`
//! timeline, under `world/<model>`.
//!
//! Run: `cargo run --release --example fig6_large_deflection [-- OUT.rrd]`

use std::path::PathBuf;

use beamplan::beam::{Beam, BeamModel, Spacing};
use beamplan::output::recording::{Recording, how_to_open};
use elastica::cantilever::{
    bisshopp_drucker_from_angle, paper_error, prb_from_angle, prb_from_load,
};
use elastica::free_end;
use nalgebra::Point2;

fn strip(points: &[Point2<f64>]) -> rerun::LineStrips2D {
    rerun::LineStrips2D::new([points.iter().map(|p| [p.x as f32, p.y as f32])])
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("fig6_large_deflection.rrd"), PathBuf::from);
    let recording = Recording::create(&path)?;
    let rec = recording.stream();
    rec.log_static("world", &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]))?;
    let names = ["KL tan", "KL ang", "cub tan", "cub ang", "PRB-a", "PRB-P"];
    println!("Fig. 6: end-loaded cantilever, unit length and EI; tip x (and y where it differs)");
    println!(
        "{:>4} {:>7} {:>10} {:>10} {:>8} {:>8} {:>8} {:>8} {:>8} {:>17} {:>17}",
        "deg",
        "alpha^2",
        "exact x",
        "exact y",
        "|el-ex|",
        names[0],
        names[1],
        names[2],
        names[3],
        names[4],
        names[5]
    );
    let mut errors = Vec::new();
    for deg in (5..=80).step_by(5) {
        rec.set_time_sequence("tip_angle_deg", deg as i64);
        let exact = bisshopp_drucker_from_angle((deg as f64).to_radians())?;
        let (delta, angle) = (exact.tip.y, exact.tip_angle);
        let rod = free_end(1.0, delta, angle, 64)?;
        rec.log("world/elastica", &strip(rod.points()))?;
        let mut tips = Vec::new();
        for (model, name) in [(BeamModel::KohLiu, "koh-liu"), (BeamModel::Cubic, "cubic")] {
            let beam = Beam::new(model, 1.0, false)?;
            // "tan": phi is the tip angle; "ang": the tip angle is taken as the slope.
            for (reading, phi) in [("tan", angle), ("ang", angle.atan())] {
                let shape = beam.shape(delta, phi)?;
                let points = shape.points(64, Spacing::UniformArcLength)?;
                rec.log(format!("world/{name}_{reading}"), &strip(&points))?;
                tips.push(Point2::new(shape.span(), delta));
            }
        }
        let prb_a = prb_from_angle(-angle)?.tip;
        let prb_p = prb_from_load(exact.alpha2)?.tip;
        for (name, tip) in [("prb_angle", prb_a), ("prb_load", prb_p)] {
            // The PRB model: a rigid link of (1 - gamma) L, a pivot, and a link to the tip.
            let pivot = Point2::new(1.0 - 0.85, 0.0);
            rec.log(
                format!("world/{name}"),
                &strip(&[Point2::origin(), pivot, tip]),
            )?;
        }
        tips.extend([prb_a, prb_p]);
        println!(
            "{deg:>4} {:>7.4} {:>10.7} {:>10.7} {:>8.1e} {:>8.5} {:>8.5} {:>8.5} {:>8.5} {:>8.5},{:>8.5} {:>8.5},{:>8.5}",
            exact.alpha2,
            exact.tip.x,
            exact.tip.y,
            (rod.tip() - exact.tip).norm(),
            tips[0].x,
            tips[1].x,
            tips[2].x,
            tips[3].x,
            prb_a.x,
            prb_a.y,
            prb_p.x,
            prb_p.y
        );
        errors.push((
            deg,
            tips.iter()
                .map(|t| paper_error(exact.tip, *t))
                .collect::<Vec<_>>(),
        ));
    }
    println!("\nEqs. 33-35 errors, scalar / vector (relative to the exact tip's displacement)");
    println!(
        "{:>4} {}",
        "deg",
        names.map(|n| format!("{n:>15}")).join(" ")
    );
    for (deg, row) in errors {
        let cells: Vec<String> = row
            .iter()
            .map(|(s, v)| format!("{s:>7.4} {v:>7.4}"))
            .collect();
        println!("{deg:>4} {}", cells.join(" "));
    }
    recording.finish_alone()?;
    println!("\n{}", how_to_open(&path));
    Ok(())
}
