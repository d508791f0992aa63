//! Fig. 6 of the paper: the end-loaded cantilever (unit length and EI, vertical tip force
//! down) against the models. `cargo run --release --example fig6_table`
use elastica::cantilever::{
    bisshopp_drucker_from_angle, paper_error, prb_from_angle, prb_from_load,
};
use elastica::{BeamModel, NullSpaceBeam, SlopeConvention, free_end};
use nalgebra::Point2;

fn main() {
    println!(
        "Exact tip: Bisshopp-Drucker (elliptic integrals). Every model is fed the exact tip's"
    );
    println!(
        "delta = y_tip and tip angle phi (phi < 0: turned down); the beams (constant length 1)"
    );
    println!("read phi as the end slope tan(phi) ('tan') or as phi itself ('ang', the paper's");
    println!("small-angle reading); their tip is (span, delta). PRB (gamma 0.85, c_theta 1.2385):");
    println!("'PRB-a' driven by the exact tip angle (Theta = phi / c_theta), 'PRB-P' by the load");
    println!("(K_Theta = 2.65: K_Theta Theta = alpha^2 cos Theta).\n");
    println!("Tip positions (x; y where it differs from the exact one)");
    println!(
        "{:>4} {:>8} {:>10} {:>10} {:>9} {:>8} {:>8} {:>8} {:>8} {:>17} {:>17}",
        "deg",
        "alpha^2",
        "BD x",
        "BD y",
        "|el-BD|",
        "KL tan",
        "KL ang",
        "cub tan",
        "cub ang",
        "PRB-a (x, y)",
        "PRB-P (x, y)"
    );
    let mut rows = Vec::new();
    for deg in (5..=80).step_by(5) {
        let exact = bisshopp_drucker_from_angle((deg as f64).to_radians()).unwrap();
        let (d, phi) = (exact.tip.y, exact.tip_angle);
        let el = free_end(1.0, d, phi, 64).unwrap();
        let el_err = (el.tip() - exact.tip).norm();
        let beam = |m, c: SlopeConvention| {
            let b = NullSpaceBeam::inextensible(m, 1.0, d, c.slope(phi)).unwrap();
            Point2::new(b.span(), d)
        };
        let models = [
            beam(BeamModel::KohLiu, SlopeConvention::Tangent),
            beam(BeamModel::KohLiu, SlopeConvention::Angle),
            beam(BeamModel::Cubic, SlopeConvention::Tangent),
            beam(BeamModel::Cubic, SlopeConvention::Angle),
            prb_from_angle(-phi).unwrap().tip,
            prb_from_load(exact.alpha2).unwrap().tip,
            Point2::new(1.0, d),
        ];
        println!(
            "{:>4} {:>8.4} {:>10.7} {:>10.7} {:>9.1e} {:>8.5} {:>8.5} {:>8.5} {:>8.5} {:>8.5},{:>8.5} {:>8.5},{:>8.5}",
            deg,
            exact.alpha2,
            exact.tip.x,
            exact.tip.y,
            el_err,
            models[0].x,
            models[1].x,
            models[2].x,
            models[3].x,
            models[4].x,
            models[4].y,
            models[5].x,
            models[5].y
        );
        rows.push((deg, exact.tip, models));
    }
    println!(
        "\nErrors in the sense of Eqs. 33-35 (relative to delta_r = |(1 - a, b)|, the exact tip's"
    );
    println!(
        "displacement): scalar = |delta_r - delta_o| / delta_r, vector = |tip_r - tip_o| / delta_r"
    );
    println!(
        "'no short.': any beam fed delta with its span kept at the length (no flexural shortening):"
    );
    println!("tip (1, delta); shown to explain larger error curves.");
    println!(
        "{:>4} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15}",
        "deg", "KL tan", "KL ang", "cub tan", "cub ang", "PRB-a", "PRB-P", "no short."
    );
    println!("{:>4} {}", "", "  scalar vector".repeat(7));
    for (deg, tip, models) in rows {
        let cells: Vec<String> = models
            .iter()
            .map(|m| {
                let (s, v) = paper_error(tip, *m);
                format!("{s:>7.4} {v:>7.4}")
            })
            .collect();
        println!("{deg:>4} {}", cells.join(" "));
    }
}
