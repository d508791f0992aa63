//! Timings of the fit (std::time::Instant over batches; medians of repeated batches).
//!
//! Run: `cargo run --release --example bench`

use std::hint::black_box;
use std::time::Instant;

use beam::{Beam, BeamModel};
use chainfit::{BeamCurve, Curve, Polyline, fit_to_end, fit_with_module_length};
use nalgebra::Point2;

const BATCH: usize = 5000;
const REPEATS: usize = 41;

/// This thread's CPU time (user + system) in seconds, from /proc (10 ms ticks), or NaN.
fn cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/thread-self/stat") else {
        return f64::NAN;
    };
    // Fields after the parenthesised command name: state is field 3; utime 14, stime 15.
    let Some(rest) = stat.rsplit_once(')').map(|(_, r)| r) else {
        return f64::NAN;
    };
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| fields.get(i - 3).and_then(|v| v.parse::<f64>().ok());
    match (ticks(14), ticks(15)) {
        (Some(u), Some(s)) => (u + s) / 100.0,
        _ => f64::NAN,
    }
}

/// Wall-clock median, min and max of the batch means (us per call), and the CPU time per
/// call over all batches (us; the machine's 2 cores are shared, so wall time includes
/// waiting for a core).
fn time(mut f: impl FnMut()) -> (f64, f64, f64, f64) {
    for _ in 0..BATCH {
        f();
    }
    let cpu0 = cpu_seconds();
    let mut per_call: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..BATCH {
                f();
            }
            t.elapsed().as_secs_f64() * 1e6 / BATCH as f64
        })
        .collect();
    let cpu = (cpu_seconds() - cpu0) * 1e6 / (BATCH * REPEATS) as f64;
    per_call.sort_by(f64::total_cmp);
    (
        per_call[REPEATS / 2],
        per_call[0],
        per_call[REPEATS - 1],
        cpu,
    )
}

fn report(name: &str, (median, min, max, cpu): (f64, f64, f64, f64)) {
    println!(
        "{name:54} wall median {median:6.2} us (min {min:6.2}, max {max:6.2}); CPU {cpu:6.2} us"
    );
}

fn main() {
    let modules = 11;
    let (delta, phi) = (-0.2, -(2.0_f64).atan());
    let object = Beam::new(BeamModel::KohLiu, 1.0, true).unwrap();
    let beam = BeamCurve::new(object.shape(delta, phi).unwrap());
    let points: Vec<Point2<f64>> = (0..64).map(|i| beam.point(i as f64 / 63.0)).collect();
    let poly = Polyline::new(points.clone()).unwrap();
    let l_beam = fit_to_end(&beam, modules).unwrap().chain.module_length();
    let l_poly = fit_to_end(&poly, modules).unwrap().chain.module_length();
    println!("Fig. 10(b) shape, {modules} modules; batches of {BATCH}, {REPEATS} repeats");
    for round in 0..3 {
        println!("round {round}");
        report(
            "Koh-Liu beam, default l_m (root solve included)",
            time(|| {
                black_box(fit_to_end(black_box(&beam), modules).unwrap());
            }),
        );
        report(
            "Koh-Liu beam, given l_m",
            time(|| {
                black_box(fit_with_module_length(black_box(&beam), modules, l_beam).unwrap());
            }),
        );
        report(
            "Koh-Liu beam, construct (arc length) + default l_m",
            time(|| {
                let b = BeamCurve::new(object.shape(black_box(delta), phi).unwrap());
                black_box(fit_to_end(&b, modules).unwrap());
            }),
        );
        report(
            "64-point polyline, default l_m (root solve included)",
            time(|| {
                black_box(fit_to_end(black_box(&poly), modules).unwrap());
            }),
        );
        report(
            "64-point polyline, given l_m",
            time(|| {
                black_box(fit_with_module_length(black_box(&poly), modules, l_poly).unwrap());
            }),
        );
        report(
            "64-point polyline, construct + default l_m",
            time(|| {
                let p = Polyline::new(black_box(points.clone())).unwrap();
                black_box(fit_to_end(&p, modules).unwrap());
            }),
        );
    }
}
