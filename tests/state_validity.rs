//! Hand-computed validity cases: the object lies straight along y = 1.5 from x = 0.5 to
//! 1.5 unless said otherwise.

mod common;

use std::f64::consts::FRAC_PI_4;

use beamplan::geometry::Point;
use beamplan::space::Config;
use beamplan::validity::Invalidity;
use common::scenes::scene;
use rand::{Rng, SeedableRng};

const STRAIGHT: Config = Config {
    x: 0.5,
    y: 1.5,
    theta: 0.0,
    span: 0.0,
    delta: 0.0,
    phi: 0.0,
};

fn check(object: &str, obstacles: &str, q: Config) -> Result<(), Invalidity> {
    let scene = scene(object, obstacles);
    scene.state_checker().check_state(&q)
}

fn collision_clearance(result: Result<(), Invalidity>) -> f64 {
    match result {
        Err(Invalidity::Collision {
            obstacle: 0,
            clearance,
            ..
        }) => clearance,
        other => panic!("expected a collision with obstacle 0, got {other:?}"),
    }
}

#[test]
fn circle_clearance_against_the_radius() {
    // Centre 0.3 above the line: clearance 0.3 - r.
    let circle =
        |r: f64| format!("[[obstacles]]\ncircle = {{ center = [1.0, 1.8], radius = {r} }}");
    assert_eq!(check("radius = 0.01", &circle(0.25), STRAIGHT), Ok(()));
    let clearance = collision_clearance(check("radius = 0.01", &circle(0.295), STRAIGHT));
    assert!((clearance - 0.005).abs() < 1e-12, "{clearance}");
    // The object's own radius: clearance 0.05.
    assert_eq!(check("radius = 0.04", &circle(0.25), STRAIGHT), Ok(()));
    assert!(check("radius = 0.06", &circle(0.25), STRAIGHT).is_err());
    // Overlapping: clearance 0.
    assert_eq!(collision_clearance(check("", &circle(0.5), STRAIGHT)), 0.0);
}

#[test]
fn rotated_rectangles() {
    // Half extents 0.3 x 0.05 centred 0.25 above the line. Unrotated its bottom is 0.2
    // above; turned by 45 degrees its lowest corner is 0.25 - (0.3 + 0.05) / sqrt(2)
    // = 0.00251 above.
    let rect = |angle: f64| {
        format!(
            "[[obstacles]]\nrectangle = {{ center = [1.0, 1.75], half_extents = [0.3, 0.05], angle = {angle} }}"
        )
    };
    assert_eq!(check("radius = 0.01", &rect(0.0), STRAIGHT), Ok(()));
    let clearance = collision_clearance(check("radius = 0.01", &rect(FRAC_PI_4), STRAIGHT));
    let expected = 0.25 - 0.35 / 2f64.sqrt();
    assert!(
        (clearance - expected).abs() < 1e-12,
        "{clearance} vs {expected}"
    );
    assert_eq!(check("radius = 0.002", &rect(FRAC_PI_4), STRAIGHT), Ok(()));
}

#[test]
fn non_convex_polygons_block_curves_inside_and_across_but_not_in_a_notch() {
    // A U opening upwards: its notch spans x in [0.4, 1.6], y in [1.3, 2.5].
    let u = "[[obstacles]]\npolygon = [[0.2, 1.0], [1.8, 1.0], [1.8, 2.5], [1.6, 2.5], [1.6, 1.3], [0.4, 1.3], [0.4, 2.5], [0.2, 2.5]]";
    assert_eq!(check("radius = 0.01", u, STRAIGHT), Ok(()), "in the notch");
    // Lowered into the U's base: wholly inside the polygon, no boundary crossed.
    assert_eq!(
        collision_clearance(check(
            "",
            u,
            Config {
                x: 0.45,
                y: 1.15,
                ..STRAIGHT
            }
        )),
        0.0
    );
    // Through the U's arm: crosses the boundary.
    assert_eq!(
        collision_clearance(check("", u, Config { x: 1.2, ..STRAIGHT })),
        0.0
    );
    // Bent up out of the notch's top without touching the arms: valid.
    let bent = Config {
        x: 0.6,
        y: 1.4,
        theta: 0.0,
        span: 0.0,
        delta: 0.3,
        phi: 0.6,
    };
    assert_eq!(check("radius = 0.01", u, bent), Ok(()));
}

