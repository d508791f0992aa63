//! The shape models against the conditions they must satisfy.

mod common;

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use beamplan::beam::{
    Beam, BeamError, BeamModel, Shape, ShapeSampler, Spacing, discrete_curvature_energy,
};
use proptest::prelude::*;

fn assert_close(actual: f64, expected: f64, tol: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tol,
        "{what}: {actual} vs {expected} (diff {:e}, tol {tol:e})",
        (actual - expected).abs()
    );
}

/// v(0) = 0, v'(0) = 0, v(L) = delta, v'(L) = tan(phi) to 1e-12 (relative to the scale).
fn check_boundary_conditions(shape: &Shape) {
    let [v0, d0, _] = shape.derivatives(0.0);
    let [vl, dl, _] = shape.derivatives(shape.span());
    let scale = shape.delta().abs().max(shape.span()).max(1.0);
    let slope = shape.end_slope();
    assert_close(v0, 0.0, 1e-12 * scale, "v(0)");
    assert_close(d0, 0.0, 1e-12 * slope.abs().max(1.0), "v'(0)");
    assert_close(vl, shape.delta(), 1e-12 * scale, "v(L)");
    assert_close(dl, slope, 1e-12 * slope.abs().max(1.0), "v'(L)");
    let points = shape.points(16, Spacing::UniformX).unwrap();
    assert_eq!((points[0].x, points[0].y), (0.0, 0.0));
    assert_eq!((points[15].x, points[15].y), (shape.span(), shape.delta()));
}

