//! An independent recheck of a state of an object that may rest on contact pegs.

use beamplan::beam::{Beam, BeamModel};
use beamplan::model::Resting;
use beamplan::scene::Scene;
use beamplan::space::Config;
use beamplan::validity::ObstacleKind;
use beamplan_contacts::Shape;
use nalgebra::Point2;

/// Points along a curve for the dense checks.
const DENSE: usize = 4001;

/// `q`'s rest (the model's answer) checked against the conditions it must meet, each
/// evaluated on the curve: while the independently computed free cubic (the program's
/// own beam model, not the contacts crate) keeps out of every contact peg the object is
/// free; otherwise it rests on the one peg it enters with its curve clamped at the
/// origin, meeting the free-end conditions (and the arc length when inextensible),
/// passing through the contact point on the peg's outline (a reach from its core: a
/// circle's centre, a rectangle's corners) tangent to it, C2 there with the shear jumping
/// by the reaction, cubic on each piece, pushed (never pulled) away from the peg (the
/// reaction along the outline's normal there), and no point of 4001 inside any peg.
pub fn recheck_contact_state(scene: &Scene, q: &Config) -> Result<Option<Resting>, String> {
    let Some(model) = scene.model.contact_model() else {
        return Err("not a contact scene".into());
    };
    let rest = model.rest(q).map_err(|e| e.to_string())?;
    let o = &scene.object;
    let (sin, cos) = q.theta.sin_cos();
    let to_local = |w: &Point2<f64>| {
        let (dx, dy) = (w.x - q.x, w.y - q.y);
        Point2::new(cos * dx + sin * dy, cos * dy - sin * dx)
    };
    // (index, core in the local frame, reach): a circle's centre, a rectangle's corners.
    let pegs: Vec<(usize, Vec<Point2<f64>>, f64)> = scene
        .problem
        .obstacles
        .iter()
        .filter(|p| p.contact)
        .map(|p| match p.kind {
            ObstacleKind::Circle { center, radius } => {
                (p.index, vec![to_local(&center)], radius + o.radius)
            }
            _ => (
                p.index,
                p.outline(0).iter().map(to_local).collect(),
                o.radius,
            ),
        })
        .collect();
    let free = Beam::new(BeamModel::Cubic, o.length, o.extensible)
        .and_then(|b| b.shape(q.delta, q.phi))
        .map_err(|e| e.to_string())?;
    let least = |f: &dyn Fn(f64) -> f64, span: f64, core: &[Point2<f64>]| {
        (0..DENSE)
            .map(|i| {
                let x = span * i as f64 / (DENSE - 1) as f64;
                let p = Point2::new(x, f(x));
                if inside(core, p) {
                    0.0
                } else {
                    (p - nearest(core, p)).norm()
                }
            })
            .fold(f64::INFINITY, f64::min)
    };
    let entered: Vec<usize> = pegs
        .iter()
        .filter(|(_, c, reach)| least(&|x| free.deflection(x), free.span(), c) < *reach)
        .map(|p| p.0)
        .collect();
    let Some(resting) = &rest else {
        // Dense points overestimate the least distance by at most ~1e-7 here.
        for (i, c, reach) in &pegs {
            let d = least(&|x| free.deflection(x), free.span(), c);
            if d < reach * (1.0 - 1e-6) {
                return Err(format!(
                    "free, but the free cubic enters peg {i} ({d} < {reach})"
                ));
            }
        }
        return Ok(rest);
    };
    let contact = resting.contact;
    if entered.len() > 1 || entered.first().is_some_and(|&e| e != contact.obstacle) {
        return Err(format!(
            "rests on {} but the free cubic enters {entered:?}",
            contact.obstacle
        ));
    }
    let (_, core, reach) = pegs.iter().find(|p| p.0 == contact.obstacle).unwrap();
    let (core, reach) = (core.as_slice(), *reach);
    if least(&|x| free.deflection(x), free.span(), core) > reach * (1.0 + 1e-6) {
        return Err("rests on a peg the free cubic keeps out of".into());
    }
    let shape = &resting.shape;
    let span = shape.span();
    let tol = 1e-9 * o.length;
    let [v0, d0, _, _] = shape.derivatives4(0.0);
    let [vl, dl, _, _] = shape.derivatives4(span);
    if v0.abs() > tol || d0.abs() > 1e-9 {
        return Err(format!("clamp: v(0) = {v0:e}, v'(0) = {d0:e}"));
    }
    if (vl - q.delta).abs() > tol || (dl - q.phi.tan()).abs() > 1e-9 {
        return Err(format!(
            "free end: v(L) - delta = {:e}, v'(L) - tan phi = {:e}",
            vl - q.delta,
            dl - q.phi.tan()
        ));
    }
    if !o.extensible && (shape.arc_length() - o.length).abs() > 1e-9 * o.length {
        return Err(format!("arc length {}", shape.arc_length()));
    }
    let p = contact.point;
    let left = shape.piece_derivatives(0, p.x).map_err(|e| e.to_string())?;
    let right = shape.piece_derivatives(1, p.x).map_err(|e| e.to_string())?;
    if (left[0] - p.y).abs() > tol || (right[0] - p.y).abs() > tol {
        return Err("the curve misses the contact point".into());
    }
    let foot = nearest(core, p);
    if ((p - foot).norm() - reach).abs() > tol {
        return Err(format!(
            "contact {} from the peg's core, not {reach}",
            (p - foot).norm()
        ));
    }
    let normal = (p - foot) / reach;
    let tangency = normal.x + left[1] * normal.y;
    if tangency.abs() > 1e-9 || (left[1] - right[1]).abs() > 1e-9 {
        return Err(format!("not tangent to the peg ({tangency:e})"));
    }
    let curvature_scale = left[2].abs().max(1.0 / o.length);
    if (left[2] - right[2]).abs() > 1e-9 * curvature_scale {
        return Err(format!(
            "v'' jumps by {:e} at the contact",
            right[2] - left[2]
        ));
    }
    let jump = right[3] - left[3];
    if (jump - contact.reaction).abs() > 1e-7 * contact.reaction.abs().max(1.0) {
        return Err(format!(
            "shear jumps by {jump}, reaction {}",
            contact.reaction
        ));
    }
    for (piece, (a, b)) in [(0, (0.0, p.x)), (1, (p.x, span))] {
        let (x1, x2) = (a + 0.25 * (b - a), a + 0.75 * (b - a));
        let t1 = shape.piece_derivatives(piece, x1).unwrap()[3];
        let t2 = shape.piece_derivatives(piece, x2).unwrap()[3];
        if (t1 - t2).abs() > 1e-7 * t1.abs().max(1.0) {
            return Err(format!("piece {piece} is not a cubic (v''' {t1} and {t2})"));
        }
    }
    // The peg pushes the curve away from itself: the reaction (along local y) has the
    // sign of the outline's normal at the contact, which points from the core to the curve.
    if contact.reaction * normal.y < 0.0 {
        return Err(format!(
            "the peg pulls (reaction {}, normal {normal:?})",
            contact.reaction
        ));
    }
    for (i, core, r) in &pegs {
        let d = least(&|x| shape.deflection(x), span, core);
        if d < r * (1.0 - 1e-9) {
            return Err(format!("the resting curve enters peg {i} ({d} < {r})"));
        }
    }
    Ok(rest)
}

/// The nearest point of `core` (one point, or a convex polygon counter-clockwise) to `p`
/// on its boundary.
fn nearest(core: &[Point2<f64>], p: Point2<f64>) -> Point2<f64> {
    if let [only] = core {
        return *only;
    }
    let n = core.len();
    (0..n)
        .map(|i| {
            let (a, b) = (core[i], core[(i + 1) % n]);
            let t = ((p - a).dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
            a + (b - a) * t
        })
        .min_by(|x, y| (p - x).norm().total_cmp(&(p - y).norm()))
        .unwrap()
}

/// Whether `p` is inside the polygon `core` (never for a point core).
fn inside(core: &[Point2<f64>], p: Point2<f64>) -> bool {
    let n = core.len();
    n > 1 && (0..n).all(|i| (core[(i + 1) % n] - core[i]).perp(&(p - core[i])) >= 0.0)
}
