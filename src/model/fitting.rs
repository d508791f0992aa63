//! The curves of this project's models as [`chainfit::Curve`]s, for fitting chains of
//! rigid modules onto them (planar hyper-redundant robots, the paper's Fig. 10).

use chainfit::{BeamCurve, Curve};
use nalgebra::Vector2;

use super::{ObjectModel, ShapeError};
use crate::geometry::Point;
use crate::space::Config;

/// A solved free-end elastica, parametrised by `u = s / length`, through its dense output.
pub struct ElasticaCurve {
    rod: elastica::Elastica,
    length: f64,
    turn_rate: f64,
}

impl ElasticaCurve {
    /// The fitting curve of a solved rod.
    pub fn new(rod: elastica::Elastica) -> ElasticaCurve {
        let length = rod.length();
        let turn_rate = length * rod.max_curvature();
        ElasticaCurve {
            rod,
            length,
            turn_rate,
        }
    }
}

impl Curve for ElasticaCurve {
    fn point(&self, u: f64) -> Point {
        if u >= 1.0 {
            return self.rod.tip();
        }
        self.rod.at(u * self.length).position
    }

    fn tangent_angle(&self, u: f64) -> f64 {
        self.rod.at(u.min(1.0) * self.length).angle
    }

    /// Unit speed in arc length: `dP/du = length (cos theta, sin theta)`.
    fn derivative(&self, u: f64) -> Vector2<f64> {
        let (sin, cos) = self.tangent_angle(u).sin_cos();
        Vector2::new(cos, sin) * self.length
    }

    fn speed_bound(&self) -> f64 {
        self.length
    }

    fn arc_length(&self) -> f64 {
        self.length
    }

    /// `|d theta / du| = length |kappa| <= length max|kappa|`.
    /// At least one ulp ahead (so the fitter always advances): beyond `turn` by at most
    /// the turning over one ulp of `u`.
    fn turn_limit(&self, u: f64, turn: f64) -> f64 {
        if self.turn_rate > 0.0 {
            (u + turn / self.turn_rate).max(u.next_up()).min(1.0)
        } else {
            1.0
        }
    }
}

/// The curve of any [`ObjectModel`], for the fitter (static dispatch per model).
pub enum ModelCurve {
    /// An analytic beam's.
    Beam(BeamCurve),
    /// An elastica's (free-end or held).
    Elastica(Box<ElasticaCurve>),
}

impl ObjectModel {
    /// The curve of `q`'s deformation, in the local frame, as a fitting curve (a robot's:
    /// the curve it is fitted onto).
    ///
    /// # Errors
    /// When the deformation has no shape in this model.
    pub fn fitting_curve(&self, q: &Config) -> Result<ModelCurve, ShapeError> {
        Ok(match self {
            ObjectModel::Graph(m) => {
                ModelCurve::Beam(BeamCurve::new(m.beam().shape(q.delta, q.phi)?))
            }
            ObjectModel::Elastica(m) => {
                ModelCurve::Elastica(Box::new(ElasticaCurve::new(m.solve(q)?)))
            }
            ObjectModel::Held(m) => ModelCurve::Elastica(Box::new(ElasticaCurve::new(m.solve(q)?))),
            ObjectModel::Chain(m) => m.curve_model().fitting_curve(q)?,
            ObjectModel::Contact(_) => {
                return Err(ShapeError::Chain(
                    "a robot is not fitted onto an object resting on pegs".into(),
                ));
            }
        })
    }
}

macro_rules! each {
    ($self:ident, $c:ident => $e:expr) => {
        match $self {
            ModelCurve::Beam($c) => $e,
            ModelCurve::Elastica($c) => $e,
        }
    };
}

impl Curve for ModelCurve {
    fn point(&self, u: f64) -> Point {
        each!(self, c => c.point(u))
    }
    fn tangent_angle(&self, u: f64) -> f64 {
        each!(self, c => c.tangent_angle(u))
    }
    fn derivative(&self, u: f64) -> Vector2<f64> {
        each!(self, c => c.derivative(u))
    }
    fn point_and_derivative(&self, u: f64) -> (Point, Vector2<f64>) {
        each!(self, c => c.point_and_derivative(u))
    }
    fn speed_bound(&self) -> f64 {
        each!(self, c => c.speed_bound())
    }
    fn arc_length(&self) -> f64 {
        each!(self, c => c.arc_length())
    }
    fn turn_limit(&self, u: f64, turn: f64) -> f64 {
        each!(self, c => c.turn_limit(u, turn))
    }
}
