//! Objects held at both ends (two grippers, `held = "both"`): the relative pose a
//! five-parameter object cannot take, scene keys and their errors, six-number
//! configurations through the command line and the path file. Every planner on the
//! shipped held scenes: `tests/planning.rs` (each state rechecked by
//! `common::held::recheck_held_state`).

mod common;

use std::path::Path;

use beamplan::model::Held;
use beamplan::model::{HeldModel, ShapeError, ShapeModel};
use beamplan::scene::Scene;
use beamplan::space::{Config, StateSpace};
use beamplan::validity::Invalidity;
use common::command::scratch;

fn pose(span: f64, delta: f64, phi: f64) -> Config {
    Config::from_held_array([0.0, 0.0, 0.0, span, delta, phi])
}

#[test]
fn parallel_grippers_at_sixty_percent_are_reached_exactly_and_not_by_a_free_end() {
    let model = HeldModel::new(1.0, 64).unwrap();
    let rod = model.solve(&pose(0.6, 0.0, 0.0)).unwrap();
    assert!((rod.tip().x - 0.6).abs() < 1e-9, "{}", rod.tip().x);
    assert!(rod.tip().y.abs() < 1e-9 && rod.tip_angle().abs() < 1e-9);
    assert!(rod.stability().unwrap().is_stable());
    // The nearest far-end pose an object held at one end (the free-end elastica of the
    // same length) can take, in the pose distance sqrt(dx^2 + dy^2 + (L dphi)^2): a pose
    // within 0.3 would need |delta| < 0.3 and |phi| < 0.3, which this grid covers at a
    // step of 0.005 (a pose moves less than 0.01 between grid points there).
    let mut nearest = (f64::INFINITY, 0.0, 0.0, 0.0);
    for i in -60..=60 {
        for j in -60..=60 {
            let (delta, phi) = (0.005 * i as f64, 0.005 * j as f64);
            let Ok(free) = elastica::free_end(1.0, delta, phi, 2) else {
                continue;
            };
            let d = ((free.span() - 0.6).powi(2) + delta * delta + phi * phi).sqrt();
            if d < nearest.0 {
                nearest = (d, free.span(), delta, phi);
            }
        }
    }
    eprintln!(
        "nearest pose of a free end to (0.6, 0, 0): ({:.4}, {:.4}, {:.4}) at distance {:.4}",
        nearest.1, nearest.2, nearest.3, nearest.0
    );
    assert!(nearest.0 >= 0.3 + 0.01, "{nearest:?}");
}

const HELD_OBJECT: &str = r#"
model = "elastica"
held = "both"
span = [0.3, 0.95]
"#;

fn held_scene(object: &str, query: &str) -> Result<Scene, String> {
    let text = format!(
        r#"
name = "held"
[workspace]
bounds = [[0.0, 0.0], [3.0, 2.0]]
[object]
length = 1.0
delta = [-0.3, 0.3]
phi = [-0.8, 0.8]
{object}
[query]
{query}
"#
    );
    Scene::parse(Path::new("held.toml"), &text).map_err(|e| e.to_string())
}

const QUERY: &str = r#"
start = [0.5, 0.5, 0.0, 0.9, 0.0, 0.0]
goal = [1.5, 1.0, 0.0, 0.5, 0.1, 0.2]
"#;

