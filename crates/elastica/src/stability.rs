//! Stability of an equilibrium: the Jacobi (conjugate point) test.
//!
//! The shape minimises `E = 1/2 integral theta'^2` among rods with `theta(0) = 0`,
//! `theta(1) = phi` and the isoperimetric constraints `integral sin theta = delta`
//! (both variants) and `integral cos theta = span` (held only). Its second variation is
//! `Q[eta] = integral (eta'^2 - mu2 eta^2)`, `mu2 = a2 cos theta + a3 sin theta`, over
//! `eta(0) = eta(1) = 0` and the linearised constraints. The Jacobi fields are the
//! variations of the shooting family: for the free end, columns `a1, a3` (with `a2 = 0`
//! held fixed) and the determinant `D(s) = det d(y, theta)(s) / d(a1, a3)`; for the held
//! rod, columns `a1, a2, a3` and `D(s) = det d(x, y, theta)(s) / d(a1, a2, a3)`
//! (Bretl and McCarthy's `det J(t)`). A zero of `D` in `(0, 1]` is a conjugate point.
//! Near `s = 0`, `D(s) = s^4 / 12 + ...` (free end) and `D(s) = a1^2 s^9 / 8640 + ...`
//! (held), both positive, so: stable (a strict local minimum) iff `D(s) > 0` on `(0, 1]`;
//! unstable iff `D` vanishes in `(0, 1)`; `D(1) = 0` is the fold between the two.

use std::convert::Infallible;

use crate::error::ElasticaError;
use crate::newton::det;
use crate::shape::{Elastica, Variant};
use crate::taylor::{self, DT, DX, DY, FullRecorder, ORDER, Observer, Series, StepData};
use nalgebra::{Matrix2, Matrix3};

/// Sub-intervals per Taylor step at which the determinant is checked.
const SCAN: usize = 4;

/// The outcome of the conjugate-point test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stability {
    /// No conjugate point in `(0, length]`: a strict local minimum of the energy.
    Stable {
        /// `D(1)` scaled by its straight-rod value (1/12 free end): how far from a fold.
        end_determinant: f64,
    },
    /// A conjugate point at arc length `conjugate_point` in `(0, length]`: not a
    /// minimum (at `length` exactly: a fold, marginal).
    Unstable {
        /// Arc length of the first conjugate point.
        conjugate_point: f64,
    },
}

impl Stability {
    /// Whether the equilibrium is stable.
    pub fn is_stable(&self) -> bool {
        matches!(self, Stability::Stable { .. })
    }
}

fn eval<const M: usize>(var: &[[Series; 4]; M], t: f64, rows: &[usize]) -> [[f64; 3]; 3] {
    let mut m = [[0.0; 3]; 3];
    for (i, &r) in rows.iter().enumerate() {
        for (j, col) in var.iter().enumerate() {
            let c = &col[r];
            let top = top_order(c);
            let mut v = c[top];
            for n in (0..top).rev() {
                v = v * t + c[n];
            }
            m[i][j] = v;
        }
    }
    m
}

/// The highest nonzero coefficient (trailing zero coefficients of truncated variational
/// series are skipped).
#[inline]
fn top_order(c: &Series) -> usize {
    c.iter().rposition(|&v| v != 0.0).unwrap_or(0)
}

fn determinant<const M: usize>(var: &[[Series; 4]; M], t: f64) -> f64 {
    if M == 2 {
        let m = eval(var, t, &[DY, DT]);
        det(&Matrix2::new(m[0][0], m[0][1], m[1][0], m[1][1]))
    } else {
        let m = eval(var, t, &[DX, DY, DT]);
        det3(&m)
    }
}

#[inline]
fn det3(m: &[[f64; 3]; 3]) -> f64 {
    det(&Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    ))
}

/// `D` at the [`SCAN`] points `h q / SCAN`, `q = 1..=SCAN`, of one step, bit for bit as
/// [`determinant`] at each point (the same Horner recurrences, run side by side).
fn determinants_of_step<const M: usize>(var: &[[Series; 4]; M], h: f64) -> [f64; SCAN] {
    let ts: [f64; SCAN] = std::array::from_fn(|q| h * (q + 1) as f64 / SCAN as f64);
    if M != 3 {
        return ts.map(|t| determinant(var, t));
    }
    let mut m = [[[0.0; 3]; 3]; SCAN];
    for (i, &r) in [DX, DY, DT].iter().enumerate() {
        for (j, col) in var.iter().enumerate() {
            let c = &col[r];
            let top = top_order(c);
            let mut v = [c[top]; SCAN];
            for n in (0..top).rev() {
                for (v, &t) in v.iter_mut().zip(&ts) {
                    *v = *v * t + c[n];
                }
            }
            for (mq, &v) in m.iter_mut().zip(&v) {
                mq[i][j] = v;
            }
        }
    }
    m.map(|mq| det3(&mq))
}

