//! Planning through contact (`contact = true` pegs): the object rests on a peg as on a
//! frictionless roller where its free curve would enter it. A goal that only exists
//! resting on the peg, every state of every path rechecked against the contact
//! conditions, the motion that would pass through a peg refused, continuity where
//! contact is made, scene keys and their errors, and the path file's contacts.

mod common;

use std::path::Path;

use beamplan::model::ShapeModel;
use beamplan::planning::Algorithm;
use beamplan::scene::Scene;
use beamplan::space::Config;
use beamplan::validity::{Invalidity, Validity};
use common::command::{beamplan_in, scratch};
use common::contact::recheck_contact_state;
use common::scenes::{plan_first, shipped_named};

fn drape() -> Scene {
    shipped_named("peg-drape")
}

/// peg-drape's text with `edit` applied.
fn drape_text(edit: impl Fn(String) -> String) -> String {
    edit(std::fs::read_to_string("scenes/peg-drape.toml").unwrap())
}

fn parse(text: &str) -> Result<Scene, String> {
    Scene::parse(Path::new("edited.toml"), text).map_err(|e| e.to_string())
}

/// Asserts that `text` with its contact pegs made ordinary obstacles has its goal in
/// collision with obstacle `obstacle` (the goal needs the contact).
fn assert_goal_collides_without_contact(text: &str, obstacle: usize) {
    let rigid = parse(&text.replace("\ncontact = true", "\n")).unwrap();
    let why = rigid
        .discrete_checker()
        .check_state(&rigid.goal)
        .unwrap_err();
    assert!(
        matches!(why, Invalidity::Collision { obstacle: o, .. } if o == obstacle),
        "{why}"
    );
}

fn pose(x: f64, y: f64) -> Config {
    Config::from_array([x, y, 0.0, 0.0, 0.0])
}

#[test]
fn the_draped_goal_exists_only_resting_on_the_peg() {
    let scene = drape();
    let rest = recheck_contact_state(&scene, &scene.goal).unwrap();
    let contact = rest.expect("the goal rests on the peg").contact;
    assert_eq!(contact.obstacle, 2);
    assert!(
        contact.reaction > 0.0,
        "the peg below pushes up: {}",
        contact.reaction
    );
    assert!(scene.discrete_checker().check_state(&scene.goal).is_ok());
    // The same scene with the peg an ordinary obstacle: the goal's free cable cuts into it.
    assert_goal_collides_without_contact(&drape_text(|t| t), 2);
}

#[test]
fn rrt_connect_drapes_the_cable_on_nine_of_ten_seeds_through_valid_contact_states() {
    let scene = drape();
    let mut solved = 0;
    for seed in 0..10 {
        let planned = plan_first(&scene, scene.planner.algorithm, seed);
        if !planned.solved() {
            continue;
        }
        solved += 1;
        let dense = beamplan::space::densify(&scene.space, &planned.path, 0.002);
        let mut resting = 0;
        for q in &dense {
            let rest = recheck_contact_state(&scene, q)
                .unwrap_or_else(|e| panic!("seed {seed} at {q:?}: {e}"));
            resting += usize::from(rest.is_some());
        }
        assert!(resting > 0, "seed {seed}: no state rests on the peg");
        scene
            .recheck_path(&planned.path, scene.planner.resolution / 10.0)
            .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
    }
    assert!(solved >= 9, "{solved} of 10 seeds");
}

#[test]
fn every_planner_drapes_the_cable() {
    let scene = drape();
    for algorithm in Algorithm::ALL {
        let planned = plan_first(&scene, algorithm, scene.planner.seed);
        assert!(planned.solved(), "{}", algorithm.name());
        let last = planned.path.last().unwrap();
        assert!(recheck_contact_state(&scene, last).unwrap().is_some());
    }
}

