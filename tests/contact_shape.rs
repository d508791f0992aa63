//! `beamplan shape --support ... | --surface ...`: the beams in contact, as a user runs
//! them (the paper's Figs. 8 and 9 and Fig. 2's surfaces).

mod common;

fn shape(args: &[&str]) -> (i32, serde_json::Value, String) {
    let fixed = ["shape", "--length", "1", "--extensible", "--json"];
    common::command::beamplan_json(&[&fixed[..], args].concat())
}

fn reactions(json: &serde_json::Value) -> Vec<f64> {
    json["supports"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["reaction"].as_f64().unwrap())
        .collect()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Fig. 8(a), delta_F = 0.05, phi_F = 0.1 (delta = -0.05, tan phi = -0.1): the curve
/// passes through the support, the Fourier reaction is -0.8 (fixed by the slope), the
/// spline's 2.4, and the spline (the exact small-deflection optimum) has less energy.
#[test]
fn one_support_fig8() {
    let phi = (-0.1f64).atan().to_string();
    let common = [
        "--delta",
        "-0.05",
        "--phi",
        &phi,
        "--samples",
        "101",
        "--support",
        "0.5,0",
    ];
    let (code, fourier, err) = shape(&[&common[..], &["--model", "koh-liu"]].concat());
    assert_eq!(code, 0, "{err}");
    let (code, spline, err) = shape(&[&common[..], &["--model", "cubic"]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(
        close(reactions(&fourier)[0], -0.8, 1e-9),
        "{:?}",
        reactions(&fourier)
    );
    assert!(
        close(reactions(&spline)[0], 2.4, 1e-9),
        "{:?}",
        reactions(&spline)
    );
    for json in [&fourier, &spline] {
        let p = &json["points"][50];
        assert!(
            close(p[0].as_f64().unwrap(), 0.5, 1e-12) && close(p[1].as_f64().unwrap(), 0.0, 1e-12)
        );
        let last = &json["points"][100];
        assert!(close(last[1].as_f64().unwrap(), -0.05, 1e-12));
        assert_eq!(json["supports"][0]["side"], serde_json::Value::Null);
    }
    assert_eq!(fourier["supports"][0]["pushes_from"], "above");
    assert_eq!(spline["supports"][0]["pushes_from"], "below");
    let energy = |j: &serde_json::Value| j["energy"].as_f64().unwrap();
    assert!(
        energy(&spline) < energy(&fourier),
        "{} vs {}",
        energy(&spline),
        energy(&fourier)
    );
}

/// Fig. 9(a), delta_F = -0.04, phi_F = -0.1: pushed up at x = 0.2, down at x = 0.6 (a roller
/// under the first support, one over the second); the sides given decide validity.
#[test]
fn two_supports_fig9_and_unilateral_contact() {
    let phi = (0.1f64).atan().to_string();
    let run = |model: &str, a: &str, b: &str| {
        let (s1, s2) = (format!("0.2,0.03{a}"), format!("0.6,-0.03{b}"));
        shape(&[
            "--delta",
            "0.04",
            "--phi",
            &phi,
            "--model",
            model,
            "--support",
            &s2,
            "--support",
            &s1,
        ])
    };
    let (code, fourier, err) = run("koh-liu", ",below", ",above");
    assert_eq!(code, 0, "{err}");
    let r = reactions(&fourier);
    assert!(
        close(r[0], 40.5529, 1e-4) && close(r[1], -3.9503, 1e-4),
        "{r:?}"
    );
    assert_eq!(fourier["contact_valid"], true);
    let (_, spline, _) = run("cubic", ",below", ",above");
    let r = reactions(&spline);
    assert!(
        close(r[0], 46.3451, 1e-4) && close(r[1], -23.6005, 1e-4),
        "{r:?}"
    );
    assert_eq!(spline["contact_valid"], true);
    let (_, swapped, _) = run("cubic", ",above", ",above");
    assert_eq!(swapped["contact_valid"], false);
    assert_eq!(swapped["supports"][0]["pushes"], false);
    assert_eq!(swapped["supports"][1]["pushes"], true);
    let (_, partial, _) = run("cubic", "", ",above");
    assert_eq!(partial["contact_valid"], serde_json::Value::Null);
    assert_eq!(partial["supports"][1]["pushes"], true);
}

/// A flat surface below with the cubic free part: the object leaves it where the
/// curvature jump vanishes, `L - x_B = 3 delta / tan phi`, with a pushing point force
/// `2 tan phi / (L - x_B)^2` there.
#[test]
fn flat_surface_contact_point_in_closed_form() {
    let (delta, slope) = (0.1f64, 0.5f64);
    let (code, json, err) = shape(&[
        "--delta",
        &delta.to_string(),
        "--phi",
        &slope.atan().to_string(),
        "--model",
        "cubic",
        "--surface",
        "flat",
    ]);
    assert_eq!(code, 0, "{err}");
    let s = &json["surface"];
    let free = 3.0 * delta / slope;
    assert!(
        close(s["contact_x"].as_f64().unwrap(), 1.0 - free, 1e-9),
        "{s}"
    );
    assert!(
        close(
            s["contact_force"].as_f64().unwrap(),
            2.0 * slope / (free * free),
            1e-6
        ),
        "{s}"
    );
    assert_eq!(s["contact_pushes"], true);
    assert_eq!(s["feasible"], true);
    let (code, circle, err) = shape(&[
        "--delta",
        "0.1",
        "--phi",
        "0.5",
        "--surface",
        "circle:2",
        "--surface-side",
        "below",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(circle["surface"]["kind"], "circle");
    assert_eq!(circle["surface"]["radius"], 2.0);
}

#[test]
fn bad_contact_input_names_the_flag() {
    for (args, needle) in [
        (vec!["--support", "1.5,0"], "--support"),
        (vec!["--support", "0.5"], "--support"),
        (vec!["--support", "0.5,0,left"], "SIDE"),
        (vec!["--support", "0.5,nan"], "--support"),
        (
            vec!["--support", "0.5,0", "--support", "0.5,0"],
            "--support",
        ),
        (vec!["--support", "0.5,0", "--surface", "flat"], "not both"),
        (vec!["--surface", "circle:-1"], "--surface"),
        (vec!["--surface", "bumpy"], "--surface"),
        (
            vec!["--surface", "flat", "--surface-side", "left"],
            "--surface-side",
        ),
        (vec!["--support", "0.5,0", "--model", "elastica"], "--model"),
        (
            vec!["--support", "0.5,0", "--uniform-arc-length"],
            "--uniform-arc-length",
        ),
    ] {
        let (code, _, err) = shape(&[&["--delta", "0.1", "--phi", "0.2"], &args[..]].concat());
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// An inextensible object on a flat surface it never touches (phi = 0, delta > 0: the
/// free beam stays above) is the free beam, whatever its deflection; the span solve once
/// refused spans shorter than delta ("did not converge in 0 iterations") for both
/// families. No input of the sweep may end in a "please report" failure.
#[test]
fn surface_span_may_be_shorter_than_the_deflection() {
    use beamplan::beam::{Beam, BeamModel};
    use beamplan_contacts::{
        ContactError, ObstacleSide, Shape, Surface, SurfaceBeam, SurfaceFamily,
    };
    for (family, model) in [
        (SurfaceFamily::Cubic, BeamModel::Cubic),
        (SurfaceFamily::Fourier, BeamModel::KohLiu),
    ] {
        let on = SurfaceBeam::new(Surface::Flat, ObstacleSide::Below, family, 1.0, false).unwrap();
        for k in 1..=18 {
            let delta = 0.05 * k as f64;
            let free = Beam::new(model, 1.0, false)
                .unwrap()
                .shape(delta, 0.0)
                .unwrap();
            let lying = on
                .shape(delta, 0.0)
                .unwrap_or_else(|e| panic!("{family:?} delta {delta}: {e}"));
            assert!(
                close(lying.span(), free.span(), 1e-9),
                "{family:?} {delta}: {} vs {}",
                lying.span(),
                free.span()
            );
            assert!(!lying.contact_active());
        }
        for k in 0..200 {
            let (delta, phi) = (
                -0.9 + 0.009 * k as f64,
                -1.2 + 0.012 * ((k * 37) % 200) as f64,
            );
            if let Err(e) = on.shape(delta, phi) {
                assert!(
                    !matches!(e, ContactError::SpanSolveFailed { .. }),
                    "{family:?} ({delta}, {phi}): {e}"
                );
            }
        }
    }
}
