//! The contract's path file (`plan --json`): written by `plan`, read by `render`. The
//! contract's fields come first; the rest are additions. A reader needs only `scene`,
//! `solved` and `waypoints`, so that path files of other tools can be read too.

use serde::{Deserialize, Serialize};

use crate::model::{ModelKind, ShapeModel};
use crate::num::Num;
use crate::planning::{Outcome, PlanRequest, Planned, Stop};
use crate::scene::Scene;
use crate::space::Config;

/// The object as the path file describes it.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ObjectReport {
    /// Arc length (or span when extensible).
    pub length: f64,
    /// Half-thickness.
    pub radius: f64,
    /// The curve model's name.
    #[serde(serialize_with = "model_name", deserialize_with = "model_from_name")]
    pub model: ModelKind,
    /// Whether `length` is the span.
    pub extensible: bool,
    /// `one` (the far end free) or `both` (two grippers: waypoints of six numbers).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub held: Option<String>,
    /// A `[robot]` scene's robot: `modules` and `joint_limit` (radians, or null).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot: Option<RobotReport>,
}

/// The robot of a `[robot]` scene, in the path file.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobotReport {
    /// How many modules.
    pub modules: usize,
    /// The joint limit in radians, if any.
    pub joint_limit: Option<f64>,
}

/// One path file.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PathFile {
    /// The scene's `name`.
    pub scene: String,
    /// The planner.
    #[serde(default)]
    pub algorithm: String,
    /// The random seed.
    #[serde(default)]
    pub seed: u64,
    /// Whether a path was found.
    pub solved: bool,
    /// Seconds of search (and of its certification in lazy mode).
    #[serde(default)]
    pub time_s: f64,
    /// The object planned.
    #[serde(default)]
    pub object: Option<ObjectReport>,
    /// Five numbers each, or six for an object held at both ends.
    pub waypoints: Vec<Vec<f64>>,
    /// Why the run did not solve, when it did not.
    #[serde(default)]
    pub reason: Option<String>,
    /// How motions were checked: `lazy`, `discrete` or `certified`.
    #[serde(default)]
    pub motion_check: Option<String>,
    /// The least clearance margin certified along the path (null in discrete mode).
    #[serde(default)]
    pub certified_margin: Option<f64>,
    /// Motions of the search's path that failed certification and were repaired.
    #[serde(default)]
    pub repaired: usize,
    /// The time limit cut work short: the path is valid but may differ from a run with
    /// more time.
    #[serde(default)]
    pub cut_short: bool,
    /// The run's time limit in seconds.
    #[serde(default)]
    pub time_limit_s: Option<f64>,
    /// Seconds of post-processing (shortcutting, the energy pass).
    #[serde(default)]
    pub post_s: f64,
    /// Search iterations.
    #[serde(default)]
    pub iterations: u64,
    /// Shapes checked (motion checks included) by the search and its certification.
    #[serde(default)]
    pub states_checked: u64,
    /// Motions checked by the search and its certification.
    #[serde(default)]
    pub motions_checked: u64,
    /// Nodes of the search's tree(s) or roadmap.
    #[serde(default)]
    pub graph_size: usize,
    /// Configuration distance along the path (solved runs).
    #[serde(default)]
    pub path_length: Option<f64>,
    /// The energy integrated along the path over configuration distance (solved runs).
    #[serde(default)]
    pub energy: Option<f64>,
    /// The search's path before post-processing.
    #[serde(default)]
    pub raw_waypoints: Vec<Vec<f64>>,
    /// Scenes with contact pegs: per waypoint, the peg it rests on, or null when free.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contacts: Option<Vec<Option<WaypointContact>>>,
}

/// The contact a waypoint rests on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WaypointContact {
    /// Index in the scene's `[[obstacles]]` list.
    pub obstacle: usize,
    /// The contact point on the object's centre line, world coordinates.
    pub point: [f64; 2],
    /// The force the peg exerts on the object per unit EI, along the object's local +y
    /// (its sign says which side the peg is on).
    pub reaction: f64,
}

/// Why a run did not solve, in words.
fn reason(outcome: &Outcome, time_limit: f64) -> Option<String> {
    match outcome {
        Outcome::Solved => None,
        Outcome::Unsolved(Stop::Deadline) => Some(format!(
            "no path within the time limit of {} s",
            Num(time_limit)
        )),
        Outcome::Unsolved(Stop::Budget) => Some("no path within the iteration budget".into()),
        Outcome::Uncertified(e) => Some(e.to_string()),
        Outcome::InvalidStart(why) => Some(format!("the start is invalid: {why}")),
        Outcome::InvalidGoal(why) => Some(format!("the goal is invalid: {why}")),
    }
}

/// Per waypoint, the contact peg it rests on (`None` for an object that rests on none).
fn waypoint_contacts(scene: &Scene, path: &[Config]) -> Option<Vec<Option<WaypointContact>>> {
    scene.model.contacts(&scene.start)?;
    let contact = |q: &Config| {
        let c = scene.model.contacts(q)?.into_iter().next()?;
        let p = crate::geometry::place(&c.point, q.x, q.y, q.theta.sin_cos());
        Some(WaypointContact {
            obstacle: c.obstacle,
            point: [p.x, p.y],
            reaction: c.reaction,
        })
    };
    Some(path.iter().map(contact).collect())
}

impl PathFile {
    /// The path file of `planned`, a run of `request` on `scene`.
    pub fn of(scene: &Scene, request: &PlanRequest, planned: &Planned) -> PathFile {
        let stats = planned.plan.stats;
        let solved = planned.solved();
        PathFile {
            scene: scene.name.clone(),
            algorithm: request.algorithm.name().into(),
            seed: request.seed,
            solved,
            time_s: stats.time_s,
            object: Some(ObjectReport {
                length: scene.object.length,
                radius: scene.object.radius,
                model: scene.object.model,
                extensible: scene.object.extensible,
                held: Some(scene.object.held.name().into()),
                robot: scene.object.robot.map(|r| RobotReport {
                    modules: r.modules,
                    joint_limit: r.joint_limit,
                }),
            }),
            waypoints: planned.path.iter().map(|q| scene.numbers(q)).collect(),
            reason: reason(&planned.plan.outcome, request.time_limit),
            motion_check: Some(planned.motion_check.name().into()),
            certified_margin: planned.certified_margin.filter(|m| m.is_finite()),
            repaired: planned.repaired,
            cut_short: planned.cut_short,
            time_limit_s: Some(request.time_limit),
            post_s: planned.post_s,
            iterations: stats.iterations,
            states_checked: stats.states_checked,
            motions_checked: stats.motions_checked,
            graph_size: stats.graph_size,
            path_length: solved.then_some(planned.length),
            energy: solved.then_some(planned.energy),
            raw_waypoints: planned.raw.iter().map(|q| scene.numbers(q)).collect(),
            contacts: waypoint_contacts(scene, &planned.path),
        }
    }
}

fn model_name<S: serde::Serializer>(model: &ModelKind, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(model.name())
}

fn model_from_name<'de, D: serde::Deserializer<'de>>(d: D) -> Result<ModelKind, D::Error> {
    let name = String::deserialize(d)?;
    name.parse().map_err(serde::de::Error::custom)
}
