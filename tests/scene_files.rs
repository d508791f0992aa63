//! Scene loading: every shipped scene loads with a valid start and goal, and every kind of
//! bad input is a typed error that names the file, position and key.

use std::path::Path;

use beamplan::scene::{BadValue, Scene, SceneError};
use beamplan::validity::PolygonFault;

const VALID: &str = r#"
name = "test"
[workspace]
bounds = [[0.0, 0.0], [4.0, 3.0]]
[object]
length = 1.0
radius = 0.01
delta = [-0.5, 0.5]
phi = [-1.0, 1.0]
[[obstacles]]
circle = { center = [2.0, 1.5], radius = 0.3 }
[query]
start = [0.3, 1.5, 0.0, 0.0, 0.0]
goal = [3.2, 2.5, 0.0, 0.2, 0.5]
"#;

fn parse(text: &str) -> Result<Scene, SceneError> {
    Scene::parse(Path::new("bad.toml"), text)
}

/// The error of `VALID` with `from` replaced by `to`.
fn error_with(from: &str, to: &str) -> SceneError {
    assert!(VALID.contains(from), "{from}");
    parse(&VALID.replacen(from, to, 1)).expect_err(to)
}

fn assert_invalid<'a>(error: &'a SceneError, key: &str, line: usize) -> &'a BadValue {
    let message = error.to_string();
    match error {
        SceneError::Invalid {
            key: k,
            line: l,
            problem,
            ..
        } => {
            assert_eq!(k, key, "{message}");
            assert_eq!(*l, line, "{message}");
            assert!(
                message.starts_with(&format!("bad.toml:{line}:")),
                "{message}"
            );
            problem
        }
        other => panic!("expected an invalid value, got {other}"),
    }
}

#[test]
fn every_shipped_scene_loads_with_a_valid_start_and_goal() {
    let mut count = 0;
    for entry in std::fs::read_dir("scenes").unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
            assert!(
                scene.description.is_some(),
                "{} has no description",
                path.display()
            );
            let mut checker = scene.state_checker();
            for q in [scene.start, scene.goal] {
                checker
                    .check_state(&q)
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            }
            count += 1;
        }
    }
    assert!(count >= 8, "only {count} scenes");
}

#[test]
fn a_valid_scene_gets_its_defaults() {
    let scene = parse(VALID).unwrap();
    assert_eq!(scene.object.samples, 64);
    assert!(!scene.object.extensible);
    assert_eq!(scene.planner.algorithm.name(), "rrt-connect");
    assert_eq!(scene.planner.resolution, 0.01);
    assert_eq!(scene.problem.obstacles.len(), 1);
}

#[test]
fn syntax_missing_keys_unknown_keys_and_wrong_types_name_the_line() {
    for (from, to, needle) in [
        ("name = \"test\"\n", "", "name"),
        ("length = 1.0", "length = \"long\"", "length"),
        ("radius = 0.01", "radius = 0.01\ncolour = 3", "colour"),
        ("[query]", "[quary]", "quary"),
        (
            "bounds = [[0.0, 0.0], [4.0, 3.0]]",
            "bounds = [[0.0, 0.0], [4.0, 3.0]",
            "line",
        ),
    ] {
        let e = error_with(from, to);
        let message = e.to_string();
        assert!(matches!(e, SceneError::Syntax { .. }), "{message}");
        assert!(message.starts_with("bad.toml: "), "{message}");
        assert!(message.contains(needle), "{message} lacks {needle}");
        assert!(message.contains("line"), "{message} has no line");
    }
}

#[test]
fn bad_values_are_typed_errors_at_their_line() {
    let e = error_with("radius = 0.3", "radius = -0.3");
    assert_eq!(
        assert_invalid(&e, "obstacles[0].circle.radius", 11),
        &BadValue::NotPositive(-0.3)
    );
    let e = error_with("radius = 0.01", "radius = -0.01");
    assert_eq!(
        assert_invalid(&e, "object.radius", 7),
        &BadValue::Negative(-0.01)
    );
    let e = error_with("length = 1.0", "length = 0.0");
    assert_eq!(
        assert_invalid(&e, "object.length", 6),
        &BadValue::NotPositive(0.0)
    );
    let e = error_with("delta = [-0.5, 0.5]", "delta = [0.5, -0.5]");
    assert_eq!(
        assert_invalid(&e, "object.delta", 8),
        &BadValue::InvertedRange(0.5, -0.5)
    );
    let e = error_with("[4.0, 3.0]]", "[0.0, 3.0]]");
    assert!(matches!(
        assert_invalid(&e, "workspace.bounds", 4),
        BadValue::EmptyBounds(..)
    ));
    let e = error_with("length = 1.0", "length = nan");
    assert!(matches!(assert_invalid(&e, "object.length", 6), BadValue::NonFinite(v) if v.is_nan()));
    let e = error_with("[0.3, 1.5, 0.0, 0.0, 0.0]", "[0.3, inf, 0.0, 0.0, 0.0]");
    assert!(matches!(
        assert_invalid(&e, "query.start", 13),
        BadValue::NonFinite(_)
    ));
    let e = error_with("[3.2, 2.5, 0.0, 0.2, 0.5]", "[3.2, 2.5, 0.0, 0.7, 0.5]");
    assert!(matches!(
        assert_invalid(&e, "query.goal", 14),
        BadValue::OutsideRange {
            range: "object.delta",
            ..
        }
    ));
    let e = error_with("[3.2, 2.5, 0.0, 0.2, 0.5]", "[3.2, 2.5, 0.0, 0.2, 1.5]");
    assert!(matches!(
        assert_invalid(&e, "query.goal", 14),
        BadValue::OutsideRange {
            range: "object.phi",
            ..
        }
    ));
    let e = error_with("phi = [-1.0, 1.0]", "phi = [-1.0, 1.0]\nsamples = 1");
    assert!(matches!(
        assert_invalid(&e, "object.samples", 10),
        BadValue::CountOutOfRange { min: 2, .. }
    ));
    let e = error_with(
        "phi = [-1.0, 1.0]",
        "phi = [-1.0, 1.0]\nmodel = \"elastica\"\nextensible = true",
    );
    assert_eq!(
        assert_invalid(&e, "object.model", 10),
        &BadValue::Shape(beamplan::model::ShapeError::ExtensibleElastica)
    );
    // The elastica takes end angles beyond a quarter turn; the beams do not.
    let elastica = VALID.replace(
        "phi = [-1.0, 1.0]",
        "phi = [-2.5, 2.5]\nmodel = \"elastica\"",
    );
    assert!(parse(&elastica).is_ok());
    let e = error_with("phi = [-1.0, 1.0]", "phi = [-1.0, 1.0]\nmodel = \"spline\"");
    assert!(matches!(
        assert_invalid(&e, "object.model", 10),
        BadValue::UnknownModel(_)
    ));
    let e = error_with(
        "goal = [3.2, 2.5, 0.0, 0.2, 0.5]",
        "goal = [3.2, 2.5, 0.0, 0.2, 0.5]\n[planner]\nalgorithm = \"a-star\"",
    );
    assert!(matches!(
        assert_invalid(&e, "planner.algorithm", 16),
        BadValue::UnknownName(_)
    ));
    let e = error_with(
        "goal = [3.2, 2.5, 0.0, 0.2, 0.5]",
        "goal = [3.2, 2.5, 0.0, 0.2, 0.5]\n[planner]\ntime_limit = -1.0",
    );
    assert!(matches!(
        assert_invalid(&e, "planner.time_limit", 16),
        BadValue::NotPositive(_)
    ));
}

