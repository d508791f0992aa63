//! The validity check's cost: one state (shape, 64 samples, broad and narrow phase) against
//! the obstacle count, and motions in both modes.
use std::hint::black_box;
use std::path::Path;

use beamplan::scene::Scene;
use beamplan::space::{Config, StateSpace};
use beamplan::validity::Validity;
use criterion::{Bencher, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A 10 x 10 workspace with `n` obstacles (circles and rotated squares) of total area
/// about 10 % of the workspace, and an inextensible Koh-Liu object of length 1.
fn field(n: usize) -> Scene {
    let mut rng = ChaCha8Rng::seed_from_u64(n as u64);
    let size = (10.0 / (std::f64::consts::PI * n as f64)).sqrt();
    let mut text = String::from(
        "name = \"field\"\n[workspace]\nbounds = [[0.0, 0.0], [10.0, 10.0]]\n[object]\nlength = 1.0\nradius = 0.01\ndelta = [-0.5, 0.5]\nphi = [-1.0, 1.0]\n",
    );
    for i in 0..n {
        let (x, y) = (rng.random_range(0.5..9.5), rng.random_range(0.5..9.5));
        if i % 2 == 0 {
            text +=
                &format!("[[obstacles]]\ncircle = {{ center = [{x}, {y}], radius = {size} }}\n");
        } else {
            let angle: f64 = rng.random_range(0.0..1.5);
            text += &format!(
                "[[obstacles]]\nrectangle = {{ center = [{x}, {y}], half_extents = [{h}, {h}], angle = {angle} }}\n",
                h = 0.886 * size
            );
        }
    }
    text += "[query]\nstart = [0.1, 0.1, 0.0, 0.0, 0.0]\ngoal = [0.1, 0.1, 0.0, 0.0, 0.0]\n";
    Scene::parse(Path::new("field.toml"), &text).unwrap()
}

/// Checks `queries` in turn, one per iteration.
fn check_in_turn(b: &mut Bencher, checker: &mut impl Validity, queries: &[Config]) {
    let mut i = 0;
    b.iter(|| {
        i += 1;
        black_box(checker.is_valid(&queries[i % queries.len()]))
    })
}

fn states(scene: &Scene, count: usize) -> Vec<Config> {
    let space = scene.space;
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    (0..count).map(|_| space.sample(&mut rng)).collect()
}

fn state_check(c: &mut Criterion) {
    let mut group = c.benchmark_group("validity/state_64_samples");
    group.throughput(Throughput::Elements(1));
    for n in [1, 4, 10, 20, 100, 1000] {
        let scene = field(n);
        let queries = states(&scene, 512);
        let mut checker = scene.discrete_checker();
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            check_in_turn(b, &mut checker, queries.as_slice())
        });
    }
    group.finish();
}

/// A checker's motion check as a closure: whether the motion is valid, and the states
/// per motion checked so far.
fn counted<V: Validity>(mut checker: V) -> impl FnMut(&Config, &Config) -> (bool, f64) {
    move |a, b| {
        let valid = checker.check_motion(a, b);
        let counts = checker.counts();
        (valid, counts.states as f64 / counts.motions as f64)
    }
}

fn motion_check(c: &mut Criterion) {
    let mut group = c.benchmark_group("validity/motion");
    let scene = field(20);
    let space = scene.space;
    let mut probe = scene.discrete_checker();
    let valid: Vec<Config> = states(&scene, 4000)
        .into_iter()
        .filter(|q| probe.check_state(q).is_ok())
        .collect();
    // Motions of about a tenth of the workspace, as a planner's steps.
    let motions: Vec<(Config, Config)> = valid
        .windows(2)
        .map(|w| (w[0], space.interpolate(&w[0], &w[1], 0.1)))
        .collect();
    let mut bench = |name: &str, checker: &mut dyn FnMut(&Config, &Config) -> (bool, f64)| {
        let mut i = 0;
        let mut per_motion = 0.0;
        group.bench_function(name, |b| {
            b.iter(|| {
                i += 1;
                let (a, q) = &motions[i % motions.len()];
                let (valid, states) = checker(a, q);
                per_motion = states;
                black_box(valid)
            })
        });
        println!("{name}: {per_motion:.1} states per motion");
    };
    bench("Discrete", &mut counted(scene.discrete_checker()));
    bench("Certified", &mut counted(scene.certified_checker()));
    group.finish();
}

