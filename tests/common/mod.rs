//! Independent reference computations for the tests: nothing here uses the crate's
//! quadrature tables.
#![allow(dead_code)]

pub mod command;
pub mod contact;
pub mod held;

use beamplan::beam::Shape;

/// Adaptive Simpson quadrature of `f` on `[a, b]` to absolute tolerance `tol`.
pub fn adaptive_simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    #[allow(clippy::too_many_arguments)] // the classic recursive form
    fn step(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        b: f64,
        fa: f64,
        fm: f64,
        fb: f64,
        whole: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let m = 0.5 * (a + b);
        let (lm, rm) = (0.5 * (a + m), 0.5 * (m + b));
        let (flm, frm) = (f(lm), f(rm));
        let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
        let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
        let delta = left + right - whole;
        // Stop at the tolerance, or where rounding, not truncation, dominates the estimate.
        if depth == 0 || delta.abs() <= 15.0 * tol || delta.abs() <= 1e-15 * (left + right).abs() {
            left + right + delta / 15.0
        } else {
            step(f, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1)
                + step(f, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1)
        }
    }
    // Start from 64 panels so that no feature is missed by the first coarse estimate.
    let panels = 64;
    let h = (b - a) / panels as f64;
    (0..panels)
        .map(|i| {
            let (x0, x1) = (a + h * i as f64, a + h * (i + 1) as f64);
            let (f0, fm, f1) = (f(x0), f(0.5 * (x0 + x1)), f(x1));
            let whole = (x1 - x0) / 6.0 * (f0 + 4.0 * fm + f1);
            step(f, x0, x1, f0, fm, f1, whole, tol / panels as f64, 30)
        })
        .sum()
}

/// Arc length of a shape by adaptive Simpson on `sqrt(1 + v'^2)`.
pub fn reference_arc_length(shape: &Shape) -> f64 {
    adaptive_simpson(
        &|x| {
            let d = shape.derivatives(x)[1];
            (1.0 + d * d).sqrt()
        },
        0.0,
        shape.span(),
        1e-14 * shape.span(),
    )
}

/// Curvature energy by adaptive Simpson on `kappa^2 ds/dx`.
pub fn reference_energy(shape: &Shape) -> f64 {
    adaptive_simpson(
        &|x| {
            let [_, d1, d2] = shape.derivatives(x);
            d2 * d2 / (1.0 + d1 * d1).powf(2.5)
        },
        0.0,
        shape.span(),
        1e-14,
    )
}
pub mod scenes;