#[test]
fn bad_obstacles_are_typed_errors() {
    let obstacle = "circle = { center = [2.0, 1.5], radius = 0.3 }";
    let with = |to: &str| error_with(obstacle, to);
    let e = with("polygon = [[0.0, 0.0], [1.0, 0.0]]");
    assert_eq!(
        assert_invalid(&e, "obstacles[0].polygon", 11),
        &BadValue::Polygon(PolygonFault::TooFewVertices(2))
    );
    let e = with("polygon = [[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 1.0]]");
    assert!(matches!(
        assert_invalid(&e, "obstacles[0].polygon", 11),
        BadValue::Polygon(PolygonFault::SelfIntersecting(0, 2))
    ));
    let e = with("polygon = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]");
    assert_eq!(
        assert_invalid(&e, "obstacles[0].polygon", 11),
        &BadValue::Polygon(PolygonFault::Degenerate)
    );
    let e = with("rectangle = { center = [1.0, 1.0], half_extents = [0.0, 0.2] }");
    assert_eq!(
        assert_invalid(&e, "obstacles[0].rectangle.half_extents", 11),
        &BadValue::NotPositive(0.0)
    );
    let e = with(
        "circle = { center = [2.0, 1.5], radius = 0.3 }\npolygon = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]",
    );
    assert_eq!(
        assert_invalid(&e, "obstacles[0]", 10),
        &BadValue::ShapeCount(2)
    );
    let e = with("");
    assert_eq!(
        assert_invalid(&e, "obstacles[0]", 10),
        &BadValue::ShapeCount(0)
    );
    let e = with("circle = { center = [2.0, 1.5], radius = 0.3, colour = 1 }");
    assert!(matches!(e, SceneError::Syntax { .. }), "{e}");
}

/// Issue 25: a polygon whose long edges lie at every angle (a zigzag star) loaded in
/// quadratic time. It loads (the timing is the unit test's count of the sweep's work),
/// and the same star with one spike bent across its neighbours is refused, naming two
/// edges of that spike's neighbourhood.
#[test]
fn a_zigzag_star_polygon_loads_and_one_bent_across_its_neighbours_is_refused() {
    let n = 30_000;
    let vertex = |i: usize, r: f64| {
        let a = std::f64::consts::TAU * i as f64 / n as f64;
        [2.0 + 0.3 * r * a.cos(), 1.5 + 0.3 * r * a.sin()]
    };
    let mut star: Vec<[f64; 2]> = (0..n)
        .map(|i| vertex(i, if i % 2 == 0 { 0.8 } else { 1.1 }))
        .collect();
    let scene_with = |v: &[[f64; 2]]| {
        let points: Vec<String> = v.iter().map(|[x, y]| format!("[{x:?}, {y:?}]")).collect();
        let polygon = format!("polygon = [{}]", points.join(", "));
        VALID.replacen(
            "circle = { center = [2.0, 1.5], radius = 0.3 }",
            &polygon,
            1,
        )
    };
    let scene = parse(&scene_with(&star)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.problem.obstacles.len(), 1);
    let mut checker = scene.state_checker();
    checker.check_state(&scene.start).unwrap();
    let k = n / 3;
    star[k] = vertex(k + 2, 1.1);
    let e = parse(&scene_with(&star)).unwrap_err();
    match assert_invalid(&e, "obstacles[0].polygon", 11) {
        &BadValue::Polygon(PolygonFault::SelfIntersecting(i, j)) => {
            assert!(i < j && k - 2 <= i && j <= k + 3, "{e}")
        }
        other => panic!("{other}"),
    }
}

#[test]
fn a_missing_file_names_the_path() {
    let e = Scene::load(Path::new("scenes/no-such-scene.toml")).unwrap_err();
    assert!(e.to_string().contains("scenes/no-such-scene.toml"), "{e}");
}
