//! The paper's Fig. 8 (one roller support at (0.5, 0)) and Fig. 9 (supports at
//! (0.2, 0.03) and (0.6, -0.03)) with its delta_F and phi_F values: the beam through the
//! supports in the paper's Eq. 21 family ("fourier", Koh-Liu's) and as the clamped cubic
//! spline ("spline", the exact small-deflection optimum, cubic's), with each support's
//! reaction (per unit EI, + up on the object), the side an obstacle must be on to push
//! it, and the energies.
//!
//! Assumptions: extensible, L = 1; the paper measures deflections downward, so
//! `delta = -delta_F`, `tan phi = -phi_F`; supports are local (x from the clamp, y up).
//! The paper prints no numbers for these figures: the tables are ours.
//!
//! Writes `fig8_fig9_supports.rrd` (or the path given as the first argument): every curve
//! under `world/<figure>/<family>/<case>` and the supports under `world/<figure>/supports`.
//!
//! Run: `cargo run --release --example fig8_fig9_supports [-- OUT.rrd]`

use std::path::PathBuf;

use beamplan::output::recording::{Recording, how_to_open};
use beamplan_contacts::{Family, ObstacleSide, Shape, SupportedBeam};
use nalgebra::Point2;

/// (figure, supports, cases `(delta_F, phi_F)`)
type Figure = (&'static str, Vec<Point2<f64>>, Vec<(f64, f64)>);

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("fig8_fig9_supports.rrd"), PathBuf::from);
    let recording = Recording::create(&path)?;
    let rec = recording.stream();
    rec.log_static("world", &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]))?;
    let one = vec![Point2::new(0.5, 0.0)];
    let two = vec![Point2::new(0.2, 0.03), Point2::new(0.6, -0.03)];
    let figures: [Figure; 4] = [
        (
            "fig8a",
            one.clone(),
            [0.05, 0.0, -0.05, -0.1].map(|d| (d, 0.1)).to_vec(),
        ),
        (
            "fig8b",
            one,
            [-0.4, -0.2, 0.0, 0.2].map(|p| (0.1, p)).to_vec(),
        ),
        (
            "fig9a",
            two.clone(),
            [-0.04, -0.06, -0.08, -0.1].map(|d| (d, -0.1)).to_vec(),
        ),
        (
            "fig9b",
            two,
            [-0.4, -0.2, 0.0, 0.2].map(|p| (0.02, p)).to_vec(),
        ),
    ];
    for (name, supports, cases) in figures {
        rec.log_static(
            format!("world/{name}/supports"),
            &rerun::Points2D::new(supports.iter().map(|p| [p.x as f32, p.y as f32]))
                .with_radii([0.012]),
        )?;
        println!("\n{name}: supports {supports:?}");
        println!(
            "{:>8} {:>6} | {:>22} {:>8} {:>14} | {:>22} {:>8} {:>14}",
            "delta_F",
            "phi_F",
            "fourier reactions",
            "CE",
            "push from",
            "spline reactions",
            "CE",
            "push from"
        );
        for (delta_f, phi_f) in cases {
            let (delta, slope) = (-delta_f + 0.0, -phi_f + 0.0);
            let mut row = format!("{delta_f:>8} {phi_f:>6} |");
            for family in Family::ALL {
                let shape =
                    SupportedBeam::new(family, 1.0, true, &supports)?.shape(delta, slope.atan())?;
                let reactions: Vec<String> = shape
                    .reactions()
                    .iter()
                    .map(|r| format!("{r:.4}"))
                    .collect();
                let sides: Vec<&str> = shape
                    .reactions()
                    .iter()
                    .map(|&r| ObstacleSide::required_for(r).map_or("-", ObstacleSide::name))
                    .collect();
                row += &format!(
                    " {:>22} {:>8.4} {:>14} |",
                    reactions.join(", "),
                    shape.curvature_energy(),
                    sides.join(", ")
                );
                let points = shape.points(101)?;
                rec.log_static(
                    format!(
                        "world/{name}/{}/dF_{delta_f:+.2}_phiF_{phi_f:+.2}",
                        family.name()
                    ),
                    &rerun::LineStrips2D::new([points.iter().map(|p| [p.x as f32, p.y as f32])]),
                )?;
            }
            println!("{}", row.trim_end_matches(" |"));
        }
    }
    recording.finish_alone()?;
    println!("\n{}", how_to_open(&path));
    Ok(())
}
