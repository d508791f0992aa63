//! A beam on frictionless roller supports, or lying on a flat or circular surface from the
//! clamp (the paper's Sections 3-4 and Fig. 2), for `beamplan shape --support/--surface`:
//! the contact crate's shapes behind the model layer. Koh-Liu maps to the paper's Fourier
//! families, cubic to the clamped cubic spline (the exact small-deflection optimum through
//! the supports) and the cubic free part on a surface.

use beamplan_contacts::{
    Family, Shape as _, SupportedBeam, SurfaceBeam, SurfaceFamily, SurfaceShape,
};

pub use beamplan_contacts::{ContactError, ObstacleSide, Surface};

use super::{Equilibrium, Loads};
use crate::geometry::Point;
use beam::BeamModel;

/// One support's contact state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportState {
    /// Where the support was given (local frame).
    pub at: Point,
    /// The force on the object per unit EI along local +y.
    pub reaction: f64,
    /// Where an obstacle must lie for the reaction to be a push (`None` when it is zero).
    pub pushes_from: Option<ObstacleSide>,
    /// The side given with the support, if any.
    pub side: Option<ObstacleSide>,
    /// Whether the obstacle on `side` can produce the reaction (`None` without a side).
    pub pushes: Option<bool>,
}

/// A beam through roller supports.
#[derive(Debug, Clone, PartialEq)]
pub struct Supported {
    /// Span, arc length, energy and loads (the reactions are in `supports`).
    pub equilibrium: Equilibrium,
    /// Sample points, uniform in x.
    pub points: Vec<Point>,
    /// Each support's state, in the order given.
    pub supports: Vec<SupportState>,
    /// With a side given for every support: whether every reaction pushes.
    pub valid: Option<bool>,
}

/// A beam lying on a surface from the clamp, then leaving it.
#[derive(Debug, Clone, PartialEq)]
pub struct OnSurface {
    /// Span, arc length, energy and loads.
    pub equilibrium: Equilibrium,
    /// Sample points, uniform in x.
    pub points: Vec<Point>,
    /// Where the object leaves the surface (0: it does not lie on it).
    pub contact_x: f64,
    /// That point.
    pub contact_point: Point,
    /// The length lying on the surface.
    pub wrapped_length: f64,
    /// The span of the free part.
    pub free_span: f64,
    /// The point force at the contact's end, per unit EI.
    pub contact_force: f64,
    /// Whether it pushes.
    pub contact_pushes: bool,
    /// The free part keeps to the free side of the surface.
    pub feasible: bool,
}

/// `[v, v', v'', v''']` at both ends: the clamp's and the free end's loads (unit EI,
/// small-deflection reading, as the beams'); reactions are reported apart.
fn loads(at0: [f64; 4], at_l: [f64; 4]) -> Loads {
    Loads {
        clamp_force: [0.0, at0[3]],
        clamp_moment: -at0[2],
        tip_force: [0.0, -at_l[3]],
        tip_moment: at_l[2],
    }
}

/// The contact families of a beam model.
fn families(model: BeamModel) -> (Family, SurfaceFamily) {
    match model {
        BeamModel::KohLiu => (Family::Fourier, SurfaceFamily::Fourier),
        BeamModel::Cubic => (Family::Spline, SurfaceFamily::Cubic),
    }
}

/// The beam `model` of `length` (the span when `extensible`) with its free end at `delta`,
/// `phi`, through the roller supports `supports` (local points, each optionally with the
/// side its obstacle is on), sampled at `samples` points.
///
/// # Errors
/// The contact crate's: an unusable support (outside the span, too close to another), a
/// singular system, or an unreachable end.
pub fn on_supports(
    model: BeamModel,
    (length, extensible): (f64, bool),
    supports: &[(Point, Option<ObstacleSide>)],
    (delta, phi): (f64, f64),
    samples: usize,
) -> Result<Supported, ContactError> {
    let (family, _) = families(model);
    let points: Vec<Point> = supports.iter().map(|s| s.0).collect();
    let beam = SupportedBeam::new(family, length, extensible, &points)?;
    let shape = beam.shape(delta, phi)?;
    let l = shape.span();
    let equilibrium = Equilibrium {
        span: l,
        arc_length: shape.arc_length(),
        energy: shape.curvature_energy(),
        loads: loads(shape.derivatives4(0.0), shape.derivatives4(l)),
        stability: None,
    };
    // The library sorts the supports by x (distinct: it refuses near-coincident ones) and
    // reports them off its curve: match each to the given one by x.
    let sorted: Vec<usize> = shape
        .supports()
        .iter()
        .map(|p| {
            (0..points.len())
                .min_by(|&i, &j| {
                    (points[i].x - p.x)
                        .abs()
                        .total_cmp(&(points[j].x - p.x).abs())
                })
                .unwrap_or(0)
        })
        .collect();
    let given = |i: &usize| supports[*i].1;
    // The library classifies every contact; a support given no side is classified against
    // the side its reaction needs (so it pushes) and reported as unknown.
    let sides: Vec<ObstacleSide> = sorted
        .iter()
        .zip(shape.reactions())
        .map(|(i, &r)| {
            given(i).unwrap_or(ObstacleSide::required_for(r).unwrap_or(ObstacleSide::Below))
        })
        .collect();
    let classified = shape.contacts(&sides)?;
    let all_given = sorted.iter().all(|i| given(i).is_some());
    Ok(Supported {
        equilibrium,
        points: shape.points(samples)?,
        supports: sorted
            .iter()
            .zip(&classified.contacts)
            .map(|(i, c)| SupportState {
                at: points[*i],
                reaction: c.reaction,
                pushes_from: ObstacleSide::required_for(c.reaction)
                    .filter(|_| c.reaction.abs() > classified.tolerance),
                side: given(i),
                pushes: given(i).map(|_| c.pushes),
            })
            .collect(),
        valid: all_given.then_some(classified.valid),
    })
}

/// The beam `model` of `length` (the span when `extensible`) with its free end at `delta`,
/// `phi`, lying on `surface` on its `side` from the clamp on, sampled at `samples` points.
///
/// # Errors
/// The contact crate's: an unusable surface, or no equilibrium on it.
pub fn on_surface(
    model: BeamModel,
    (length, extensible): (f64, bool),
    (surface, side): (Surface, ObstacleSide),
    (delta, phi): (f64, f64),
    samples: usize,
) -> Result<OnSurface, ContactError> {
    let (_, family) = families(model);
    let beam = SurfaceBeam::new(surface, side, family, length, extensible)?;
    let shape: SurfaceShape = beam.shape(delta, phi)?;
    let l = shape.span();
    Ok(OnSurface {
        equilibrium: Equilibrium {
            span: l,
            arc_length: shape.arc_length(),
            energy: shape.curvature_energy(),
            loads: loads(shape.derivatives4(0.0), shape.derivatives4(l)),
            stability: None,
        },
        points: shape.points(samples)?,
        contact_x: shape.contact_x(),
        contact_point: shape.contact_point(),
        wrapped_length: shape.wrapped_length(),
        free_span: shape.free_span(),
        contact_force: shape.contact_force(),
        contact_pushes: shape.contact_pushes(),
        feasible: shape.feasible(),
    })
}
