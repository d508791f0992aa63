//! A planar hyper-redundant robot as a shape model: `modules` equal rigid modules fitted
//! onto another model's curve (Andersson's fitting, the paper's Fig. 10). Its "curve" is
//! the chain of joints, so every check sees the robot itself: a state is valid when the
//! chain fits, every joint is within its limit, and the modules (the chain's segments
//! with the object's radius: rectangles of width `2 radius` with round ends, the joints'
//! housings) are clear.

use chainfit::{JointLimit, fit_to_end};

use super::{Equilibrium, MotionBound, NoBound, ObjectModel, Sampled, ShapeError, ShapeModel};
use crate::geometry::Point;
use crate::space::{Config, Interval};

/// A robot of equal modules fitted onto the curve of `curve`'s model.
#[derive(Debug, Clone)]
pub struct ChainModel {
    curve: ObjectModel,
    modules: usize,
    joint_limit: Option<JointLimit>,
}

impl ChainModel {
    /// # Errors
    /// No modules, or a joint limit that is not a positive finite angle.
    pub fn new(
        curve: ObjectModel,
        modules: usize,
        joint_limit: Option<f64>,
    ) -> Result<ChainModel, ShapeError> {
        if modules == 0 {
            return Err(ShapeError::Chain("a robot needs at least 1 module".into()));
        }
        let joint_limit = joint_limit
            .map(|b| JointLimit::symmetric(b).map_err(|e| ShapeError::Chain(e.to_string())))
            .transpose()?;
        Ok(ChainModel {
            curve,
            modules,
            joint_limit,
        })
    }

    /// The model whose curves the chain is fitted onto.
    pub fn curve_model(&self) -> &ObjectModel {
        &self.curve
    }

    /// How many modules the robot has.
    pub fn modules(&self) -> usize {
        self.modules
    }

    /// The chain's joints (N + 1, from the base) in the local frame.
    ///
    /// # Errors
    /// No curve, no exact fit, or a joint beyond its limit.
    fn joints(&self, q: &Config, out: &mut Vec<Point>) -> Result<(), ShapeError> {
        let curve = self.curve.fitting_curve(q)?;
        let fit = fit_to_end(&curve, self.modules).map_err(|e| ShapeError::Chain(e.to_string()))?;
        if let Some(limit) = self.joint_limit
            && let Some(v) = fit.chain.uniform_limit_violations(limit).first()
        {
            return Err(ShapeError::JointLimit {
                joint: v.joint,
                angle: v.angle,
                limit: limit.max(),
            });
        }
        out.clear();
        out.extend_from_slice(fit.chain.joints());
        Ok(())
    }
}

impl ShapeModel for ChainModel {
    fn samples(&self) -> usize {
        self.modules + 1
    }

    /// The joints: the chain's segments are the robot's spine exactly (no chord gap).
    fn sample_into(&self, q: &Config, out: &mut Vec<Point>) -> Result<Sampled, ShapeError> {
        self.joints(q, out)?;
        Ok(Sampled { chord_gap: 0.0 })
    }

    /// The joints, whatever `points` asks (the chain is its own drawing).
    fn curve(&self, q: &Config, points: usize) -> Result<Vec<Point>, ShapeError> {
        if points < 2 {
            return Err(ShapeError::Beam(beam::BeamError::TooFewSamples(points)));
        }
        let mut out = Vec::with_capacity(self.modules + 1);
        self.joints(q, &mut out)?;
        Ok(out)
    }

    /// The energy of the curve the robot is posed on.
    fn energy(&self, q: &Config) -> Result<f64, ShapeError> {
        self.curve.energy(q)
    }

    /// None is derived: the joints slide along the curve as it deforms, so the curve's
    /// material-point bound does not cover them. The robot's motions are checked at the
    /// resolution.
    fn motion_bound(&self, _: &Config, _: &Config) -> Result<MotionBound, NoBound> {
        Err(NoBound::Model(
            "a robot's motions are checked discretely only (its joints slide along the curve as it deforms, and no displacement bound is derived for them)",
        ))
    }

    /// The equilibrium of the curve the robot is posed on.
    fn equilibrium(&self, q: &Config) -> Result<Equilibrium, ShapeError> {
        self.curve.equilibrium(q)
    }

    fn check_ranges(&self, delta: Interval, phi: Interval) -> Result<(), ShapeError> {
        self.curve.check_ranges(delta, phi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ModelKind, ObjectDescription};

    fn robot(limit: Option<f64>) -> ChainModel {
        let curve = ObjectModel::new(&ObjectDescription::new(ModelKind::KohLiu, 1.0)).unwrap();
        ChainModel::new(curve, 11, limit).unwrap()
    }

    fn q(delta: f64, phi: f64) -> Config {
        Config::from_array([0.0, 0.0, 0.0, delta, phi])
    }

    #[test]
    fn joints_are_a_module_apart_and_end_on_the_free_end() {
        let mut out = Vec::new();
        robot(None).sample_into(&q(0.3, 0.5), &mut out).unwrap();
        assert_eq!(out.len(), 12);
        let l = (out[1] - out[0]).norm();
        assert!(
            out.windows(2)
                .all(|w| ((w[1] - w[0]).norm() - l).abs() < 1e-12)
        );
        assert!((out[11].y - 0.3).abs() < 1e-9);
    }

    #[test]
    fn a_joint_beyond_its_limit_has_no_shape() {
        let bent = q(0.3, 1.2);
        let mut out = Vec::new();
        assert!(robot(Some(1.0)).sample_into(&bent, &mut out).is_ok());
        let err = robot(Some(0.05)).sample_into(&bent, &mut out).unwrap_err();
        assert!(
            matches!(err, ShapeError::JointLimit { limit, .. } if limit == 0.05),
            "{err}"
        );
        assert!(matches!(
            robot(None).motion_bound(&bent, &bent),
            Err(NoBound::Model(_))
        ));
        assert!(ChainModel::new(robot(None).curve, 0, None).is_err());
        assert!(ChainModel::new(robot(None).curve, 3, Some(-1.0)).is_err());
    }
}
