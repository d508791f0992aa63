//! `beamplan render`: a well-formed SVG for every shipped scene, with and without a path.

mod common;

use std::path::Path;

use beamplan::model::Held;
use beamplan::output::svg::{Style, render};
use beamplan::planning::PlanRequest;
use common::command::{beamplan_in, scratch};
use common::scenes::shipped;

/// Checks that `svg` is well-formed XML as this renderer writes it: one root `svg`
/// element, every tag closed in order, attribute values quoted, no stray `<` or `&`.
/// Returns the element names in document order.
fn well_formed(svg: &str) -> Result<Vec<String>, String> {
    let mut stack: Vec<String> = Vec::new();
    let mut elements = Vec::new();
    let mut rest = svg.trim_end();
    if !rest.starts_with("<svg ") {
        return Err("does not start with <svg".into());
    }
    while let Some(open) = rest.find('<') {
        let text = &rest[..open];
        if text.contains('>')
            || text
                .replace("&amp;", "")
                .replace("&lt;", "")
                .replace("&gt;", "")
                .replace("&quot;", "")
                .contains('&')
        {
            return Err(format!("bad text {text:?}"));
        }
        let close = rest[open..].find('>').ok_or("unclosed tag")? + open;
        let tag = &rest[open + 1..close];
        if tag.contains('<') {
            return Err(format!("'<' inside tag {tag:?}"));
        }
        if !tag.matches('"').count().is_multiple_of(2) {
            return Err(format!("unbalanced quotes in {tag:?}"));
        }
        if let Some(name) = tag.strip_prefix('/') {
            if stack.pop().as_deref() != Some(name) {
                return Err(format!("</{name}> closes the wrong element"));
            }
        } else {
            let name = tag
                .split_whitespace()
                .next()
                .ok_or("empty tag")?
                .trim_end_matches('/');
            if stack.is_empty() && !elements.is_empty() {
                return Err(format!("second root element {name}"));
            }
            elements.push(name.to_string());
            if !tag.ends_with('/') {
                stack.push(name.to_string());
            }
        }
        rest = &rest[close + 1..];
    }
    if !stack.is_empty() || !rest.trim().is_empty() {
        return Err(format!("unclosed elements {stack:?}"));
    }
    Ok(elements)
}

#[test]
fn every_shipped_scene_renders_well_formed_with_its_obstacles_and_a_path() {
    for scene in shipped() {
        let plain = render(&scene, None, Style::default()).unwrap();
        let elements = well_formed(&plain).unwrap_or_else(|e| panic!("{}: {e}", scene.name));
        let shapes = elements
            .iter()
            .filter(|e| *e == "polygon" || *e == "circle")
            .count();
        // Each obstacle, plus the clamped-end dots of start and goal.
        assert_eq!(shapes, scene.problem.obstacles.len() + 2, "{}", scene.name);

        let request = PlanRequest {
            first_solution: true,
            ..scene.request()
        };
        let planned = scene.plan(&request, None).unwrap();
        assert!(planned.solved(), "{}", scene.name);
        let with_path = render(&scene, Some(&planned.path), Style { ghosts: 5 }).unwrap();
        let elements = well_formed(&with_path).unwrap_or_else(|e| panic!("{}: {e}", scene.name));
        // Start, goal, two end traces and five ghosts; for an object held at both ends
        // also both grippers of each of those seven curves.
        let curves = elements.iter().filter(|e| *e == "polyline").count();
        let grippers = if scene.object.held == Held::Both {
            2 * 7
        } else {
            0
        };
        assert_eq!(curves, 2 + 2 + 5 + grippers, "{}", scene.name);
    }
}

#[test]
fn the_checker_rejects_malformed_svg() {
    for bad in [
        "<svg a=\"1\"><g></svg>",
        "<svg a=\"1\"><g/></svg><svg a=\"1\"></svg>",
        "<svg a=\"1>\"</svg>",
        "<svg a=\"1\">R&D</svg>",
    ] {
        assert!(well_formed(bad).is_err(), "{bad}");
    }
    assert!(well_formed("<svg a=\"1\"><title>R&amp;D</title></svg>\n").is_ok());
}

