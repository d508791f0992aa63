//! `beamplan ik`: chains fitted onto the models' curves, as a user runs it.

mod common;

use std::process::Command;

use beamplan::beam::{Beam, BeamModel};

fn ik(args: &[&str]) -> (i32, serde_json::Value, String) {
    common::command::beamplan_json(&[&["ik"][..], args, &["--json"]].concat())
}

fn points(json: &serde_json::Value, key: &str) -> Vec<[f64; 2]> {
    json[key]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect()
}

/// Every module has the chain's length, every joint lies on the curve, the last on the
/// free end (default module length), for both beams and the elastica.
#[test]
fn joints_lie_on_the_curve_a_module_length_apart() {
    for (model, delta, phi, extensible) in [
        ("koh-liu", -0.2, -(2.0f64).atan(), true),
        ("cubic", 0.3, 0.6, false),
        ("koh-liu", 0.4, 1.2, false),
        ("elastica", 0.2, 2.0, false),
    ] {
        let (d, p) = (delta.to_string(), phi.to_string());
        let mut args = vec![
            "--modules",
            "11",
            "--model",
            model,
            "--delta",
            &d,
            "--phi",
            &p,
        ];
        if extensible {
            args.push("--extensible");
        }
        let (code, json, err) = ik(&args);
        assert_eq!(code, 0, "{model}: {err}");
        let joints = points(&json, "joints");
        let l = json["module_length"].as_f64().unwrap();
        assert_eq!(joints.len(), 12);
        assert_eq!(json["joint_angles"].as_array().unwrap().len(), 11);
        for w in joints.windows(2) {
            let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            assert!((d - l).abs() < 1e-12, "{model}: module {d} vs {l}");
        }
        let last = joints[11];
        match model {
            "elastica" => {
                let rod = elastica::free_end(1.0, delta, phi, 64).unwrap();
                let tip = rod.tip();
                assert!((last[0] - tip.x).abs() < 1e-9 && (last[1] - tip.y).abs() < 1e-9);
                // Each joint is some point of the rod: nearest of a dense sampling.
                for j in &joints {
                    let near = (0..=20_000)
                        .map(|k| rod.at(k as f64 / 20_000.0).position)
                        .map(|q| ((q.x - j[0]).powi(2) + (q.y - j[1]).powi(2)).sqrt())
                        .fold(f64::INFINITY, f64::min);
                    assert!(near < 1e-4, "elastica joint {j:?} is {near} from the rod");
                }
            }
            _ => {
                let m = if model == "cubic" {
                    BeamModel::Cubic
                } else {
                    BeamModel::KohLiu
                };
                let shape = Beam::new(m, 1.0, extensible)
                    .unwrap()
                    .shape(delta, phi)
                    .unwrap();
                for j in &joints {
                    assert!(
                        (j[1] - shape.deflection(j[0])).abs() < 1e-9,
                        "{model}: {j:?} off the curve"
                    );
                }
                assert!((last[0] - shape.span()).abs() < 1e-9 && (last[1] - delta).abs() < 1e-9);
            }
        }
        assert_eq!(json["reach"], "at-end");
    }
}

/// With the chain as long as the curve (module length = arc length / N), the end effector
/// misses the free end by less and less as N grows.
#[test]
fn the_end_error_falls_as_the_modules_multiply() {
    let arc = Beam::new(BeamModel::KohLiu, 1.0, true)
        .unwrap()
        .shape(-0.2, -(2.0f64).atan())
        .unwrap()
        .arc_length();
    let mut previous = f64::INFINITY;
    for n in [4, 8, 16, 32, 64] {
        let l = (arc / n as f64).to_string();
        let (code, json, err) = ik(&[
            "--modules",
            &n.to_string(),
            "--delta",
            "-0.2",
            "--phi",
            &(-(2.0f64).atan()).to_string(),
            "--extensible",
            "--module-length",
            &l,
        ]);
        assert_eq!(code, 0, "{err}");
        let e = &json["end_error"];
        let distance = e[0].as_f64().unwrap().hypot(e[1].as_f64().unwrap());
        assert!(
            distance < previous * 0.6,
            "N = {n}: {distance} after {previous}"
        );
        previous = distance;
    }
}

