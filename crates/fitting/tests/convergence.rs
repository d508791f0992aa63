//! End-effector error of a chain as long as the curve (l_m = arc / N): how it falls with N.
//!
//! Joints on the curve cover more arc than their chords, so a chain of total length equal
//! to the arc length runs past the free end; with `Overrun::ExtendTangent` the last joints
//! continue on the end tangent and the error is measured there.

mod common;

use chainfit::{CircularArc, Curve, FitOptions, ModuleLength, Overrun, fit_chain};
use common::*;

/// `(N, position error, heading error)` for l_m = arc / N.
fn errors<C: Curve + ?Sized>(curve: &C, ns: &[usize]) -> Vec<(usize, f64, f64)> {
    ns.iter()
        .map(|&n| {
            let options = FitOptions {
                module_length: ModuleLength::Fixed(curve.arc_length() / n as f64),
                overrun: Overrun::ExtendTangent,
            };
            let fit = fit_chain(curve, n, options).unwrap();
            assert_module_lengths(&fit.chain, 1e-12);
            (n, fit.end_error.distance, fit.end_error.dheading.abs())
        })
        .collect()
}

/// Least-squares slope of log(error) against log(N).
fn rate(data: &[(usize, f64)]) -> f64 {
    let pts: Vec<(f64, f64)> = data
        .iter()
        .map(|&(n, e)| ((n as f64).ln(), e.ln()))
        .collect();
    let m = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mx, my) = (sx / m, sy / m);
    let num: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let den: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    num / den
}

fn check<C: Curve + ?Sized>(name: &str, curve: &C) {
    let ns = [4, 8, 16, 32, 64, 128, 256];
    let e = errors(curve, &ns);
    for &(n, p, h) in &e {
        println!("{name}: N = {n:4}  position error {p:.3e}  heading error {h:.3e}");
    }
    // Asymptotic rates from N >= 32.
    let tail = &e[3..];
    let position = rate(&tail.iter().map(|&(n, p, _)| (n, p)).collect::<Vec<_>>());
    let heading = rate(&tail.iter().map(|&(n, _, h)| (n, h)).collect::<Vec<_>>());
    println!("{name}: position error ~ N^{position:.3}, heading error ~ N^{heading:.3}");
    // Second order in position, first order in heading.
    assert!((position + 2.0).abs() < 0.1, "position rate {position}");
    assert!((heading + 1.0).abs() < 0.1, "heading rate {heading}");
    for w in e.windows(2) {
        assert!(w[1].1 < w[0].1, "position error must fall: {w:?}");
    }
}

#[test]
fn koh_liu_fig10b_beam() {
    check("Koh-Liu fig10b", &fig10b());
}

#[test]
fn cubic_beam() {
    check("cubic", &beam(BeamModel::Cubic, 1.0, 0.3, 1.0));
}

#[test]
fn circular_arc_exact_constant() {
    // On a circle every module spans the same angle a = 2 asin(l / 2R), so the chain's
    // overshoot is known in closed form: the position error tends to arc^3 / (24 R^2 N^2)
    // along the tangent (to leading order).
    let (length, turn) = (1.0, 2.0);
    let arc = CircularArc::new(length, turn).unwrap();
    check("arc", &arc);
    let n = 256;
    let e = errors(&arc, &[n])[0].1;
    let r = length / turn;
    let predicted = length.powi(3) / (24.0 * r * r * (n * n) as f64);
    assert!((e / predicted - 1.0).abs() < 0.02, "{e} vs {predicted}");
}
