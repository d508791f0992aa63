//! The choices a scene's `[planner]` table or the command line makes besides the planner
//! ([`super::Algorithm`]): which motion check, which objective.

use std::fmt;
use std::str::FromStr;

use clap::builder::PossibleValue;

/// How motions between configurations are checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum MotionCheck {
    /// Search with discrete checks, then certify the final path (repairing any motion that
    /// fails): OMPL's speed with a certified answer.
    #[default]
    Lazy,
    /// States at most `resolution` apart in curve displacement, as OMPL's discrete
    /// validator: a feature thinner than the resolution can slip between checked shapes.
    Discrete,
    /// Conservative advancement throughout: the whole continuous motion of the whole
    /// continuous curve keeps its clearance.
    Certified,
}

impl MotionCheck {
    /// Every mode, in the order help and messages list them.
    pub const ALL: [MotionCheck; 3] = [
        MotionCheck::Lazy,
        MotionCheck::Discrete,
        MotionCheck::Certified,
    ];

    /// The name used in scene files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            MotionCheck::Lazy => "lazy",
            MotionCheck::Discrete => "discrete",
            MotionCheck::Certified => "certified",
        }
    }

    fn summary(self) -> &'static str {
        match self {
            MotionCheck::Lazy => "discrete search, then the final path certified (the default)",
            MotionCheck::Discrete => "states at most `resolution` apart, nothing certified",
            MotionCheck::Certified => "conservative advancement for every motion",
        }
    }

    /// Whether the answer's motions are certified (lazy certifies the final path).
    pub fn certifies(self) -> bool {
        self != MotionCheck::Discrete
    }
}

/// What an optimising planner (RRT*) minimises, and what the energy pass lowers.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum ObjectiveKind {
    /// The configuration distance travelled.
    #[default]
    PathLength,
    /// The curvature energy integrated over the configuration distance travelled.
    Deformation,
    /// `w * length + (1 - w) * deformation`, `w` in `[0, 1]`.
    Weighted(f64),
}

impl ObjectiveKind {
    /// The name used on the command line (`weighted:W` for a weighted sum).
    pub fn name(self) -> String {
        match self {
            ObjectiveKind::PathLength => "length".into(),
            ObjectiveKind::Deformation => "deformation".into(),
            ObjectiveKind::Weighted(w) => format!("weighted:{}", crate::num::Num(w)),
        }
    }
}

/// A name that is not one of a list's.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} \"{name}\": use one of {choices}")]
pub struct UnknownName {
    /// What kind of name (`planner`, `motion check`, `objective`).
    pub what: &'static str,
    /// The name given.
    pub name: String,
    /// The names accepted.
    pub choices: String,
}

impl FromStr for MotionCheck {
    type Err = UnknownName;
    fn from_str(s: &str) -> Result<MotionCheck, UnknownName> {
        MotionCheck::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownName {
                what: "motion check",
                name: s.into(),
                choices: MotionCheck::ALL.map(MotionCheck::name).join(", "),
            })
    }
}

impl FromStr for ObjectiveKind {
    type Err = UnknownName;
    fn from_str(s: &str) -> Result<ObjectiveKind, UnknownName> {
        match s {
            "length" => Ok(ObjectiveKind::PathLength),
            "deformation" => Ok(ObjectiveKind::Deformation),
            _ => s
                .strip_prefix("weighted:")
                .and_then(|w| w.parse::<f64>().ok())
                .filter(|w| (0.0..=1.0).contains(w))
                .map(ObjectiveKind::Weighted)
                .ok_or_else(|| UnknownName {
                    what: "objective",
                    name: s.into(),
                    choices: "length, deformation, weighted:W (W in [0, 1], the weight of length)"
                        .into(),
                }),
        }
    }
}

impl fmt::Display for MotionCheck {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

// The command line lists the choices, with their summaries, from the same lists.
impl clap::ValueEnum for MotionCheck {
    fn value_variants<'a>() -> &'a [Self] {
        &MotionCheck::ALL
    }
    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.name()).help(self.summary()))
    }
}
