//! Koh and Liu's Fig. 10(b): 11 modules on the extensible Koh-Liu beam with
//! `delta_F / L = 0.2` and end slope `phi_F = 2.0`, `L = 1`.
//!
//! Convention: the paper measures deflections downward (`delta_F = -delta`,
//! `phi_F = -tan(phi)`, SCENES.md), so in our local frame (y up) the beam is
//! `delta = -0.2`, `phi = -atan(2.0)` (about -63.43 degrees). The upward mirror image
//! (`delta = 0.2`, `phi = atan 2`) has the same joints with y and every angle negated.
//!
//! Run: `cargo run --release --example fig10b`

use beam::{Beam, BeamModel};
use chainfit::{BeamCurve, Curve, fit_to_end};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (delta, phi) = (-0.2, -(2.0_f64).atan());
    let beam = BeamCurve::new(Beam::new(BeamModel::KohLiu, 1.0, true)?.shape(delta, phi)?);
    let fit = fit_to_end(&beam, 11)?;
    let chain = &fit.chain;
    println!("Fig. 10(b): Koh-Liu beam, extensible, L = 1, delta = {delta}, phi = {phi:.6} rad");
    println!(
        "arc length {:.12}, module length {:.12} (chain {:.12}), {} chains laid, {:?}",
        beam.arc_length(),
        chain.module_length(),
        chain.module_length() * 11.0,
        fit.iterations,
        fit.certification
    );
    println!(" k        u            x              y         angle (deg)  heading (deg)");
    for (k, (p, u)) in chain.joints().iter().zip(chain.joint_params()).enumerate() {
        let (angle, heading) = if k < chain.modules() {
            (
                format!("{:12.6}", chain.joint_angles()[k].to_degrees()),
                format!("{:12.6}", chain.headings()[k].to_degrees()),
            )
        } else {
            (String::new(), String::new())
        };
        println!(
            "{k:2} {u:12.9} {:14.10} {:14.10} {angle} {heading}",
            p.x, p.y
        );
    }
    let e = fit.end_error;
    println!(
        "end effector ({:.12}, {:.12}) heading {:.6} deg; error dx {:.2e} dy {:.2e} dheading {:.6} deg",
        chain.end_effector().position.x,
        chain.end_effector().position.y,
        chain.end_effector().heading.to_degrees(),
        e.dx,
        e.dy,
        e.dheading.to_degrees()
    );
    Ok(())
}
