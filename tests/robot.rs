//! Planning a hyper-redundant robot (a `[robot]` scene): every planner solves the shipped
//! robot scene, and every state along every path is rechecked with a chain fitted
//! independently and its modules' rectangles tested against the obstacles exactly.

mod common;

use std::path::Path;

use beamplan::beam::{Beam, BeamModel};
use beamplan::geometry::Point;
use beamplan::model::BeamCurve;
use beamplan::planning::{Algorithm, MotionCheck};
use beamplan::scene::Scene;
use beamplan::space::{Config, StateSpace};
use beamplan::validity::ObstacleKind;
use beamplan::validity::{Certify, Uncertified, Validity};
use chainfit::fit_to_end;
use common::command::{beamplan_in, scratch};
use common::scenes::{plan_first, shipped_named};

/// The corners of each module (rectangle of the robot's width along each chord), placed.
fn module_corners(scene: &Scene, q: &Config) -> (Vec<[Point; 4]>, Vec<f64>) {
    let robot = scene.object.robot.unwrap();
    let shape = Beam::new(BeamModel::KohLiu, scene.object.length, false)
        .unwrap()
        .shape(q.delta, q.phi)
        .unwrap();
    let fit =
        fit_to_end(&BeamCurve::new(shape), robot.modules).unwrap_or_else(|e| panic!("{q:?}: {e}"));
    let (sin, cos) = q.theta.sin_cos();
    let place = |p: Point| Point::new(q.x + cos * p.x - sin * p.y, q.y + sin * p.x + cos * p.y);
    let rects = fit
        .chain
        .module_rectangles(2.0 * scene.object.radius)
        .unwrap()
        .iter()
        .map(|r| r.corners().map(place))
        .collect();
    (rects, fit.chain.joint_angles().to_vec())
}

/// Separating-axis test of two convex quadrilaterals (touching counts as meeting).
fn quads_meet(a: &[Point; 4], b: &[Point; 4]) -> bool {
    for quad in [a, b] {
        for i in 0..4 {
            let e = quad[(i + 1) % 4] - quad[i];
            let axis = nalgebra::Vector2::new(-e.y, e.x);
            let span = |q: &[Point; 4]| {
                q.iter()
                    .map(|p| p.coords.dot(&axis))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                        (lo.min(v), hi.max(v))
                    })
            };
            let ((a0, a1), (b0, b1)) = (span(a), span(b));
            if a1 < b0 || b1 < a0 {
                return false;
            }
        }
    }
    true
}

fn obstacle_quads(scene: &Scene) -> Vec<[Point; 4]> {
    scene
        .problem
        .obstacles
        .iter()
        .map(|o| match &o.kind {
            ObstacleKind::Rectangle {
                center,
                half_extents,
                angle,
            } => {
                let (s, c) = angle.sin_cos();
                [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(u, v)| {
                    let (x, y) = (u * half_extents[0], v * half_extents[1]);
                    Point::new(center.x + c * x - s * y, center.y + s * x + c * y)
                })
            }
            other => panic!("robot-window has rectangles only, not {other:?}"),
        })
        .collect()
}

/// Every planner solves robot-window on at least 3 of 4 seeds (`tests/planning.rs` asserts 9
/// of 10 for every shipped scene, this one included); every state of every path
/// (the configuration distance between states at most a fifth of the resolution) has its
/// joints within the limit, its modules clear of every wall and inside the workspace.
#[test]
fn every_planner_plans_the_robot_through_the_windows() {
    let scene = shipped_named("robot-window");
    assert_eq!(scene.planner.motion_check, MotionCheck::Discrete);
    let limit = scene.object.robot.unwrap().joint_limit.unwrap();
    let walls = obstacle_quads(&scene);
    let space = scene.space;
    for algorithm in Algorithm::ALL {
        let mut solved = 0;
        for seed in 0..4 {
            let planned = plan_first(&scene, algorithm, seed);
            if !planned.solved() {
                continue;
            }
            solved += 1;
            let name = format!("{} seed {seed}", algorithm.name());
            for w in planned.path.windows(2) {
                let n = (space.distance(&w[0], &w[1]) / (scene.planner.resolution / 5.0)).ceil()
                    as usize;
                for i in 0..=n {
                    let q = space.interpolate(&w[0], &w[1], i as f64 / n as f64);
                    let (modules, angles) = module_corners(&scene, &q);
                    let worst = angles.iter().fold(0.0f64, |m, a| m.max(a.abs()));
                    assert!(worst <= limit, "{name}: joint angle {worst} at {q:?}");
                    for (k, m) in modules.iter().enumerate() {
                        assert!(
                            m.iter().all(|p| {
                                let (lo, hi) =
                                    (scene.problem.workspace.min, scene.problem.workspace.max);
                                (lo.x..=hi.x).contains(&p.x) && (lo.y..=hi.y).contains(&p.y)
                            }),
                            "{name}: module {k} leaves the workspace at {q:?}"
                        );
                        for (j, wall) in walls.iter().enumerate() {
                            assert!(
                                !quads_meet(m, wall),
                                "{name}: module {k} meets wall {j} at {q:?}"
                            );
                        }
                    }
                }
            }
        }
        assert!(solved >= 3, "{}: {solved} of 4", algorithm.name());
    }
}

