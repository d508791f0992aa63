//! The table behind `beam::quadrature`'s choice of rule: for random shapes, the relative
//! error of each composite rule (2^level panels of 16 Gauss-Legendre nodes) against the
//! finest, bucketed by the slope rate `max|w'|`. Pass `energy` to tabulate the curvature
//! energy instead of the arc length.
//!
//! Run: `cargo run --release --example quadrature_calibration [-- energy]`

use beamplan::beam::BeamModel;
use beamplan::beam::quadrature::{self, MAX_LEVEL, Rule};
use rand::{Rng, SeedableRng};

const BUCKETS: usize = 40;

/// The arc length (or energy) of the extensible shape `L = 1`, `delta = d`, `tan phi = s`.
fn integral(rule: &Rule, d: f64, s: f64, energy: bool) -> f64 {
    rule.integrate(|n| {
        let p = d * n.d1 + s * n.d2;
        let r2 = 1.0 + p * p;
        if energy {
            let q = d * n.dd1 + s * n.dd2;
            q * q / (r2 * r2 * r2.sqrt())
        } else {
            r2.sqrt()
        }
    })
}

fn main() {
    let energy = std::env::args().nth(1).is_some_and(|a| a == "energy");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let mut worst = vec![[0.0f64; MAX_LEVEL]; BUCKETS];
    for _ in 0..20_000 {
        let model = if rng.random_bool(0.5) {
            BeamModel::Cubic
        } else {
            BeamModel::KohLiu
        };
        let d: f64 = rng.random_range(-3.0..3.0);
        let s = rng.random_range(-1.55f64..1.55).tan();
        let rate = model.max_slope_rate(d, s);
        let reference = integral(quadrature::rule(model, MAX_LEVEL), d, s, energy);
        if rate > 200.0 || reference == 0.0 {
            continue;
        }
        let bucket = ((rate.log2() * 4.0).floor().max(0.0) as usize).min(BUCKETS - 1);
        for (level, w) in worst[bucket].iter_mut().enumerate() {
            let e = (integral(quadrature::rule(model, level), d, s, energy) - reference).abs()
                / reference;
            *w = w.max(e);
        }
    }
    println!(
        "worst relative error of the {} by rule level",
        if energy {
            "curvature energy"
        } else {
            "arc length"
        }
    );
    println!(
        "{:>16} {}",
        "slope rate",
        (0..MAX_LEVEL)
            .map(|l| format!("{l:>8}"))
            .collect::<String>()
    );
    for (b, w) in worst.iter().enumerate().filter(|(_, w)| w[0] > 0.0) {
        let rate = 2f64.powf((b + 1) as f64 / 4.0);
        println!(
            "{:>16}{}",
            format!("<= {rate:.2}"),
            w.iter().map(|e| format!("{e:>9.1e}")).collect::<String>()
        );
    }
}
