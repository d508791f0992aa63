//! An object held at both ends (two grippers) as a [`ShapeModel`]: the held elastica
//! (`crates/elastica`), clamped at the origin along +x with its far end held at
//! `(span, delta)` with tangent angle `phi`, the arc length fixed. Its shape is the
//! equilibrium `elastica::held_on` returns on the model's branch (the default, upper:
//! Newton from the analytic held beam's member bulging to +y, and below a quarter of the
//! length continuation in the span along the same bulge, which between parallel grippers
//! stays stable down to where the rod touches itself, 0.1513 of the length; least-energy:
//! the lower-energy member, with continuation fallbacks), and only stable equilibria have
//! a shape: an unstable one is not where a held cable rests ([`ShapeError::Unstable`]).
//! Optionally a curve that touches itself has none either ([`ShapeError::SelfContact`]):
//! the solver does not know about contact, and below that span returns the bulge with
//! its strands crossed.
//!
//! The solve is a function of the end pose, but not a continuous one everywhere: a pose
//! can have two stable equilibria (a cable bulging up or down between parallel grippers),
//! and the solver's choice switches where the analytic seed's does. A motion across such
//! a switch is a snap-through, not a motion: the discrete check finds it (consecutive
//! shapes stay far apart however often the step is halved) and the motion bound refuses
//! it (the solves along the motion disagree with its speed bound).

use super::{Equilibrium, MotionBound, NoBound, Sampled, ShapeModel};
use crate::geometry::{Point, place, segment_segment_distance_sq};
use crate::model::ShapeError;
use crate::space::{Config, Interval};

/// How large grippers are drawn, as a share of the object's length.
pub const GRIPPER_SHARE: f64 = 0.06;

/// The outlines of the grippers of an object held at both ends in `q`, each an open jaw of
/// 4 points around one end (mouth toward the object, `size` deep and `size` wide): first
/// the clamp's (behind `(x0, y0)` along `-theta0`), then the far one's (beyond the far end
/// `(span, delta)` along its tangent `theta0 + phi`). Read from the configuration alone.
fn gripper_outlines(q: &Config, size: f64) -> [[Point; 4]; 2] {
    let frame = q.theta.sin_cos();
    let far = place(&Point::new(q.span, q.delta), q.x, q.y, frame);
    let jaw = |end: Point, angle: f64, behind: f64| {
        let (s, c) = angle.sin_cos();
        let (t, n) = (nalgebra::Vector2::new(c, s), nalgebra::Vector2::new(-s, c));
        let (half, back) = (0.5 * size * n, behind * size * t);
        [end + half, end + half - back, end - half - back, end - half]
    };
    [
        jaw(Point::new(q.x, q.y), q.theta, 1.0),
        jaw(far, q.theta + q.phi, -1.0),
    ]
}

/// Halvings of a motion whose bound the quadratic model does not trust.
const MAX_SPLITS: u32 = 6;

/// The held elastica of one object.
#[derive(Debug, Clone, Copy)]
pub struct HeldModel {
    length: f64,
    samples: usize,
    /// `Some(radius)`: a curve whose parts come within `2 radius` of each other (away
    /// from its own bends) has no shape.
    self_contact: Option<f64>,
    /// Which member of the analytic held beam seeds each solve.
    branch: elastica::HeldBranch,
    /// Unstable equilibria have shapes too (`beamplan shape` shows them; planning never).
    unstable_allowed: bool,
}

impl HeldModel {
    /// The held rod of arc length `length`, sampled at `samples` points.
    ///
    /// # Errors
    /// A length that is not positive and finite, or fewer than 2 samples.
    pub fn new(length: f64, samples: usize) -> Result<HeldModel, ShapeError> {
        // A solve of the gentle bulge checks the inputs the way every later solve will.
        elastica::held(length, 0.9 * length, 0.0, 0.0, samples)?;
        Ok(HeldModel {
            length,
            samples,
            self_contact: None,
            branch: elastica::HeldBranch::Upper,
            unstable_allowed: false,
        })
    }