/// The chain, not the curve, is what is checked: a bent state whose curve is clear is
/// invalid for its joint limit, and the robot's state check agrees with the exact
/// rectangles on states near the walls.
#[test]
fn states_are_judged_on_the_fitted_chain() {
    let scene = shipped_named("robot-window");
    let mut checker = scene.certified_checker();
    let bent = Config {
        x: 0.5,
        y: 1.0,
        theta: 0.0,
        span: 0.0,
        delta: 0.35,
        phi: -0.4,
    };
    let why = checker.check_state(&bent).unwrap_err().to_string();
    assert!(why.contains("joint") && why.contains("limit"), "{why}");
    checker.check_state(&scene.goal).unwrap();
    // No bound, no certificate (and no endless advancement on an infinite bound).
    let near = Config {
        x: scene.goal.x - 0.05,
        ..scene.goal
    };
    assert_eq!(
        checker.certify(&near, &scene.goal),
        Err(Uncertified::Unbounded)
    );
    // Sliding the goal up or down into the window's edges: invalid exactly when some
    // module's rectangle (plus nothing: the round ends lie inside the neighbours' or the
    // wall's reach only at the two tips) meets a wall, up to the round ends' excess.
    let walls = obstacle_quads(&scene);
    let mut disagreements = 0;
    for k in -40..=40 {
        let q = Config {
            y: scene.goal.y + k as f64 * 0.002,
            ..scene.goal
        };
        let exact = module_corners(&scene, &q)
            .0
            .iter()
            .any(|m| walls.iter().any(|w| quads_meet(m, w)));
        match (checker.check_state(&q).is_ok(), exact) {
            (true, true) => panic!("valid state with a module in a wall: {q:?}"),
            (false, false) => disagreements += 1,
            _ => {}
        }
    }
    // The round ends make the check conservative by at most the radius at the two tips.
    assert!(
        disagreements <= 12,
        "{disagreements} conservative rejections of 81"
    );
}

#[test]
fn robot_scenes_check_motions_discretely_and_refuse_certification() {
    let dir = scratch("robot-cli");
    let scene = std::fs::canonicalize("scenes/robot-window.toml").unwrap();
    let scene = scene.to_str().unwrap();
    let (code, out) = beamplan_in(&dir, &["plan", scene, "--motion-check", "certified"]);
    assert_eq!(code, 2, "{out}");
    assert!(
        out.contains("--motion-check discrete") && out.contains("robot-window.toml"),
        "{out}"
    );
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_beamplan"))
        .args(["check", scene])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let described = String::from_utf8(out.stdout).unwrap();
    assert!(described.contains("robot: 11 modules"), "{described}");
    let (code, out) = beamplan_in(
        &dir,
        &[
            "plan",
            scene,
            "--json",
            "p.json",
            "--rrd",
            "r.rrd",
            "--record-chain",
            "5",
        ],
    );
    assert_eq!(code, 0, "{out}");
    assert!(dir.join("p.json").exists() && dir.join("r.rrd").exists());
    // A chain drawn into no recording is refused, not ignored.
    let (code, out) = beamplan_in(&dir, &["plan", scene, "--record-chain", "5"]);
    assert_eq!(code, 2, "{out}");
    assert!(out.contains("--record-chain"), "{out}");
}

fn parse(robot: &str, planner: &str) -> Result<Scene, String> {
    let text = format!(
        "name = \"r\"\n[workspace]\nbounds = [[0, 0], [4, 3]]\n[object]\nlength = 1\nradius = 0.03\ndelta = [-0.4, 0.4]\nphi = [-1, 1]\n{robot}\n[query]\nstart = [1, 1, 0, 0, 0]\ngoal = [2, 2, 0, 0, 0]\n{planner}"
    );
    Scene::parse(Path::new("robot.toml"), &text).map_err(|e| e.to_string())
}

#[test]
fn bad_robot_tables_name_the_key() {
    assert!(parse("[robot]\nmodules = 11", "").is_ok());
    for (robot, planner, needle) in [
        ("[robot]\nmodules = 0", "", "robot.modules"),
        ("[robot]\nmodules = 10001", "", "robot.modules"),
        (
            "[robot]\nmodules = 3\njoint_limit = -0.1",
            "",
            "robot.joint_limit",
        ),
        (
            "[robot]\nmodules = 3\njoint_limit = 4.0",
            "",
            "robot.joint_limit",
        ),
        ("[robot]\nmodules = 3\nwidth = 1", "", "width"),
        ("[robot]\njoint_limit = 0.3", "", "modules"),
        (
            "[robot]\nmodules = 3",
            "[planner]\nmotion_check = \"lazy\"",
            "planner.motion_check",
        ),
        (
            "[robot]\nmodules = 3",
            "[planner]\nmotion_check = \"certified\"",
            "discrete",
        ),
    ] {
        let err = parse(robot, planner).expect_err(robot);
        assert!(err.contains(needle), "{robot} {planner}: {err}");
    }
    // A start whose chain breaks its joint limit is reported at check time, not a panic.
    let scene = parse("[robot]\nmodules = 11\njoint_limit = 0.01", "").unwrap();
    let mut checker = scene.state_checker();
    let q = Config {
        delta: 0.3,
        phi: 0.5,
        ..scene.start
    };
    assert!(
        checker
            .check_state(&q)
            .unwrap_err()
            .to_string()
            .contains("limit")
    );
}
