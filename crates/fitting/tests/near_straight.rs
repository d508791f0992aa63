//! Nearly straight beams: the default module length must never be a spurious `NoExactFit`.
//!
//! Regression: beamplan's Koh-Liu beam (inextensible length 1, delta = 2.0142e-4,
//! phi = -2.1556e-4) with 11 modules reported a jump of `u_N(l)` at `l = arc / 11`. On such a
//! beam `F(arc / N) = u_N - 1` (the chord deficit, 6.6e-10 here) is smaller than the
//! placement error of the coarse first chain of the solve, whose wrong sign (-2.7e-10) was
//! taken as the lower bracket end: bisection then closed in on `arc / N` as on a jump.

mod common;

use beam::Beam;
use chainfit::{BeamCurve, Certification, Curve, FitError, Reach, fit_to_end};
use common::*;
use nalgebra::{Point2, Vector2};

/// The inextensible beam of arc length `length` (the span solved by the `beam` crate, as
/// beamplan solves it).
fn inextensible(model: BeamModel, length: f64, delta: f64, phi: f64) -> BeamCurve {
    BeamCurve::new(
        Beam::new(model, length, false)
            .unwrap()
            .shape(delta, phi)
            .unwrap(),
    )
}

/// A beam reporting a given arc length (an inextensible object's nominal length) instead
/// of its integrated one.
struct Reported<'a>(&'a BeamCurve, f64);

impl Curve for Reported<'_> {
    fn point(&self, u: f64) -> Point2<f64> {
        self.0.point(u)
    }
    fn tangent_angle(&self, u: f64) -> f64 {
        self.0.tangent_angle(u)
    }
    fn derivative(&self, u: f64) -> Vector2<f64> {
        self.0.derivative(u)
    }
    fn speed_bound(&self) -> f64 {
        self.0.speed_bound()
    }
    fn arc_length(&self) -> f64 {
        self.1
    }
    fn turn_limit(&self, u: f64, turn: f64) -> f64 {
        self.0.turn_limit(u, turn)
    }
}

/// Fits `n` modules with the default length. `Err` describes a failure: a `NoExactFit`
/// whose jump of `u_N` over 1 does not verify (or that reports no jump), or a fit that
/// misses the free end. `Ok(true)` is a verified (genuine) `NoExactFit`.
fn check<C: Curve + ?Sized>(
    curve: &C,
    n: usize,
    what: &dyn Fn() -> String,
) -> Result<bool, String> {
    let fit = match fit_to_end(curve, n) {
        Ok(fit) => fit,
        Err(
            e @ FitError::NoExactFit {
                jump: Some((lo, hi)),
                ..
            },
        ) => {
            let below = last_param(curve, n, lo * (1.0 - 1e-9));
            let above = last_param(curve, n, hi * (1.0 + 1e-9));
            if below < 1.0 && above > 1.0 && above - below > 1e-5 {
                return Ok(true);
            }
            return Err(format!(
                "{}: spurious: {e} (u_N = {below} .. {above})",
                what()
            ));
        }
        Err(e) => return Err(format!("{}: {e}", what())),
    };
    let end = curve.point(1.0);
    let last = *fit.chain.joints().last().unwrap();
    let l = fit.chain.module_length();
    let lengths_ok = fit
        .chain
        .joints()
        .windows(2)
        .all(|w| ((w[1] - w[0]).norm() - l).abs() <= 1e-12);
    if (last - end).norm() > 1e-12
        || fit.reach != Reach::AtEnd
        || fit.certification != Certification::Global
        || !lengths_ok
    {
        return Err(format!(
            "{}: end {:e} away, {:?}, {:?}, module lengths within 1e-12: {lengths_ok}",
            what(),
            (last - end).norm(),
            fit.reach,
            fit.certification
        ));
    }
    Ok(false)
}

fn describe(beam: &BeamCurve, n: usize) -> String {
    let shape = beam.shape();
    format!(
        "{:?} span {:e} delta {:e} phi {:e} N {n}",
        shape.model(),
        shape.span(),
        shape.delta(),
        shape.phi()
    )
}

#[test]
fn near_straight_beam_is_not_a_jump() {
    let (delta, phi) = (0.000_201_421_635_624_457_77, -0.000_215_556_453_176_208_25);
    let beam = inextensible(BeamModel::KohLiu, 1.0, delta, phi);
    // The span beamplan solves for this beam (`beamplan shape --json`).
    let span = 0.999_999_953_877_499_8;
    assert!(
        (beam.shape().span() - span).abs() < 1e-15,
        "{}",
        beam.shape().span()
    );
    let given = curve(BeamModel::KohLiu, span, delta, phi);
    for b in [beam, given] {
        let what = || describe(&b, 11);
        assert_eq!(check(&b, 11, &what), Ok(false));
        assert_eq!(check(&Reported(&b, 1.0), 11, &what), Ok(false));
        let fit = fit_to_end(&b, 11).unwrap();
        // The chain is just shorter than the curve: by the chord deficit of its modules,
        // 6.6e-10 (the whole curve's chord is 2.6e-8 shorter than its arc).
        let deficit = b.arc_length() - 11.0 * fit.chain.module_length();
        assert!(deficit > 5e-10 && deficit < 8e-10, "{deficit:e}");
        assert_on_curve(&b, &fit.chain, 1e-12);
        assert_first_crossings(&b, &fit.chain, 200);
        // u_N is smooth and increasing across the solved length (slope ~ N / arc): no jump.
        for s in [-1e-9, -1e-12, 1e-12, 1e-9] {
            let u = last_param(&b, 11, fit.chain.module_length() * (1.0 + s));
            assert!(
                (u - 1.0).abs() < 2.0 * s.abs() && (u > 1.0) == (s > 0.0),
                "{s}: {u}"
            );
        }
    }
}

/// |delta|, |tan phi| in {1, 2.7} x 10^-12 .. 10^-2 (and 0), both signs, both models,
/// extensible (span 1) and inextensible (arc length 1) spans, N = 1 ..= 40: 324 000 fits.
#[test]
fn near_straight_sweep_has_no_spurious_no_exact_fit() {
    let mut sizes = vec![0.0];
    for e in -12..=-2 {
        let m = 10f64.powi(e);
        sizes.extend([m, -m, 2.7 * m, -2.7 * m]);
    }
    let mut cases = 0;
    let mut genuine = 0;
    let mut failures = Vec::new();
    for model in [BeamModel::KohLiu, BeamModel::Cubic] {
        for &delta in &sizes {
            for &slope in &sizes {
                let phi = slope.atan();
                let beams = [
                    curve(model, 1.0, delta, phi),
                    inextensible(model, 1.0, delta, phi),
                ];
                for b in &beams {
                    for n in 1..=40 {
                        cases += 1;
                        match check(b, n, &|| describe(b, n)) {
                            Ok(false) => {}
                            Ok(true) => genuine += 1,
                            Err(e) => failures.push(e),
                        }
                    }
                }
            }
        }
    }
    assert_eq!(cases, 324_000);
    assert!(
        failures.is_empty(),
        "{} of {cases} near-straight fits failed, e.g.:\n{}",
        failures.len(),
        failures[..failures.len().min(10)].join("\n")
    );
    // These beams turn through far less than a quarter turn, so u_N(l) is increasing
    // (NOTES.md, well-posedness): not even a genuine jump is possible.
    assert_eq!(genuine, 0);
}