/// Scans `D` along the recorded steps; returns the first `s` with `D(s) <= 0` (refined
/// by bisection), or `None` and `D(1)`.
fn scan<const M: usize>(rec: &FullRecorder<M>) -> (Option<f64>, f64) {
    let mut last = 0.0;
    for (s0, h, _, var) in &rec.steps {
        let mut lo = 0.0;
        let ds = determinants_of_step(var, *h);
        for (q, &d) in (1..=SCAN).zip(&ds) {
            let t = h * q as f64 / SCAN as f64;
            if d.is_nan() || d <= 0.0 {
                let Ok((_, hi)) = beam::root::bisect(
                    |mid| Ok::<_, Infallible>(determinant(var, mid) <= 0.0),
                    (lo, t),
                    60,
                );
                return (Some(s0 + hi), d);
            }
            lo = t;
            last = d;
        }
    }
    (None, last)
}

/// Checks `D > 0` during an integration, at the same points as [`scan`] (no refinement):
/// the held solver's screen of its candidates, at no extra integration.
pub(crate) struct DetScan {
    pub positive: bool,
}

impl<const M: usize> Observer<M> for DetScan {
    fn step(&mut self, d: &StepData<'_, M>) {
        if !self.positive {
            return;
        }
        if determinants_of_step(d.var, d.h)
            .iter()
            .any(|&v| v.is_nan() || v <= 0.0)
        {
            self.positive = false;
        }
    }
}

impl Elastica {
    /// The conjugate-point test of the module documentation, on a re-integration of the
    /// shape with full-order variational equations.
    ///
    /// # Errors
    /// Only if the re-integration fails (it succeeded for the shape, so it does not).
    pub fn stability(&self) -> Result<Stability, ElasticaError> {
        self.stability_with::<ORDER>(taylor::TOLERANCE)
    }

    /// The test on an integration of the given tolerance and variational order (held
    /// solves screen their candidates with a coarse one).
    pub(crate) fn stability_with<const VAR_ORDER: usize>(
        &self,
        tolerance: f64,
    ) -> Result<Stability, ElasticaError> {
        let [a1, a2, a3] = self.wrench;
        let (conjugate, end) = match self.variant {
            Variant::FreeEnd { .. } => {
                let mut rec = FullRecorder::<2> { steps: Vec::new() };
                taylor::integrate_with::<2, false, VAR_ORDER>(
                    [a1, 0.0, a3],
                    [0, 2],
                    &mut rec,
                    tolerance,
                )?;
                let (c, d) = scan(&rec);
                (c, d * 12.0)
            }
            Variant::Held { .. } => {
                let mut rec = FullRecorder::<3> { steps: Vec::new() };
                taylor::integrate_with::<3, true, VAR_ORDER>(
                    [a1, a2, a3],
                    [0, 1, 2],
                    &mut rec,
                    tolerance,
                )?;
                scan(&rec)
            }
        };
        Ok(match conjugate {
            Some(s) => Stability::Unstable {
                conjugate_point: s * self.length,
            },
            None => Stability::Stable {
                end_determinant: end,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `D` at small `s` from a recorded integration's first step.
    fn small_s<const M: usize>(a: [f64; 3], params: [usize; M], s: f64) -> f64 {
        let mut rec = FullRecorder::<M> { steps: Vec::new() };
        taylor::integrate::<M, true, ORDER>(a, params, &mut rec).unwrap();
        let (s0, h, _, var) = &rec.steps[0];
        assert!(*s0 == 0.0 && s < *h);
        determinant(var, s)
    }

    #[test]
    fn determinants_start_positive_with_the_derived_leading_terms() {
        for s in [1e-2, 3e-3] {
            // Free end: D = s^4 / 12 + O(s^5).
            let d = small_s([1.5, 0.0, -2.0], [0, 2], s);
            assert!(
                (d / s.powi(4) * 12.0 - 1.0).abs() < 0.05,
                "{}",
                d / s.powi(4)
            );
            // Held: D = a1^2 s^9 / 8640 + O(s^10).
            let a1 = 2.0;
            let d = small_s([a1, 5.0, -3.0], [0, 1, 2], s);
            let lead = a1 * a1 * s.powi(9) / 8640.0;
            assert!((d / lead - 1.0).abs() < 0.05, "{}", d / lead);
        }
    }
}