#[test]
fn workspace_bounds_with_the_radius() {
    let at = |x: f64, y: f64| Config { x, y, ..STRAIGHT };
    assert_eq!(check("radius = 0.01", "", at(0.02, 1.5)), Ok(()));
    match check("radius = 0.01", "", at(0.005, 1.5)) {
        Err(Invalidity::OutOfBounds {
            side: "left",
            clearance,
            ..
        }) => assert!((clearance - 0.005).abs() < 1e-12),
        other => panic!("{other:?}"),
    }
    // Straight along x ending at x = 3.995: 0.005 from the right bound.
    assert!(matches!(
        check("radius = 0.01", "", at(2.995, 1.5)),
        Err(Invalidity::OutOfBounds { side: "right", .. })
    ));
    // Pointing up from near the top.
    let up = Config {
        x: 2.0,
        y: 2.5,
        theta: std::f64::consts::FRAC_PI_2,
        span: 0.0,
        delta: 0.0,
        phi: 0.0,
    };
    assert!(matches!(
        check("", "", up),
        Err(Invalidity::OutOfBounds { side: "top", .. })
    ));
}

#[test]
fn shape_errors_make_states_invalid() {
    let q = Config {
        delta: 1.0,
        ..STRAIGHT
    };
    assert!(matches!(check("", "", q), Err(Invalidity::Shape(_))));
}

#[test]
fn a_thin_wall_between_two_samples_is_found() {
    // 2 samples: the polyline is one segment from x = 0.5 to 1.5; the wall at x = 1.0 is
    // 0.002 thick and lies between them.
    let wall = "[[obstacles]]\nrectangle = { center = [1.0, 1.5], half_extents = [0.001, 0.2] }";
    assert_eq!(
        collision_clearance(check("samples = 2", wall, STRAIGHT)),
        0.0
    );
}

/// A valid state's continuous curve keeps its clearance: whatever the samples, a state
/// whose curve at 4000 samples collides is invalid at few samples too (the check raises
/// the requirement by the gap between curve and polyline).
#[test]
fn coarse_samples_never_pass_a_curve_the_fine_check_rejects() {
    let obstacles = "[[obstacles]]\ncircle = { center = [2.0, 1.5], radius = 0.3 }\n[[obstacles]]\nrectangle = { center = [1.2, 2.3], half_extents = [0.4, 0.05], angle = 0.3 }";
    let fine_scene = scene("samples = 4000\nradius = 0.01", obstacles);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let mut rejected = 0;
    for samples in [3, 5, 9, 17] {
        let coarse_scene = scene(&format!("samples = {samples}\nradius = 0.01"), obstacles);
        let mut fine = fine_scene.state_checker();
        let mut coarse = coarse_scene.state_checker();
        for _ in 0..3000 {
            let q = Config {
                x: rng.random_range(0.5..2.5),
                y: rng.random_range(0.5..2.5),
                theta: rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
                span: 0.0,
                delta: rng.random_range(-0.8..0.8),
                phi: rng.random_range(-1.2..1.2),
            };
            if fine.check_state(&q).is_err() {
                rejected += 1;
                assert!(
                    coarse.check_state(&q).is_err(),
                    "{samples} samples pass {q:?}"
                );
            }
        }
    }
    assert!(
        rejected > 1000,
        "too few rejections to mean anything: {rejected}"
    );
}

/// A circle, a rotated rectangle and a small convex polygon (one leaf each).
const ROUND_AND_CONVEX: &str = "[[obstacles]]\ncircle = { center = [1.0, 1.0], radius = 0.3 }\n\
     [[obstacles]]\nrectangle = { center = [3.0, 1.0], half_extents = [0.4, 0.2], angle = 0.7 }\n\
     [[obstacles]]\npolygon = [[1.0, 2.0], [1.5, 1.8], [2.0, 2.2], [1.4, 2.6]]\n";

/// A polygon with `n` vertices on a wavy circle (non-convex when `wave > 0`).
fn wavy_polygon(center: (f64, f64), radius: f64, n: usize, wave: f64) -> String {
    let vertices: Vec<String> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            let r = radius * (1.0 + wave * (7.0 * a).sin());
            format!("[{}, {}]", center.0 + r * a.cos(), center.1 + r * a.sin())
        })
        .collect();
    format!("[[obstacles]]\npolygon = [{}]\n", vertices.join(", "))
}

