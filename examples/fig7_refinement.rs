//! The paper's refinement (Eqs. 36-37, Fig. 7): the discrete curvature energy of an N-node
//! polyline of fixed length 1 with both ends prescribed (clamp at the origin along +x, the
//! end at line A = (0.88, 0.4) or line B = (0.67, 0.7) with `phi_F = pi/3`), minimised
//! from an analytic beam as the seed (points equally spaced in arc length), against the
//! exact held elastica as N grows. The seed is the analytic held beam (Eq. 13 with its
//! lambda chosen so the arc length is 1) where it exists, else this project's Koh-Liu
//! beam (Eq. 18 at the line's span): from Eq. 18, line B with the slope reading does not
//! converge (Newton's steps blow up), so the seed matters.
//!
//! `phi_F = pi/3` is read as the end slope (the paper's Eq. 37, `tan phi = pi/3`) and as
//! the end angle. Prints E_N, its error against the elastica's CE, the largest node
//! distance to the elastica and the observed orders; writes `fig7_refinement.rrd` (or the
//! path given as the first argument): the elastica, the seed beam and every refined
//! polyline on the `nodes` timeline, under `world/<reading>/<line>`.
//!
//! Run: `cargo run --release --example fig7_refinement [-- OUT.rrd]`

use std::f64::consts::FRAC_PI_3;
use std::path::PathBuf;

use beamplan::beam::{Beam, BeamModel, Spacing};
use beamplan::output::recording::{Recording, how_to_open};
use elastica::{DiscreteEnds, analytic_held, discrete_refinement, held};
use nalgebra::Point2;

fn strip(points: &[Point2<f64>]) -> rerun::LineStrips2D {
    rerun::LineStrips2D::new([points.iter().map(|p| [p.x as f32, p.y as f32])])
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("fig7_refinement.rrd"), PathBuf::from);
    let recording = Recording::create(&path)?;
    let rec = recording.stream();
    rec.log_static("world", &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]))?;
    println!(
        "Fig. 7: length 1, clamp at the origin along +x; discrete minimiser (Eq. 36-37, the paper's end segments) vs the held elastica"
    );
    for (reading, phi) in [("slope", FRAC_PI_3.atan()), ("angle", FRAC_PI_3)] {
        for (line, x, y) in [("A", 0.88, 0.4), ("B", 0.67, 0.7)] {
            let entity = format!("world/{reading}/{line}");
            let (exact, _) = held(1.0, x, y, phi, 2)?;
            let ce = exact.curvature_energy();
            let beam = Beam::new(BeamModel::KohLiu, x, true)?.shape(y, phi)?;
            let held_beam = analytic_held(1.0, x, y, phi).ok();
            // Seed points: equal arc length along the chosen analytic beam.
            let seed_points = |n: usize| match &held_beam {
                Some(b) => b
                    .points_by_arc_length(n)
                    .map_err(Box::<dyn std::error::Error>::from),
                None => Ok(beam.points(n, Spacing::UniformArcLength)?),
            };
            rec.log_static(format!("{entity}/elastica"), &strip(exact.points()))?;
            rec.log_static(format!("{entity}/seed_beam"), &strip(&seed_points(200)?))?;
            let seed_name = match &held_beam {
                Some(b) => format!(
                    "analytic held beam (lambda {:.6}, CE {:.6})",
                    b.lambda(),
                    b.curvature_energy()
                ),
                None => "Eq. 18 (no analytic held beam of length 1 here)".to_string(),
            };
            println!(
                "\nline {line}, phi_F = pi/3 as the end {reading} (phi = {phi:.6} rad): elastica CE {ce:.6} (stable: {}); Eq. 18 at span {x}: CE {:.6}, arc length {:.6}; seed: {seed_name}",
                exact.stability()?.is_stable(),
                beam.curvature_energy(),
                beam.arc_length()
            );
            println!(
                "{:>6} {:>12} {:>11} {:>6} {:>11} {:>6}",
                "N", "E_N", "|E_N - CE|", "order", "max dist", "order"
            );
            let mut previous: Option<(f64, f64)> = None;
            for k in 3..=10 {
                let n = 1usize << k;
                // The seed's segment angles: chords of the beam at equal arc length (Eq. 18
                // is not of length 1; the refinement imposes it).
                let seed: Vec<f64> = seed_points(n)?
                    .windows(2)
                    .map(|w| (w[1].y - w[0].y).atan2(w[1].x - w[0].x))
                    .collect();
                let curve = discrete_refinement(
                    1.0,
                    Point2::new(x, y),
                    phi,
                    n,
                    DiscreteEnds::Segments,
                    &seed,
                );
                let curve = match curve {
                    Ok(curve) => curve,
                    Err(e) => {
                        println!("{n:>6} no minimiser found: {e}");
                        continue;
                    }
                };
                let h = 1.0 / (n - 1) as f64;
                let dist = curve
                    .nodes
                    .iter()
                    .enumerate()
                    .map(|(i, p)| (p - exact.at(i as f64 * h).position).norm())
                    .fold(0.0, f64::max);
                let error = (curve.energy - ce).abs();
                let order = |before: f64, now: f64| format!("{:.2}", (before / now).log2());
                let (oe, od) = previous.map_or((String::new(), String::new()), |(pe, pd)| {
                    (order(pe, error), order(pd, dist))
                });
                println!(
                    "{n:>6} {:>12.8} {error:>11.3e} {oe:>6} {dist:>11.3e} {od:>6}",
                    curve.energy
                );
                rec.set_time_sequence("nodes", n as i64);
                rec.log(format!("{entity}/refined"), &strip(&curve.nodes))?;
                previous = Some((error, dist));
            }
        }
    }
    println!(
        "\norder: log2 of the error ratio from N/2 to N nodes (1 = first order in the node spacing)"
    );
    recording.finish_alone()?;
    println!("\n{}", how_to_open(&path));
    Ok(())
}
