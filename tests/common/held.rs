//! An independent recheck of a state of an object held at both ends.

use beamplan::geometry::{Point, place, segment_segment_distance_sq};
use beamplan::scene::Scene;
use beamplan::space::Config;
use beamplan::validity::ObstacleKind;
use beamplan::validity::convex_contains;

/// The held elastica (on the scene's branch) solved again at 129 points meets the far
/// gripper's pose (position and tangent angle) to 1e-9, is
/// stable by the full conjugate-point test, and keeps every segment clear of the
/// workspace bounds and of the (rectangular) obstacles by more than the radius.
pub fn recheck_held_state(scene: &Scene, q: &Config) -> Result<(), String> {
    let o = &scene.object;
    let (rod, _, _) = elastica::held_on(o.length, q.span, q.delta, q.phi, 129, o.branch)
        .map_err(|e| e.to_string())?;
    let tip = rod.tip();
    if (tip.x - q.span).abs() > 1e-9 || (tip.y - q.delta).abs() > 1e-9 {
        return Err(format!("tip {tip:?}"));
    }
    if (rod.tip_angle() - q.phi).abs() > 1e-9 {
        return Err(format!("tip angle {} for phi {}", rod.tip_angle(), q.phi));
    }
    if !rod.stability().map_err(|e| e.to_string())?.is_stable() {
        return Err("unstable".into());
    }
    let frame = q.theta.sin_cos();
    let r = scene.object.radius;
    let world: Vec<Point> = rod
        .points()
        .iter()
        .map(|p| place(p, q.x, q.y, frame))
        .collect();
    let (min, max) = (scene.problem.workspace.min, scene.problem.workspace.max);
    for w in &world {
        if w.x - r <= min.x || w.y - r <= min.y || w.x + r >= max.x || w.y + r >= max.y {
            return Err(format!("outside the workspace at {w:?}"));
        }
    }
    for o in &scene.problem.obstacles {
        let ObstacleKind::Rectangle { .. } = o.kind else {
            return Err("the held scenes' obstacles are rectangles".into());
        };
        // Counter-clockwise.
        let corners = o.outline(0);
        for s in world.windows(2) {
            let inside = convex_contains(&corners, &s[0]);
            let distance = corners
                .iter()
                .zip(corners.iter().cycle().skip(1))
                .map(|(a, b)| segment_segment_distance_sq(&s[0], &s[1], a, b).sqrt())
                .fold(f64::INFINITY, f64::min);
            if inside || distance <= r {
                return Err(format!(
                    "segment {:?} within {distance} of obstacle {}",
                    s[0], o.index
                ));
            }
        }
    }
    Ok(())
}