    /// The same model, seeding each solve from the analytic held beam's member `branch`
    /// (the default, [`elastica::HeldBranch::Upper`], follows one bulge continuously,
    /// below [`elastica::BRANCH_FOLLOW_BELOW`] of the length by continuation in the span;
    /// [`elastica::HeldBranch::LeastEnergy`] takes the lower-energy bulge, which switches
    /// sides at `phi = 0`).
    pub fn on_branch(self, branch: elastica::HeldBranch) -> HeldModel {
        HeldModel { branch, ..self }
    }

    /// The same model, giving unstable equilibria a shape too when `allowed` (to show them,
    /// with their stability; a planner's model never does).
    pub fn accepting_unstable(self, allowed: bool) -> HeldModel {
        HeldModel {
            unstable_allowed: allowed,
            ..self
        }
    }

    /// The same model, giving no shape to curves that touch themselves: two parts of the
    /// curve more than `pi radius` apart along it must stay more than `2 radius` apart
    /// (an object of half-thickness `radius` may bend to a radius of `radius`, not
    /// overlap itself).
    pub fn forbid_self_contact(self, radius: f64) -> HeldModel {
        HeldModel {
            self_contact: Some(radius),
            ..self
        }
    }

    /// The rod's arc length.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The solved, stable rod of `q`'s far-end pose `(span, delta, phi)`, at the model's
    /// sample count.
    ///
    /// # Errors
    /// An unreachable pose (`|(span, delta)| >= length`), no converged equilibrium, an
    /// unstable one, or (when forbidden) self-contact.
    pub fn solve(&self, q: &Config) -> Result<elastica::Elastica, ShapeError> {
        let (rod, _, screened_stable) = elastica::held_on(
            self.length,
            q.span,
            q.delta,
            q.phi,
            self.samples,
            self.branch,
        )?;
        // The solver's own conjugate-point screen (on Newton's last Jacobian integration)
        // decides: it agreed with the full test on 2000 of 2000 poses
        // (crates/elastica/NOTES.md) and can differ only within the last Newton
        // correction of a fold, and the full test would add 16 us to a 25 us solve.
        if !screened_stable && !self.unstable_allowed {
            return Err(unstable(&rod));
        }
        Ok(rod)
    }

    /// The bound of the change from `a` to `b`, split into parts where the quadratic model
    /// is not trusted (travel adds up over the parts).
    fn bound(&self, a: [f64; 3], b: [f64; 3], splits: u32) -> Option<f64> {
        let from = (a[0], a[1], a[2]);
        let to = (b[0], b[1], b[2]);
        match elastica::held_displacement_bound_on(self.length, from, to, self.branch) {
            Ok(m) => Some(super::elastica::EXTRA_SAFETY * m.speed),
            Err(elastica::ElasticaError::Domain { .. }) if splits < MAX_SPLITS => {
                let mid = [0, 1, 2].map(|i| 0.5 * (a[i] + b[i]));
                Some(self.bound(a, mid, splits + 1)? + self.bound(mid, b, splits + 1)?)
            }
            Err(_) => None,
        }
    }
}

/// The error of a rod whose screen found no stable equilibrium (the accurate test says
/// where its conjugate point is, when it finds one).
fn unstable(rod: &elastica::Elastica) -> ShapeError {
    let conjugate_point = match rod.stability() {
        Ok(elastica::Stability::Unstable { conjugate_point }) => conjugate_point * rod.length(),
        _ => rod.length(),
    };
    ShapeError::Unstable { conjugate_point }
}

