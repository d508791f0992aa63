//! The models, shapes, sampler and energies against the conditions they must satisfy and
//! against independent computations.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use beam::{
    Beam, BeamError, BeamModel, NullSpaceBeam, Point, ShapeSampler, SlopeConvention, Spacing,
    discrete_curvature_energy, place,
};
use proptest::prelude::*;

fn close(what: &str, actual: f64, expected: f64, tol: f64) {
    assert!(
        (actual - expected).abs() <= tol,
        "{what}: {actual} against {expected} (off by {:e}, allowed {tol:e})",
        (actual - expected).abs()
    );
}

/// `integral_a^b f` by recursive Simpson with Richardson's correction: independent of the
/// crate's Gauss-Legendre rules.
fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    fn halve(
        f: &dyn Fn(f64) -> f64,
        ends: [(f64, f64); 3],
        whole: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let [(a, fa), (m, fm), (b, fb)] = ends;
        let (l, r) = (0.5 * (a + m), 0.5 * (m + b));
        let (fl, fr) = (f(l), f(r));
        let left = (m - a) / 6.0 * (fa + 4.0 * fl + fm);
        let right = (b - m) / 6.0 * (fm + 4.0 * fr + fb);
        let change = left + right - whole;
        if depth == 0 || change.abs() <= 15.0 * tol || change.abs() <= 1e-15 * (left + right).abs()
        {
            left + right + change / 15.0
        } else {
            halve(f, [(a, fa), (l, fl), (m, fm)], left, 0.5 * tol, depth - 1)
                + halve(f, [(m, fm), (r, fr), (b, fb)], right, 0.5 * tol, depth - 1)
        }
    }
    let m = 0.5 * (a + b);
    let (fa, fm, fb) = (f(a), f(m), f(b));
    halve(
        f,
        [(a, fa), (m, fm), (b, fb)],
        (b - a) / 6.0 * (fa + 4.0 * fm + fb),
        tol,
        40,
    )
}

fn models() -> [BeamModel; 2] {
    BeamModel::ALL
}

/// The six basis conditions, the derivatives against central differences, the third
/// derivatives, and the null-space shape's four zero end conditions.
#[test]
fn basis_functions_meet_their_end_conditions() {
    for model in models() {
        let (b0, b1) = (model.basis(0.0), model.basis(1.0));
        for (value, expected, what) in [
            (b0.deflection[0], 0.0, "f1(0)"),
            (b0.deflection[1], 0.0, "f1'(0)"),
            (b1.deflection[0], 1.0, "f1(1)"),
            (b1.deflection[1], 0.0, "f1'(1)"),
            (b0.slope[0], 0.0, "f2(0)"),
            (b0.slope[1], 0.0, "f2'(0)"),
            (b1.slope[0], 0.0, "f2(1)"),
            (b1.slope[1], 1.0, "f2'(1)"),
        ] {
            close(&format!("{model} {what}"), value, expected, 1e-15);
        }
        let [w0, dw0, _] = model.null_space(0.0);
        let [w1, dw1, _] = model.null_space(1.0);
        for value in [w0, dw0, w1, dw1] {
            close(
                &format!("{model} null space at the ends"),
                value,
                0.0,
                1e-14,
            );
        }
        let h = 1e-5;
        for k in 1..20 {
            let u = k as f64 / 20.0;
            let (lo, mid, hi) = (model.basis(u - h), model.basis(u), model.basis(u + h));
            let third = model.third_derivatives(u);
            for (f, i) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                let pick = |b: &beam::Basis| if f == 0 { b.deflection } else { b.slope };
                let derivative = (pick(&hi)[i] - pick(&lo)[i]) / (2.0 * h);
                close(
                    &format!("{model} f{}^({}) rate", f + 1, i),
                    derivative,
                    pick(&mid)[i + 1],
                    1e-8,
                );
            }
            let rate = |b: beam::Basis| [b.deflection[2], b.slope[2]];
            for (f, third) in third.iter().enumerate() {
                let derivative = (rate(hi)[f] - rate(lo)[f]) / (2.0 * h);
                close(&format!("{model} f{}'''", f + 1), derivative, *third, 1e-6);
            }
            let (wl, wm, wh) = (
                model.null_space(u - h),
                model.null_space(u),
                model.null_space(u + h),
            );
            for i in 0..2 {
                close(
                    &format!("{model} w^({i}) rate"),
                    (wh[i] - wl[i]) / (2.0 * h),
                    wm[i + 1],
                    1e-6,
                );
            }
        }
    }
    // The Koh-Liu moment a0 + a1 sin(2 pi u): f1'' and f2'' are of that form.
    for k in 0..=10 {
        let u = k as f64 / 10.0;
        let b = BeamModel::KohLiu.basis(u);
        close("f1''", b.deflection[2], TAU * (TAU * u).sin(), 1e-14);
        close("f2''", b.slope[2], 1.0 - PI * (TAU * u).sin(), 1e-14);
    }
}

