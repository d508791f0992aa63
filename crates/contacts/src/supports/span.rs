//! The inextensible span solve: `arc_length(L) = length` with the supports fixed in the
//! local frame.

use beam::root::{SpanFailure, solve_arc_span};

use crate::error::ContactError;

use super::{MIN_RELATIVE_GAP, Solved, SupportedBeam};

/// Solves the span for `delta` and `slope = tan(phi)` by [`solve_arc_span`].
///
/// The least admissible span keeps the last support `MIN_RELATIVE_GAP * L` before the
/// free end (with no supports: `|delta|`, where the arc length is at least `|delta|`) and
/// the system conditioned (a trial span where it is not raises the floor). If the arc
/// length at the floor still exceeds the length, no admissible span exists: the solved
/// span would leave a support at or beyond the free end, [`ContactError::SpanUnreachable`].
pub(super) fn solve_span(
    beam: &SupportedBeam,
    delta: f64,
    slope: f64,
) -> Result<Solved, ContactError> {
    let length = beam.length;
    let last = beam.supports.last().map_or(0.0, |p| p.x);
    // With no support only the scale bounds the span below (a steep graph's span may be
    // shorter than its deflection).
    let l_min = if beam.supports.is_empty() {
        1e-9 * length
    } else {
        last / (1.0 - MIN_RELATIVE_GAP) * (1.0 + 4.0 * f64::EPSILON)
    };
    // Trial spans skip the conditioning estimate; a nearly singular trial gives a huge
    // (or non-finite) arc length, which reads as "too long". The root is re-solved with
    // the check.
    // The polyline from the clamp through the supports to the end is never longer than
    // the curve: where it reaches the length, the residual is not negative, and a start
    // closer to the root than `length`. If it cannot reach, no span can.
    let (mut chain, mut last_point) = (0.0, nalgebra::Point2::origin());
    for p in &beam.supports {
        chain += (p - last_point).norm();
        last_point = *p;
    }
    let (reach, rise) = (length - chain, delta - last_point.y);
    if reach <= rise.abs() {
        return Err(ContactError::SpanUnreachable {
            last_support: last,
            length,
        });
    }
    let start = (last_point.x + ((reach - rise) * (reach + rise)).sqrt()).min(length);
    if start <= l_min {
        return Err(ContactError::SpanUnreachable {
            last_support: last,
            length,
        });
    }
    let base = |l: f64| {
        let run = l - last_point.x;
        let chord = run.hypot(rise);
        (chain + chord, run / chord)
    };
    let outcome = solve_arc_span(length, (l_min, start), base, |span| {
        match beam.solve_checked(span, delta, slope, false) {
            Ok(solved) => {
                let r = solved.curve.arc_length() - length;
                Ok(r.is_finite().then_some((r, ())))
            }
            Err(ContactError::IllConditioned { .. }) => Ok(None),
            Err(e) => Err(e),
        }
    })?;
    match outcome {
        Ok((span, ())) => beam.solve_at(span, delta, slope),
        Err(SpanFailure::Unreachable) => Err(ContactError::SpanUnreachable {
            last_support: last,
            length,
        }),
        Err(SpanFailure::NoConvergence(residual)) => Err(ContactError::SpanSolveFailed {
            iterations: 100,
            residual,
        }),
    }
}