#[test]
fn targets_and_bad_input() {
    let (code, json, err) = ik(&["--modules", "6", "--target", "0.9,0.3,0.4", "--extensible"]);
    assert_eq!(code, 0, "{err}");
    let last = *points(&json, "joints").last().unwrap();
    assert!((last[0] - 0.9).abs() < 1e-9 && (last[1] - 0.3).abs() < 1e-9);
    for (args, needle) in [
        (
            vec!["--modules", "0", "--delta", "0.1", "--phi", "0.1"],
            "--modules",
        ),
        (
            vec!["--modules", "3", "--delta", "nan", "--phi", "0.1"],
            "delta",
        ),
        (
            vec!["--modules", "3", "--target", "-0.5,0.1,0.0", "--extensible"],
            "--target",
        ),
        (
            vec!["--modules", "3", "--target", "0.5,0.1", "--extensible"],
            "--target",
        ),
        (
            vec!["--modules", "3", "--target", "0.5,0.1,0.2"],
            "out of reach",
        ),
        (
            vec!["--modules", "3", "--target", "0.5,inf,0.2", "--extensible"],
            "finite",
        ),
        (
            vec!["--modules", "3", "--target", "0.9,0.1,1.6", "--extensible"],
            "--target",
        ),
        (
            vec![
                "--modules",
                "3",
                "--delta",
                "0.1",
                "--phi",
                "0.1",
                "--joint-limit",
                "-1",
            ],
            "--joint-limit",
        ),
        (vec!["--modules", "3", "--delta", "0.1"], "--phi"),
        (
            vec![
                "--modules",
                "3",
                "--delta",
                "0.1",
                "--phi",
                "0.1",
                "--module-length",
                "-1",
            ],
            "--delta",
        ),
        (
            vec!["--modules", "3", "--delta", "1.5", "--phi", "0.1"],
            "delta",
        ),
    ] {
        let (code, _, err) = ik(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// An object of fixed length reaches a target only where its end lies: the report of
/// `--delta D --phi P` gives that x, and a target there is reached, by every model.
#[test]
fn a_fixed_length_reaches_the_target_where_its_end_lies() {
    for model in ["koh-liu", "cubic", "elastica"] {
        let (code, json, err) = ik(&[
            "--modules",
            "7",
            "--model",
            model,
            "--delta",
            "0.3",
            "--phi",
            "0.9",
        ]);
        assert_eq!(code, 0, "{model}: {err}");
        let span = json["span"].as_f64().unwrap();
        assert!(span > 0.5 && span < 1.0, "{model}: span {span}");
        let target = format!("{span},0.3,0.9");
        let (code, again, err) = ik(&["--modules", "7", "--model", model, "--target", &target]);
        assert_eq!(code, 0, "{model}: {err}");
        assert_eq!(again["joints"], json["joints"], "{model}");
        let short = format!("{},0.3,0.9", span - 1e-3);
        let (code, _, err) = ik(&["--modules", "7", "--model", model, "--target", &short]);
        assert_eq!(code, 2, "{model}");
        assert!(
            err.contains("out of reach") && err.contains(&span.to_string()),
            "{model}: {err}"
        );
    }
}

/// A joint limit below the chain's largest joint angle is reported (exit 1, JSON still
/// written) and one above it is not.
#[test]
fn joint_limits_are_reported() {
    let base = [
        "--modules",
        "11",
        "--delta",
        "-0.2",
        "--phi",
        "-1.1071487177940904",
        "--extensible",
    ];
    let (_, json, _) = ik(&base);
    let largest = json["joint_angles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a.as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    let run = |limit: f64| {
        let out = Command::new(env!("CARGO_BIN_EXE_beamplan"))
            .arg("ik")
            .args(base)
            .args(["--joint-limit", &limit.to_string(), "--json"])
            .output()
            .unwrap();
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        (out.status.code().unwrap(), json)
    };
    let (code, json) = run(largest * 1.01);
    assert_eq!(code, 0);
    assert!(json["limit_violations"].as_array().unwrap().is_empty());
    let (code, json) = run(largest * 0.99);
    assert_eq!(code, 1);
    let v = json["limit_violations"].as_array().unwrap();
    assert!(!v.is_empty());
    assert!(
        v.iter()
            .all(|v| v["angle"].as_f64().unwrap().abs() > largest * 0.99)
    );
}

/// `--phi -1e-4` was read as an unknown flag `-1` (clap's negative-number test does not
/// know exponents): every number flag takes a value that starts with a hyphen.
#[test]
fn negative_numbers_with_exponents_are_values() {
    let (code, json, err) = ik(&["--modules", "3", "--delta", "-2e-1", "--phi", "-1e-4"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json["phi"].as_f64(), Some(-1e-4));
    for command in [
        vec!["shape", "--delta", "-1e-3", "--phi", "-1e-4"],
        vec!["plan", "scenes/wall-gap.toml", "--time-limit", "-1e1"],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_beamplan"))
            .args(&command)
            .output()
            .unwrap();
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(!err.contains("unexpected argument"), "{command:?}: {err}");
    }
}