/// The closed-form bounds the certificates rely on hold on a dense grid, and are tight.
#[test]
fn basis_bounds_hold_and_are_tight() {
    for model in models() {
        let n = 100_000;
        // |f2|, |f2'| and |f1'| on a grid of n + 1 points of [0, 1].
        let grid = |pick: fn(beam::Basis) -> f64| -> Vec<f64> {
            (0..=n)
                .map(|i| pick(model.basis(i as f64 / n as f64)).abs())
                .collect()
        };
        let largest = |values: Vec<f64>| values.into_iter().fold(0.0, f64::max);
        let f2_max = largest(grid(|b| b.slope[0]));
        let f1_slope = largest(grid(|b| b.deflection[1]));
        // integral |f2'| by the left Riemann sum (|f2'| is piecewise monotone).
        let f2_variation = grid(|b| b.slope[1])[..n].iter().sum::<f64>() / n as f64;
        let (max_bound, variation_bound) = model.slope_basis_bounds();
        assert!(
            f2_max <= max_bound && max_bound - f2_max < 1e-3,
            "{model}: max |f2| {f2_max}"
        );
        assert!(
            f2_variation <= variation_bound && variation_bound - f2_variation < 1e-3,
            "{model}: integral |f2'| {f2_variation}"
        );
        close(
            &format!("{model} max |f1'|"),
            f1_slope,
            model.max_deflection_basis_slope(),
            1e-9,
        );
        for (d, s) in [(0.3, -0.2), (-1.0, 2.0), (0.0, 1.0), (2.5, 0.1)] {
            let sampled = (0..=n)
                .map(|i| {
                    let b = model.basis(i as f64 / n as f64);
                    (d * b.deflection[2] + s * b.slope[2]).abs()
                })
                .fold(0.0, f64::max);
            let bound = model.max_slope_rate(d, s);
            assert!(sampled <= bound * (1.0 + 1e-12) && bound - sampled < 1e-6 * bound.max(1.0));
        }
        let w_rate = (0..=1000)
            .map(|i| model.null_space(i as f64 / 1000.0)[2].abs())
            .fold(0.0, f64::max);
        close(
            &format!("{model} max |w''|"),
            w_rate,
            model.max_null_space_rate(),
            1e-12,
        );
    }
}

#[test]
fn models_are_named_and_parsed() {
    assert_eq!(BeamModel::ALL, [BeamModel::KohLiu, BeamModel::Cubic]);
    assert_eq!(BeamModel::default(), BeamModel::KohLiu);
    for model in models() {
        assert_eq!(model.name().parse::<BeamModel>(), Ok(model));
        assert_eq!(model.to_string(), model.name());
    }
    let error = "elastica".parse::<BeamModel>().unwrap_err();
    assert_eq!(error, beam::UnknownModel("elastica".into()));
    assert_eq!(
        error.to_string(),
        "unknown beam model 'elastica': use \"koh-liu\" or \"cubic\""
    );
    assert_eq!(SlopeConvention::Tangent.slope(1.0), 1.0_f64.tan());
    assert_eq!(SlopeConvention::Angle.slope(1.0), 1.0);
}

#[cfg(feature = "serde")]
#[test]
fn models_serialise_by_name() {
    for model in models() {
        let text = serde_json::to_string(&model).unwrap();
        assert_eq!(text, format!("\"{}\"", model.name()));
        assert_eq!(serde_json::from_str::<BeamModel>(&text).unwrap(), model);
    }
    assert!(serde_json::from_str::<BeamModel>("\"KohLiu\"").is_err());
}

