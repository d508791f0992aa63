//! An object that may rest on contact obstacles (a scene's `contact = true` circles and
//! rectangles, "pegs") as on frictionless roller supports: the first sound version of
//! planning through contact.
//!
//! The configuration stays `[x0, y0, theta0, delta, phi]`; which contact is active is a
//! function of it. The equilibrium is the cubic (the exact small-deflection optimum) when
//! that curve keeps out of every contact peg, and otherwise the clamped spline through one
//! support where the curve is tangent to the outline of the peg it enters (a circle, or a
//! rectangle with corners rounded by the object's radius), pushed away from the peg
//! ([`beamplan_contacts::rest_on_peg`]). With zero reaction the two coincide, so
//! contact is made and released continuously, exactly where the reaction is zero. A
//! configuration is then invalid (no shape) when the support would have to pull, the
//! resting curve still enters a peg, two pegs would be touched at once, or no tangent
//! point lies between the clamp and the free end (2 % of the span from each).
//!
//! The shape depends on where the clamp is relative to the pegs, so unlike the other
//! models this one reads the whole configuration, and it has no motion bound: its motions
//! are checked at the resolution (measured displacements, halved until consecutive shapes
//! are that close; a jump between contact states fails the check).

use std::convert::Infallible;
use std::f64::consts::FRAC_PI_2;

use beamplan_contacts::{
    ContactError, Family, ObstacleSide, Peg, Sampler, Shape as _, SupportedShape, rest_on_peg,
    root::golden,
};

use super::{Equilibrium, GraphModel, Loads, MotionBound, NoBound, Sampled, ShapeModel};
use crate::geometry::{Point, point_segment_distance_sq};
use crate::model::ShapeError;
use crate::space::{Config, Interval};
use beam::{BeamModel, Shape};

/// Relative depth under which a point of a resting curve counts as on its peg's outline
/// (the tangency is found to ~1e-14).
const ON_PEG: f64 = 1e-9;
/// The share of a chord to which golden-section search refines the curve's distance to a
/// peg (the distance's error is of its square).
const GOLDEN_TOLERANCE: f64 = 5e-9;

/// A peg the object may rest on: its `[[obstacles]]` index and its shape in world
/// coordinates (checked once, when the scene is loaded).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactPeg {
    /// Its index in the scene file's `[[obstacles]]` list.
    pub obstacle: usize,
    /// Its outline as the object's centre line sees it (world frame).
    pub peg: Peg,
}

/// The contact a configuration rests on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActiveContact {
    /// Index in the scene's `[[obstacles]]` list.
    pub obstacle: usize,
    /// The contact point on the centre line, in the local frame.
    pub point: Point,
    /// The force the peg exerts on the object per unit EI, along local +y (its sign
    /// says where the peg lies: positive below the object).
    pub reaction: f64,
}

/// A configuration resting on a peg: the shape, and the contact.
#[derive(Debug, Clone)]
pub struct Resting {
    /// The resting curve.
    pub shape: SupportedShape,
    /// What it rests on.
    pub contact: ActiveContact,
}

/// A configuration's equilibrium: free, or resting on a peg.
enum Rest {
    /// The cubic, touching no peg.
    Free(Shape),
    Resting(Box<Resting>),
}

/// The cubic beam resting on contact pegs.
#[derive(Debug, Clone)]
pub struct ContactModel {
    length: f64,
    extensible: bool,
    /// The free cubic (the program's own tables: the fast path).
    free: GraphModel,
    sampler: Sampler,
    pegs: Vec<ContactPeg>,
}

fn contact_error(obstacle: usize) -> impl Fn(ContactError) -> ShapeError {
    move |e| ShapeError::Contact {
        obstacle,
        why: e.to_string(),
    }
}

fn sampler_error(e: ContactError) -> ShapeError {
    ShapeError::ContactShape(e.to_string())
}

impl ContactModel {
    /// # Errors
    /// An unusable length, or fewer than 2 samples.
    pub fn new(
        length: f64,
        extensible: bool,
        samples: usize,
        pegs: Vec<ContactPeg>,
    ) -> Result<ContactModel, ShapeError> {
        Ok(ContactModel {
            length,
            extensible,
            free: GraphModel::new(BeamModel::Cubic, length, extensible, samples)?,
            sampler: Sampler::new(samples).map_err(sampler_error)?,
            pegs,
        })
    }

    /// The peg `q` rests on and its shape, or `None` when `q` is free (its shape is then
    /// the cubic's).
    ///
    /// # Errors
    /// No free shape, or the contact reasons of the module docs.
    pub fn rest(&self, q: &Config) -> Result<Option<Resting>, ShapeError> {
        let mut out = Vec::with_capacity(self.sampler.samples());
        Ok(match self.equilibrium_into(q, &mut out)? {
            Rest::Free(_) => None,
            Rest::Resting(rest) => Some(*rest),
        })
    }

