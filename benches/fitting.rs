//! Fitting a hyper-redundant robot onto a curve: the paper's Fig. 10(b) shape (extensible
//! Koh-Liu beam, delta = -0.2, tan phi = -2), with the default module length (a root solve
//! putting the last joint on the free end) and with a given one, on the analytic curve and
//! on its 64-point polyline, for 11 modules and a sweep of module counts.
use std::hint::black_box;

use beamplan::beam::{Beam, BeamModel, Spacing};
use beamplan::model::BeamCurve;
use chainfit::{Curve, FitOptions, ModuleLength, Overrun, Polyline, fit_chain, fit_to_end};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

fn fitting(c: &mut Criterion) {
    let shape = Beam::new(BeamModel::KohLiu, 1.0, true)
        .unwrap()
        .shape(-0.2, -(2.0f64).atan())
        .unwrap();
    let beam = BeamCurve::new(shape);
    let polyline = Polyline::new(shape.points(64, Spacing::UniformArcLength).unwrap()).unwrap();
    let given = |l| FitOptions {
        module_length: ModuleLength::Fixed(l),
        overrun: Overrun::Error,
    };
    for (name, curve) in [("beam", &beam as &dyn Curve), ("polyline_64", &polyline)] {
        let l = fit_to_end(curve, 11).unwrap().chain.module_length() * 0.999;
        c.bench_function(&format!("fit/{name}/11_modules/default_length"), |b| {
            b.iter(|| black_box(fit_to_end(black_box(curve), 11).unwrap()))
        });
        c.bench_function(&format!("fit/{name}/11_modules/given_length"), |b| {
            b.iter(|| black_box(fit_chain(black_box(curve), 11, given(l)).unwrap()))
        });
    }
    let mut group = c.benchmark_group("fit/beam/default_length_by_modules");
    for n in [4usize, 11, 32, 100] {
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| black_box(fit_to_end(&beam, n).unwrap()))
        });
    }
    group.finish();
}

criterion_group!(benches, fitting);
criterion_main!(benches);