/// The first pair of segments of the polyline `points` (spaced `h` in arc length, each
/// within `gap` of the curve) more than `pi radius` apart along the curve whose distance
/// is at most `2 (radius + gap)`: `(first segment, second segment, distance)`.
fn self_contact(points: &[Point], h: f64, radius: f64, gap: f64) -> Option<(usize, usize, f64)> {
    let required = 2.0 * (radius + gap);
    let segments = points.len().saturating_sub(1);
    // Segments i and j > i are (j - i - 1) h apart along the curve between their ends;
    // a curve shorter than pi radius has no two parts far enough apart to count.
    let apart = (std::f64::consts::PI * radius / h).ceil();
    if apart >= segments as f64 {
        return None;
    }
    let skip = (apart as usize).max(1) + 1;
    for i in 0..segments {
        let (a, b) = (&points[i], &points[i + 1]);
        let mid = nalgebra::center(a, b);
        for j in (i + skip)..segments {
            let (c, d) = (&points[j], &points[j + 1]);
            // Midpoints of segments of length h: the segments are at least this far apart.
            let far = (nalgebra::center(c, d) - mid).norm() - h;
            if far > required {
                continue;
            }
            let distance = segment_segment_distance_sq(a, b, c, d).sqrt();
            if distance <= required {
                return Some((i, j, distance));
            }
        }
    }
    None
}

impl ShapeModel for HeldModel {
    fn samples(&self) -> usize {
        self.samples
    }