/// End conditions, the inextensible length and the extensible span on a grid.
#[test]
fn shapes_meet_their_end_conditions_and_lengths() {
    for model in models() {
        for length in [0.2, 1.0, 9.0] {
            for extensible in [false, true] {
                let beam = Beam::new(model, length, extensible).unwrap();
                assert_eq!(
                    (beam.model(), beam.length(), beam.extensible()),
                    (model, length, extensible)
                );
                for i in -8..=8 {
                    for j in -7..=7 {
                        let (delta, phi) = (0.11 * i as f64 * length, 0.21 * j as f64);
                        let shape = beam.shape(delta, phi).unwrap();
                        assert_eq!(
                            (shape.model(), shape.delta(), shape.phi()),
                            (model, delta, phi)
                        );
                        assert_eq!(shape.end_slope(), phi.tan());
                        let l = shape.span();
                        let scale = length.max(delta.abs());
                        let [v0, d0, _] = shape.derivatives(0.0);
                        let [v1, d1, _] = shape.derivatives(l);
                        close("v(0)", v0, 0.0, 1e-13 * scale);
                        close("v'(0)", d0, 0.0, 1e-13 * (1.0 + phi.tan().abs()));
                        close("v(L)", v1, delta, 1e-13 * scale);
                        close("v'(L)", d1, phi.tan(), 1e-13 * (1.0 + phi.tan().abs()));
                        if extensible {
                            assert_eq!(l, length);
                        } else {
                            close("arc length", shape.arc_length(), length, 1e-13 * length);
                            // The chord is shorter than the arc.
                            assert!(l > 0.0 && l.hypot(delta) <= length * (1.0 + 1e-15));
                        }
                    }
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    /// Random shapes: the arc length and the curvature energy against adaptive Simpson,
    /// and the curvature against its definition.
    #[test]
    fn integrals_match_an_independent_rule(
        cubic in any::<bool>(),
        extensible in any::<bool>(),
        length in 0.05f64..20.0,
        fraction in -0.98f64..0.98,
        phi in -1.5f64..1.5,
    ) {
        let model = if cubic { BeamModel::Cubic } else { BeamModel::KohLiu };
        let shape = Beam::new(model, length, extensible).unwrap().shape(fraction * length, phi).unwrap();
        let l = shape.span();
        let arc = simpson(&|x| shape.derivatives(x)[1].hypot(1.0), 0.0, l, 1e-13 * shape.arc_length());
        prop_assert!((shape.arc_length() - arc).abs() <= 1e-11 * arc, "{} vs {arc}", shape.arc_length());
        let scale = shape.curvature_energy().max(1e-6 / l);
        let energy = simpson(&|x| {
            let [_, d1, d2] = shape.derivatives(x);
            d2 * d2 / (1.0 + d1 * d1).powf(2.5)
        }, 0.0, l, 1e-12 * scale);
        prop_assert!((shape.curvature_energy() - energy).abs() <= 1e-9 * scale, "{} vs {energy}", shape.curvature_energy());
        let x = 0.37 * l;
        let [_, d1, d2] = shape.derivatives(x);
        prop_assert!((shape.curvature(x) - d2 / (1.0 + d1 * d1).powf(1.5)).abs() <= 1e-12 * d2.abs().max(1e-300));
        prop_assert!(shape.max_second_derivative() >= d2.abs() * (1.0 - 1e-12));
    }
}

/// The small-slope energy in closed form for the cubic (`int v''^2 = 4 (3 a^2 L + 9 a b L^2 +
/// 9 b^2 L^3)` for `v = a x^2 + b x^3`), the third derivative, and the strain energy.
#[test]
fn energies_and_third_derivative_in_closed_form() {
    let shape = Beam::new(BeamModel::Cubic, 2.0, true)
        .unwrap()
        .shape(0.3, 0.4)
        .unwrap();
    let (l, d, s) = (2.0, 0.3, 0.4_f64.tan());
    let a = (3.0 * d - s * l) / (l * l);
    let b = (s * l - 2.0 * d) / (l * l * l);
    let exact = 4.0 * (a * a * l + 3.0 * a * b * l * l + 3.0 * b * b * l * l * l);
    close(
        "small-slope energy",
        shape.small_slope_energy(),
        exact,
        1e-14 * exact,
    );
    close("v'''", shape.third_derivative(0.7), 6.0 * b, 1e-14);
    close(
        "strain energy",
        shape.strain_energy(4.0),
        2.0 * shape.curvature_energy(),
        1e-15,
    );
    // The cubic minimises int v''^2: Koh-Liu carries more for the same ends.
    let koh_liu = Beam::new(BeamModel::KohLiu, 2.0, true)
        .unwrap()
        .shape(0.3, 0.4)
        .unwrap();
    assert!(koh_liu.small_slope_energy() > shape.small_slope_energy());
    let straight = Beam::new(BeamModel::KohLiu, 1.0, false)
        .unwrap()
        .shape(0.0, 0.0)
        .unwrap();
    assert_eq!((straight.curvature_energy(), straight.span()), (0.0, 1.0));
}

/// Arc-length spacing: equal arcs, on the curve, ends exact; the inversion at the ends.
#[test]
fn arc_length_spacing_and_its_inversion() {
    for model in models() {
        let shape = Beam::new(model, 3.0, false)
            .unwrap()
            .shape(-1.4, 1.1)
            .unwrap();
        let points = shape.points(25, Spacing::UniformArcLength).unwrap();
        assert_eq!(points.len(), 25);
        for pair in points.windows(2) {
            close(
                "arc step",
                shape.arc_length_between(pair[0].x, pair[1].x),
                3.0 / 24.0,
                1e-12,
            );
            close(
                "on the curve",
                pair[1].y,
                shape.deflection(pair[1].x),
                1e-15,
            );
        }
        assert_eq!((points[24].x, points[24].y), (shape.span(), -1.4));
        assert_eq!(shape.x_at_arc_length(0.0), 0.0);
        close(
            "x at the full length",
            shape.x_at_arc_length(3.0),
            shape.span(),
            1e-12,
        );
        close(
            "kappa(0)",
            shape.curvature_at_arc_length(0.0),
            shape.curvature(0.0),
            1e-15,
        );
    }
}

/// The sampler's tables against direct evaluation, its placed points against [`place`],
/// and its end exactly at `(L, delta)`.
#[test]
fn the_sampler_matches_direct_evaluation() {
    for model in models() {
        let sampler = ShapeSampler::new(model, 41).unwrap();
        assert_eq!((sampler.model(), sampler.samples()), (model, 41));
        let shape = Beam::new(model, 1.3, false)
            .unwrap()
            .shape(0.6, -0.8)
            .unwrap();
        let (mut local, mut world) = (Vec::new(), Vec::new());
        sampler.sample_into(&shape, &mut local);
        let frame = 0.9_f64.sin_cos();
        sampler.sample_placed_into(&shape, (2.0, -1.0), frame, &mut world);
        for (i, (p, q)) in local.iter().zip(&world).enumerate() {
            let x = shape.span() * i as f64 / 40.0;
            close("x", p.x, x, 1e-15);
            close("y", p.y, shape.deflection(x), 1e-15);
            assert_eq!(*q, place(p, 2.0, -1.0, frame));
        }
        assert_eq!(local[40], Point::new(shape.span(), 0.6));
        assert_eq!(shape.points(41, Spacing::UniformX).unwrap(), local);
    }
}

#[test]
#[should_panic(expected = "sampler and shape models differ")]
fn a_sampler_refuses_another_models_shape() {
    let shape = Beam::new(BeamModel::KohLiu, 1.0, true)
        .unwrap()
        .shape(0.1, 0.1)
        .unwrap();
    ShapeSampler::new(BeamModel::Cubic, 8)
        .unwrap()
        .sample_into(&shape, &mut Vec::new());
}

/// The polyline energy converges (first order) to the curvature energy; a corner and a
/// repeated point.
#[test]
fn discrete_energy_converges_and_refuses_repeated_points() {
    let shape = Beam::new(BeamModel::Cubic, 1.0, false)
        .unwrap()
        .shape(0.4, -0.3)
        .unwrap();
    let exact = shape.curvature_energy();
    let error = |n| {
        let points = shape.points(n, Spacing::UniformArcLength).unwrap();
        (discrete_curvature_energy(&points).unwrap() - exact).abs() / exact
    };
    let (coarse, fine) = (error(40), error(640));
    assert!(fine < 1e-2 && fine < coarse / 5.0, "{coarse} -> {fine}");
    let corner = [
        Point::new(0.0, 0.0),
        Point::new(2.0, 0.0),
        Point::new(2.0, 2.0),
    ];
    close(
        "corner",
        discrete_curvature_energy(&corner).unwrap(),
        FRAC_PI_2 * FRAC_PI_2 / 2.0,
        1e-15,
    );
    let repeated = [
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(1.0, 0.0),
    ];
    assert_eq!(
        discrete_curvature_energy(&repeated),
        Err(BeamError::DegeneratePolyline { index: 1 })
    );
}

/// Every error, its variant and its message (beamplan's `ShapeError` texts).
#[test]
fn errors_name_the_value_and_what_is_accepted() {
    use BeamError::*;
    let kl = BeamModel::KohLiu;
    let message = |e: BeamError| e.to_string();
    assert_eq!(Beam::new(kl, 0.0, true), Err(NonPositiveLength(0.0)));
    assert_eq!(
        message(Beam::new(kl, f64::NAN, false).unwrap_err()),
        "length = NaN is not a finite number: give a finite value"
    );
    assert_eq!(
        message(Beam::new(kl, 1e101, false).unwrap_err()),
        "the shape's size (1e101) is beyond what double precision can integrate; rescale so \
         lengths and deflections stay between 1e-100 and 1e100"
    );
    assert_eq!(
        Beam::new(kl, 1e-101, true),
        Err(OutOfScale { size: 1e-101 })
    );
    let beam = Beam::new(kl, 1.0, false).unwrap();
    assert_eq!(
        message(beam.shape(0.0, 2.0).unwrap_err()),
        "phi = 2 rad is out of range: beam models need |phi| < pi/2 (the free end's tangent \
         may not turn back past the vertical); use a smaller |phi|"
    );
    assert_eq!(
        message(beam.shape(1.0, 0.0).unwrap_err()),
        "delta = 1 is unreachable for an inextensible object of length 1: the free end can \
         deflect at most |delta| < length; reduce |delta| or make the object extensible"
    );
    assert!(matches!(
        beam.shape(f64::INFINITY, 0.0),
        Err(NonFinite { name: "delta", .. })
    ));
    assert!(matches!(
        beam.shape(0.0, f64::NAN),
        Err(NonFinite { name: "phi", .. })
    ));
    assert!(matches!(
        beam.shape_with_end_slope(0.0, f64::NAN),
        Err(NonFinite { name: "slope", .. })
    ));
    assert!(matches!(
        beam.shape_with_end_slope(0.0, 1e300),
        Err(SlopeOutOfRange { .. })
    ));
    assert!(matches!(
        Beam::new(kl, 1.0, true).unwrap().shape(1e120, 0.0),
        Err(OutOfScale { .. })
    ));
    assert_eq!(
        message(ShapeSampler::new(kl, 1).unwrap_err()),
        "samples = 1 is too few: a curve needs at least 2 sample points"
    );
    assert_eq!(
        beam.shape(0.0, 0.0)
            .unwrap()
            .points(1, Spacing::UniformArcLength),
        Err(TooFewSamples(1))
    );
    assert_eq!(
        message(SpanSolveFailed {
            delta: 0.5,
            phi: 0.25,
            iterations: 200,
            residual: 1e-3
        }),
        "the span solve for delta = 0.5, phi = 0.25 did not converge in 200 iterations \
         (residual 1e-3); please report this input"
    );
    assert_eq!(
        message(DegeneratePolyline { index: 3 }),
        "polyline points 3 and 4 coincide: the turning angle there is undefined"
    );
}

/// The null-space beam: end conditions for every amplitude, the moment's cos term, the
/// family's energy optimum at `lambda = 0`, and agreement with [`beam::Shape`] there.
#[test]
fn the_null_space_beam_keeps_its_ends_and_costs_energy() {
    let (span, delta, slope) = (0.9, 0.15, -0.3);
    let plain = NullSpaceBeam::new(BeamModel::KohLiu, span, delta, slope, 0.0).unwrap();
    for lambda in [-0.2, 0.0, 0.03, 0.4] {
        let beam = NullSpaceBeam::new(BeamModel::KohLiu, span, delta, slope, lambda).unwrap();
        assert_eq!(
            (beam.span(), beam.delta(), beam.slope(), beam.lambda()),
            (span, delta, slope, lambda)
        );
        let [v0, d0, _] = beam.derivatives(0.0);
        let [v1, d1, _] = beam.derivatives(span);
        close("v(0)", v0, 0.0, 1e-15);
        close("v'(0)", d0, 0.0, 1e-15);
        close("v(L)", v1, delta, 1e-15);
        close("v'(L)", d1, slope, 1e-14);
        // v'' = a0 + a1 sin + lambda (2 pi)^2 cos / L.
        for k in 0..=8 {
            let x = span * k as f64 / 8.0;
            let extra = lambda * TAU * TAU * (TAU * x / span).cos() / span;
            close(
                "v''",
                beam.derivatives(x)[2],
                plain.derivatives(x)[2] + extra,
                1e-12,
            );
        }
        let arc = simpson(&|x| beam.derivatives(x)[1].hypot(1.0), 0.0, span, 1e-15);
        close("arc length", beam.arc_length(), arc, 1e-13);
        let energy = simpson(
            &|x| {
                let [_, d1, d2] = beam.derivatives(x);
                d2 * d2 / (1.0 + d1 * d1).powf(2.5)
            },
            0.0,
            span,
            1e-14,
        );
        close(
            "curvature energy",
            beam.curvature_energy(),
            energy,
            1e-10 * energy,
        );
        assert!(beam.curvature_energy() >= plain.curvature_energy() * (1.0 - 1e-12));
        let points = beam.points_by_arc_length(17).unwrap();
        assert_eq!((points[16].x, points[16].y), (span, delta));
        for p in &points {
            close("on the curve", p.y, beam.derivatives(p.x)[0], 1e-15);
        }
    }
    // lambda = 0 is the shape's curve, and the inextensible form is the shape's span.
    let shape = Beam::new(BeamModel::KohLiu, span, true)
        .unwrap()
        .shape(delta, slope.atan())
        .unwrap();
    let from = NullSpaceBeam::from(shape);
    close(
        "arc length against the shape's",
        from.arc_length(),
        shape.arc_length(),
        1e-15,
    );
    close(
        "energy against the shape's",
        from.curvature_energy(),
        shape.curvature_energy(),
        1e-13,
    );
    for model in models() {
        for convention in [SlopeConvention::Tangent, SlopeConvention::Angle] {
            let inextensible =
                NullSpaceBeam::inextensible(model, 2.0, 0.7, convention.slope(0.6)).unwrap();
            close("inextensible arc", inextensible.arc_length(), 2.0, 1e-13);
            assert_eq!(inextensible.slope(), convention.slope(0.6));
            let shape = Beam::new(model, 2.0, false)
                .unwrap()
                .shape_with_end_slope(0.7, convention.slope(0.6))
                .unwrap();
            assert_eq!(inextensible.span(), shape.span());
        }
    }
    use BeamError::*;
    assert_eq!(
        NullSpaceBeam::new(BeamModel::Cubic, 1.0, 0.1, 0.1, 0.2),
        Err(NullSpaceOfCubic { lambda: 0.2 })
    );
    assert!(NullSpaceBeam::new(BeamModel::Cubic, 1.0, 0.1, 0.1, 0.0).is_ok());
    for span in [0.0, -1.0, f64::NAN, 1e101] {
        assert!(matches!(
            NullSpaceBeam::new(BeamModel::KohLiu, span, 0.0, 0.0, 0.0),
            Err(SpanOutOfRange { .. })
        ));
    }
    assert!(matches!(
        NullSpaceBeam::new(BeamModel::KohLiu, 1.0, 0.0, 0.0, f64::NAN),
        Err(NonFinite { name: "lambda", .. })
    ));
    assert_eq!(plain.points_by_arc_length(1), Err(TooFewSamples(1)));
    assert_eq!(
        NullSpaceBeam::inextensible(BeamModel::Cubic, 1.0, 1.0, 0.0),
        Err(DeflectionUnreachable {
            delta: 1.0,
            length: 1.0
        })
    );
    assert_eq!(
        NullSpaceBeam::new(BeamModel::Cubic, 1.0, 0.0, 0.0, 1.0)
            .unwrap_err()
            .to_string(),
        "lambda = 1 must be 0 for the cubic: it has no null-space term"
    );
}
