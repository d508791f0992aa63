//! Deterministic one-dimensional root finding and minimisation: the workspace's one set of
//! safeguarded solvers.
//!
//! * [`newton_bisect`]: Newton's method kept inside a bracket by bisection (a derivative
//!   is at hand: the analytic span solve).
//! * [`newton`]: Newton's method without a bracket, for functions where it is monotone or
//!   known to converge (convex functions from outside a root, minimisers of convex ones).
//! * [`bisect`]: bisection on a predicate, down to adjacent floating-point numbers.
//! * [`brent`]: Brent's method (no derivative).
//! * [`golden`]: golden-section search for a minimum.
//! * [`solve_arc_span`]: the span at which an expensive arc length equals a length, by
//!   model steps on its excess over a known function, finished by [`brent`].
//!
//! Every solver runs a fixed sequence of operations for given inputs: the same bits on
//! every machine.

mod arc_span;

pub use arc_span::{SpanFailure, solve_arc_span};

/// Tolerances of [`newton_bisect`]: it stops at a point whose `|residual| <= residual`,
/// after a step of at most `step` times the new point, or when the bracket's width is at
/// most `width` times its upper end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Largest accepted `|f(x)|` (absolute).
    pub residual: f64,
    /// Largest relative step after which `x` counts as converged.
    pub step: f64,
    /// Smallest relative bracket width.
    pub width: f64,
}

/// Where [`newton_bisect`] stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracketed {
    /// The point: the last one evaluated when it met the residual tolerance, else the
    /// point after the last (small) step.
    pub x: f64,
    /// The last residual evaluated (infinite when no evaluation was allowed).
    pub residual: f64,
    /// Evaluations of `f`.
    pub iterations: usize,
    /// Whether a tolerance was met (else `max_iterations` ran out).
    pub converged: bool,
}

/// Newton's method safeguarded by bisection on the bracket `[low, high]` (`f(low) <= 0 <
/// f(high)` for an increasing `f`: a positive residual moves `high`, any other `low`).
///
/// `f(x)` returns `(residual, derivative)` and may carry state (e.g. the rule it
/// evaluates with). From `x0`, each iteration evaluates `f(x)`, stops when `|residual| <=
/// tolerances.residual`, narrows the bracket to `x`, and takes the Newton point `x -
/// residual / derivative` if it lies in the bracket (ends included), else the bracket's
/// midpoint; it stops after a step `|next - x| <= tolerances.step * next` or once `high -
/// low <= tolerances.width * high`. At most `max_iterations` evaluations.
///
/// # Example
/// ```
/// use beam::root::{Tolerances, newton_bisect};
/// let tolerances = Tolerances { residual: 1e-15, step: 1e-12, width: 1e-15 };
/// let r = newton_bisect(|x: f64| (x * x - 2.0, 2.0 * x), 2.0, (0.0, 2.0), tolerances, 50);
/// assert!(r.converged && (r.x - 2f64.sqrt()).abs() < 1e-15);
/// ```
#[inline]
pub fn newton_bisect(
    mut f: impl FnMut(f64) -> (f64, f64),
    x0: f64,
    (mut low, mut high): (f64, f64),
    tolerances: Tolerances,
    max_iterations: usize,
) -> Bracketed {
    let mut x = x0;
    let mut residual = f64::INFINITY;
    for iteration in 1..=max_iterations {
        let rate;
        (residual, rate) = f(x);
        if residual.abs() <= tolerances.residual {
            return Bracketed {
                x,
                residual,
                iterations: iteration,
                converged: true,
            };
        }
        if residual > 0.0 {
            high = x;
        } else {
            low = x;
        }
        let newton = x - residual / rate;
        let next = if newton >= low && newton <= high {
            newton
        } else {
            0.5 * (low + high)
        };
        let step = (next - x).abs();
        x = next;
        if step <= tolerances.step * x || high - low <= tolerances.width * high {
            return Bracketed {
                x,
                residual,
                iterations: iteration,
                converged: true,
            };
        }
    }
    Bracketed {
        x,
        residual,
        iterations: max_iterations,
        converged: false,
    }
}

/// Where [`newton`] stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newton {
    /// The last iterate.
    pub x: f64,
    /// Steps taken.
    pub iterations: usize,
    /// Whether `done` accepted a step (else a step was not finite, or `max_iterations`
    /// ran out).
    pub converged: bool,
}

