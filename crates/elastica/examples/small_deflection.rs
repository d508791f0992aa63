//! The elastica against the constant-length cubic at small deflections: the curve
//! difference (equal arc-length fractions) is O(eps^3). `cargo run --release --example small_deflection`
use elastica::{BeamModel, NullSpaceBeam, free_end};
fn main() {
    println!("{:>10} {:>12} {:>7}", "eps", "max dist", "ratio");
    let mut prev = f64::NAN;
    for k in 0..7 {
        let eps = 0.4 / (1u32 << k) as f64;
        let (d, p) = (0.3 * eps, 0.5 * eps);
        let e = free_end(1.0, d, p, 101).unwrap();
        let c = NullSpaceBeam::inextensible(BeamModel::Cubic, 1.0, d, p.tan())
            .unwrap()
            .points_by_arc_length(101)
            .unwrap();
        let dist = e
            .points()
            .iter()
            .zip(&c)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max);
        println!("{eps:>10.5} {dist:>12.4e} {:>7.3}", prev / dist);
        prev = dist;
    }
}
