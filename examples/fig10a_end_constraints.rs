//! The paper's Fig. 10(a): optimal curves for various end constraints. The span is fixed
//! (L = 1) and the object is extensible, so each curve's length follows from its end
//! deflection and slope (the paper's "length automatically adjusted", Eq. 20).
//!
//! On each Koh-Liu curve a hyper-redundant robot of 11 equal modules is fitted (module
//! length chosen so the last joint is the free end), as the paper's figure shows.
//!
//! Prints the arc length and curvature energy of every curve for both models, the robot's
//! module length and largest joint angle, and writes `fig10a_end_constraints.rrd` (or the
//! path given as the first argument): one entity per curve,
//! `world/<model>/phi_<phi>/delta_<delta>`, and per robot `.../chain`.
//!
//! Fig. 10(b) (phi_F = 2.0, read as a slope and as an angle) is
//! `examples/fig10b_hyper_redundant.rs`.
//!
//! Run: `cargo run --release --example fig10a_end_constraints [-- OUT.rrd]`

use std::path::PathBuf;

use beamplan::beam::{Beam, BeamModel, Spacing};
use beamplan::model::BeamCurve;
use beamplan::output::recording::{Recording, how_to_open};
use chainfit::fit_to_end;

const MODULES: usize = 11;

const DELTAS: [f64; 5] = [-0.4, -0.2, 0.0, 0.2, 0.4];
const PHIS: [f64; 5] = [-1.0, -0.5, 0.0, 0.7, 1.4];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args_os().nth(1).map_or_else(
        || PathBuf::from("fig10a_end_constraints.rrd"),
        PathBuf::from,
    );
    let recording = Recording::create(&path)?;
    let rec = recording.stream();
    // The viewer's 2D views point y down; the paper's y points up.
    rec.log_static("world", &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]))?;
    println!("Fig. 10(a): extensible optimal curves, span L = 1; arc length s and energy CE");
    println!(
        "{:>6} {:>6} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}",
        "dF/L", "phiF", "s koh-liu", "s cubic", "CE koh-liu", "CE cubic", "module", "max joint"
    );
    for phi in PHIS {
        for delta in DELTAS {
            let mut row = Vec::new();
            let mut robot = String::new();
            for model in BeamModel::ALL {
                let shape = Beam::new(model, 1.0, true)?.shape(delta, phi)?;
                row.push((shape.arc_length(), shape.curvature_energy()));
                let points = shape.points(101, Spacing::UniformArcLength)?;
                let entity = format!("world/{}/phi_{phi:+.1}/delta_{delta:+.1}", model.name());
                rec.log_static(
                    entity.as_str(),
                    &rerun::LineStrips2D::new([points.iter().map(|p| [p.x as f32, p.y as f32])])
                        .with_labels([format!("dF/L {delta:+.1}, phiF {phi:+.1}")]),
                )?;
                if model == BeamModel::KohLiu {
                    // A steep curve that dips back can have no exact fit: a first crossing
                    // jumps past the free end as the module length grows (chainfit's NOTES).
                    robot = match fit_to_end(&BeamCurve::new(shape), MODULES) {
                        Ok(fit) => {
                            let chain = fit.chain;
                            let joints = chain.joints().iter().map(|p| [p.x as f32, p.y as f32]);
                            rec.log_static(
                                format!("{entity}/chain"),
                                &rerun::LineStrips2D::new([joints]),
                            )?;
                            let largest = chain
                                .joint_angles()
                                .iter()
                                .fold(0.0f64, |m, a| m.max(a.abs()));
                            format!(
                                "{:>10.6} {:>8.2} deg",
                                chain.module_length(),
                                largest.to_degrees()
                            )
                        }
                        Err(chainfit::FitError::NoExactFit { .. }) => {
                            format!("{:>21}", "no exact fit")
                        }
                        Err(e) => return Err(e.into()),
                    };
                }
            }
            println!(
                "{delta:>6.1} {phi:>6.1} {:>10.5} {:>10.5} {:>10.5} {:>10.5} {robot}",
                row[0].0, row[1].0, row[0].1, row[1].1
            );
        }
    }
    recording.finish_alone()?;
    println!("{}", how_to_open(&path));
    Ok(())
}
