//! The planners by name: one list ([`Algorithm::ALL`]) and one match. Adding a planner:
//! its file in this module, its `mod` line in `planning/mod.rs`, and its name and variant
//! here.

use std::fmt;
use std::str::FromStr;

use clap::builder::PossibleValue;

use super::{
    ObjectiveKind, Planner, Prm, Query, Rrt, RrtConnect, RrtStar, Search, Termination, TwoStage,
    UnknownName,
};
use crate::space::{Deformations, StateSpace};
use crate::validity::Validity;

/// The planners beamplan offers; [`Algorithm::ALL`] is the one list every registry,
/// message and help text is derived from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// The probabilistic roadmap.
    Prm,
    /// One tree with goal bias.
    Rrt,
    /// Two trees, greedy connection.
    RrtConnect,
    /// Asymptotically optimal RRT*.
    RrtStar,
    /// The paper's two-stage global planner.
    TwoStage,
}

impl Algorithm {
    /// Every planner, in the order help and messages list them.
    pub const ALL: [Algorithm; 5] = [
        Algorithm::Prm,
        Algorithm::Rrt,
        Algorithm::RrtConnect,
        Algorithm::RrtStar,
        Algorithm::TwoStage,
    ];

    /// The name used in scene files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Prm => "prm",
            Algorithm::Rrt => "rrt",
            Algorithm::RrtConnect => "rrt-connect",
            Algorithm::RrtStar => "rrt-star",
            Algorithm::TwoStage => "two-stage",
        }
    }

    /// One line on what the planner does (for `--help`).
    pub fn summary(self) -> &'static str {
        match self {
            Algorithm::Prm => "roadmap of valid samples linked to their nearest; shortest path",
            Algorithm::Rrt => "one tree grown toward samples, 5 % goal bias",
            Algorithm::RrtConnect => "two trees, greedy connection (the default)",
            Algorithm::RrtStar => "asymptotically optimal tree for --objective, anytime",
            Algorithm::TwoStage => {
                "the paper's Section 5.2: the clamped end's trajectory, then the deformations"
            }
        }
    }

    /// What the planner minimises unless told otherwise: the deformation for two-stage
    /// (its second stage's purpose), path length for the others.
    pub fn default_objective(self) -> ObjectiveKind {
        match self {
            Algorithm::TwoStage => ObjectiveKind::Deformation,
            _ => ObjectiveKind::PathLength,
        }
    }

    /// `"prm, rrt, ..."`: the names, for messages.
    pub fn names() -> String {
        Algorithm::ALL.map(Algorithm::name).join(", ")
    }
}

impl FromStr for Algorithm {
    type Err = UnknownName;
    fn from_str(s: &str) -> Result<Algorithm, UnknownName> {
        Algorithm::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| UnknownName {
                what: "planner",
                name: s.into(),
                choices: Algorithm::names(),
            })
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

// The command line lists the choices, with their summaries, from the same list.
impl clap::ValueEnum for Algorithm {
    fn value_variants<'a>() -> &'a [Self] {
        &Algorithm::ALL
    }
    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.name()).help(self.summary()))
    }
}

/// Any of beamplan's planners.
#[derive(Debug)]
pub enum AnyPlanner {
    /// The probabilistic roadmap.
    Prm(Prm),
    /// One tree with goal bias.
    Rrt(Rrt),
    /// Two trees, greedy connection.
    RrtConnect(RrtConnect),
    /// Asymptotically optimal RRT*.
    RrtStar(RrtStar),
    /// The paper's two-stage global planner.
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