#[test]
fn held_scenes_load_six_numbers_and_bad_keys_are_named() {
    let scene = held_scene(HELD_OBJECT, QUERY).unwrap();
    assert_eq!(scene.object.held, Held::Both);
    assert_eq!(scene.start.span, 0.9);
    assert_eq!(
        (scene.goal.span, scene.goal.delta, scene.goal.phi),
        (0.5, 0.1, 0.2)
    );
    let space = scene.space;
    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(3);
    for _ in 0..200 {
        let q = space.sample(&mut rng);
        assert!((0.3..=0.95).contains(&q.span), "{q:?}");
    }
    let mid = space.interpolate(&scene.start, &scene.goal, 0.5);
    assert!((mid.span - 0.7).abs() < 1e-15);
    // The span moves the far end along the clamp's axis: it counts like delta.
    let longer = Config {
        span: scene.start.span - 0.2,
        ..scene.start
    };
    assert!((space.distance(&scene.start, &longer) - 0.2).abs() < 1e-12);
    let goal_pose = scene.goal.with_deformation_of(&scene.start);
    assert_eq!(goal_pose.span, scene.start.span);

    for (object, query, expect) in [
        (
            HELD_OBJECT,
            "start = [0.5, 0.5, 0.0, 0.0, 0.0]\ngoal = [1.5, 1.0, 0.0, 0.1, 0.2]",
            "query.start` must have exactly 6 numbers",
        ),
        (
            "model = \"elastica\"\nheld = \"both\"",
            QUERY,
            "`object.span` is required when held = \"both\"",
        ),
        (
            "held = \"both\"\nspan = [0.3, 0.9]",
            QUERY,
            "needs model = \"elastica\"",
        ),
        (
            "model = \"elastica\"\nextensible = true\nheld = \"both\"\nspan = [0.3, 0.9]",
            QUERY,
            "needs model = \"elastica\" (inextensible)",
        ),
        (
            "model = \"elastica\"\nheld = \"two\"\nspan = [0.3, 0.9]",
            QUERY,
            "unknown value \"two\"",
        ),
        (
            "model = \"elastica\"\nspan = [0.3, 0.9]",
            QUERY,
            "`object.span` applies only to an object held at both ends",
        ),
        (
            "model = \"elastica\"\nheld = \"both\"\nspan = [0.3, 1.2]",
            QUERY,
            "1.2 is outside the scene's span",
        ),
        (
            "model = \"elastica\"\nheld = \"both\"\nspan = [0.3, 0.95]\nrequire_stable = false",
            QUERY,
            "always required to be stable",
        ),
        (
            "model = \"elastica\"\nforbid_self_contact = true",
            "start = [0.5, 0.5, 0.0, 0.0, 0.0]\ngoal = [1.5, 1.0, 0.0, 0.1, 0.2]",
            "forbid_self_contact` applies only",
        ),
        (
            HELD_OBJECT,
            "start = [0.5, 0.5, 0.0, 0.2, 0.0, 0.0]\ngoal = [1.5, 1.0, 0.0, 0.5, 0.1, 0.2]",
            "0.2 is outside the scene's object.span range",
        ),
        (
            &format!("{HELD_OBJECT}\nbranch = \"middle\""),
            QUERY,
            "unknown value \"middle\": use \"upper\"",
        ),
        (
            "model = \"elastica\"\nheld = \"both\"\nspan = [0.0, 0.9]",
            QUERY,
            "`object.span` is outside what branch = \"upper\" (the default) or \"lower\" can follow",
        ),
        (
            "model = \"elastica\"\nbranch = \"upper\"",
            "start = [0.5, 0.5, 0.0, 0.0, 0.0]\ngoal = [1.5, 1.0, 0.0, 0.1, 0.2]",
            "`object.branch` applies only",
        ),
    ] {
        let err = held_scene(object, query).unwrap_err();
        assert!(err.contains(expect), "{object} / {query}: {err}");
    }
    let robot = format!("{HELD_OBJECT}\n[robot]\nmodules = 5");
    let err = held_scene(&robot, QUERY).unwrap_err();
    assert!(err.contains("cannot be combined with a [robot]"), "{err}");
}