/// parry2d's shape for an obstacle, and whether a non-convex polygon's interior holds a
/// point (parry's polyline is the boundary only).
fn parry_distance(obstacle: &beamplan::validity::Obstacle, a: &Point, b: &Point) -> f64 {
    use beamplan::validity::ObstacleKind;
    use parry2d_f64::query;
    use parry2d_f64::shape::{Ball, Polyline, Segment};
    let segment = Segment::new(*a, *b);
    let identity = nalgebra::Isometry2::identity();
    match &obstacle.kind {
        ObstacleKind::Circle { center, radius } => query::distance(
            &identity,
            &segment,
            &nalgebra::Isometry2::translation(center.x, center.y),
            &Ball::new(*radius),
        )
        .unwrap(),
        _ => {
            let v = obstacle.outline(0);
            if parry2d_f64::utils::point_in_poly2d(a, &v) {
                return 0.0;
            }
            let n = v.len() as u32;
            let boundary = Polyline::new(v, Some((0..n).map(|i| [i, (i + 1) % n]).collect()));
            query::distance(&identity, &segment, &identity, &boundary).unwrap()
        }
    }
}

/// The checker's margin of straight two-point objects (segments) and of curves agrees with
/// parry2d's distance queries, for circles, rotated rectangles, small convex polygons, a
/// C, a comb with collinear vertices, a star, and many-vertex convex and non-convex
/// polygons (checked edge by edge); the planners' plain check (`is_valid`) agrees with it.
#[test]
fn margins_match_parry_distances() {
    use beamplan::model::ShapeModel;
    use beamplan::space::StateSpace;
    let star: Vec<String> = (0..14)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 14.0;
            let r = if i % 2 == 0 { 0.3 } else { 0.12 };
            format!("[{}, {}]", 2.0 + r * a.cos(), 2.5 + r * a.sin())
        })
        .collect();
    let obstacles = format!(
        "{ROUND_AND_CONVEX}[[obstacles]]\npolygon = [[2.5, 2.0], [3.5, 2.0], [3.5, 2.8], [3.3, 2.8], [3.3, 2.2], [2.7, 2.2], [2.7, 2.8], [2.5, 2.8]]\n\
         [[obstacles]]\npolygon = [[0.2, 0.1], [1.2, 0.1], [1.2, 0.3], [1.0, 0.3], [1.0, 0.6], [0.9, 0.6], [0.9, 0.3], [0.6, 0.3], [0.6, 0.6], [0.5, 0.6], [0.5, 0.3], [0.2, 0.3], [0.2, 0.2]]\n\
         [[obstacles]]\npolygon = [{}]\n{}{}",
        star.join(", "),
        wavy_polygon((3.3, 0.3), 0.22, 300, 0.0),
        wavy_polygon((0.4, 2.5), 0.3, 170, 0.15)
    );
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let (mut touching, mut compared) = (0, 0);
    for samples in [2, 64] {
        let scene = scene(&format!("samples = {samples}"), &obstacles);
        let mut checker = scene.state_checker();
        let model = &scene.model;
        let space = scene.space;
        let mut local = Vec::new();
        let draws = if samples == 2 { 20_000 } else { 3_000 };
        for _ in 0..draws {
            let mut q = space.sample(&mut rng);
            if samples == 2 {
                (q.delta, q.phi) = (0.0, 0.0);
            }
            assert_eq!(
                checker.is_valid(&q),
                checker.margin(&q, 10.0).is_ok(),
                "{q:?}"
            );
            let sampled = model.sample_into(&q, &mut local).unwrap();
            let frame = q.theta.sin_cos();
            let world: Vec<Point> = local
                .iter()
                .map(|p| beamplan::geometry::place(p, q.x, q.y, frame))
                .collect();
            let w = &scene.problem.workspace;
            let inside = world.iter().all(|p| {
                p.x > w.min.x + sampled.chord_gap
                    && p.y > w.min.y + sampled.chord_gap
                    && p.x < w.max.x - sampled.chord_gap
                    && p.y < w.max.y - sampled.chord_gap
            });
            if !inside {
                continue;
            }
            let expected = scene
                .problem
                .obstacles
                .iter()
                .flat_map(|o| {
                    world
                        .windows(2)
                        .map(move |s| parry_distance(o, &s[0], &s[1]))
                })
                .fold(f64::INFINITY, f64::min)
                - sampled.chord_gap;
            let bounds = world
                .iter()
                .map(|p| {
                    (p.x - w.min.x)
                        .min(p.y - w.min.y)
                        .min(w.max.x - p.x)
                        .min(w.max.y - p.y)
                })
                .fold(f64::INFINITY, f64::min)
                - sampled.chord_gap;
            match checker.margin(&q, 10.0) {
                Ok(margin) => {
                    assert!(
                        (margin - expected.min(bounds)).abs() < 1e-9,
                        "{q:?}: margin {margin}, parry {expected}, bounds {bounds}"
                    );
                    compared += 1;
                }
                Err(Invalidity::Collision { clearance, .. }) => {
                    assert!(
                        expected <= 1e-9,
                        "{q:?}: collision at {clearance}, parry {expected}"
                    );
                    touching += 1;
                }
                Err(other) => assert!(bounds <= 1e-9, "{q:?}: {other}"),
            }
        }
    }
    assert!(
        compared > 4_000 && touching > 1_000,
        "{compared} compared, {touching} touching"
    );
}

