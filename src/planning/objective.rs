//! What optimising planners minimise, as OMPL's `OptimizationObjective`: a state's cost
//! rate and a motion's cost. The one definition of a configuration's energy and the one
//! discretisation of its integral along a motion, used by RRT*, the deformation pass, the
//! path statistics and the recordings.

use super::ObjectiveKind;
use crate::model::ShapeModel;
use crate::space::{Config, StateSpace};

/// A cost to minimise over paths.
pub trait OptimizationObjective {
    /// The state's cost rate per unit of configuration distance (its curvature energy for
    /// the deformation objective, 0 for path length).
    fn state_cost(&self, q: &Config) -> f64;
    /// The cost of the motion `a -> b`, given the ends' state costs `ca` and `cb`.
    fn motion_cost(&self, a: &Config, ca: f64, b: &Config, cb: f64) -> f64;

    /// The cost of a whole path.
    fn path_cost(&self, path: &[Config]) -> f64 {
        let costs: Vec<f64> = path.iter().map(|q| self.state_cost(q)).collect();
        path.windows(2)
            .zip(costs.windows(2))
            .map(|(q, c)| self.motion_cost(&q[0], c[0], &q[1], c[1]))
            .sum()
    }
}

/// Path length, deformation (the curvature energy integrated over the configuration
/// distance) or a weighted sum, on one space and shape model.
#[derive(Clone, Copy)]
pub struct Objective<'a> {
    kind: ObjectiveKind,
    space: &'a dyn StateSpace,
    model: &'a dyn ShapeModel,
    /// Largest configuration distance of one trapezoid of the energy integral.
    spacing: f64,
}

impl<'a> Objective<'a> {
    /// The objective `kind` on `space` and `model`, integrating energies in steps of at most `spacing` configuration distance.
    pub fn new(
        kind: ObjectiveKind,
        space: &'a dyn StateSpace,
        model: &'a dyn ShapeModel,
        spacing: f64,
    ) -> Objective<'a> {
        Objective {
            kind,
            space,
            model,
            spacing,
        }
    }

    /// Which cost it is.
    pub fn kind(&self) -> ObjectiveKind {
        self.kind
    }

    /// The same space, model and spacing with another kind of cost.
    pub fn with_kind(&self, kind: ObjectiveKind) -> Objective<'a> {
        Objective { kind, ..*self }
    }

    /// Largest configuration distance of one step of the energy integral.
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// The curvature energy of `q`; infinite for a configuration without a shape (never a
    /// valid one), so that no path through one is ever preferred.
    pub fn energy(&self, q: &Config) -> f64 {
        self.model.energy(q).unwrap_or(f64::INFINITY)
    }

    /// The curvature energy integrated over the configuration distance of `a -> b` (ends'
    /// energies given), by the trapezoid rule on steps at most `spacing` long.
    pub fn deformation(&self, a: &Config, ea: f64, b: &Config, eb: f64) -> f64 {
        let d = self.space.distance(a, b);
        if d == 0.0 {
            return 0.0;
        }
        let n = (d / self.spacing).ceil().max(1.0) as usize;
        let mut previous = ea;
        let mut total = 0.0;
        for i in 1..=n {
            let current = if i == n {
                eb
            } else {
                self.energy(&self.space.interpolate(a, b, i as f64 / n as f64))
            };
            total += 0.5 * (previous + current) * d / n as f64;
            previous = current;
        }
        total
    }
}

impl OptimizationObjective for Objective<'_> {
    fn state_cost(&self, q: &Config) -> f64 {
        match self.kind {
            ObjectiveKind::PathLength => 0.0,
            _ => self.energy(q),
        }
    }

    fn motion_cost(&self, a: &Config, ca: f64, b: &Config, cb: f64) -> f64 {
        match self.kind {
            ObjectiveKind::PathLength => self.space.distance(a, b),
            ObjectiveKind::Deformation => self.deformation(a, ca, b, cb),
            ObjectiveKind::Weighted(w) => {
                w * self.space.distance(a, b) + (1.0 - w) * self.deformation(a, ca, b, cb)
            }
        }
    }
}