#[test]
fn unreachable_unstable_and_self_touching_states_are_invalid_with_the_reason() {
    let scene = held_scene(HELD_OBJECT, QUERY).unwrap();
    let mut checker = scene.state_checker();
    let at = |span, delta, phi| Config {
        x: 1.0,
        y: 1.0,
        ..pose(span, delta, phi)
    };
    checker.check_state(&at(0.6, 0.0, 0.0)).unwrap();
    let far = checker.check_state(&at(0.95, 0.4, 0.0)).unwrap_err();
    assert!(
        far.to_string().contains("needs |(span, delta)| < length"),
        "{far}"
    );
    // Poses where the solver finds only unstable equilibria: the far ends of equilibria
    // of a grid of base wrenches (every wrench is an equilibrium of the pose it ends at),
    // checked until some come back unstable. On least-energy, whose fallbacks land on
    // whatever equilibrium they reach: the two this grid finds (span 0.061) were unstable
    // on the upper branch too until it followed its bulge below a quarter of the length
    // (issue 25); there it is now stable.
    let least_energy =
        held_scene(&format!("{HELD_OBJECT}\nbranch = \"least-energy\""), QUERY).unwrap();
    let mut checker = least_energy.state_checker();
    let (mut unstable, mut tried) = (0, 0);
    'grid: for a1 in [-8.0, -3.0, 0.0, 3.0, 8.0] {
        for a2 in [-50.0, -20.0, 20.0, 50.0] {
            for a3 in [-50.0, -20.0, 20.0, 50.0] {
                let e = elastica::from_wrench(1.0, [a1, a2, a3], 2).unwrap();
                let (x, y, p) = (e.tip().x, e.tip().y, e.tip_angle());
                if x.hypot(y) >= 0.99 || x.abs() > 0.95 || y.abs() > 0.3 || p.abs() > 0.8 {
                    continue;
                }
                tried += 1;
                if let Err(Invalidity::Shape(ShapeError::Unstable { conjugate_point })) =
                    checker.check_state(&at(x, y, p))
                {
                    assert!(conjugate_point > 0.0 && conjugate_point <= 1.0);
                    unstable += 1;
                    if unstable == 3 {
                        break 'grid;
                    }
                }
            }
        }
    }
    eprintln!("poses found unstable: {unstable} of {tried}");
    assert!(unstable > 0, "no unstable pose among {tried}");
    // Self-contact: a thick object in a tight loop.
    // (The upper branch's seed needs |phi| < pi/2: a loop is planned on least-energy.)
    let thick = held_scene(
        &format!(
            "{HELD_OBJECT}\nbranch = \"least-energy\"\nradius = 0.05\nforbid_self_contact = true"
        ),
        QUERY,
    )
    .unwrap();
    let mut checker = thick.state_checker();
    let mut touching = 0;
    for k in 0..30 {
        if let Err(Invalidity::Shape(ShapeError::SelfContact {
            distance, radius, ..
        })) = checker.check_state(&at(0.0 + 0.01 * k as f64, 0.0, std::f64::consts::PI - 0.2))
        {
            assert!(distance <= 2.0 * radius + 1e-3);
            touching += 1;
        }
    }
    assert!(touching > 0, "no tight loop touched itself");
}

#[test]
fn plan_writes_six_number_waypoints_and_render_draws_both_grippers() {
    let dir = scratch("held_cli");
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/parallel-grippers.toml");
    let scene = scene.to_str().unwrap();
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_beamplan"))
            .current_dir(&dir)
            .args(args)
            .output()
            .unwrap()
    };
    let out = run(&["plan", scene, "--json", "path.json"]);
    assert!(out.status.success(), "{out:?}");
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("path.json")).unwrap()).unwrap();
    assert_eq!(report["object"]["held"], "both");
    let waypoints = report["waypoints"].as_array().unwrap();
    assert!(waypoints.iter().all(|w| w.as_array().unwrap().len() == 6));
    assert_eq!(
        waypoints[0],
        serde_json::json!([0.75, 0.35, 0.0, 0.9, 0.0, 0.0])
    );
    let out = run(&["render", scene, "--path", "path.json", "--svg", "path.svg"]);
    assert!(out.status.success(), "{out:?}");
    let picture = std::fs::read_to_string(dir.join("path.svg")).unwrap();
    assert_eq!(picture.matches("class=\"start-gripper\"").count(), 2);
    assert_eq!(picture.matches("class=\"goal-gripper\"").count(), 2);
    // A five-number path file does not fit a held scene.
    std::fs::write(
        dir.join("five.json"),
        r#"{"scene": "parallel-grippers", "solved": true, "waypoints": [[0.75, 0.35, 0.0, 0.0, 0.0]]}"#,
    )
    .unwrap();
    let out = run(&["render", scene, "--path", "five.json", "--svg", "five.svg"]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("has 5 numbers; this scene's configurations have 6"),
        "{stderr}"
    );
    assert!(!dir.join("five.svg").exists());
    // The held shape from the command line.
    let held = [
        "shape", "--length", "1", "--span", "0.6", "--delta", "0", "--phi", "0",
    ];
    let out = run(&[&held[..], &["--model", "elastica", "--json"]].concat());
    assert!(out.status.success(), "{out:?}");
    let shape: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(shape["held"], "both");
    assert_eq!(shape["stability"]["stable"], true);
    let last = shape["points"].as_array().unwrap().last().unwrap().clone();
    assert!((last[0].as_f64().unwrap() - 0.6).abs() < 1e-9);
    assert!(last[1].as_f64().unwrap().abs() < 1e-9);
    let out = run(&held);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("give --model elastica"));
}