    /// Points equally spaced in arc length `h`; the chord gap is `h^2 / 8 max|kappa|`.
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError> {
        let rod = self.solve(q)?;
        let chord_gap = super::elastica::chord_gap(&rod, self.samples);
        if let Some(radius) = self.self_contact {
            let h = self.length / (self.samples - 1) as f64;
            if let Some((first, second, distance)) =
                self_contact(rod.points(), h, radius, chord_gap)
            {
                return Err(ShapeError::SelfContact {
                    first: first as f64 * h,
                    second: second as f64 * h,
                    distance,
                    radius,
                });
            }
        }
        out.clear();
        out.extend_from_slice(rod.points());
        Ok(Sampled { chord_gap })
    }

    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError> {
        super::elastica::rod_curve(&self.solve(q)?, points)
    }

    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        Ok(self.solve(q)?.curvature_energy())
    }

    /// The crate's measured bound of the held rod (`elastica::held_displacement_bound_on`,
    /// split where its quadratic model is not trusted), times the free end's further
    /// `EXTRA_SAFETY` (the crate validated it on spans 0.5 to 0.95 and `|phi| <= 0.8`;
    /// scenes go beyond); a motion with no equilibrium somewhere, or whose solves change
    /// branch, has no bound, so that it is never certified. The reach is the rod's length.
    fn motion_bound(&self, a: &Config, b: &Config) -> Result<MotionBound, NoBound> {
        let pose = |q: &Config| [q.span, q.delta, q.phi];
        let travel = self.bound(pose(a), pose(b), 0).ok_or(NoBound::Motion)?;
        Ok(MotionBound {
            reach: self.length,
            travel,
        })
    }

    fn equilibrium(&self, q: &Config) -> Result<Equilibrium, ShapeError> {
        super::elastica::rod_equilibrium(&self.solve(q)?)
    }

    /// Both grippers, drawn `GRIPPER_SHARE` of the length deep and wide.
    fn grippers(&self, q: &Config) -> Option<[[Point; 4]; 2]> {
        Some(gripper_outlines(q, GRIPPER_SHARE * self.length))
    }

    /// The far end's Jacobi determinant over the straight rod's (0 when unstable).
    fn stability_margin(&self, q: &Config) -> Option<f64> {
        match self.solve(q).ok()?.stability().ok()? {
            elastica::Stability::Stable { end_determinant } => Some(end_determinant),
            elastica::Stability::Unstable { .. } => Some(0.0),
        }
    }

    /// Stability (and Newton's convergence from the seed) can fail between two states
    /// that pass.
    fn shapes_checked_along_motions(&self) -> bool {
        true
    }

    fn check_ranges(&self, delta: Interval, _phi: Interval) -> Result<(), ShapeError> {
        super::elastica::reachable(delta, self.length)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(span: f64, delta: f64, phi: f64) -> Config {
        Config::from_held_array([0.0, 0.0, 0.0, span, delta, phi])
    }

    #[test]
    fn parallel_grippers_at_sixty_percent_hold_a_stable_bulge() {
        let model = HeldModel::new(1.0, 64).unwrap();
        let rod = model.solve(&pose(0.6, 0.0, 0.0)).unwrap();
        assert!((rod.tip().x - 0.6).abs() < 1e-9 && rod.tip().y.abs() < 1e-9);
        assert!(rod.tip_angle().abs() < 1e-9);
        let mut points = Vec::new();
        model
            .sample_into(&pose(0.6, 0.0, 0.0), &mut points)
            .unwrap();
        assert_eq!(points.len(), 64);
        assert!(points.iter().map(|p| p.y.abs()).fold(0.0, f64::max) > 0.3);
    }

    #[test]
    fn unreachable_and_self_touching_poses_have_no_shape() {
        let model = HeldModel::new(1.0, 64).unwrap();
        assert!(model.solve(&pose(0.8, 0.7, 0.0)).is_err());
        // Grippers nearly together and facing each other: the loop closes on itself.
        let tight = pose(0.02, 0.0, std::f64::consts::PI);
        let loops = model.on_branch(elastica::HeldBranch::LeastEnergy);
        loops.solve(&tight).unwrap();
        let err = loops
            .forbid_self_contact(0.05)
            .sample_into(&tight, &mut Vec::new())
            .unwrap_err();
        assert!(matches!(err, ShapeError::SelfContact { .. }), "{err}");
        // The upper branch's seed (a graph over the span) has no member facing back.
        assert!(model.solve(&tight).is_err());
        let thick = model.forbid_self_contact(0.05);
        // A gentle bulge is far from touching itself.
        thick
            .sample_into(&pose(0.8, 0.0, 0.0), &mut Vec::new())
            .unwrap();
    }

    #[test]
    fn self_contact_finds_a_crossing_and_skips_bends() {
        // A polyline folded back on itself at distance 0.01.
        let h = 0.1;
        let mut points: Vec<Point> = (0..6).map(|i| Point::new(i as f64 * h, 0.0)).collect();
        points.extend((0..6).rev().map(|i| Point::new(i as f64 * h, 0.01)));
        assert!(self_contact(&points, h, 0.01, 0.0).is_some());
        assert!(self_contact(&points, h, 0.004, 0.0).is_none());
        assert!(self_contact(&points[..6], h, 0.01, 0.0).is_none());
        // A straight line never touches itself, however thick.
        let line: Vec<Point> = (0..20).map(|i| Point::new(i as f64 * h, 0.0)).collect();
        assert!(self_contact(&line, h, 0.3, 0.0).is_none());
        // Arcs of radius 0.1, 256 points a length 2 pi 0.1 / 200 apart: a half turn and a
        // thickness 0.099 bend within themselves (no contact); three quarters of a turn
        // bring the ends 0.14 apart, within 2 x 0.099; a whole turn closes.
        let arc = |turn: f64| -> (Vec<Point>, f64) {
            let step = std::f64::consts::TAU / 200.0;
            let n = (turn / step).round() as usize;
            let p = (0..=n)
                .map(|i| {
                    let a = i as f64 * step;
                    Point::new(0.1 * a.sin(), 0.1 * (1.0 - a.cos()))
                })
                .collect();
            (p, 0.1 * step)
        };
        let (half, h) = arc(std::f64::consts::PI);
        assert!(self_contact(&half, h, 0.099, 0.0).is_none());
        let (three_quarters, h) = arc(1.5 * std::f64::consts::PI);
        assert!(self_contact(&three_quarters, h, 0.099, 0.0).is_some());
        assert!(self_contact(&three_quarters, h, 0.05, 0.0).is_none());
        let (whole, h) = arc(std::f64::consts::TAU);
        assert!(self_contact(&whole, h, 0.01, 0.0).is_some());
    }
}
