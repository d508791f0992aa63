use beamplan::beam::*;
use rand::{Rng, SeedableRng};
fn main() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    // max error per (rate bucket, level)
    let mut worst = vec![[0.0f64; 9]; 40];
    for _ in 0..20000 {
        let model = if rng.random_bool(0.5) { BeamModel::Cubic } else { BeamModel::KohLiu };
        let span = 1.0;
        let d: f64 = rng.random_range(-3.0..3.0);
        let phi: f64 = rng.random_range(-1.55..1.55);
        let s = phi.tan();
        let shape = Beam::new(model, span, true).unwrap().shape(d, phi).unwrap();
        let reference = shape.arc_length_between(0.0, 1.0); // placeholder replaced below
        let _ = reference;
        // reference: level 8 composite of own rule is fine for rates < 300
        let r8 = quadrature::rule(model, 8);
        let arc = |r: &quadrature::Rule| -> f64 { (0..r.weights.len()).map(|k| { let p = d * r.d1[k] + s * r.d2[k]; r.weights[k] * (1.0 + p*p).sqrt() }).sum() };
        let refv = arc(r8);
        let en = |r: &quadrature::Rule| -> f64 { (0..r.weights.len()).map(|k| { let p = d * r.d1[k] + s * r.d2[k]; let q = d * r.dd1[k] + s * r.dd2[k]; let r2 = 1.0 + p*p; r.weights[k] * q*q / (r2*r2*r2.sqrt()) }).sum() };
        let refe = en(r8);
        let rate = model.max_slope_rate(d, s);
        if rate > 300.0 { continue; }
        let bucket = ((rate.log2() * 4.0).floor().max(0.0) as usize).min(39);
        for level in 0..8 {
            let e = if std::env::var("ENERGY").is_ok() { (en(quadrature::rule(model, level)) - refe).abs() / refe.max(1e-300) } else { (arc(quadrature::rule(model, level)) - refv).abs() / refv };
            worst[bucket][level] = worst[bucket][level].max(e);
        }
    }
    for (b, w) in worst.iter().enumerate() {
        if w[0] == 0.0 { continue; }
        println!("rate <= {:7.2}: {}", 2f64.powf((b + 1) as f64 / 4.0), w[..8].iter().map(|e| format!("{e:8.1e}")).collect::<Vec<_>>().join(" "));
    }
}
