//! Shared helpers for the integration tests.
#![allow(dead_code)]

use elastica::Elastica;
use nalgebra::{DMatrix, Point2};

/// A small deterministic generator (xorshift64).
pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// Largest deviation of the bending moment from the moment of the end loads, over the
/// output points: `EI kappa(s) = M_tip + (tip - P(s)) x F_tip` (unit EI; loads in units
/// of EI/length^2 and EI/length are rescaled).
pub fn moment_residual(e: &Elastica) -> f64 {
    let l = e.length();
    let loads = e.loads();
    let (f, m) = (loads.tip_force / (l * l), loads.tip_moment / l);
    let tip = e.tip();
    let n = e.points().len();
    let mut worst: f64 = 0.0;
    for (i, p) in e.points().iter().enumerate() {
        let s = l * i as f64 / (n - 1) as f64;
        let c = e.at(s);
        assert!(
            (c.position - p).norm() <= 1e-12 * l,
            "dense output and points disagree"
        );
        let r = tip - p;
        let moment = m + r.x * f.y - r.y * f.x;
        worst = worst.max((c.curvature - moment).abs() * l);
    }
    worst
}

/// Smallest eigenvalue of the discretised second variation
/// `Q = integral eta'^2 - mu2 eta^2` over `eta(0) = eta(L) = 0` and the linearised
/// constraints (`integral cos theta eta = 0`, plus `integral sin theta eta = 0` when
/// `held`), on `n` intervals, constraints imposed by a large penalty. An independent check
/// of the conjugate-point test (unit length; `a` the base wrench).
pub fn second_variation_min_eigenvalue(e: &Elastica, held: bool, n: usize) -> f64 {
    let [_, a2, a3] = e.wrench();
    let l = e.length();
    let h = 1.0 / n as f64;
    let m = n - 1;
    let theta: Vec<f64> = (1..n).map(|i| e.at(l * i as f64 * h).angle).collect();
    let mut k = DMatrix::<f64>::zeros(m, m);
    for i in 0..m {
        let mu2 = a2 * theta[i].cos() + a3 * theta[i].sin();
        k[(i, i)] = 2.0 / h - h * mu2;
        if i + 1 < m {
            k[(i, i + 1)] = -1.0 / h;
            k[(i + 1, i)] = -1.0 / h;
        }
    }
    let mut constraints = vec![theta.iter().map(|t| h * t.cos()).collect::<Vec<_>>()];
    if held {
        constraints.push(theta.iter().map(|t| h * t.sin()).collect());
    }
    let beta = 1e4 / h;
    for c in &constraints {
        let norm2: f64 = c.iter().map(|v| v * v).sum();
        for i in 0..m {
            for j in 0..m {
                k[(i, j)] += beta * c[i] * c[j] / norm2;
            }
        }
    }
    let eig = k.symmetric_eigenvalues();
    eig.iter().cloned().fold(f64::INFINITY, f64::min)
}

/// Max distance between two polylines sampled at the same arc-length fractions.
pub fn max_distance(a: &[Point2<f64>], b: &[Point2<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
}

/// A planner-like far-end pose `(span, delta, phi)` of a rod of `length`: span in
/// [0.5, 0.95], delta in [-0.3, 0.3] (times the length), phi in [-0.8, 0.8], with
/// `|(span, delta)| < 0.98 length` (drawn again until it is).
pub fn planner_like_pose(rng: &mut Rng, length: f64) -> (f64, f64, f64) {
    loop {
        let (x, y, p) = (
            rng.range(0.5, 0.95),
            rng.range(-0.3, 0.3),
            rng.range(-0.8, 0.8),
        );
        if x.hypot(y) < 0.98 {
            return (length * x, length * y, p);
        }
    }
}
