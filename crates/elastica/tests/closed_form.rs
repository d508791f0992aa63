//! Closed forms: elliptic integrals, Bisshopp-Drucker, the pseudo-rigid-body model, the
//! analytic beams and their loads.
use elastica::cantilever::{
    PRB_C_THETA, bisshopp_drucker, bisshopp_drucker_from_angle, paper_error, prb_from_angle,
    prb_from_load,
};
use elastica::elliptic::{
    carlson_rd, carlson_rf, elliptic_e, elliptic_e_incomplete, elliptic_f, elliptic_k,
};
use elastica::{BeamModel, NullSpaceBeam, cubic_loads, free_end};
use nalgebra::Point2;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn carlson_reference_values() {
    // Carlson (1995), Numerical Algorithms 10, test values.
    assert!(close(
        carlson_rf(1.0, 2.0, 0.0).unwrap(),
        1.311_028_777_146_1,
        1e-13
    ));
    assert!(close(
        carlson_rf(2.0, 3.0, 4.0).unwrap(),
        0.584_082_841_677_15,
        1e-13
    ));
    assert!(close(
        carlson_rd(0.0, 2.0, 1.0).unwrap(),
        1.797_210_352_103_4,
        1e-13
    ));
    assert!(close(
        carlson_rd(2.0, 3.0, 4.0).unwrap(),
        0.165_105_272_942_61,
        1e-13
    ));
    // Symmetry and homogeneity: R_F(l x, l y, l z) = R_F / sqrt(l).
    let r = carlson_rf(0.3, 1.7, 2.2).unwrap();
    assert!(close(carlson_rf(2.2, 0.3, 1.7).unwrap(), r, 1e-15));
    assert!(close(carlson_rf(1.2, 6.8, 8.8).unwrap(), r / 2.0, 1e-15));
    assert!(carlson_rf(-1.0, 1.0, 1.0).is_err());
    assert!(carlson_rf(0.0, 0.0, 1.0).is_err());
    assert!(carlson_rd(1.0, 1.0, 0.0).is_err());
    assert!(carlson_rd(f64::NAN, 1.0, 1.0).is_err());
}

/// `K` and `E` by the arithmetic-geometric mean (an independent method).
fn agm_k_e(k: f64) -> (f64, f64) {
    let (mut a, mut b) = (1.0f64, (1.0 - k * k).sqrt());
    let mut c = k;
    let mut sum = 0.5 * c * c;
    let mut pow = 0.5;
    for _ in 0..40 {
        let an = 0.5 * (a + b);
        let bn = (a * b).sqrt();
        c = 0.5 * (a - b);
        pow *= 2.0;
        sum += pow * c * c;
        a = an;
        b = bn;
        if c.abs() < 1e-17 {
            break;
        }
    }
    let kk = std::f64::consts::PI / (2.0 * a);
    (kk, kk * (1.0 - sum))
}

#[test]
fn complete_integrals_match_agm_and_legendre_relation() {
    for i in 0..=99 {
        let k = i as f64 / 100.0;
        let (kk, ee) = agm_k_e(k);
        assert!(close(elliptic_k(k).unwrap(), kk, 2e-15), "K({k})");
        assert!(close(elliptic_e(k).unwrap(), ee, 2e-15), "E({k})");
        if i > 0 {
            let kp = (1.0 - k * k).sqrt();
            let legendre = elliptic_e(k).unwrap() * elliptic_k(kp).unwrap()
                + elliptic_e(kp).unwrap() * elliptic_k(k).unwrap()
                - elliptic_k(k).unwrap() * elliptic_k(kp).unwrap();
            assert!(
                close(legendre, std::f64::consts::FRAC_PI_2, 1e-14),
                "Legendre at {k}"
            );
        }
    }
    assert!(close(
        elliptic_k(0.5f64.sqrt()).unwrap(),
        1.854_074_677_301_372,
        1e-15
    ));
    assert!(elliptic_k(1.0).is_err());
}

#[test]
fn incomplete_integrals_match_quadrature() {
    // 64-point composite Simpson on 4096 intervals of the integrands.
    for &(phi, k) in &[
        (0.3, 0.2),
        (1.0, 0.7),
        (1.5, 0.95),
        (std::f64::consts::FRAC_PI_2, 0.5),
    ] {
        let n = 4096;
        let (mut f, mut e) = (0.0, 0.0);
        for i in 0..=n {
            let t = phi * i as f64 / n as f64;
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let d = (1.0 - k * k * t.sin().powi(2)).sqrt();
            f += w / d;
            e += w * d;
        }
        let h = phi / n as f64 / 3.0;
        assert!(close(elliptic_f(phi, k).unwrap(), f * h, 1e-12));
        assert!(close(elliptic_e_incomplete(phi, k).unwrap(), e * h, 1e-12));
    }
    assert!(close(
        elliptic_f(std::f64::consts::FRAC_PI_2, 0.6).unwrap(),
        elliptic_k(0.6).unwrap(),
        1e-15
    ));
    assert!(elliptic_f(2.0, 0.5).is_err());
}

