//! `[object] require_stable = true`: unstable equilibria are invalid states.

mod common;

use std::path::Path;

use beamplan::planning::Algorithm;
use beamplan::scene::Scene;
use common::scenes::plan_first;

fn hook_peg(extra: &str) -> Result<Scene, String> {
    let text = std::fs::read_to_string("scenes/hook-peg.toml").unwrap();
    let text = text.replacen("[object]", &format!("[object]\n{extra}"), 1);
    Scene::parse(Path::new("scenes/hook-peg.toml"), &text).map_err(|e| e.to_string())
}

/// The elastica with stable equilibria only plans hook-peg, and every waypoint's rod is
/// stable by the crate's own conjugate-point test.
#[test]
fn stable_only_plans_keep_every_waypoint_stable() {
    let scene = hook_peg("require_stable = true").unwrap();
    assert!(scene.object.require_stable);
    let mut solved = 0;
    for seed in 0..3 {
        let planned = plan_first(&scene, Algorithm::RrtConnect, seed);
        if !planned.solved() {
            continue;
        }
        solved += 1;
        for q in &planned.path {
            let rod = elastica::free_end(scene.object.length, q.delta, q.phi, scene.object.samples)
                .unwrap();
            assert!(rod.stability().unwrap().is_stable(), "seed {seed}: {q:?}");
        }
    }
    assert!(solved >= 2, "{solved} of 3");
}

#[test]
fn require_stable_needs_the_elastica() {
    let text = std::fs::read_to_string("scenes/wall-gap.toml").unwrap();
    let text = text.replacen("[object]", "[object]\nrequire_stable = true", 1);
    let err = Scene::parse(Path::new("wall-gap.toml"), &text)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("object.require_stable") && err.contains("elastica"),
        "{err}"
    );
    let text = std::fs::read_to_string("scenes/wall-gap.toml").unwrap();
    let off = text.replacen("[object]", "[object]\nrequire_stable = false", 1);
    assert!(Scene::parse(Path::new("wall-gap.toml"), &off).is_ok());
    let err = hook_peg("require_stable = 1").unwrap_err();
    assert!(err.contains("require_stable"), "{err}");
}
