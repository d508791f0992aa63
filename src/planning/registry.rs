//! The planners by name: one list ([`Algorithm::ALL`]) and one match.

use super::{Planner, Prm, Query, Rrt, RrtConnect, RrtStar, Search, Termination, TwoStage};
use crate::settings::{Algorithm, ObjectiveKind};
use crate::space::{Deformations, StateSpace};
use crate::validity::Validity;

/// Any of beamplan's planners.
#[derive(Debug)]
pub enum AnyPlanner {
    Prm(Prm),
    Rrt(Rrt),
    RrtConnect(RrtConnect),
    RrtStar(RrtStar),
    TwoStage(TwoStage),
}

impl AnyPlanner {
    /// The planner `algorithm` with its default settings, for deformations in the ranges.
    pub fn new(algorithm: Algorithm, deformations: Deformations) -> AnyPlanner {
        match algorithm {
            Algorithm::Prm => AnyPlanner::Prm(Prm::new()),
            Algorithm::Rrt => AnyPlanner::Rrt(Rrt::default()),
            Algorithm::RrtConnect => AnyPlanner::RrtConnect(RrtConnect),
            Algorithm::RrtStar => AnyPlanner::RrtStar(RrtStar::default()),
            Algorithm::TwoStage => AnyPlanner::TwoStage(TwoStage::new(deformations)),
        }
    }

    /// What the planner minimises unless told otherwise: the deformation for two-stage
    /// (its second stage's purpose), path length for the others.
    pub fn default_objective(&self) -> ObjectiveKind {
        match self {
            AnyPlanner::TwoStage(_) => ObjectiveKind::Deformation,
            _ => ObjectiveKind::PathLength,
        }
    }
}

impl Planner for AnyPlanner {
    fn name(&self) -> &'static str {
        match self {
            AnyPlanner::Prm(p) => p.name(),
            AnyPlanner::Rrt(p) => p.name(),
            AnyPlanner::RrtConnect(p) => p.name(),
            AnyPlanner::RrtStar(p) => p.name(),
            AnyPlanner::TwoStage(p) => p.name(),
        }
    }

    fn search<S: StateSpace, V: Validity>(
        &mut self,
        query: &mut Query<S, V>,
        termination: &Termination,
    ) -> Search {
        match self {
            AnyPlanner::Prm(p) => p.search(query, termination),
            AnyPlanner::Rrt(p) => p.search(query, termination),
            AnyPlanner::RrtConnect(p) => p.search(query, termination),
            AnyPlanner::RrtStar(p) => p.search(query, termination),
            AnyPlanner::TwoStage(p) => p.search(query, termination),
        }
    }
}