/// A chunk of curve is passed over when [`Leaf::box_within`] says no point of its box comes
/// within `d` of the leaf: then no segment inside the box does, for circles, rotated
/// rectangles, convex polygons and the lone long edges and edge runs of non-convex ones.
#[test]
fn a_box_said_to_be_farther_than_d_from_a_leaf_holds_no_segment_within_d() {
    use parry2d_f64::bounding_volume::Aabb;
    let obstacles = format!(
        "{ROUND_AND_CONVEX}[[obstacles]]\npolygon = [[1.576899, 0.378129], [2.54224, 0.905497], [1.823101, 2.221871], [1.48962, 2.039689], [1.551945, 1.925604], [1.727462, 2.021489], [2.312361, 0.950838], [1.66295, 0.596063], [1.078051, 1.666714], [1.253567, 1.762599], [1.191242, 1.876685], [0.85776, 1.694503]]\n{}",
        wavy_polygon((0.4, 2.5), 0.3, 170, 0.15)
    );
    let scene = scene("", &obstacles);
    let index = scene.problem.index();
    let everything = Aabb::new(Point::new(-10.0, -10.0), Point::new(10.0, 10.0));
    let leaves: Vec<usize> = index.leaves_meeting(&everything).collect();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
    let (mut passed_over, mut tried) = (0, 0);
    for _ in 0..40_000 {
        let leaf = index.leaf(leaves[rng.random_range(0..leaves.len())]);
        // A box about a chunk's size, near the leaf's box.
        let (low, high) = (leaf.aabb.mins, leaf.aabb.maxs);
        let corner = Point::new(
            rng.random_range(low.x - 0.3..high.x + 0.3),
            rng.random_range(low.y - 0.3..high.y + 0.3),
        );
        let size = (rng.random_range(0.0..0.15), rng.random_range(0.0..0.15));
        let aabb = Aabb::new(corner, Point::new(corner.x + size.0, corner.y + size.1));
        let d = rng.random_range(0.0..0.2);
        tried += 1;
        if leaf.box_within(index, &aabb, d) {
            continue;
        }
        passed_over += 1;
        let inside = |rng: &mut rand_chacha::ChaCha8Rng| {
            Point::new(
                rng.random_range(aabb.mins.x..=aabb.maxs.x),
                rng.random_range(aabb.mins.y..=aabb.maxs.y),
            )
        };
        // The box's corners among the segments' ends, where the box comes nearest.
        let corners = [
            aabb.mins,
            aabb.maxs,
            Point::new(aabb.mins.x, aabb.maxs.y),
            Point::new(aabb.maxs.x, aabb.mins.y),
        ];
        for k in 0..12 {
            let a = corners.get(k).copied().unwrap_or_else(|| inside(&mut rng));
            let b = inside(&mut rng);
            let distance = leaf.distance_to_segment(index, &a, &b);
            assert!(
                distance > d,
                "{aabb:?} passed over at {d}, but {a:?}-{b:?} is {distance} from leaf {leaf:?}"
            );
        }
    }
    // The test means something only if boxes are passed over often.
    assert!(passed_over * 10 > tried, "{passed_over} of {tried}");
}