#[test]
fn boundary_conditions_hold_on_a_grid() {
    for model in BeamModel::ALL {
        for extensible in [false, true] {
            for length in [0.25, 1.0, 7.5] {
                let beam = Beam::new(model, length, extensible).unwrap();
                for i in -9..=9 {
                    for j in -7..=7 {
                        let delta = 0.105 * i as f64 * length;
                        let phi = 0.2 * j as f64;
                        check_boundary_conditions(&beam.shape(delta, phi).unwrap());
                    }
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]
    #[test]
    fn boundary_conditions_hold_for_random_inputs(
        cubic in any::<bool>(),
        extensible in any::<bool>(),
        length in 0.01f64..100.0,
        delta_fraction in -0.999f64..0.999,
        phi in -1.55f64..1.55,
    ) {
        let model = if cubic { BeamModel::Cubic } else { BeamModel::KohLiu };
        let beam = Beam::new(model, length, extensible).unwrap();
        let shape = beam.shape(delta_fraction * length, phi).unwrap();
        check_boundary_conditions(&shape);
        if !extensible {
            let arc = common::reference_arc_length(&shape);
            prop_assert!((arc - length).abs() <= 1e-10 * length, "arc {arc} vs {length}");
        }
    }

    /// ERRATA item 3: the cubic is the exact minimiser of int v''^2, so it never carries
    /// more small-slope energy than the Fourier beam with the same span and end.
    #[test]
    fn cubic_small_slope_energy_never_exceeds_koh_liu(
        span in 0.1f64..10.0,
        delta_fraction in -2.0f64..2.0,
        phi in -1.5f64..1.5,
    ) {
        let cubic = Beam::new(BeamModel::Cubic, span, true).unwrap().shape(delta_fraction * span, phi).unwrap();
        let koh_liu = Beam::new(BeamModel::KohLiu, span, true).unwrap().shape(delta_fraction * span, phi).unwrap();
        let (c, k) = (cubic.small_slope_energy(), koh_liu.small_slope_energy());
        prop_assert!(c <= k * (1.0 + 1e-12) + 1e-300, "cubic {c} > koh-liu {k}");
    }
}

#[test]
fn koh_liu_bending_moment_is_a0_plus_a1_sine() {
    let beam = Beam::new(BeamModel::KohLiu, 2.0, true).unwrap();
    for (delta, phi) in [(0.3, 0.2), (-0.7, 0.9), (0.05, -1.2), (1.5, 0.0)] {
        let shape = beam.shape(delta, phi).unwrap();
        let l = shape.span();
        // Fit a0 and a1 from two points, then require the form everywhere.
        let a0 = shape.derivatives(0.0)[2];
        let a1 = shape.derivatives(0.25 * l)[2] - a0;
        // And they are the values the end conditions force (derived by hand).
        let s = phi.tan();
        assert_close(a0, s / l, 1e-12, "a0");
        assert_close(a1, PI * (2.0 * delta - s * l) / (l * l), 1e-12, "a1");
        for k in 0..=100 {
            let x = l * k as f64 / 100.0;
            let expected = a0 + a1 * (TAU * x / l).sin();
            assert_close(shape.derivatives(x)[2], expected, 1e-12, "v''");
        }
    }
}

/// Eq. (32) with unit length and EI: v = -M0 x^2 / 2 - P x^2 (3L - x) / 6.
fn eq32(load: f64, x: f64) -> [f64; 2] {
    [
        -load * x * x / 2.0 - load * x * x * (3.0 - x) / 6.0,
        -load * x - load * (6.0 * x - 3.0 * x * x) / 6.0,
    ]
}

#[test]
fn cubic_equals_eq32_for_the_fig5_loads() {
    let beam = Beam::new(BeamModel::Cubic, 1.0, true).unwrap();
    for load in [0.05, 0.1, 0.15, 0.2] {
        let [delta, slope] = eq32(load, 1.0);
        let shape = beam.shape(delta, slope.atan()).unwrap();
        for k in 0..=200 {
            let x = k as f64 / 200.0;
            assert_close(shape.deflection(x), eq32(load, x)[0], 1e-12, "v vs Eq. 32");
        }
        // The printed table: delta_F / L and phi_F.
        assert_close(-delta, 5.0 * load / 6.0, 1e-15, "delta_F");
        assert_close(-slope, 1.5 * load, 1e-15, "phi_F");
    }
}

/// The figures of ERRATA item 3, recomputed: Koh-Liu vs the cubic for the Fig. 5 loads,
/// for a pure end force, and for a pure end moment (where they coincide).
#[test]
fn koh_liu_departs_from_the_cubic_as_the_errata_state() {
    let compare = |delta: f64, slope: f64| {
        let kl = Beam::new(BeamModel::KohLiu, 1.0, true)
            .unwrap()
            .shape(delta, slope.atan())
            .unwrap();
        let cu = Beam::new(BeamModel::Cubic, 1.0, true)
            .unwrap()
            .shape(delta, slope.atan())
            .unwrap();
        let deviation = (0..=1000)
            .map(|k| (kl.deflection(k as f64 / 1000.0) - cu.deflection(k as f64 / 1000.0)).abs())
            .fold(0.0, f64::max);
        (
            deviation / delta.abs(),
            kl.small_slope_energy() / cu.small_slope_energy(),
        )
    };
    let [d, s] = eq32(0.1, 1.0);
    let (deviation, ratio) = compare(d, s);
    assert!((0.006..0.008).contains(&deviation), "deviation {deviation}");
    assert!((1.02..1.026).contains(&ratio), "energy ratio {ratio}");
    // Pure end force P: delta = -P/3, slope = -P/2.
    let (_, ratio) = compare(-1.0 / 3.0, -0.5);
    assert!(
        (1.15..1.17).contains(&ratio),
        "end force energy ratio {ratio}"
    );
    // Pure end moment: delta = -M/2, slope = -M.
    let (deviation, ratio) = compare(-0.05, -0.1);
    assert!(
        deviation < 1e-13 && (ratio - 1.0).abs() < 1e-12,
        "{deviation} {ratio}"
    );
}

#[test]
fn inextensible_arc_length_equals_length() {
    for model in BeamModel::ALL {
        for length in [0.3, 1.0, 12.0] {
            let beam = Beam::new(model, length, false).unwrap();
            for i in -19..=19 {
                for j in -15..=15 {
                    let shape = beam
                        .shape(0.05 * i as f64 * length, 0.1 * j as f64)
                        .unwrap();
                    let arc = common::reference_arc_length(&shape);
                    assert_close(arc, length, 1e-10 * length, "reference arc length");
                    assert_close(shape.arc_length(), length, 1e-13 * length, "own arc length");
                    assert!(shape.span() > 0.0 && shape.span() <= length);
                }
            }
        }
    }
}

/// The span, as a function of delta at fixed phi, rises to one maximum and falls on both
/// sides of it: it is monotone in |delta - delta_max|. For phi = 0 the maximum is at
/// delta = 0 (monotone in |delta|); for phi != 0 it sits between 0 and the straight
/// chord's `length sin(phi)`, where the curve is closest to straight, so "monotone in
/// |delta|" holds only on the side of delta opposite to phi.
#[test]
fn span_is_monotone_in_deflection_away_from_its_maximum() {
    for model in BeamModel::ALL {
        let beam = Beam::new(model, 1.0, false).unwrap();
        for phi in [-1.2, -0.6, -0.1, 0.0, 0.1, 0.6, 1.2] {
            let spans: Vec<(f64, f64)> = (-990..=990)
                .map(|i| {
                    let delta = i as f64 / 1000.0;
                    (delta, beam.shape(delta, phi).unwrap().span())
                })
                .collect();
            let peak = spans
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.1.total_cmp(&b.1.1))
                .unwrap()
                .0;
            for w in spans[..=peak].windows(2) {
                assert!(
                    w[1].1 > w[0].1,
                    "{model} phi {phi}: not rising at delta {}",
                    w[1].0
                );
            }
            for w in spans[peak..].windows(2) {
                assert!(
                    w[1].1 < w[0].1,
                    "{model} phi {phi}: not falling at delta {}",
                    w[1].0
                );
            }
            let delta_max = spans[peak].0;
            if phi == 0.0 {
                assert_eq!(delta_max, 0.0);
            } else {
                assert!(
                    delta_max * phi > 0.0 && delta_max.abs() < phi.sin().abs(),
                    "{model} phi {phi}: peak at {delta_max}"
                );
            }
        }
    }
}

#[test]
fn curvature_energy_matches_an_independent_quadrature() {
    for model in BeamModel::ALL {
        for extensible in [false, true] {
            let beam = Beam::new(model, 1.5, extensible).unwrap();
            for (delta, phi) in [(0.0, 0.0), (0.2, 0.1), (-0.9, 1.0), (1.2, -1.4), (0.5, 1.5)] {
                let shape = beam.shape(delta, phi).unwrap();
                let reference = common::reference_energy(&shape);
                let energy = shape.curvature_energy();
                assert_close(energy, reference, 1e-10 * reference.max(1.0), "CE");
                assert_close(shape.strain_energy(3.0), 1.5 * energy, 1e-15 * energy, "SE");
            }
        }
    }
    // A straight object has none.
    let straight = Beam::new(BeamModel::KohLiu, 1.0, false)
        .unwrap()
        .shape(0.0, 0.0)
        .unwrap();
    assert_eq!(straight.curvature_energy(), 0.0);
    assert_close(straight.span(), 1.0, 1e-15, "straight span");
}

#[test]
fn exact_curvature_differs_from_the_small_slope_one_for_large_slopes() {
    let shape = Beam::new(BeamModel::Cubic, 1.0, false)
        .unwrap()
        .shape(0.5, 1.0)
        .unwrap();
    let x = shape.span();
    let [_, d1, d2] = shape.derivatives(x);
    assert_close(
        shape.curvature(x),
        d2 / (1.0 + d1 * d1).powf(1.5),
        1e-15,
        "kappa",
    );
    assert!((shape.curvature(x) - d2).abs() > 0.1 * d2.abs());
    // Curvature by arc length: at s = 0 the clamped end, at the full length the free end.
    assert_close(
        shape.curvature_at_arc_length(0.0),
        shape.curvature(0.0),
        1e-15,
        "kappa(0)",
    );
    assert_close(
        shape.curvature_at_arc_length(1.0),
        shape.curvature(x),
        1e-9,
        "kappa(l)",
    );
}

#[test]
fn arc_length_spacing_gives_equal_arcs() {
    for model in BeamModel::ALL {
        let shape = Beam::new(model, 2.0, false)
            .unwrap()
            .shape(1.1, -1.3)
            .unwrap();
        let points = shape.points(33, Spacing::UniformArcLength).unwrap();
        assert_eq!(points.len(), 33);
        for w in points.windows(2) {
            assert_close(
                shape.arc_length_between(w[0].x, w[1].x),
                2.0 / 32.0,
                1e-12,
                "arc",
            );
            assert_close(w[1].y, shape.deflection(w[1].x), 1e-15, "on the curve");
        }
        assert_eq!((points[32].x, points[32].y), (shape.span(), 1.1));
    }
}

#[test]
fn sampler_matches_direct_evaluation() {
    for model in BeamModel::ALL {
        let beam = Beam::new(model, 1.0, false).unwrap();
        let sampler = ShapeSampler::new(model, 64).unwrap();
        let shape = beam.shape(-0.4, 0.7).unwrap();
        let mut points = Vec::new();
        sampler.sample_into(&shape, &mut points);
        assert_eq!(points.len(), 64);
        for (i, p) in points.iter().enumerate() {
            let x = shape.span() * i as f64 / 63.0;
            assert_close(p.x, x, 1e-15, "x");
            assert_close(p.y, shape.deflection(x), 1e-15, "y");
        }
    }
}

#[test]
fn discrete_energy_converges_to_the_curvature_energy() {
    let shape = Beam::new(BeamModel::KohLiu, 1.0, false)
        .unwrap()
        .shape(0.4, 0.8)
        .unwrap();
    let exact = shape.curvature_energy();
    let error = |n: usize| {
        let points = shape.points(n, Spacing::UniformArcLength).unwrap();
        (discrete_curvature_energy(&points).unwrap() - exact).abs() / exact
    };
    // First order: the two end half-segments carry no vertex.
    let (coarse, fine) = (error(50), error(400));
    assert!(fine < 5e-3, "relative error {fine} at 400 points");
    assert!(
        fine < coarse / 6.0,
        "no first-order convergence: {coarse} -> {fine}"
    );
    // A right-angle corner of unit legs: one turn of pi/2 over a mean length 1.
    let corner =
        [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]].map(|[x, y]| beamplan::geometry::Point::new(x, y));
    assert_close(
        discrete_curvature_energy(&corner).unwrap(),
        FRAC_PI_2 * FRAC_PI_2,
        1e-15,
        "corner",
    );
    let repeated =
        [[0.0, 0.0], [0.0, 0.0], [1.0, 1.0]].map(|[x, y]| beamplan::geometry::Point::new(x, y));
    assert_eq!(
        discrete_curvature_energy(&repeated),
        Err(BeamError::DegeneratePolyline { index: 0 })
    );
}

#[test]
fn infeasible_inputs_return_their_errors() {
    use BeamError::*;
    let kl = BeamModel::KohLiu;
    assert_eq!(Beam::new(kl, 0.0, false), Err(NonPositiveLength(0.0)));
    assert_eq!(Beam::new(kl, -1.0, true), Err(NonPositiveLength(-1.0)));
    assert!(matches!(
        Beam::new(kl, f64::NAN, false),
        Err(NonFinite { name: "length", .. })
    ));
    assert!(matches!(
        Beam::new(kl, f64::INFINITY, false),
        Err(NonFinite { name: "length", .. })
    ));
    assert!(matches!(
        Beam::new(kl, 1e200, false),
        Err(OutOfScale { .. })
    ));
    for extensible in [false, true] {
        let beam = Beam::new(kl, 1.0, extensible).unwrap();
        assert_eq!(
            beam.shape(0.1, FRAC_PI_2),
            Err(SlopeOutOfRange { phi: FRAC_PI_2 })
        );
        assert_eq!(beam.shape(0.1, -2.0), Err(SlopeOutOfRange { phi: -2.0 }));
        assert!(matches!(
            beam.shape(f64::NAN, 0.0),
            Err(NonFinite { name: "delta", .. })
        ));
        assert!(matches!(
            beam.shape(0.0, f64::NEG_INFINITY),
            Err(NonFinite { name: "phi", .. })
        ));
        assert!(matches!(beam.shape(1e150, 0.0), Err(OutOfScale { .. })));
    }
    let inextensible = Beam::new(kl, 1.0, false).unwrap();
    for delta in [1.0, -1.0, 1.5] {
        assert_eq!(
            inextensible.shape(delta, 0.0),
            Err(DeflectionUnreachable { delta, length: 1.0 })
        );
    }
    // Extensible objects reach any finite delta.
    assert!(Beam::new(kl, 1.0, true).unwrap().shape(3.0, 0.0).is_ok());
    assert_eq!(ShapeSampler::new(kl, 1).unwrap_err(), TooFewSamples(1));
    let shape = inextensible.shape(0.0, 0.0).unwrap();
    assert_eq!(shape.points(0, Spacing::UniformX), Err(TooFewSamples(0)));
}

#[test]
fn nearly_vertical_ends_still_solve_to_the_length() {
    for model in BeamModel::ALL {
        let beam = Beam::new(model, 1.0, false).unwrap();
        // Full accuracy up to |phi| = 1.56 (0.6 degrees from vertical); closer, the finest
        // quadrature rule no longer resolves the kink and accuracy degrades gracefully.
        for (phi, tol) in [
            (1.55, 1e-10),
            (-1.56, 1e-10),
            (1.565, 1e-8),
            (-1.5699, 1e-7),
        ] {
            for delta in [-0.9, 0.0, 0.5, 0.95] {
                let shape = beam.shape(delta, phi).unwrap();
                let arc = common::reference_arc_length(&shape);
                assert!(shape.span().is_finite() && shape.span() > 0.0);
                assert_close(arc, 1.0, tol, "arc length near vertical");
            }
        }
    }
}