/// A state check on the curved slot cut into a 168-vertex non-convex polygon, and in the
/// 8-vertex U of nonconvex-trap (long edges: a leaf each), with states drawn near the
/// goal (a mix of valid and invalid); on the slot also `check_state`, which measures the
/// clearance of a collision to report it.
fn non_convex_polygons(c: &mut Criterion) {
    for (name, file) in [
        ("curved_slot", "scenes/untuned/p-curved-slot.toml"),
        ("nonconvex_trap", "scenes/nonconvex-trap.toml"),
    ] {
        let scene = Scene::load(Path::new(file)).unwrap();
        let space = scene.space;
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let queries: Vec<Config> = (0..512)
            .map(|_| {
                let q = space.sample(&mut rng);
                space.interpolate(&scene.goal, &q, rng.random_range(0.0..0.3))
            })
            .collect();
        let mut checker = scene.discrete_checker();
        c.bench_function(&format!("validity/state_{name}"), |b| {
            check_in_turn(b, &mut checker, &queries)
        });
        if name == "curved_slot" {
            let mut i = 0;
            c.bench_function("validity/state_curved_slot_reported", |b| {
                b.iter(|| {
                    i += 1;
                    black_box(checker.check_state(&queries[i % queries.len()]).is_ok())
                })
            });
        }
    }
}

/// A state check with the elastica (hook-peg: its shape solve, 64 samples, the scene's
/// three obstacles), and with `require_stable` (the conjugate-point test added).
fn elastica_state(c: &mut Criterion) {
    let text = std::fs::read_to_string("scenes/hook-peg.toml").unwrap();
    let mut group = c.benchmark_group("validity/state_elastica");
    for (name, extra) in [("free", ""), ("stable_only", "require_stable = true\n")] {
        let text = text.replacen("[object]\n", &format!("[object]\n{extra}"), 1);
        let scene = Scene::parse(Path::new("hook-peg.toml"), &text).unwrap();
        let queries = states(&scene, 512);
        let mut checker = scene.discrete_checker();
        group.bench_function(name, |b| check_in_turn(b, &mut checker, queries.as_slice()));
    }
    group.finish();
}

/// A state check of an object held at both ends (held-transfer: the held elastica's
/// solve with its stability screen, 64 samples, the wall).
fn held_state(c: &mut Criterion) {
    let scene = Scene::load(Path::new("scenes/held-transfer.toml")).unwrap();
    let queries = states(&scene, 512);
    let mut checker = scene.discrete_checker();
    let mut group = c.benchmark_group("validity/held");
    group.bench_function("state", |b| check_in_turn(b, &mut checker, &queries));
    group.finish();
}

/// A state check of a cable that may rest on a peg (peg-drape): states sampled over the
/// scene ("mixed": mostly free), and states resting on the peg (the tangent point's
/// root search, each step an inextensible supported spline).
fn contact_state(c: &mut Criterion) {
    let scene = Scene::load(Path::new("scenes/peg-drape.toml")).unwrap();
    let mixed = states(&scene, 512);
    let resting: Vec<Config> = (0..64)
        .map(|i| {
            let g = scene.goal;
            let (dx, dy) = ((i % 8) as f64 * 0.01 - 0.04, (i / 8) as f64 * 0.005 - 0.02);
            Config::from_array([g.x + dx, g.y + dy, 0.0, 0.01 * dy, 0.0])
        })
        .collect();
    let mut checker = scene.discrete_checker();
    assert!(resting.iter().all(|q| checker.check_state(q).is_ok()));
    let mut group = c.benchmark_group("validity/contact");
    for (name, queries) in [("mixed", &mixed), ("resting", &resting)] {
        group.bench_function(name, |b| check_in_turn(b, &mut checker, queries.as_slice()));
    }
    group.finish();
}

/// Loading a scene with one wavy non-convex polygon of `n` vertices (parsing, the
/// simplicity check and the index).
fn polygon_load(c: &mut Criterion) {
    let mut group = c.benchmark_group("scene/load_polygon");
    group.sample_size(10);
    for n in [1_000, 10_000, 100_000, 300_000] {
        let vertices: Vec<String> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                let r = 1.0 + 0.1 * (37.0 * a).sin();
                format!("[{:.9}, {:.9}]", 2.0 + r * a.cos(), 1.5 + r * a.sin())
            })
            .collect();
        let text = format!(
            "name = \"big\"\n[workspace]\nbounds = [[-1.0, -1.0], [5.0, 4.0]]\n[object]\nlength = 0.5\ndelta = [-0.2, 0.2]\nphi = [-0.5, 0.5]\n[[obstacles]]\npolygon = [{}]\n[query]\nstart = [-0.5, 0.0, 0.0, 0.0, 0.0]\ngoal = [4.2, 3.5, 0.0, 0.0, 0.0]\n",
            vertices.join(", ")
        );
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &text, |b, text| {
            b.iter(|| black_box(Scene::parse(Path::new("big.toml"), text).unwrap()))
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    state_check,
    motion_check,
    non_convex_polygons,
    elastica_state,
    held_state,
    contact_state,
    polygon_load
);
criterion_main!(benches);
