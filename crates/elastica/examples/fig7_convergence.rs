//! Fig. 7 of the paper: the discrete curvature-energy minimiser (Eqs. 36-37) converging to
//! the held elastica as the node count grows. `cargo run --release --example fig7_convergence`
use std::f64::consts::FRAC_PI_3;

use elastica::{BeamModel, DiscreteEnds, NullSpaceBeam, analytic_held, discrete_refinement, held};
use nalgebra::Point2;

fn seed_angles(beam: &NullSpaceBeam, nodes: usize) -> Vec<f64> {
    let pts = beam.points_by_arc_length(nodes).expect("points");
    pts.windows(2)
        .map(|w| (w[1].y - w[0].y).atan2(w[1].x - w[0].x))
        .collect()
}

fn main() {
    println!(
        "Fig. 7 (length 1, EI 1, clamp at the origin along +x). Lines: A = (0.88, 0.4), B = (0.67, 0.7)."
    );
    println!(
        "phi_F = pi/3 read as the end SLOPE (the paper's Eq. 37: tan phi = pi/3, phi = {:.6} rad) and, second, as the end ANGLE.\n",
        FRAC_PI_3.atan()
    );
    for (conv, phi) in [
        ("slope tan(phi) = pi/3", FRAC_PI_3.atan()),
        ("angle phi = pi/3", FRAC_PI_3),
    ] {
        for (line, x, y) in [("A", 0.88, 0.4), ("B", 0.67, 0.7)] {
            let (exact, seed_kind) = held(1.0, x, y, phi, 2).expect("held elastica");
            let ce = exact.curvature_energy();
            let eq18 = NullSpaceBeam::new(BeamModel::KohLiu, x, y, phi.tan(), 0.0).unwrap();
            let ah = analytic_held(1.0, x, y, phi);
            println!(
                "== line {line}, {conv}: held elastica CE = {ce:.6} (stable: {}, seed {:?}); Eq. 18 (span {x}) CE = {:.6}, arc {:.6}; analytic held: {}",
                exact.stability().unwrap().is_stable(),
                seed_kind,
                eq18.curvature_energy(),
                eq18.arc_length(),
                match &ah {
                    Ok(b) => format!("lambda {:.6}, CE {:.6}", b.lambda(), b.curvature_energy()),
                    Err(e) => format!("none ({e})"),
                }
            );
            let seed_beam = ah.clone().unwrap_or(eq18);
            for ends in [DiscreteEnds::Segments, DiscreteEnds::Nodes] {
                println!("  ends = {ends:?}");
                println!(
                    "  {:>6} {:>12} {:>11} {:>6} {:>11} {:>6} {:>5}",
                    "N", "E_N", "|E_N - CE|", "rate", "max dist", "rate", "iter"
                );
                let (mut pe, mut pd) = (f64::NAN, f64::NAN);
                for k in 3..=11 {
                    let n = 1usize << k;
                    let seed = seed_angles(&seed_beam, n);
                    let c = match discrete_refinement(1.0, Point2::new(x, y), phi, n, ends, &seed) {
                        Ok(c) => c,
                        Err(e) => {
                            println!("  {n:>6} {e}");
                            continue;
                        }
                    };
                    let h = 1.0 / (n - 1) as f64;
                    let dist = c
                        .nodes
                        .iter()
                        .enumerate()
                        .map(|(i, p)| (p - exact.at(i as f64 * h).position).norm())
                        .fold(0.0, f64::max);
                    let de = (c.energy - ce).abs();
                    let re = if pe.is_nan() {
                        String::from("")
                    } else {
                        format!("{:.2}", (pe / de).log2())
                    };
                    let rd = if pd.is_nan() {
                        String::from("")
                    } else {
                        format!("{:.2}", (pd / dist).log2())
                    };
                    println!(
                        "  {:>6} {:>12.8} {:>11.3e} {:>6} {:>11.3e} {:>6} {:>5}",
                        n, c.energy, de, re, dist, rd, c.iterations
                    );
                    pe = de;
                    pd = dist;
                }
            }
        }
    }
    println!(
        "\nrate = log2 of the error ratio between N and 2N (segments halve: 1 = first order, 2 = second order)."
    );
}