#[test]
fn a_motion_through_the_peg_is_refused() {
    // A level cable above the peg's centre rests on it (pushed up), one below it hangs
    // under it (pushed down): both valid, but no continuous motion joins them.
    let scene = drape();
    let (above, below) = (pose(1.7, 1.0), pose(1.7, 0.86));
    let mut checker = scene.discrete_checker();
    for q in [above, below] {
        checker.check_state(&q).unwrap();
    }
    let sides = [above, below].map(|q| recheck_contact_state(&scene, &q).unwrap().unwrap().contact);
    assert!(
        sides[0].reaction > 0.0 && sides[1].reaction < 0.0,
        "{sides:?}"
    );
    assert!(!checker.check_motion(&above, &below));
    assert!(!checker.check_motion(&below, &above));
}

#[test]
fn contact_is_made_and_released_continuously() {
    // Lowered onto the peg from above: free, touching at zero reaction, then resting.
    let scene = drape();
    let (high, low) = (pose(1.7, 1.1), pose(1.7, 1.0));
    let mut checker = scene.discrete_checker();
    assert!(checker.check_motion(&high, &low) && checker.check_motion(&low, &high));
    let model = scene.model.contact_model().expect("a contact scene");
    let steps = 2000;
    let mut previous: Option<Vec<beamplan::geometry::Point>> = None;
    let mut reactions = Vec::new();
    for k in 0..=steps {
        let q = pose(1.7, 1.1 - 0.1 * k as f64 / steps as f64);
        let mut local = Vec::new();
        model.sample_into(&q, &mut local).unwrap();
        let world: Vec<_> = local
            .iter()
            .map(|p| p + nalgebra::Vector2::new(q.x, q.y))
            .collect();
        if let Some(before) = &previous {
            let moved = world
                .iter()
                .zip(before)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max);
            // The clamp moves 5e-5 a step; no point more than a few times that.
            assert!(moved < 5e-4, "step {k}: a jump of {moved}");
        }
        previous = Some(world);
        reactions.push(model.rest(&q).unwrap().map_or(0.0, |r| r.contact.reaction));
    }
    let first = reactions
        .iter()
        .position(|&r| r != 0.0)
        .expect("contact is made");
    assert!(
        first > 0 && reactions[first] < 1e-2 * reactions[steps],
        "{}",
        reactions[first]
    );
    assert!(
        reactions[first..].windows(2).all(|w| w[1] > w[0]),
        "the reaction grows as it is lowered"
    );
}

#[test]
fn contact_keys_are_checked() {
    let cases = [
        (
            drape_text(|t| {
                t.replace("\ncontact = true", "\ncontact = true\n[[obstacles]]\npolygon = [[2.8, 1.7], [2.9, 1.7], [2.9, 1.8]]\ncontact = true")
            }),
            "obstacles[3].contact` is modelled for circles (round pegs) and rectangles (blocks) only",
        ),
        (
            drape_text(|t| {
                t.replace("radius = 0.01\n", "").replace("\ncontact = true", "\ncontact = true\n[[obstacles]]\nrectangle = { center = [2.9, 1.8], half_extents = [0.05, 0.05] }\ncontact = true")
            }),
            "obstacles[3].contact` on a rectangle needs object.radius > 0",
        ),
        (
            drape_text(|t| t.replace("model = \"cubic\"", "model = \"koh-liu\"")),
            "needs object.model = \"cubic\", not \"koh-liu\"",
        ),
        (
            drape_text(|t| {
                t.replace(
                    "resolution = 0.01",
                    "resolution = 0.01\nmotion_check = \"lazy\"",
                )
            }),
            "`planner.motion_check` cannot be \"lazy\": an object resting on pegs is checked discretely only",
        ),
        (
            drape_text(|t| t + "[robot]\nmodules = 8\n"),
            "cannot be combined with a [robot] table",
        ),
    ];
    for (text, expected) in cases {
        let err = parse(&text).unwrap_err();
        assert!(err.contains(expected), "{err}");
    }
    // `contact = false` is an ordinary obstacle.
    let rigid = parse(&drape_text(|t| {
        t.replace("\ncontact = true", "\ncontact = false")
    }))
    .unwrap();
    assert!(rigid.model.contact_model().is_none());
}

