//! The paper's Fig. 10(b): a planar hyper-redundant robot of 11 equal modules fitted onto
//! the optimal curve with `delta_F / L = 0.2`, `phi_F = 2.0`, `L = 1` (Andersson's
//! fitting: each joint on the curve a module length from the last, the module length
//! chosen so that the last joint is the free end).
//!
//! Two readings of `phi_F = 2.0`, both drawn:
//! * the paper's small-deflection reading, `phi_F` the end *slope* (`tan phi = 2.0`, 63.4
//!   deg): the extensible Koh-Liu beam of span 1 (the one the paper draws) and the cubic;
//! * `phi_F` the end *angle*, 2.0 rad (114.6 deg, beyond a quarter turn, not a graph over
//!   x): the free-end elastica of length 1, the only model that has it.
//!
//! The paper measures deflection downward (`delta_F = -delta`), so the curves are
//! `delta = -0.2` with `phi = -atan 2` or `phi = -2.0` in our frame (y up).
//!
//! Prints each chain's joints and angles and writes `fig10b_hyper_redundant.rrd` (or the
//! path given as the first argument): `world/<reading>/curve`, `.../chain`, `.../joints`.
//!
//! Run: `cargo run --release --example fig10b_hyper_redundant [-- OUT.rrd]`

use std::path::PathBuf;

use beamplan::model::{ModelKind, ObjectDescription, ObjectModel, ShapeModel};
use beamplan::output::recording::{Recording, how_to_open};
use beamplan::space::Config;
use chainfit::fit_to_end;

const MODULES: usize = 11;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args_os().nth(1).map_or_else(
        || PathBuf::from("fig10b_hyper_redundant.rrd"),
        PathBuf::from,
    );
    let recording = Recording::create(&path)?;
    let rec = recording.stream();
    // The viewer's 2D views point y down; the paper's y points up.
    rec.log_static("world", &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]))?;
    let readings = [
        ("slope/koh-liu", ModelKind::KohLiu, true, -(2.0f64).atan()),
        ("slope/cubic", ModelKind::Cubic, true, -(2.0f64).atan()),
        ("angle/elastica", ModelKind::Elastica, false, -2.0),
    ];
    println!("Fig. 10(b): {MODULES} modules, delta_F / L = 0.2, phi_F = 2.0, L = 1");
    for (name, kind, extensible, phi) in readings {
        let model = ObjectModel::new(&ObjectDescription {
            extensible,
            ..ObjectDescription::new(kind, 1.0)
        })?;
        let q = Config {
            x: 0.0,
            y: 0.0,
            theta: 0.0,
            span: 0.0,
            delta: -0.2,
            phi,
        };
        let curve = model.fitting_curve(&q)?;
        let fit = fit_to_end(&curve, MODULES)?;
        let chain = &fit.chain;
        println!(
            "\n{name}: phi = {phi:.6} rad, curve length {:.9}, module length {:.9}, energy CE {:.6}",
            chainfit::Curve::arc_length(&curve),
            chain.module_length(),
            model.energy(&q)?
        );
        println!("{:>3} {:>13} {:>13} {:>13}", "k", "x", "y", "angle (deg)");
        for (k, p) in chain.joints().iter().enumerate() {
            let angle = chain
                .joint_angles()
                .get(k)
                .map_or(String::new(), |a| format!("{:13.6}", a.to_degrees()));
            println!("{k:>3} {:13.9} {:13.9} {angle}", p.x, p.y);
        }
        let e = fit.end_error;
        println!(
            "end error: dx {:.1e}, dy {:.1e}, heading {:.3} deg (the last chord against the end tangent)",
            e.dx,
            e.dy,
            e.dheading.to_degrees()
        );
        let joints: Vec<[f32; 2]> = chain
            .joints()
            .iter()
            .map(|p| [p.x as f32, p.y as f32])
            .collect();
        let points = model.curve(&q, 201)?;
        rec.log_static(
            format!("world/{name}/curve"),
            &rerun::LineStrips2D::new([points.iter().map(|p| [p.x as f32, p.y as f32])]),
        )?;
        rec.log_static(
            format!("world/{name}/chain"),
            &rerun::LineStrips2D::new([joints.clone()])
                .with_labels([format!("{name}: {MODULES} modules")]),
        )?;
        rec.log_static(
            format!("world/{name}/joints"),
            &rerun::Points2D::new(joints).with_radii([0.008]),
        )?;
    }
    recording.finish_alone()?;
    println!("\n{}", how_to_open(&path));
    Ok(())
}