#[test]
fn render_draws_a_planned_path_file_and_rejects_bad_ones() {
    let dir = scratch("render");
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/wall-gap.toml");
    let scene = scene.to_str().unwrap();
    assert_eq!(
        beamplan_in(&dir, &["plan", scene, "--json", "path.json"]).0,
        0
    );
    let (code, err) = beamplan_in(
        &dir,
        &["render", scene, "--path", "path.json", "--svg", "out.svg"],
    );
    assert_eq!(code, 0, "{err}");
    let svg = std::fs::read_to_string(dir.join("out.svg")).unwrap();
    assert!(well_formed(&svg).unwrap().contains(&"polyline".to_string()));

    std::fs::write(dir.join("broken.json"), "{\"scene\": \"wall-gap\"").unwrap();
    let waypoint = "[0.4, 1.5, 0.0, 5.0, 0.0]"; // delta 5 is longer than the object
    std::fs::write(
        dir.join("impossible.json"),
        format!("{{\"scene\": \"wall-gap\", \"solved\": true, \"waypoints\": [{waypoint}]}}"),
    )
    .unwrap();
    for (file, needle) in [
        ("broken.json", "broken.json"),
        ("impossible.json", "waypoint 0"),
        ("missing.json", "missing.json"),
    ] {
        let (code, err) = beamplan_in(&dir, &["render", scene, "--path", file, "--svg", "out.svg"]);
        assert_eq!(code, 2, "{file}: {err}");
        assert!(err.contains(needle), "{file}: {err}");
        // The earlier picture is untouched.
        assert_eq!(std::fs::read_to_string(dir.join("out.svg")).unwrap(), svg);
    }
}

/// A contact path whose motion crosses a state with no resting shape (between two
/// waypoints that have one) is refused with a message naming the path file, the motion
/// and where along it; nothing is written.
#[test]
fn a_path_crossing_a_state_without_a_shape_names_the_file_and_the_motion() {
    let dir = scratch("render-no-shape");
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/peg-drape.toml");
    let scene = scene.to_str().unwrap();
    // Both ends rest on (or clear) the peg; in between, around x = 2.1, the curve can
    // rest on no point of the peg's outline.
    std::fs::write(
        dir.join("across.json"),
        r#"{"scene": "peg-drape", "solved": true, "waypoints": [
            [0.15, 1.75, 0.0, 0.1, 0.3],
            [1.992, 0.931, 0.335, -0.091, 0.489],
            [2.392, 0.931, 0.335, -0.091, 0.489]]}"#,
    )
    .unwrap();
    let (code, err) = beamplan_in(
        &dir,
        &["render", scene, "--path", "across.json", "--svg", "out.svg"],
    );
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("cannot use the path file across.json: motion 1 (waypoint 1 to 2) at t = ")
            && err.contains(
                "has no shape for this object: the object cannot rest on contact obstacle 2"
            ),
        "{err}"
    );
    assert!(!dir.join("out.svg").exists());
}

/// `render --time-limit S` bounds the command: a path of 100 000 held waypoints (each a
/// held elastica's solve) is cut at once by a limit far below one solve, exit 1 with a
/// message naming the flag, and nothing is written; a bad limit is exit 2.
#[test]
fn render_stops_at_its_time_limit() {
    let dir = scratch("render-time-limit");
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/parallel-grippers.toml");
    let scene = scene.to_str().unwrap();
    let waypoint = "[0.75, 0.35, 0.0, 0.9, 0.0, 0.0]";
    let waypoints = vec![waypoint; 100_000].join(",");
    std::fs::write(
        dir.join("held.json"),
        format!(r#"{{"scene": "parallel-grippers", "solved": true, "waypoints": [{waypoints}]}}"#),
    )
    .unwrap();
    let (code, err) = beamplan_in(
        &dir,
        &[
            "render",
            scene,
            "--path",
            "held.json",
            "--svg",
            "out.svg",
            "--time-limit",
            "1e-9",
        ],
    );
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("the time limit of 1e-9 s (--time-limit) passed after checking")
            && err.contains("nothing was written"),
        "{err}"
    );
    assert!(!dir.join("out.svg").exists());
    for bad in ["0", "-1", "nan"] {
        let (code, err) = beamplan_in(
            &dir,
            &["render", scene, "--svg", "out.svg", "--time-limit", bad],
        );
        assert_eq!(code, 2, "{bad}: {err}");
        assert!(err.contains("--time-limit"), "{bad}: {err}");
    }
    // A limit too long for the clock is no limit.
    let (code, err) = beamplan_in(
        &dir,
        &["render", scene, "--svg", "out.svg", "--time-limit", "1e308"],
    );
    assert_eq!(code, 0, "{err}");
}
