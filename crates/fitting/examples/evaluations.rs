//! How many curve evaluations a fit costs (the fit's work is almost all evaluations).
//!
//! Run: `cargo run --release --example evaluations`

use std::cell::Cell;

use beam::{Beam, BeamModel};
use chainfit::{BeamCurve, Curve, Polyline, fit_to_end, fit_with_module_length};
use nalgebra::{Point2, Vector2};

/// A curve that counts its point/derivative evaluations.
struct Counted<C> {
    curve: C,
    evaluations: Cell<usize>,
}

impl<C: Curve> Curve for Counted<C> {
    fn point(&self, u: f64) -> Point2<f64> {
        self.point_and_derivative(u).0
    }
    fn tangent_angle(&self, u: f64) -> f64 {
        self.curve.tangent_angle(u)
    }
    fn derivative(&self, u: f64) -> Vector2<f64> {
        self.point_and_derivative(u).1
    }
    fn point_and_derivative(&self, u: f64) -> (Point2<f64>, Vector2<f64>) {
        self.evaluations.set(self.evaluations.get() + 1);
        self.curve.point_and_derivative(u)
    }
    fn speed_bound(&self) -> f64 {
        self.curve.speed_bound()
    }
    fn arc_length(&self) -> f64 {
        self.curve.arc_length()
    }
    fn turn_limit(&self, u: f64, turn: f64) -> f64 {
        self.curve.turn_limit(u, turn)
    }
}

fn count<C: Curve>(name: &str, curve: C, modules: usize) {
    let c = Counted {
        curve,
        evaluations: Cell::new(0),
    };
    let fit = fit_to_end(&c, modules).unwrap();
    let default = c.evaluations.replace(0);
    fit_with_module_length(&c, modules, fit.chain.module_length()).unwrap();
    let fixed = c.evaluations.get();
    println!(
        "{name}: {modules} modules: default l_m {default} evaluations ({} chains laid), \
         given l_m {fixed}",
        fit.iterations
    );
}

fn main() {
    let shape = Beam::new(BeamModel::KohLiu, 1.0, true)
        .unwrap()
        .shape(-0.2, -(2.0_f64).atan())
        .unwrap();
    let beam = BeamCurve::new(shape);
    let points: Vec<Point2<f64>> = (0..64).map(|i| beam.point(i as f64 / 63.0)).collect();
    count("Koh-Liu Fig. 10(b) beam", beam, 11);
    count(
        "64-point polyline of it",
        Polyline::new(points).unwrap(),
        11,
    );
}
