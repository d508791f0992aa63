//! Hot paths of the beam models: the inextensible shape (span solve + 64 points), the
//! extensible shape, and the curvature energy.
use std::hint::black_box;

use beamplan::beam::{Beam, BeamModel, ShapeSampler};
use beamplan::geometry::Point;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// End conditions a planner samples: |delta| up to half the length, |phi| up to 1 rad.
fn typical_inputs() -> Vec<(f64, f64)> {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    (0..256)
        .map(|_| (rng.random_range(-0.5..0.5), rng.random_range(-1.0..1.0)))
        .collect()
}

fn shapes(c: &mut Criterion) {
    let inputs = typical_inputs();
    for model in BeamModel::ALL {
        let sampler = ShapeSampler::new(model, 64).unwrap();
        let mut points: Vec<Point> = Vec::with_capacity(64);
        for extensible in [false, true] {
            let beam = Beam::new(model, 1.0, extensible).unwrap();
            let name = if extensible {
                "extensible_64"
            } else {
                "inextensible_64"
            };
            let mut i = 0;
            c.bench_function(&format!("shape/{model}/{name}"), |b| {
                b.iter(|| {
                    let (delta, phi) = inputs[i % inputs.len()];
                    i += 1;
                    let shape = beam.shape(black_box(delta), black_box(phi)).unwrap();
                    sampler.sample_into(&shape, &mut points);
                    black_box(&points);
                })
            });
        }
        let beam = Beam::new(model, 1.0, false).unwrap();
        let prepared: Vec<_> = inputs
            .iter()
            .map(|&(d, p)| beam.shape(d, p).unwrap())
            .collect();
        let mut i = 0;
        c.bench_function(&format!("shape/{model}/curvature_energy"), |b| {
            b.iter(|| {
                i += 1;
                black_box(prepared[i % prepared.len()].curvature_energy())
            })
        });
    }
}

/// The span solve's cost as the free end's angle grows (finer quadrature near vertical).
fn bending_sweep(c: &mut Criterion) {
    let mut group = c.benchmark_group("shape/inextensible_by_phi");
    let beam = Beam::new(BeamModel::KohLiu, 1.0, false).unwrap();
    for phi in [0.1, 0.5, 1.0, 1.3, 1.5] {
        group.bench_with_input(BenchmarkId::from_parameter(phi), &phi, |b, &phi| {
            b.iter(|| beam.shape(black_box(0.3), black_box(phi)).unwrap())
        });
    }
    group.finish();
}

/// The exact rod: one free-end elastica with 64 points (|phi| <= 1, the planner's inputs,
/// and |phi| up to 2.5) and one held solve (both end poses prescribed: span, delta, phi
/// of the far end), planner-like poses.
fn elastica(c: &mut Criterion) {
    let mut group = c.benchmark_group("shape/elastica");
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for (name, phi_max) in [("free_end_64/phi_1", 1.0), ("free_end_64/phi_2.5", 2.5)] {
        let inputs: Vec<(f64, f64)> = (0..256)
            .map(|_| {
                (
                    rng.random_range(-0.5..0.5),
                    rng.random_range(-phi_max..phi_max),
                )
            })
            .filter(|&(d, p)| elastica::free_end(1.0, d, p, 64).is_ok())
            .collect();
        let mut i = 0;
        group.bench_function(name, |b| {
            b.iter(|| {
                i += 1;
                let (d, p) = inputs[i % inputs.len()];
                black_box(elastica::free_end(1.0, black_box(d), black_box(p), 64).unwrap())
            })
        });
    }
    // Held poses: the far end of a free-end rod, moved a little (as a second gripper
    // would hold it).
    let poses: Vec<(f64, f64, f64)> = (0..256)
        .filter_map(|_| {
            let (d, p) = (rng.random_range(-0.4..0.4), rng.random_range(-1.0..1.0));
            let rod = elastica::free_end(1.0, d, p, 64).ok()?;
            let tip = rod.tip();
            let pose = (0.97 * tip.x, tip.y + rng.random_range(-0.05..0.05), p);
            elastica::held(1.0, pose.0, pose.1, pose.2, 64)
                .ok()
                .map(|_| pose)
        })
        .collect();
    let mut i = 0;
    group.bench_function("held_64", |b| {
        b.iter(|| {
            i += 1;
            let (x, y, p) = poses[i % poses.len()];
            black_box(elastica::held(1.0, black_box(x), black_box(y), black_box(p), 64).unwrap())
        })
    });
    group.finish();
}

criterion_group!(benches, shapes, bending_sweep, elastica);
criterion_main!(benches);
