//! Small scenes for hand-computed checks.
#![allow(dead_code)]

use std::path::Path;

use beamplan::planning::Algorithm;
use beamplan::planning::{PlanRequest, Planned};
use beamplan::scene::Scene;

/// A 4 x 3 workspace, a straight-start object of length 1 with `object` extra keys, the
/// given obstacle tables, start and goal left and right.
pub fn scene(object: &str, obstacles: &str) -> Scene {
    let text = format!(
        r#"
name = "hand"
[workspace]
bounds = [[0.0, 0.0], [4.0, 3.0]]
[object]
length = 1.0
delta = [-0.9, 0.9]
phi = [-1.2, 1.2]
{object}
{obstacles}
[query]
start = [0.2, 0.2, 0.0, 0.0, 0.0]
goal = [2.8, 0.2, 0.0, 0.0, 0.0]
"#
    );
    Scene::parse(Path::new("hand.toml"), &text).unwrap_or_else(|e| panic!("{e}"))
}

pub fn shipped() -> Vec<Scene> {
    let mut paths: Vec<_> = std::fs::read_dir("scenes")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    paths.iter().map(|p| Scene::load(p).unwrap()).collect()
}

/// The shipped scene called `name`.
pub fn shipped_named(name: &str) -> Scene {
    shipped()
        .into_iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("no shipped scene {name}"))
}

/// fig11-open with its goal shut in a box of four walls: no solution exists.
pub fn enclosed_goal_text() -> String {
    let walls = "[[obstacles]]\nrectangle = { center = [3.0, 0.9], half_extents = [0.8, 0.05] }\n\
                 [[obstacles]]\nrectangle = { center = [3.0, 2.1], half_extents = [0.8, 0.05] }\n\
                 [[obstacles]]\nrectangle = { center = [2.15, 1.5], half_extents = [0.05, 0.65] }\n\
                 [[obstacles]]\nrectangle = { center = [3.85, 1.5], half_extents = [0.05, 0.65] }\n[query]";
    std::fs::read_to_string("scenes/fig11-open.toml")
        .unwrap()
        .replace("[query]", walls)
        .replace(
            "goal = [2.5, 1.6, 0.6, 0.35, 0.8]",
            "goal = [2.5, 1.5, 0.0, 0.0, 0.0]",
        )
}

/// `algorithm` on `scene` with `seed`, stopped at its first solution (or the scene's time
/// limit), as `beamplan plan` runs it.
pub fn plan_first(scene: &Scene, algorithm: Algorithm, seed: u64) -> Planned {
    let request = PlanRequest {
        algorithm,
        seed,
        first_solution: true,
        ..scene.request()
    };
    scene.plan(&request, None).unwrap()
}