    /// The equilibrium of `q`, its sample points left in `out` (local frame).
    fn equilibrium_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Rest, ShapeError> {
        let free = self.free.beam().shape(q.delta, q.phi)?;
        self.free.sample_shape(&free, out);
        let frame = q.theta.sin_cos();
        let curve = |x: f64| free.deflection(x);
        let bend = free.max_second_derivative();
        let mut entered = None;
        for contact in &self.pegs {
            let peg = contact.peg.in_frame(Point::new(q.x, q.y), frame);
            let (x, least) = closest(out, free.span(), bend, &curve, &peg, peg.radius());
            if least < peg.radius() {
                if let Some((first, _, _)) = entered {
                    return Err(ShapeError::TwoContacts {
                        first,
                        second: contact.obstacle,
                    });
                }
                entered = Some((contact.obstacle, peg, x));
            }
        }
        let Some((obstacle, peg, x)) = entered else {
            return Ok(Rest::Free(free));
        };
        // The side: where the free curve passes the middle of the peg's cross-section, at
        // the peg's centre or, past an end of the curve, at the end.
        let (at, middle) = peg.middle_within(0.0, free.span());
        let side = if free.deflection(at.clamp(0.0, free.span())) > middle {
            ObstacleSide::Below
        } else {
            ObstacleSide::Above
        };
        let span = free.span();
        let rest = rest_on_peg(
            Family::Spline,
            self.length,
            self.extensible,
            &peg,
            side,
            q.delta,
            q.phi,
            (span, x),
        )
        .map_err(contact_error(obstacle))?;
        if !rest.contact.pushes {
            return Err(ShapeError::ContactPulls {
                obstacle,
                reaction: rest.contact.reaction,
            });
        }
        let shape = rest.shape;
        shape.sample_into(&self.sampler, out);
        let curve = |x: f64| shape.deflection(x);
        let bend = shape.max_second_derivative();
        let inside = peg.radius() * (1.0 - ON_PEG);
        let (_, least) = closest(out, shape.span(), bend, &curve, &peg, inside);
        if least < inside {
            return Err(ShapeError::ContactPenetrates {
                obstacle,
                depth: peg.radius() - least,
            });
        }
        for other in self.pegs.iter().filter(|p| p.obstacle != obstacle) {
            let other_peg = other.peg.in_frame(Point::new(q.x, q.y), frame);
            let within = other_peg.radius();
            let (_, least) = closest(out, shape.span(), bend, &curve, &other_peg, within);
            if least < within {
                return Err(ShapeError::TwoContacts {
                    first: obstacle,
                    second: other.obstacle,
                });
            }
        }
        Ok(Rest::Resting(Box::new(Resting {
            contact: ActiveContact {
                obstacle,
                point: rest.contact.position,
                reaction: rest.contact.reaction,
            },
            shape,
        })))
    }
}

