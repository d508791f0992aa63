//! The span at which an expensive arc length equals a length: `arc(L) = length`, by model
//! steps on the arc length's excess over a known function (the contact models' span
//! solve: a curve through supports whose every evaluation is a linear solve).

use super::{brent, golden};

/// How a span search ended without a root.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpanFailure {
    /// The residual is still positive at the least admissible span.
    Unreachable,
    /// No convergence; the last residual.
    NoConvergence(f64),
}

/// Model iterations before falling back to Brent's method.
const MODEL_STEPS: usize = 40;
const MAX_ITERATIONS: usize = 100;
/// A residual within this many `tolerance`s is accepted as a root (the arc length's
/// quadrature rounds at a few eps of the length).
const ACCEPTED: f64 = 1e3;

/// Solves `arc(L) = length` for the span `L` in `(l_min, start]`.
///
/// * `eval(L) = Some((arc(L) - length, payload))`, or `None` when the model cannot be
///   solved at that span (too close to singular: admissible spans then start above it).
/// * `start`: a span whose residual is known not to be negative.
/// * `base(L) = (m(L), m'(L))`: a known function with `arc(L) - m(L)` slowly varying —
///   `L` itself, or the polyline through the points the curve must pass, which `arc`
///   exceeds by a bending excess `E(L)` that changes far less than `arc` does.
///
/// Each step interpolates `E` through the last (up to) three evaluations (constant,
/// linear, quadratic) and solves `m(L) + E(L) = length` for the next span by Newton's
/// method on that cheap closed-form model, kept inside the current bracket (or above
/// `l_min` until a negative residual is seen). Steps that leave the bracket bisect it;
/// after 40 model steps [`brent`] finishes (a residual that grows on the way down is a
/// minimum of `arc`, located by [`golden`]). Stops at `|residual| <= 4 eps length`.
///
/// Returns `Ok(Ok((span, payload)))` with the payload of the evaluation with the smallest
/// residual (accepted within 1000 times that tolerance), or `Ok(Err(failure))`; `eval`'s
/// errors are passed through. When `arc` is monotone the root is unique; otherwise this
/// is the largest one reached from `start`.
///
/// # Example
/// ```
/// use beam::root::solve_arc_span;
/// // arc(L) = L + 0.1 / L (a stand-in for an expensive arc length), length 1.2.
/// let (span, ()) = solve_arc_span(1.2, (0.2, 1.2), |l| (l, 1.0), |l| {
///     Ok::<_, ()>(Some((l + 0.1 / l - 1.2, ())))
/// })
/// .unwrap()
/// .unwrap();
/// assert!((span + 0.1 / span - 1.2).abs() < 1e-15);
/// ```
pub fn solve_arc_span<T, E>(
    length: f64,
    (mut l_min, start): (f64, f64),
    base: impl Fn(f64) -> (f64, f64),
    mut eval: impl FnMut(f64) -> Result<Option<(f64, T)>, E>,
) -> Result<Result<(f64, T), SpanFailure>, E> {
    let tolerance = 4.0 * f64::EPSILON * length;
    let mut best: Option<(f64, f64, T)> = None;
    let mut residual = |span: f64| -> Result<Option<f64>, E> {
        let Some((r, payload)) = eval(span)? else {
            return Ok(None);
        };
        if best.as_ref().is_none_or(|b| r.abs() < b.1.abs()) {
            best = Some((span, r, payload));
        }
        Ok(Some(r))
    };
    let Some(r0) = residual(start)? else {
        return Ok(Err(SpanFailure::Unreachable));
    };
    let mut hi = (start, r0);
    let mut lo: Option<(f64, f64)> = None;
    // The last evaluations as (L, E = arc - m).
    let mut history = [(start, r0 + length - base(start).0); 3];
    let mut count = 1;
    let mut converged = r0.abs() <= tolerance;
    let mut steps = 0;
    let mut floor_failed = false;
    while !converged && steps < MODEL_STEPS {
        steps += 1;
        let floor = lo.map_or(l_min, |l| l.0);
        let points = &history[..count.min(3)];
        let guess = match model_root(&base, points, length, floor, hi.0, history[0].0) {
            Model::Root(x) => x,
            // The model puts the root below the least admissible span: try that span.
            Model::Below if lo.is_none() && !floor_failed => l_min,
            _ => 0.5 * (floor + hi.0),
        };
        let Some(r) = residual(guess)? else {
            if lo.is_some() || hi.0 - guess <= 1e-12 * length {
                return Ok(Err(SpanFailure::Unreachable));
            }
            l_min = guess;
            floor_failed = true;
            continue;
        };
        if r >= 0.0 {
            if guess == l_min && lo.is_none() && r > ACCEPTED * tolerance {
                return Ok(Err(SpanFailure::Unreachable));
            }
            if lo.is_none() && guess < hi.0 && r >= hi.1 && hi.1 <= ACCEPTED * tolerance {
                // At the arc length's rounding floor (a few eps, above `tolerance` when
                // the curve is long or steep) the residual no longer falls: `hi` is the
                // root to within what can be resolved, not a minimum above the length.
                converged = true;
                continue;
            }
            if lo.is_none() && guess < hi.0 && r >= hi.1 {
                // The residual grew on the way down: arc(L) has a minimum above `guess`.
                // If even that minimum is above the length there is no root; otherwise
                // it brackets the largest root with `hi`.
                let (x, r_min) = golden(
                    |x| Ok(residual(x)?.unwrap_or(f64::MAX)),
                    guess,
                    hi.0,
                    1e-9 * length,
                )?;
                if r_min > tolerance {
                    return Ok(Err(SpanFailure::Unreachable));
                }
                lo = Some((x, r_min));
                converged = r_min.abs() <= tolerance;
                continue;
            }
            hi = (guess, r);
        } else {
            lo = Some((guess, r));
        }
        history = [(guess, r + length - base(guess).0), history[0], history[1]];
        count += 1;
        let width = lo.map_or(f64::INFINITY, |l| hi.0 - l.0);
        converged = r.abs() <= tolerance || width <= 4.0 * f64::EPSILON * hi.0;
    }
    if !converged {
        let Some(lo) = lo else {
            return Ok(Err(SpanFailure::NoConvergence(hi.1)));
        };
        // Both ends are solvable; a span between them that is not counts as "too long"
        // and the final residual check decides.
        let searched = brent(
            |x| Ok(residual(x)?.unwrap_or(f64::MAX)),
            lo,
            hi,
            (2.0 * f64::EPSILON * length, tolerance),
            MAX_ITERATIONS,
        )?;
        if searched.2 >= MAX_ITERATIONS && searched.1.abs() > ACCEPTED * tolerance {
            return Ok(Err(SpanFailure::NoConvergence(searched.1)));
        }
    }
    Ok(match best {
        Some((span, r, payload)) if r.abs() <= ACCEPTED * tolerance => Ok((span, payload)),
        Some((_, r, _)) => Err(SpanFailure::NoConvergence(r)),
        None => Err(SpanFailure::NoConvergence(f64::INFINITY)),
    })
}

