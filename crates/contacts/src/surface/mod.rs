//! An object lying on a surface from the clamp to a tangent point `B`, free from `B` to
//! the free end (the paper's Fig. 2 and the end of Section 2).
//!
//! The surface is tangent to the clamp's tangent line at the clamp: [`Surface::Flat`] is
//! the local x axis itself, [`Surface::Circle`] a circle of radius `R` tangent to it at
//! the clamp. The obstacle is on the side given by an [`ObstacleSide`]: `Below` puts it
//! at -y (the half-plane `y < 0`, or the disc centred at `(0, -R)`), `Above` mirrors
//! everything. The object must stay on the free side. From the clamp to `B` it lies on
//! the surface (flat: `v = 0`; circle: the exact arc, curvature `-+1/R`); from `B` on it
//! is a free beam continuous in value and slope with the surface at `B`, and, for the
//! Fourier family, in curvature too. `B` is placed where the total small-slope energy
//! is least among the placements that keep the object on the free side.

mod free;
mod geometry;
mod select;
mod shape;

use crate::contact::ObstacleSide;
use crate::error::ContactError;
use crate::validate::{check_end, positive_in_scale};
use beam::root::{SpanFailure, solve_arc_span};

pub use geometry::MAX_WRAP_ANGLE;
pub use shape::SurfaceShape;

use free::FreePart;
use geometry::{obstacle_top, wrapped_arc};

/// Least free span `L - x_B`, relative to `L`.
pub const MIN_FREE_RELATIVE: f64 = 1e-4;

/// The surface the object lies on, tangent to the local x axis at the clamp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface {
    /// The local x axis (the clamp's tangent line).
    Flat,
    /// A circle of radius `radius` tangent to the x axis at the clamp.
    Circle {
        /// The circle's radius, > 0.
        radius: f64,
    },
}

/// The free part's family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SurfaceFamily {
    /// The paper's Eq. (5) (`EI v'' = b0 + b1 sin(2 pi t / l) + b2 cos(2 pi t / l)`,
    /// `t = x - x_B`, `l = L - x_B`): its five coefficients meet the five conditions
    /// (value, slope and curvature at `B`, value and slope at the end) exactly. A quirk of
    /// the family: the free end's curvature equals `B`'s (`v''` is `l`-periodic).
    Fourier,
    /// A cubic (C1 at `B`), the exact small-deflection beam without distributed load. Its
    /// energy-optimal `B` makes the curvature continuous whenever contact is active.
    Cubic,
}

/// An object on a surface: the model, the surface, and which side the obstacle is on.
///
/// # Example
/// ```
/// use beamplan_contacts::{ObstacleSide, Shape, Surface, SurfaceBeam, SurfaceFamily};
/// let beam =
///     SurfaceBeam::new(Surface::Flat, ObstacleSide::Below, SurfaceFamily::Cubic, 1.0, true)
///         .unwrap();
/// let shape = beam.shape(0.1, 0.6).unwrap();
/// // Small slopes: the cubic lifts off where its curvature vanishes, l = 3 delta / tan(phi).
/// assert!((shape.contact_x() - (1.0 - 0.3 / 0.6f64.tan())).abs() < 1e-12);
/// assert!(shape.derivatives(0.3)[0].abs() == 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceBeam {
    surface: Surface,
    side: ObstacleSide,
    family: SurfaceFamily,
    length: f64,
    extensible: bool,
}

impl SurfaceBeam {
    /// # Errors
    /// Non-finite, non-positive or out-of-scale `length` or radius.
    pub fn new(
        surface: Surface,
        side: ObstacleSide,
        family: SurfaceFamily,
        length: f64,
        extensible: bool,
    ) -> Result<SurfaceBeam, ContactError> {
        positive_in_scale("length", length)?;
        if let Surface::Circle { radius } = surface {
            positive_in_scale("radius", radius)?;
        }
        Ok(SurfaceBeam {
            surface,
            side,
            family,
            length,
            extensible,
        })
    }