/// Newton's method without a safeguard: `x -= step(x)` from `x0` until `done(step, x)`
/// (told the step just taken and the new `x`), a step that is not finite (not taken), or
/// `max_iterations` steps. `step(x)` is `f(x) / f'(x)` (for a minimiser, `f'(x) /
/// f''(x)`), and may record what it evaluates.
///
/// Only for problems where Newton's iteration is known to converge from `x0`: a convex
/// function's root from outside it (monotone), a convex function's minimiser.
///
/// # Example
/// ```
/// use beam::root::newton;
/// // The root of the convex x^2 - 2 from the right: monotone.
/// let r = newton(|x| (x * x - 2.0) / (2.0 * x), 3.0, |step, x| step.abs() <= 1e-15 * x, 50);
/// assert!(r.converged && (r.x - 2f64.sqrt()).abs() < 1e-15);
/// ```
#[inline]
pub fn newton(
    mut step: impl FnMut(f64) -> f64,
    x0: f64,
    done: impl Fn(f64, f64) -> bool,
    max_iterations: usize,
) -> Newton {
    let mut x = x0;
    for iteration in 1..=max_iterations {
        let s = step(x);
        if !s.is_finite() {
            return Newton {
                x,
                iterations: iteration - 1,
                converged: false,
            };
        }
        x -= s;
        if done(s, x) {
            return Newton {
                x,
                iterations: iteration,
                converged: true,
            };
        }
    }
    Newton {
        x,
        iterations: max_iterations,
        converged: false,
    }
}

