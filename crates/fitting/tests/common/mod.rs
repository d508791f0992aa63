//! Checks shared by the integration tests.
#![allow(dead_code)]

pub use beam::BeamModel;
use beam::{Beam, BeamError};
use chainfit::{BeamCurve, Chain, Curve, Polyline};
use nalgebra::Point2;

/// Every module has the chain's module length to `tol`.
pub fn assert_module_lengths(chain: &Chain, tol: f64) {
    let l = chain.module_length();
    for (k, w) in chain.joints().windows(2).enumerate() {
        let len = (w[1] - w[0]).norm();
        assert!(
            (len - l).abs() <= tol,
            "module {k}: length {len} vs l_m {l} (error {:e})",
            len - l
        );
    }
}

/// Every joint with u <= 1 is the curve's own point at its parameter, to `tol`, and the
/// parameters increase.
pub fn assert_on_curve<C: Curve + ?Sized>(curve: &C, chain: &Chain, tol: f64) {
    let params = chain.joint_params();
    assert_eq!(params[0], 0.0);
    for (k, (p, &u)) in chain.joints().iter().zip(params).enumerate() {
        if u <= 1.0 {
            let q = curve.point(u);
            assert!((p - q).norm() <= tol, "joint {k} at u = {u}: {p} vs {q}");
        }
        if k > 0 {
            assert!(u > params[k - 1], "parameters must increase: {params:?}");
        }
    }
}

/// For a beam, every joint satisfies |y - v(x)| <= tol.
pub fn assert_on_beam(beam: &BeamCurve, chain: &Chain, tol: f64) {
    for (k, p) in chain.joints().iter().enumerate() {
        let v = beam.shape().deflection(p.x);
        assert!((p.y - v).abs() <= tol, "joint {k}: y {} vs v(x) {v}", p.y);
    }
}

/// Between consecutive joints, the curve stays inside the circle around the earlier joint
/// (sampled densely): each joint is the first crossing ahead.
pub fn assert_first_crossings<C: Curve + ?Sized>(curve: &C, chain: &Chain, samples: usize) {
    let l = chain.module_length();
    let params = chain.joint_params();
    for (k, w) in chain.joints().windows(2).enumerate() {
        let (a, b) = (params[k], params[k + 1].min(1.0));
        for i in 1..samples {
            let u = a + (b - a) * i as f64 / samples as f64;
            let d = (curve.point(u) - w[0]).norm();
            assert!(
                d <= l * (1.0 + 1e-12),
                "joint {}: the curve at u = {u} is {d} > l_m = {l} from joint {k} before u = {}",
                k + 1,
                params[k + 1]
            );
        }
    }
}

/// The extensible beam of span `span` through `(span, delta)` with end angle `phi`, as a
/// curve (`beam`'s errors for inputs it does not take).
pub fn try_curve(
    model: BeamModel,
    span: f64,
    delta: f64,
    phi: f64,
) -> Result<BeamCurve, BeamError> {
    Ok(BeamCurve::new(
        Beam::new(model, span, true)?.shape(delta, phi)?,
    ))
}

/// [`try_curve`] for inputs it takes.
pub fn curve(model: BeamModel, span: f64, delta: f64, phi: f64) -> BeamCurve {
    try_curve(model, span, delta, phi).unwrap()
}

/// The beam family used across tests: end slope `slope` (`phi = atan(slope)`).
pub fn beam(model: BeamModel, span: f64, delta: f64, slope: f64) -> BeamCurve {
    curve(model, span, delta, slope.atan())
}

/// The Fig. 10(b) beam in our convention (delta = -0.2, tan phi = -2, L = 1).
pub fn fig10b() -> BeamCurve {
    beam(BeamModel::KohLiu, 1.0, -0.2, -2.0)
}

/// A polyline of `points` points sampled at equal u along a curve.
pub fn sampled<C: Curve + ?Sized>(curve: &C, points: usize) -> Polyline {
    let pts: Vec<Point2<f64>> = (0..points)
        .map(|i| curve.point(i as f64 / (points - 1) as f64))
        .collect();
    Polyline::new(pts).unwrap()
}

/// Arc length by a fine composite Simpson rule on |dP/du| (independent of the library's
/// Gauss-Legendre rule).
pub fn simpson_arc_length<C: Curve + ?Sized>(curve: &C, intervals: usize) -> f64 {
    let n = intervals + intervals % 2;
    let h = 1.0 / n as f64;
    let mut sum = curve.derivative(0.0).norm() + curve.derivative(1.0).norm();
    for i in 1..n {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * curve.derivative(i as f64 * h).norm();
    }
    sum * h / 3.0
}

/// `u_N(l)`: the last joint's parameter when the chain is laid with module length `l`
/// (continuing on the tangent extension).
pub fn last_param<C: Curve + ?Sized>(curve: &C, n: usize, l: f64) -> f64 {
    let options = chainfit::FitOptions {
        module_length: chainfit::ModuleLength::Fixed(l),
        overrun: chainfit::Overrun::ExtendTangent,
    };
    let fit = chainfit::fit_chain(curve, n, options).unwrap();
    *fit.chain.joint_params().last().unwrap()
}

/// A `NoExactFit` is genuine: `u_N(l)` jumps over 1 at the reported length (by more than
/// `1e-5` within a relative change of `1e-9` of `l`).
pub fn assert_genuine_no_fit<C: Curve + ?Sized>(curve: &C, n: usize, err: &chainfit::FitError) {
    let chainfit::FitError::NoExactFit {
        jump: Some((lo, hi)),
        ..
    } = *err
    else {
        panic!("expected NoExactFit with a jump, got {err}");
    };
    assert!(hi > lo && hi - lo <= 1e-12 * hi, "bracket {lo} .. {hi}");
    let below = last_param(curve, n, lo * (1.0 - 1e-9));
    let above = last_param(curve, n, hi * (1.0 + 1e-9));
    assert!(
        below < 1.0 && above > 1.0 && above - below > 1e-5,
        "no jump at l = {lo} .. {hi}: u_N = {below} .. {above}"
    );
}

/// Deterministic proptest settings: fixed seed (override with PROPTEST_RNG_SEED), no
/// regression files.
pub fn proptest_config(cases: u32) -> proptest::test_runner::Config {
    let seed = std::env::var("PROPTEST_RNG_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x05ee_df17);
    proptest::test_runner::Config {
        cases,
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed),
        failure_persistence: None,
        ..proptest::test_runner::Config::default()
    }
}