/// The model's sample points are the held rod's, so a held model is a shape model like
/// any other: energies and curves agree with the crate's solve.
#[test]
fn the_held_model_is_the_crates_held_rod() {
    let model = HeldModel::new(2.0, 33).unwrap();
    let q = pose(1.1, 0.3, -0.4);
    let upper = elastica::HeldBranch::Upper;
    let (rod, _, _) = elastica::held_on(2.0, 1.1, 0.3, -0.4, 33, upper).unwrap();
    assert_eq!(model.energy(&q).unwrap(), rod.curvature_energy());
    let mut points = Vec::new();
    let sampled = model.sample_into(&q, &mut points).unwrap();
    assert_eq!(points, rod.points());
    assert!(sampled.chord_gap > 0.0 && sampled.chord_gap < 1e-2);
    let curve = model.curve(&q, 5).unwrap();
    assert!((curve[4] - rod.tip()).norm() < 1e-12);
}

/// The same scene, planner and seed give the same path for an object held at both ends.
#[test]
fn same_seed_same_held_path_for_every_planner() {
    let scene = common::scenes::shipped_named("parallel-grippers");
    for algorithm in beamplan::planning::Algorithm::ALL {
        let plan = |seed| common::scenes::plan_first(&scene, algorithm, seed);
        let (a, b) = (plan(2), plan(2));
        assert!(a.solved(), "{}", algorithm.name());
        assert_eq!(a.raw, b.raw, "{}", algorithm.name());
        assert_eq!(a.path, b.path, "{}", algorithm.name());
        assert!(a.path.iter().all(|q| q.span > 0.0));
    }
}

/// Issue 25, item 7, in the model: between parallel grippers the default branch's bulge
/// has a shape at every span down to where it touches itself (0.1513 of the length,
/// `crates/elastica/tests/held_and_stability.rs`), none of them touching with
/// `forbid_self_contact`; below it the rod's strands cross, which `forbid_self_contact`
/// rejects, and no state is ever unstable (an unstable figure-eight).
#[test]
fn the_default_branch_holds_the_stable_bulge_down_to_self_contact_in_the_model() {
    let model = HeldModel::new(1.0, 64).unwrap();
    let exact = model.forbid_self_contact(0.0);
    let touches = |model: &HeldModel, span: f64| match model
        .sample_into(&pose(span, 0.0, 0.0), &mut Vec::new())
    {
        Ok(_) => false,
        Err(ShapeError::SelfContact { .. }) => true,
        Err(e) => panic!("span {span}: {e}"),
    };
    for k in 0..=19 {
        let span = 0.25 - 0.005 * k as f64;
        let rod = model.solve(&pose(span, 0.0, 0.0)).unwrap();
        assert!(rod.points().iter().all(|p| p.y > -1e-9), "span {span}");
        assert!(!touches(&exact, span), "span {span}");
    }
    let mut crossed = 0;
    for span in [0.15, 0.14, 0.12, 0.1, 0.08, 0.05, 0.02] {
        match model.solve(&pose(span, 0.0, 0.0)) {
            Ok(_) => {
                assert!(touches(&exact, span), "span {span}");
                crossed += 1;
            }
            Err(e) => assert!(
                !matches!(e, ShapeError::Unstable { .. }),
                "span {span}: {e}"
            ),
        }
    }
    assert!(crossed > 0);
    // Where the model's test (64 points, contact within twice the chord gap) starts to
    // see contact, and where a cable of radius 0.01 (the shipped scenes') does.
    let threshold = |model: &HeldModel| {
        let (mut lo, mut hi) = (0.14, 0.25);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if touches(model, mid) {
                lo = mid
            } else {
                hi = mid
            }
        }
        hi
    };
    let (zero, thick) = (
        threshold(&exact),
        threshold(&model.forbid_self_contact(0.01)),
    );
    eprintln!("self-contact seen below span {zero:.5} (radius 0), {thick:.5} (radius 0.01)");
    assert!((0.1513..0.1545).contains(&zero), "{zero}");
    assert!(thick > zero);
}