/// Where the continuous curve `y = curve(x)` on `[0, span]` (sampled uniform in x as
/// `points`, `max |v''| <= bend`) comes closest to `peg`'s core, and how close, as far as
/// it matters for `within`: every chord that could hide a point closer than `within` (the
/// curve strays at most the chord gap from its chords; a chord is at least its distance
/// to the core's centre less the core's own radius from the core) is refined by
/// golden-section search on the true curve, its ends included; `(NaN, INFINITY)` when
/// none could.
fn closest(
    points: &[Point],
    span: f64,
    bend: f64,
    curve: &impl Fn(f64) -> f64,
    peg: &Peg,
    within: f64,
) -> (f64, f64) {
    let last = points.len() - 1;
    let dx = span / last as f64;
    let near = within + chord_gap(dx, bend);
    let far = (f64::NAN, f64::INFINITY);
    let center = peg.center();
    let core_radius = peg
        .core()
        .iter()
        .map(|p| (p - center).norm())
        .fold(0.0, f64::max);
    let reach = near + core_radius;
    let (low, high) = points
        .iter()
        .fold((points[0], points[0]), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
    if center.x < low.x - reach
        || center.x > high.x + reach
        || center.y < low.y - reach
        || center.y > high.y + reach
    {
        return far;
    }
    let at = |x: f64| peg.distance(Point::new(x, curve(x)));
    points
        .windows(2)
        .enumerate()
        .filter(|(_, w)| point_segment_distance_sq(&center, &w[0], &w[1]) < reach * reach)
        .map(|(i, _)| golden_minimum(&at, i as f64 * dx, ((i + 1) as f64 * dx).min(span)))
        .fold(far, |best, candidate| {
            if candidate.1 < best.1 {
                candidate
            } else {
                best
            }
        })
}

/// The least of `f` on `[a, b]`: golden-section search (to 5e-9 of the interval), the
/// ends compared too (the distance to a point is unimodal along one chord's stretch of a
/// gently curved graph, but its least may sit at an end).
fn golden_minimum(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let Ok(inner) = golden(
        |x| Ok::<_, Infallible>(f(x)),
        a,
        b,
        GOLDEN_TOLERANCE * (b - a),
    );
    [inner, (a, f(a)), (b, f(b))]
        .into_iter()
        .fold((f64::NAN, f64::INFINITY), |best, c| {
            if c.1 < best.1 { c } else { best }
        })
}

/// How far the curve strays from a chord `dx` long where `|v''| <= bend`.
fn chord_gap(dx: f64, bend: f64) -> f64 {
    dx * dx / 8.0 * bend
}

/// `count` points equally spaced in arc length along the polyline `dense`.
fn resample_by_arc_length(dense: &[Point], count: usize) -> Vec<Point> {
    let mut along = Vec::with_capacity(dense.len());
    along.push(0.0);
    for w in dense.windows(2) {
        along.push(along[along.len() - 1] + (w[1] - w[0]).norm());
    }
    let total = along[along.len() - 1];
    let mut segment = 0;
    (0..count)
        .map(|i| {
            let s = total * i as f64 / (count - 1) as f64;
            while segment + 2 < dense.len() && along[segment + 1] < s {
                segment += 1;
            }
            let length = along[segment + 1] - along[segment];
            let t = if length > 0.0 {
                ((s - along[segment]) / length).clamp(0.0, 1.0)
            } else {
                0.0
            };
            dense[segment] + (dense[segment + 1] - dense[segment]) * t
        })
        .collect()
}

impl ShapeModel for ContactModel {
    fn samples(&self) -> usize {
        self.sampler.samples()
    }

    /// Points uniform in x; the chord gap is `dx^2 / 8 max|v''|`.
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError> {
        let (span, bend) = match self.equilibrium_into(q, out)? {
            Rest::Free(shape) => (shape.span(), shape.max_second_derivative()),
            Rest::Resting(rest) => (rest.shape.span(), rest.shape.max_second_derivative()),
        };
        let dx = span / (self.sampler.samples() - 1) as f64;
        Ok(Sampled {
            chord_gap: chord_gap(dx, bend),
        })
    }

    /// Points uniform in arc length (resting: resampled from a polyline 8 times as fine).
    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError> {
        let Some(rest) = self.rest(q)? else {
            return self.free.curve(q, points);
        };
        if points < 2 {
            return Err(ShapeError::Beam(beam::BeamError::TooFewSamples(points)));
        }
        let fine = Sampler::new(8 * points).map_err(sampler_error)?;
        let mut dense = Vec::new();
        rest.shape.sample_into(&fine, &mut dense);
        Ok(resample_by_arc_length(&dense, points))
    }

    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        match self.rest(q)? {
            None => self.free.energy(q),
            Some(rest) => Ok(rest.shape.curvature_energy()),
        }
    }

    /// None: a contact point can slide fast along its peg.
    fn motion_bound(&self, _: &Config, _: &Config) -> Result<MotionBound, NoBound> {
        Err(NoBound::Model(
            "an object resting on pegs is checked discretely only (its contact point can slide fast along a peg, and no displacement bound is derived for it)",
        ))
    }

    /// Free: the cubic's. Resting: the spline's small-deflection loads at its ends (the
    /// peg's reaction is among [`ShapeModel::contacts`]).
    fn equilibrium(&self, q: &Config) -> Result<Equilibrium, ShapeError> {
        let Some(rest) = self.rest(q)? else {
            return self.free.equilibrium(q);
        };
        let shape = &rest.shape;
        let l = shape.span();
        let (at0, at_l) = (shape.derivatives4(0.0), shape.derivatives4(l));
        Ok(Equilibrium {
            span: l,
            arc_length: shape.arc_length(),
            energy: shape.curvature_energy(),
            loads: Loads {
                clamp_force: [0.0, at0[3]],
                clamp_moment: -at0[2],
                tip_force: [0.0, -at_l[3]],
                tip_moment: at_l[2],
            },
            stability: None,
        })
    }

    fn contacts(&self, q: &Config) -> Option<Vec<ActiveContact>> {
        Some(match self.rest(q) {
            Ok(Some(rest)) => vec![rest.contact],
            _ => Vec::new(),
        })
    }

    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError> {
        for phi in [phi.min, phi.max] {
            if phi.abs() >= FRAC_PI_2 {
                return Err(ShapeError::Beam(beam::BeamError::SlopeOutOfRange { phi }));
            }
        }
        for delta in [delta.min, delta.max] {
            if !self.extensible && delta.abs() >= self.length {
                return Err(ShapeError::Beam(beam::BeamError::DeflectionUnreachable {
                    delta,
                    length: self.length,
                }));
            }
        }
        Ok(())
    }
}