/// Where the model puts the root.
enum Model {
    /// Inside the interval.
    Root(f64),
    /// Below the interval's floor.
    Below,
    /// Newton failed or left the interval upwards.
    Fail,
}

/// The root in `(floor, ceiling]` of `m(L) + E(L) = length`, `E` interpolating `points`
/// (Newton from `x0`, stepping down from a positive residual).
fn model_root(
    base: &impl Fn(f64) -> (f64, f64),
    points: &[(f64, f64)],
    length: f64,
    floor: f64,
    ceiling: f64,
    x0: f64,
) -> Model {
    let mut x = x0;
    for _ in 0..30 {
        let (m, dm) = base(x);
        let (e, de) = interpolate(points, x);
        let (f, df) = (m + e - length, dm + de);
        if !(df > 0.0 && f.is_finite()) {
            return Model::Fail;
        }
        let step = f / df;
        x -= step;
        if x <= floor {
            return Model::Below;
        }
        if x.is_nan() || x > ceiling {
            return Model::Fail;
        }
        if step.abs() <= 4.0 * f64::EPSILON * x {
            break;
        }
    }
    Model::Root(x)
}

/// Value and derivative at `x` of the polynomial through `points` (one, two or three).
fn interpolate(points: &[(f64, f64)], x: f64) -> (f64, f64) {
    match *points {
        [(_, e0)] => (e0, 0.0),
        [(x0, e0), (x1, e1)] => {
            let slope = (e1 - e0) / (x1 - x0);
            if slope.is_finite() {
                (e0 + slope * (x - x0), slope)
            } else {
                (e0, 0.0)
            }
        }
        [(x0, e0), (x1, e1), (x2, e2)] => {
            let d01 = (e1 - e0) / (x1 - x0);
            let d12 = (e2 - e1) / (x2 - x1);
            let c = (d12 - d01) / (x2 - x0);
            if !(d01.is_finite() && c.is_finite()) {
                return interpolate(&points[..2], x);
            }
            // Newton form: e0 + d01 (x - x0) + c (x - x0)(x - x1).
            let value = e0 + d01 * (x - x0) + c * (x - x0) * (x - x1);
            (value, d01 + c * ((x - x0) + (x - x1)))
        }
        _ => (0.0, 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_model_problem_with_few_evaluations() {
        // arc(L) = L + 0.1 / L: root of L + 0.1 / L = 1.2 below 1.2.
        let mut evals = 0;
        let out = solve_arc_span(
            1.2,
            (0.2, 1.2),
            |l| (l, 1.0),
            |l| {
                evals += 1;
                Ok::<_, ()>(Some((l + 0.1 / l - 1.2, ())))
            },
        )
        .unwrap()
        .unwrap();
        let root = (1.2 + (1.44f64 - 0.4).sqrt()) / 2.0;
        assert!((out.0 - root).abs() < 1e-14, "{} vs {root}", out.0);
        assert!(evals <= 7, "{evals} evaluations");
        // Unreachable: arc above the length everywhere.
        let out = solve_arc_span(
            1.0,
            (0.5, 1.0),
            |l| (l, 1.0),
            |l| Ok::<_, ()>(Some((l + 0.6 - 1.0, ()))),
        );
        assert_eq!(out.unwrap().unwrap_err(), SpanFailure::Unreachable);
    }
}