#[test]
fn bisshopp_drucker_unit_load() {
    let t = bisshopp_drucker(1.0).unwrap();
    assert!(
        (t.tip_angle.to_degrees() + 26.434).abs() < 5e-4,
        "{}",
        t.tip_angle.to_degrees()
    );
    assert!(
        (t.tip.x - 0.943_567).abs() < 5e-7 && (t.tip.y + 0.301_721).abs() < 5e-7,
        "{:?}",
        t.tip
    );
    assert!(close(t.alpha2, 1.0, 1e-14));
    // Small loads: the linear cantilever, tip angle P/2 and deflection P/3.
    let s = bisshopp_drucker(1e-4).unwrap();
    assert!(close(-s.tip_angle, 0.5e-4, 1e-4) && close(-s.tip.y, 1e-4 / 3.0, 1e-4));
    assert!(bisshopp_drucker(-1.0).is_err() && bisshopp_drucker(f64::NAN).is_err());
    assert!(bisshopp_drucker_from_angle(1.6).is_err());
}

#[test]
fn elastica_reproduces_bisshopp_drucker_to_1e7() {
    for deg in 1..=80 {
        let t = bisshopp_drucker_from_angle((deg as f64).to_radians()).unwrap();
        let e = free_end(1.0, t.tip.y, t.tip_angle, 64).unwrap();
        assert!(
            (e.span() - t.tip.x).abs() < 1e-7,
            "{deg} deg: {} vs {}",
            e.span(),
            t.tip.x
        );
        // Same loads: vertical tip force P down, no tip moment.
        let l = e.loads();
        assert!(
            (l.tip_force.y + t.alpha2).abs() < 1e-7 * (1.0 + t.alpha2),
            "{deg}: {:?}",
            l
        );
        assert!(l.tip_moment.abs() < 1e-7);
    }
}

#[test]
fn pseudo_rigid_body() {
    // Angle-driven: tip angle reproduced exactly.
    let p = prb_from_angle(0.5).unwrap();
    assert!(close(p.tip_angle, -0.5, 1e-15));
    assert!(close(
        p.tip.x,
        1.0 - 0.85 * (1.0 - (0.5 / PRB_C_THETA).cos()),
        1e-15
    ));
    // Load-driven: K_Theta Theta = alpha^2 cos Theta.
    let q = prb_from_load(1.0).unwrap();
    let theta = -q.tip_angle / PRB_C_THETA;
    assert!((2.65 * theta - theta.cos()).abs() < 1e-14);
    // Against the exact tip at alpha^2 = 1: within a few percent.
    let exact = bisshopp_drucker(1.0).unwrap();
    let (scalar, vector) = paper_error(exact.tip, q.tip);
    assert!(scalar < 0.05 && vector < 0.1, "{scalar} {vector}");
    assert_eq!(paper_error(exact.tip, exact.tip), (0.0, 0.0));
}

#[test]
fn analytic_beams_meet_their_end_conditions() {
    for model in [BeamModel::KohLiu, BeamModel::Cubic] {
        let b = NullSpaceBeam::new(model, 0.9, 0.2, -0.4, 0.0).unwrap();
        let [v0, s0, _] = b.derivatives(0.0);
        let [v1, s1, _] = b.derivatives(0.9);
        assert!(
            v0.abs() < 1e-15
                && s0.abs() < 1e-15
                && (v1 - 0.2).abs() < 1e-14
                && (s1 + 0.4).abs() < 1e-14
        );
        let i = NullSpaceBeam::inextensible(model, 1.0, 0.3, 0.5).unwrap();
        assert!((i.arc_length() - 1.0).abs() < 1e-13);
        let pts = i.points_by_arc_length(11).unwrap();
        assert_eq!(pts[10], Point2::new(i.span(), 0.3));
    }
    // The paper's Eq. 18 with its printed end condition (ERRATA item 6): 0.6915.
    let a = NullSpaceBeam::new(
        BeamModel::KohLiu,
        0.88,
        0.4,
        std::f64::consts::FRAC_PI_3,
        0.0,
    )
    .unwrap();
    assert!((a.curvature_energy() - 0.6915).abs() < 5e-5);
    assert!(matches!(
        NullSpaceBeam::new(BeamModel::Cubic, 1.0, 0.1, 0.1, 0.2),
        Err(beam::BeamError::NullSpaceOfCubic { .. })
    ));
    assert!(NullSpaceBeam::inextensible(BeamModel::Cubic, 1.0, 1.0, 0.0).is_err());
}

#[test]
fn cubic_loads_are_the_small_deflection_limit_of_the_elastica() {
    let l = cubic_loads(1.0, 0.3, 0.2).unwrap();
    // v = (3d - s) x^2 + (s - 2d) x^3: moment 2a + 6bx.
    assert!(close(l.clamp_moment, -2.0 * (0.9 - 0.2f64.tan()), 1e-15));
    assert!((l.clamp_force + l.tip_force).norm() == 0.0);
    for eps in [1e-2, 1e-3] {
        let (d, p) = (0.3 * eps, 0.2 * eps);
        let c = cubic_loads(1.0, d, p).unwrap();
        let e = free_end(1.0, d, p, 2).unwrap().loads();
        assert!(
            (c.clamp_moment - e.clamp_moment).abs() < 5.0 * eps * eps,
            "{eps}"
        );
        assert!((c.tip_force.y - e.tip_force.y).abs() < 5.0 * eps * eps);
        assert!((c.tip_moment - e.tip_moment).abs() < 5.0 * eps * eps);
    }
    // Scaling: units of EI/span^2 and EI/span.
    let a = cubic_loads(2.0, 0.6, 0.2).unwrap();
    assert!(
        close(a.clamp_moment, l.clamp_moment, 1e-15) && close(a.tip_force.y, l.tip_force.y, 1e-15)
    );
    assert!(cubic_loads(1.0, 0.1, 2.0).is_err() && cubic_loads(0.0, 0.1, 0.1).is_err());
}
