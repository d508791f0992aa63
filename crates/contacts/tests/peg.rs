//! Resting on a round peg: the returned curve is tangent to the peg's circle at the
//! contact, passes through it, meets the end conditions and stays outside the circle; a
//! peg that only touches the free curve carries no load.
mod common;

use beamplan_contacts::{Family, ObstacleSide, Peg, Shape, SupportedBeam, rest_on_peg};
use common::Rng;
use nalgebra::Point2;

/// The free cubic of the case (the spline family with no support).
fn free(length: f64, extensible: bool, delta: f64, phi: f64) -> beamplan_contacts::SupportedShape {
    SupportedBeam::new(Family::Spline, length, extensible, &[])
        .unwrap()
        .shape(delta, phi)
        .unwrap()
}

/// The least distance from `center` to 4001 points of the curve.
fn least_distance(shape: &impl Shape, center: Point2<f64>) -> f64 {
    let l = shape.span();
    (0..=4000)
        .map(|i| {
            let x = l * i as f64 / 4000.0;
            (Point2::new(x, shape.derivatives(x)[0]) - center).norm()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Where the free curve of slope `slope` would touch the peg.
fn guess(center: Point2<f64>, radius: f64, side: ObstacleSide, slope: f64) -> f64 {
    center.x - side.sign() * radius * slope / (1.0 + slope * slope).sqrt()
}

/// A random free cubic and a round peg by it: the `index`th case of a test.
struct Case {
    length: f64,
    extensible: bool,
    delta: f64,
    phi: f64,
    /// The free curve's span.
    span: f64,
    /// Where along it the peg sits, the curve's point and slope there.
    x: f64,
    point: Point2<f64>,
    slope: f64,
    radius: f64,
    side: ObstacleSide,
}

impl Case {
    fn draw(rng: &mut Rng, index: usize) -> Case {
        let length = rng.range(0.5, 2.0);
        let extensible = index.is_multiple_of(2);
        let delta = rng.range(-0.3, 0.3) * length;
        let phi = rng.range(-0.6, 0.6);
        let curve = free(length, extensible, delta, phi);
        let span = curve.span();
        let x = rng.range(0.25, 0.75) * span;
        let [v, slope, _] = curve.derivatives(x);
        let radius = rng.range(0.02, 0.2) * length;
        let side = if index % 4 < 2 {
            ObstacleSide::Below
        } else {
            ObstacleSide::Above
        };
        Case {
            length,
            extensible,
            delta,
            phi,
            span,
            x,
            point: Point2::new(x, v),
            slope,
            radius,
            side,
        }
    }

    /// The peg's centre one radius from the curve along its normal, on the peg's side,
    /// less `depth` (pressed into the curve by that much).
    fn center(&self, depth: f64) -> Point2<f64> {
        let normal = Point2::new(-self.slope, 1.0) / self.slope.hypot(1.0);
        self.point - normal.coords * self.side.sign() * (self.radius - depth)
    }

    /// The object resting on the peg at `center`.
    fn rest(
        &self,
        center: Point2<f64>,
    ) -> Result<beamplan_contacts::PegShape, beamplan_contacts::ContactError> {
        let (c, r, side) = (center, self.radius, self.side);
        rest_on_peg(
            Family::Spline,
            self.length,
            self.extensible,
            &Peg::round(c, r),
            side,
            self.delta,
            self.phi,
            (self.span, guess(c, r, side, self.slope)),
        )
    }
}

#[test]
fn a_peg_pressed_into_the_free_curve_holds_every_condition() {
    let mut rng = Rng(71);
    let (mut solved, mut clear) = (0, 0);
    for case in 0..400 {
        let k = Case::draw(&mut rng, case);
        let (length, delta, phi, radius, side) = (k.length, k.delta, k.phi, k.radius, k.side);
        // Pressed into the curve by up to half a radius.
        let center = k.center(rng.range(0.0, 0.5) * radius);
        let Ok(rest) = k.rest(center) else {
            continue;
        };
        solved += 1;
        let (shape, c) = (&rest.shape, rest.contact.position);
        let [vs, ds, _] = shape.derivatives(c.x);
        let tol = 1e-10 * length;
        assert!(
            ((c - center).norm() - radius).abs() <= tol,
            "case {case}: off the circle"
        );
        assert!(
            (vs - c.y).abs() <= tol,
            "case {case}: not through the contact"
        );
        let tangency = ds * (c.y - center.y) + (c.x - center.x);
        assert!(
            tangency.abs() <= tol,
            "case {case}: not tangent ({tangency:e})"
        );
        let [v_end, d_end, _] = shape.derivatives(shape.span());
        assert!((v_end - delta).abs() <= tol && (d_end - phi.tan()).abs() <= 1e-10);
        assert!(shape.derivatives(0.0)[0].abs() <= tol && shape.derivatives(0.0)[1].abs() <= 1e-10);
        if !k.extensible {
            assert!((shape.arc_length() - length).abs() <= 1e-9 * length);
        }
        assert!(rest.contact.pushes, "case {case}: a peg pressed in pulls");
        assert!(rest.contact.reaction * side.sign() >= 0.0);
        if least_distance(shape, center) >= radius * (1.0 - 1e-9) {
            clear += 1;
        }
    }
    assert!(solved >= 380, "{solved} of 400 solved");
    // A small deflection's pressed curve can still cut the circle elsewhere on a sharply
    // curved peg; most cases stay clear.
    assert!(
        clear >= solved * 9 / 10,
        "{clear} of {solved} clear of the peg"
    );
}

#[test]
fn a_peg_touching_the_free_curve_carries_no_load() {
    let mut rng = Rng(72);
    for case in 0..200 {
        let k = Case::draw(&mut rng, case);
        let (length, l, x) = (k.length, k.span, k.x);
        let rest = k.rest(k.center(0.0)).unwrap();
        let scale = rest.shape.reaction_scale().max(1.0 / (l * l));
        assert!(
            rest.contact.reaction.abs() <= 1e-9 * scale,
            "case {case}: {:e}",
            rest.contact.reaction
        );
        assert!(
            (rest.contact.position.x - x).abs() <= 1e-7 * length,
            "case {case}"
        );
    }
}

#[test]
fn the_reaction_grows_from_zero_as_the_peg_presses_in() {
    let curve = free(1.0, false, 0.1, 0.2);
    let x = 0.5 * curve.span();
    let [v, slope, _] = curve.derivatives(x);
    let normal = Point2::new(-slope, 1.0) / (1.0 + slope * slope).sqrt();
    let mut last = 0.0;
    for k in 1..=10 {
        let depth = 0.002 * k as f64;
        let center = Point2::new(x, v) - normal.coords * (0.05 - depth);
        let peg = Peg::round(center, 0.05);
        let rest = rest_on_peg(
            Family::Spline,
            1.0,
            false,
            &peg,
            ObstacleSide::Below,
            0.1,
            0.2,
            (curve.span(), x),
        )
        .unwrap();
        assert!(
            rest.contact.reaction > last,
            "depth {depth}: {} after {last}",
            rest.contact.reaction
        );
        last = rest.contact.reaction;
    }
}

/// Pins a fixed bug: the inextensible span solve of a support 3 % of the span before the
/// free end reported "no span" on 21 of 2001 such supports, when its residual sat at the
/// arc length's rounding floor (a few eps, above its 4 eps tolerance) and stopped falling.
#[test]
fn a_support_near_the_free_end_has_a_span_at_the_rounding_floor() {
    let (delta, phi) = (0.03214540949021863, 0.1377981340746337);
    let center = Point2::new(0.9751148237035008, -0.08072414668010734);
    for k in 0..=2000 {
        let x = 0.964 + 2e-6 * k as f64;
        let y = center.y + (0.11f64 * 0.11 - (x - center.x) * (x - center.x)).sqrt();
        let beam = SupportedBeam::new(Family::Spline, 1.0, false, &[Point2::new(x, y)]).unwrap();
        let shape = beam
            .shape(delta, phi)
            .unwrap_or_else(|e| panic!("x = {x}: {e}"));
        assert!((shape.arc_length() - 1.0).abs() <= 1e-12, "x = {x}");
    }
}

/// The nearest point of the convex polygon `corners` (counter-clockwise) to `p` outside it.
fn nearest_on_polygon(corners: &[Point2<f64>], p: Point2<f64>) -> Point2<f64> {
    let n = corners.len();
    (0..n)
        .map(|i| {
            let (a, b) = (corners[i], corners[(i + 1) % n]);
            let t = ((p - a).dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
            a + (b - a) * t
        })
        .min_by(|x, y| (p - x).norm().total_cmp(&(p - y).norm()))
        .unwrap()
}

#[test]
fn a_block_pressed_into_the_free_curve_holds_every_condition_where_it_rests() {
    let mut rng = Rng(73);
    let (mut solved, mut clear, mut on_face) = (0, 0, 0);
    for case in 0..600 {
        let length = 1.0;
        let extensible = case % 2 == 0;
        let (delta, phi) = (rng.range(-0.3, 0.3), rng.range(-0.6, 0.6));
        let curve = free(length, extensible, delta, phi);
        let l = curve.span();
        let x = rng.range(0.25, 0.75) * l;
        let v = curve.derivatives(x)[0];
        let side = if case % 4 < 2 {
            ObstacleSide::Below
        } else {
            ObstacleSide::Above
        };
        // A rotated block whose nearest face or corner is pushed up to 0.02 past the curve.
        let (hw, hh, angle) = (
            rng.range(0.02, 0.2),
            rng.range(0.02, 0.2),
            rng.range(-0.8, 0.8),
        );
        let radius = 0.01;
        let (sin, cos) = f64::sin_cos(angle);
        let reach = hw * sin.abs() + hh * cos.abs() + radius;
        let center = Point2::new(x, v - side.sign() * (reach - rng.range(0.0, 0.02)));
        let corners: Vec<Point2<f64>> = [(-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh)]
            .iter()
            .map(|&(a, b)| center + nalgebra::Vector2::new(cos * a - sin * b, sin * a + cos * b))
            .collect();
        let peg = Peg::rounded_polygon(&corners, radius).unwrap();
        let Ok(rest) = rest_on_peg(
            Family::Spline,
            length,
            extensible,
            &peg,
            side,
            delta,
            phi,
            (l, x),
        ) else {
            continue;
        };
        solved += 1;
        let (shape, c) = (&rest.shape, rest.contact.position);
        let [vs, ds, _] = shape.derivatives(c.x);
        let tol = 1e-10;
        let foot = nearest_on_polygon(&corners, c);
        assert!(
            ((c - foot).norm() - radius).abs() <= tol,
            "case {case}: off the outline"
        );
        assert!(
            (vs - c.y).abs() <= tol,
            "case {case}: not through the contact"
        );
        let normal = (c - foot) / radius;
        let tangency = normal.x + ds * normal.y;
        assert!(
            tangency.abs() <= 1e-9,
            "case {case}: not tangent ({tangency:e})"
        );
        let [v_end, d_end, _] = shape.derivatives(shape.span());
        assert!((v_end - delta).abs() <= tol && (d_end - phi.tan()).abs() <= 1e-10);
        if !rest.contact.pushes {
            continue;
        }
        let least = (0..=4000)
            .map(|i| {
                let x = shape.span() * i as f64 / 4000.0;
                peg.distance(Point2::new(x, shape.derivatives(x)[0]))
            })
            .fold(f64::INFINITY, f64::min);
        if least >= radius * (1.0 - 1e-9) {
            clear += 1;
            // On a face: the foot is inside an edge, not at a corner.
            on_face += usize::from(corners.iter().all(|k| (foot - k).norm() > 1e-9));
        }
    }
    eprintln!(
        "{solved} of 600 tangent points found, {clear} pushing and clear of the block, {on_face} of them on a face"
    );
    assert!(solved >= 500, "{solved} of 600 solved");
    assert!(
        clear >= 400 && on_face >= 5,
        "{clear} clear, {on_face} on a face"
    );
}