#[test]
fn plan_writes_each_waypoints_contact_and_refuses_certification() {
    let dir = scratch("contact_planning_cli");
    let scene = std::fs::canonicalize("scenes/peg-drape.toml").unwrap();
    let scene = scene.to_str().unwrap();
    let (code, err) = beamplan_in(&dir, &["plan", scene, "--json", "path.json"]);
    assert_eq!(code, 0, "{err}");
    let path: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("path.json")).unwrap()).unwrap();
    let contacts = path["contacts"].as_array().unwrap();
    assert_eq!(contacts.len(), path["waypoints"].as_array().unwrap().len());
    assert!(contacts[0].is_null(), "the start is free");
    let last = contacts.last().unwrap();
    assert_eq!(last["obstacle"], 2);
    assert!(last["reaction"].as_f64().unwrap() > 0.0);
    assert!((last["point"][0].as_f64().unwrap() - 2.2).abs() < 0.01);
    assert_eq!(path["motion_check"], "discrete");
    let (code, err) = beamplan_in(&dir, &["plan", scene, "--motion-check", "certified"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("an object resting on pegs is checked discretely only"),
        "{err}"
    );
    // Scenes without contact pegs write no contacts.
    let wall = std::fs::canonicalize("scenes/wall-gap.toml").unwrap();
    let (code, err) = beamplan_in(
        &dir,
        &["plan", wall.to_str().unwrap(), "--json", "wall.json"],
    );
    assert_eq!(code, 0, "{err}");
    let wall: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("wall.json")).unwrap()).unwrap();
    assert!(wall.get("contacts").is_none());
}

/// A scene whose only obstacle is a contact peg of `radius` at `center` (object radius 0),
/// the clamp's frame at the origin for the probes below.
fn peg_scene(center: [f64; 2], radius: f64) -> Scene {
    let text = format!(
        "name = \"peg\"\n[workspace]\nbounds = [[-2.0, -2.0], [3.0, 2.0]]\n[object]\nlength = 1.0\nmodel = \"cubic\"\ndelta = [-0.6, 0.6]\nphi = [-1.0, 1.0]\n[[obstacles]]\ncircle = {{ center = [{}, {}], radius = {radius} }}\ncontact = true\n[query]\nstart = [-1.5, 1.5, 0.0, 0.0, 0.0]\ngoal = [-1.5, -1.5, 0.0, 0.0, 0.0]\n",
        center[0], center[1]
    );
    parse(&text).unwrap()
}

/// A scene whose only obstacle is a contact block (object radius 0.01).
fn block_scene(center: [f64; 2], half: [f64; 2], angle: f64) -> Scene {
    let text = format!(
        "name = \"block\"\n[workspace]\nbounds = [[-2.0, -2.0], [3.0, 2.0]]\n[object]\nlength = 1.0\nradius = 0.01\nmodel = \"cubic\"\ndelta = [-0.6, 0.6]\nphi = [-1.0, 1.0]\n[[obstacles]]\nrectangle = {{ center = [{}, {}], half_extents = [{}, {}], angle = {angle} }}\ncontact = true\n[query]\nstart = [-1.5, 1.5, 0.0, 0.0, 0.0]\ngoal = [-1.5, -1.5, 0.0, 0.0, 0.0]\n",
        center[0], center[1], half[0], half[1]
    );
    parse(&text).unwrap()
}

/// Pins two fixed bugs found in review: the free cubic's distance to a peg was refined
/// around its nearest chord only, so a curve running nearly parallel to the peg entered it
/// 3.1e-5 deep elsewhere and counted as free; and a resting curve's own peg was checked
/// at the samples only, so one that re-entered it 5e-6 deep between samples counted as
/// resting. Around both cases, every state with a shape passes the dense recheck.
#[test]
fn a_curve_grazing_a_peg_between_samples_is_never_free_or_resting_inside_it() {
    let cases = [
        ([0.8311, -0.1467], 0.32367, (-0.4694, 0.1357)),
        ([0.1589, 0.0613], 0.12208, (0.4612, -0.0032)),
    ];
    for (center, radius, (delta, phi)) in cases {
        let scene = peg_scene(center, radius);
        let mut checked = 0;
        for i in 0..400 {
            let (dd, dp) = ((i % 20) as f64 - 10.0, (i / 20) as f64 - 10.0);
            let q = Config::from_array([0.0, 0.0, 0.0, delta + 2e-4 * dd, phi + 2e-4 * dp]);
            // A state the model refuses is fine; one it accepts must pass the recheck.
            if scene.discrete_checker().check_state(&q).is_ok() {
                recheck_contact_state(&scene, &q)
                    .unwrap_or_else(|e| panic!("{center:?} {q:?}: {e}"));
                checked += 1;
            }
        }
        assert!(checked > 0, "{center:?}: no state with a shape");
    }
}