/// Bisection of `[lo, hi]` on a predicate: `right(x)` says whether the sought point is at
/// or left of `x` (it is true at `hi` and false at `lo`, as `f(x) >= 0` for an increasing
/// `f`). Halves the bracket `max_iterations` times at most, stopping early when the
/// midpoint is one of the ends (the ends are adjacent floating-point numbers). Returns the
/// final `(lo, hi)`; `right`'s errors are passed through.
///
/// # Example
/// ```
/// use beam::root::bisect;
/// let (lo, hi) = bisect(|x: f64| Ok::<_, ()>(x * x >= 2.0), (1.0, 2.0), 100).unwrap();
/// assert_eq!(hi, lo.next_up());
/// assert!(lo * lo < 2.0 && hi * hi >= 2.0);
/// ```
pub fn bisect<E>(
    mut right: impl FnMut(f64) -> Result<bool, E>,
    (mut lo, mut hi): (f64, f64),
    max_iterations: usize,
) -> Result<(f64, f64), E> {
    for _ in 0..max_iterations {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if right(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok((lo, hi))
}

/// Brent's method for a root of `f` in `[a, b]`, given `f(a)` and `f(b)` of opposite
/// signs (or one of them zero). Stops when the bracket is below `tol` (absolute) or
/// `|f| <= ftol`. Returns `(root, f(root), iterations)`; `f`'s errors are passed through.
///
/// # Example
/// ```
/// use beam::root::brent;
/// let f = |x: f64| Ok::<f64, ()>(x * x * x - 2.0);
/// let (r, _, _) = brent(f, (0.0, -2.0), (2.0, 6.0), (1e-15, 0.0), 100).unwrap();
/// assert!((r - 2f64.cbrt()).abs() < 1e-14);
/// ```
pub fn brent<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    (tol, ftol): (f64, f64),
    max_iterations: usize,
) -> Result<(f64, f64, usize), E> {
    if fa == 0.0 {
        return Ok((a, fa, 0));
    }
    if fb == 0.0 {
        return Ok((b, fb, 0));
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for iteration in 1..=max_iterations {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol1 || fb.abs() <= ftol {
            return Ok((b, fb, iteration));
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = d;
            }
        } else {
            d = m;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(m) };
        fb = f(b)?;
    }
    Ok((b, fb, max_iterations))
}

/// Golden-section search for a minimum of `f` on `[a, b]` (a local one when `f` is not
/// unimodal there), to an interval below `tol` (at most 200 steps). Returns `(x, f(x))`,
/// the better of the last two interior points; `f`'s errors are passed through.
///
/// # Example
/// ```
/// use beam::root::golden;
/// let (x, _) = golden(|x: f64| Ok::<f64, ()>((x - 0.3).powi(2)), 0.0, 1.0, 1e-10).unwrap();
/// assert!((x - 0.3).abs() < 1e-9);
/// ```
pub fn golden<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    mut a: f64,
    mut b: f64,
    tol: f64,
) -> Result<(f64, f64), E> {
    const R: f64 = 0.618_033_988_749_894_8;
    let mut x1 = b - R * (b - a);
    let mut x2 = a + R * (b - a);
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        if f1 <= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - R * (b - a);
            f1 = f(x1)?;
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + R * (b - a);
            f2 = f(x2)?;
        }
    }
    Ok(if f1 <= f2 { (x1, f1) } else { (x2, f2) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_and_minima() {
        let f = |x: f64| Ok::<f64, ()>(x * x * x - 2.0);
        let (r, _, it) = brent(f, (0.0, -2.0), (2.0, 6.0), (1e-15, 0.0), 100).unwrap();
        assert!((r - 2f64.cbrt()).abs() < 1e-14 && it < 20);
        // A zero end is the root.
        assert_eq!(
            brent(f, (0.0, 0.0), (2.0, 6.0), (1e-15, 0.0), 100),
            Ok((0.0, 0.0, 0))
        );
        let (x, _) = golden(|x: f64| Ok::<f64, ()>((x - 0.3).powi(2)), 0.0, 1.0, 1e-10).unwrap();
        assert!((x - 0.3).abs() < 1e-9);
        // Errors pass through.
        assert_eq!(golden(|_| Err::<f64, _>("no"), 0.0, 1.0, 1e-10), Err("no"));
    }

    #[test]
    fn bisection_reaches_adjacent_floats_and_counts_its_halvings() {
        let (lo, hi) = bisect(|x: f64| Ok::<_, ()>(x.cos() <= 0.0), (0.0, 2.0), 200).unwrap();
        assert_eq!(hi, lo.next_up());
        assert!(
            lo.cos() > 0.0 && hi.cos() <= 0.0 && (lo - std::f64::consts::FRAC_PI_2).abs() < 1e-15
        );
        let (lo, hi) = bisect(|x: f64| Ok::<_, ()>(x >= 0.3), (0.0, 1.0), 3).unwrap();
        assert_eq!((lo, hi), (0.25, 0.375));
        assert_eq!(bisect(|_| Err::<bool, _>(7), (0.0, 1.0), 3), Err(7));
    }

    #[test]
    fn newton_stops_on_its_test_and_on_a_non_finite_step() {
        let r = newton(
            |x| (x * x - 2.0) / (2.0 * x),
            3.0,
            |s, x| s.abs() <= 1e-15 * x,
            50,
        );
        assert!(r.converged && r.iterations < 8);
        assert!((r.x - 2f64.sqrt()).abs() <= 2.0 * f64::EPSILON);
        // Division by zero at the minimiser of x^2 + 1: the step is not taken.
        let r = newton(|x| (x * x + 1.0) / (2.0 * x), 0.0, |_, _| false, 50);
        assert_eq!((r.x, r.iterations, r.converged), (0.0, 0, false));
        let r = newton(|_| 1.0, 0.0, |_, _| false, 5);
        assert_eq!((r.x, r.iterations, r.converged), (-5.0, 5, false));
    }

    /// The safeguard: a Newton point outside the bracket is replaced by the midpoint, and
    /// the bracket still closes in on the root.
    #[test]
    fn safeguarded_newton_stays_in_its_bracket() {
        let tolerances = Tolerances {
            residual: 0.0,
            step: 1e-15,
            width: 4.0 * f64::EPSILON,
        };
        // atan's Newton iteration diverges from x0 = 3 without a safeguard.
        let mut seen = Vec::new();
        let r = newton_bisect(
            |x: f64| {
                seen.push(x);
                (x.atan(), 1.0 / (1.0 + x * x))
            },
            3.0,
            (-2.0, 3.0),
            tolerances,
            200,
        );
        assert!(r.converged && r.x.abs() < 1e-15, "{r:?}");
        assert!(seen.iter().all(|x| (-2.0..=3.0).contains(x)));
        // Out of iterations.
        let r = newton_bisect(|x: f64| (x.atan(), 0.0), 3.0, (-2.0, 3.0), tolerances, 2);
        assert!(!r.converged && r.iterations == 2);
        let r = newton_bisect(|x: f64| (x, 1.0), 3.0, (-2.0, 3.0), tolerances, 0);
        assert!(!r.converged && r.residual.is_infinite());
    }
}