    /// The surface.
    pub fn surface(&self) -> Surface {
        self.surface
    }
    /// Where the obstacle lies.
    pub fn side(&self) -> ObstacleSide {
        self.side
    }
    /// The free part's family.
    pub fn family(&self) -> SurfaceFamily {
        self.family
    }
    /// Arc length (inextensible) or span (extensible).
    pub fn length(&self) -> f64 {
        self.length
    }
    /// Whether `length` is the span.
    pub fn extensible(&self) -> bool {
        self.extensible
    }

    /// The shape with free-end deflection `delta` and end angle `phi`.
    ///
    /// Inextensible: the span solve of the supported beams with the arc length of the
    /// wrapped part plus the free part; `B` is re-placed at every trial span.
    ///
    /// # Errors
    /// Bad end conditions, a free end inside the obstacle, no feasible `B`
    /// ([`ContactError::NoFeasibleContact`]), or a failed span solve.
    pub fn shape(&self, delta: f64, phi: f64) -> Result<SurfaceShape, ContactError> {
        let slope = check_end(delta, phi, self.length)?;
        let sign = self.side.sign();
        let (d, s) = (sign * delta, sign * slope);
        let (span, part) = if self.extensible {
            (self.length, self.free_part(self.length, d, s)?)
        } else {
            if delta.abs() >= self.length {
                return Err(ContactError::DeflectionUnreachable {
                    delta,
                    length: self.length,
                });
            }
            // A graph's span may be shorter than its deflection (a steep curve): only the
            // scale bounds it below.
            let l_min = 1e-9 * self.length;
            let outcome = solve_arc_span(
                self.length,
                (l_min, self.length),
                |l| (l, 1.0),
                |span| {
                    let part = self.free_part(span, d, s)?;
                    let arc = wrapped_arc(self.surface, part.x_b) + part.curve.arc_length();
                    Ok(Some((arc - self.length, part)))
                },
            )?;
            match outcome {
                Ok((span, part)) => (span, part),
                Err(SpanFailure::Unreachable) => {
                    return Err(ContactError::SurfaceSpanUnreachable {
                        length: self.length,
                    });
                }
                Err(SpanFailure::NoConvergence(residual)) => {
                    return Err(ContactError::SpanSolveFailed {
                        iterations: 100,
                        residual,
                    });
                }
            }
        };
        Ok(SurfaceShape::new(*self, span, delta, phi, slope, part))
    }

    /// The shape at span `span` with the tangent point forced to `x_b` (no placement,
    /// no feasibility requirement: see [`SurfaceShape::feasible`]). For exploring the
    /// energy landscape and for tests.
    ///
    /// # Errors
    /// Bad end conditions, or `x_b` outside `[0, x_max]` where `x_max` keeps a free span
    /// of `MIN_FREE_RELATIVE * span` and (circle) a wrap angle below [`MAX_WRAP_ANGLE`].
    pub fn shape_at_contact(
        &self,
        span: f64,
        delta: f64,
        phi: f64,
        x_b: f64,
    ) -> Result<SurfaceShape, ContactError> {
        positive_in_scale("span", span)?;
        let slope = check_end(delta, phi, span)?;
        crate::validate::finite("x_b", x_b)?;
        let x_max = geometry::max_contact(self.surface, span, MIN_FREE_RELATIVE);
        if !(0.0..=x_max).contains(&x_b) {
            return Err(ContactError::ContactOutOfRange {
                x_b,
                max_contact: x_max,
            });
        }
        let sign = self.side.sign();
        let part = FreePart::build(
            self.family,
            self.surface,
            span,
            x_b,
            sign * delta,
            sign * slope,
        );
        Ok(SurfaceShape::new(*self, span, delta, phi, slope, part))
    }

    /// The canonical (obstacle below) free part at span `span` for end `(d, s)`.
    fn free_part(&self, span: f64, d: f64, s: f64) -> Result<FreePart, ContactError> {
        if obstacle_top(self.surface, span).is_some_and(|top| d < top) {
            return Err(ContactError::EndInsideObstacle {
                span,
                delta: self.side.sign() * d,
                side: self.side.name(),
            });
        }
        select::select(self.family, self.surface, span, d, s)
    }
}