/// Random round pegs and rotated blocks pressed into random free cubics (20 of each, 100
/// end conditions each): every state the model accepts, free or resting, passes the
/// dense recheck.
#[test]
fn every_accepted_state_near_a_random_peg_passes_the_recheck() {
    let mut state = 0x5eed_u64;
    let mut unit = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut free, mut resting) = (0, 0);
    for i in 0..40 {
        let center = [0.2 + 0.7 * unit(), 0.4 * unit() - 0.2];
        let scene = if i % 2 == 0 {
            peg_scene(center, 0.03 + 0.3 * unit())
        } else {
            let (half, angle) = (
                [0.02 + 0.2 * unit(), 0.02 + 0.2 * unit()],
                2.0 * unit() - 1.0,
            );
            block_scene(center, half, angle)
        };
        let mut checker = scene.discrete_checker();
        for _ in 0..100 {
            let q = Config::from_array([0.0, 0.0, 0.0, 1.2 * unit() - 0.6, 2.0 * unit() - 1.0]);
            if checker.check_state(&q).is_ok() {
                let rest = recheck_contact_state(&scene, &q)
                    .unwrap_or_else(|e| panic!("{center:?} {q:?}: {e}"));
                if rest.is_some() {
                    resting += 1
                } else {
                    free += 1
                }
            }
        }
    }
    eprintln!("{free} free, {resting} resting states rechecked");
    assert!(
        free > 100 && resting > 100,
        "{free} free, {resting} resting"
    );
}

#[test]
fn the_block_rest_goal_lies_on_the_blocks_top_face_only_through_contact() {
    let scene = shipped_named("block-rest");
    let rest = recheck_contact_state(&scene, &scene.goal)
        .unwrap()
        .expect("the goal rests on the block");
    assert_eq!(rest.contact.obstacle, 1);
    assert!(rest.contact.reaction > 0.0, "{}", rest.contact.reaction);
    // On the flat top (y = 0.912, plus the object's radius), between the rounded corners.
    let p = beamplan::geometry::place(
        &rest.contact.point,
        scene.goal.x,
        scene.goal.y,
        scene.goal.theta.sin_cos(),
    );
    assert!(
        (p.y - 0.922).abs() < 1e-9 && (p.x - 2.05).abs() < 0.25,
        "{p:?}"
    );
    let text = std::fs::read_to_string("scenes/block-rest.toml").unwrap();
    assert_goal_collides_without_contact(&text, 1);
}

/// Pins a fixed bug found in review: a block reaching past the free end (a table under a
/// cable's tip) was refused as "entered at an end" because its centre lay beyond the
/// span, though the cable rests on its face well inside.
#[test]
fn a_cable_rests_on_a_table_that_reaches_past_its_free_end() {
    let q = Config::from_array([0.0, 0.0, 0.0, 0.0, 0.8]);
    for reach in [1.0, 1.6] {
        let left = 0.5;
        let scene = block_scene(
            [0.5 * (left + reach), -0.2],
            [0.5 * (reach - left), 0.1],
            0.0,
        );
        assert!(scene.discrete_checker().check_state(&q).is_ok(), "{reach}");
        let rest = recheck_contact_state(&scene, &q)
            .unwrap()
            .expect("rests on the table");
        assert!(rest.contact.reaction > 0.0 && (rest.contact.point.y + 0.09).abs() < 1e-9);
    }
}
