//! The paper's Fig. 5: a unit cantilever (EI = 1) under an end moment M0 and an end force
//! P, M0 = P in {0.05, 0.1, 0.15, 0.2}. Eq. (32) gives the exact small-deflection curve;
//! both beam models are fed its end deflection and slope (extensible, span L = 1, as the
//! paper notes the free end does not move horizontally at these loads).
//!
//! Prints the table and writes `fig5_small_deflection.rrd` (or the path given as the
//! first argument) with the three families of curves.
//!
//! Run: `cargo run --release --example fig5_small_deflection [-- OUT.rrd]`

use std::path::PathBuf;

use beamplan::beam::{Beam, BeamModel, Spacing};
use beamplan::output::recording::{Recording, how_to_open};

const LOADS: [f64; 4] = [0.05, 0.1, 0.15, 0.2];
const SAMPLES: usize = 201;

/// Eq. (32) with L = EI = 1 and M0 = P = `load`: `v(x)`.
fn eq32(load: f64, x: f64) -> f64 {
    -load * x * x / 2.0 - load * x * x * (3.0 - x) / 6.0
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("fig5_small_deflection.rrd"), PathBuf::from);
    let recording = Recording::create(&path)?;
    let rec = recording.stream();

    println!("Fig. 5: cantilever with M0 = P at the free end (L = EI = 1)");
    println!(
        "{:>6} {:>9} {:>9} {:>14} {:>14} {:>12} {:>12}",
        "M0=P", "dF/L", "phiF", "max|KL-Eq32|", "max|cub-Eq32|", "CE koh-liu", "CE cubic"
    );
    for load in LOADS {
        let delta = eq32(load, 1.0);
        let slope = -1.5 * load; // v'(1) of Eq. (32)
        let mut row = Vec::new();
        for model in BeamModel::ALL {
            let shape = Beam::new(model, 1.0, true)?.shape(delta, slope.atan())?;
            let points = shape.points(SAMPLES, Spacing::UniformX)?;
            let deviation = points
                .iter()
                .map(|p| (p.y - eq32(load, p.x)).abs())
                .fold(0.0, f64::max);
            row.push((deviation, shape.curvature_energy()));
            rec.log_static(
                format!("fig5/{model}/load_{load}"),
                &rerun::LineStrips2D::new([points.iter().map(|p| [p.x as f32, p.y as f32])])
                    .with_labels([format!("{model} M0=P={load}")]),
            )?;
        }
        let exact = (0..SAMPLES).map(|i| {
            let x = i as f64 / (SAMPLES - 1) as f64;
            [x as f32, eq32(load, x) as f32]
        });
        rec.log_static(
            format!("fig5/eq32/load_{load}"),
            &rerun::Points2D::new(exact.step_by(10)).with_radii([0.004]),
        )?;
        println!(
            "{load:>6} {:>9.4} {:>9.4} {:>14.3e} {:>14.3e} {:>12.6} {:>12.6}",
            -delta, -slope, row[0].0, row[1].0, row[0].1, row[1].1
        );
    }
    recording.finish_alone()?;
    println!("{}", how_to_open(&path));
    Ok(())
}
