//! The scene file's TOML form (`docs/SCENES.md`) and its validation into a
//! [`Scene`]. Values that are checked keep their spans, so that every
//! problem is reported with its line and column. Arrays have exactly their documented
//! length, angles are normalised, and every size and coordinate is bounded (see
//! [`limits`]) so that no derived quantity can overflow or lose the precision the
//! checks need.

use std::ops::Range;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::error::{BadValue, SceneError};
use super::{PlannerSettings, Scene};
use crate::geometry::{Point, wrap_angle};
use crate::model::{
    ContactObstacle, ContactShape, Held, ModelKind, ObjectDescription, ObjectModel, RobotSpec,
    ShapeError, ShapeModel, motion_bounds,
};
use crate::num::Num;
use crate::planning::MotionCheck;
use crate::space::{Config, ConfigSpace, Deformations, Interval, Workspace};
use crate::validity::{Obstacle, ObstacleKind, Problem, check_simple_polygon};

/// The accepted ranges of a scene's numbers.
pub mod limits {
    /// Largest magnitude of any coordinate or size, in scene units.
    pub const COORDINATE: f64 = 1e9;
    /// The object's length is at least this share of the workspace's larger side (else
    /// positions lose the precision its shape needs).
    pub const LENGTH_TO_EXTENT: f64 = 1e-6;
    /// The resolution is at least this share of the object's length.
    pub const RESOLUTION_TO_LENGTH: f64 = 1e-6;
    /// Most sample points along the curve.
    pub const SAMPLES: i64 = 100_000;
    /// Most modules of a robot.
    pub const MODULES: i64 = 10_000;
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    name: String,
    description: Option<String>,
    workspace: WorkspaceFile,
    object: ObjectFile,
    #[serde(default)]
    obstacles: Vec<Spanned<ObstacleFile>>,
    query: QueryFile,
    planner: Option<PlannerFile>,
    robot: Option<RobotFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotFile {
    modules: Spanned<i64>,
    joint_limit: Option<Spanned<f64>>,
}

type Numbers = Spanned<Vec<f64>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WorkspaceFile {
    bounds: Spanned<Vec<Numbers>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ObjectFile {
    length: Spanned<f64>,
    radius: Option<Spanned<f64>>,
    model: Option<Spanned<String>>,
    #[serde(default)]
    extensible: bool,
    samples: Option<Spanned<i64>>,
    delta: Numbers,
    phi: Numbers,
    require_stable: Option<Spanned<bool>>,
    held: Option<Spanned<String>>,
    span: Option<Numbers>,
    forbid_self_contact: Option<Spanned<bool>>,
    branch: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ObstacleFile {
    circle: Option<CircleFile>,
    rectangle: Option<RectangleFile>,
    polygon: Option<Spanned<Vec<Numbers>>>,
    contact: Option<Spanned<bool>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CircleFile {
    center: Numbers,
    radius: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RectangleFile {
    center: Numbers,
    half_extents: Numbers,
    angle: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct QueryFile {
    start: Numbers,
    goal: Numbers,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PlannerFile {
    algorithm: Option<Spanned<String>>,
    seed: Option<u64>,
    time_limit: Option<Spanned<f64>>,
    resolution: Option<Spanned<f64>>,
    motion_check: Option<Spanned<String>>,
}

/// Builds errors that point into one file.
struct Source<'a> {
    path: &'a Path,
    text: &'a str,
}

impl Source<'_> {
    fn error(&self, span: Range<usize>, key: impl Into<String>, problem: BadValue) -> SceneError {
        let before = &self.text[..span.start.min(self.text.len())];
        let line = before.matches('\n').count() + 1;
        let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
        SceneError::Invalid {
            path: self.path.to_path_buf(),
            line,
            column,
            key: key.into(),
            problem: Box::new(problem),
        }
    }

    /// Every value finite and within [`limits::COORDINATE`].
    fn bounded(&self, span: &Range<usize>, key: &str, values: &[f64]) -> Result<(), SceneError> {
        for &v in values {
            if !v.is_finite() {
                return Err(self.error(span.clone(), key, BadValue::NonFinite(v)));
            }
            if v.abs() > limits::COORDINATE {
                return Err(self.error(
                    span.clone(),
                    key,
                    BadValue::OutOfScale {
                        value: v,
                        limit: limits::COORDINATE,
                    },
                ));
            }
        }
        Ok(())
    }

    /// Exactly `N` bounded numbers.
    fn numbers<const N: usize>(&self, value: &Numbers, key: &str) -> Result<[f64; N], SceneError> {
        let v = value.get_ref();
        let array: [f64; N] = v.as_slice().try_into().map_err(|_| {
            self.error(
                value.span(),
                key,
                BadValue::Length {
                    expected: N,
                    found: v.len(),
                },
            )
        })?;
        self.bounded(&value.span(), key, &array)?;
        Ok(array)
    }

    fn positive(&self, value: &Spanned<f64>, key: &str) -> Result<f64, SceneError> {
        let v =
            BadValue::positive(*value.get_ref()).map_err(|p| self.error(value.span(), key, p))?;
        self.bounded(&value.span(), key, &[v])?;
        Ok(v)
    }

    fn interval(&self, value: &Numbers, key: &str) -> Result<Interval, SceneError> {
        let [min, max] = self.numbers(value, key)?;
        if min > max {
            return Err(self.error(value.span(), key, BadValue::InvertedRange(min, max)));
        }
        Ok(Interval { min, max })
    }

    fn point(&self, value: &Numbers, key: &str) -> Result<Point, SceneError> {
        let [x, y] = self.numbers(value, key)?;
        Ok(Point::new(x, y))
    }
}

pub(super) fn parse(path: &Path, text: &str) -> Result<Scene, SceneError> {
    let file: SceneFile = toml::from_str(text).map_err(|e| SceneError::Syntax {
        path: path.to_path_buf(),
        message: e.to_string().trim_end().to_string(),
    })?;
    let src = Source { path, text };

    let workspace = workspace(&src, &file.workspace)?;
    let (mut object, deformations, model) =
        object(&src, &file.object, file.robot.as_ref(), &workspace)?;

    let obstacles = file
        .obstacles
        .iter()
        .enumerate()
        .map(|(i, o)| obstacle(&src, i, o, &object))
        .collect::<Result<Vec<_>, _>>()?;
    object.contacts = obstacles.iter().filter_map(contact_obstacle).collect();
    // An object that may rest on pegs has a model of its own.
    let model = match object.contacts.first() {
        None => model,
        Some(first) => {
            let at = file.obstacles[first.obstacle].span();
            ObjectModel::new(&object)
                .map_err(|e| src.error(at, format!("obstacles[{}]", first.obstacle), e.into()))?
        }
    };
    let space = ConfigSpace::with_deformations(workspace, deformations, object.length);
    let space = if object.held == Held::Both {
        space.held_at_both_ends()
    } else {
        space
    };

    let start = config(&src, &file.query.start, "query.start", &space)?;
    let goal = config(&src, &file.query.goal, "query.goal", &space)?;

    let planner = planner(&src, file.planner.as_ref(), &object, &model, &start)?;
    let problem = Problem::new(workspace, obstacles, &object, planner.resolution);
    Ok(Scene {
        path: path.to_path_buf(),
        name: file.name,
        description: file.description,
        object,
        model,
        space,
        problem,
        start,
        goal,
        planner,
    })
}

/// The contact description of an obstacle marked `contact = true` (loading allows only
/// circles and rectangles: four corners counter-clockwise).
fn contact_obstacle(o: &Obstacle) -> Option<ContactObstacle> {
    o.contact.then(|| ContactObstacle {
        obstacle: o.index,
        shape: match o.kind {
            ObstacleKind::Circle { center, radius } => ContactShape::Round { center, radius },
            _ => ContactShape::Block {
                corners: o.outline(0),
            },
        },
    })
}

fn workspace(src: &Source, w: &WorkspaceFile) -> Result<Workspace, SceneError> {
    let key = "workspace.bounds";
    let corners = w.bounds.get_ref();
    if corners.len() != 2 {
        return Err(src.error(
            w.bounds.span(),
            key,
            BadValue::Length {
                expected: 2,
                found: corners.len(),
            },
        ));
    }
    let [x0, y0] = src.numbers(&corners[0], key)?;
    let [x1, y1] = src.numbers(&corners[1], key)?;
    if x1 <= x0 || y1 <= y0 {
        return Err(src.error(w.bounds.span(), key, BadValue::EmptyBounds(x0, y0, x1, y1)));
    }
    Ok(Workspace {
        min: Point::new(x0, y0),
        max: Point::new(x1, y1),
    })
}

/// The object's description (without contact obstacles: those come with the obstacles),
/// its deformation ranges, and its model (checked against the ranges).
fn object(
    src: &Source,
    o: &ObjectFile,
    robot_file: Option<&RobotFile>,
    workspace: &Workspace,
) -> Result<(ObjectDescription, Deformations, ObjectModel), SceneError> {
    let length = src.positive(&o.length, "object.length")?;
    let shortest = limits::LENGTH_TO_EXTENT * workspace.extent();
    if length < shortest {
        return Err(src.error(
            o.length.span(),
            "object.length",
            BadValue::TooSmall {
                value: length,
                min: shortest,
            },
        ));
    }
    let radius = match &o.radius {
        None => 0.0,
        Some(r) => {
            let v = *r.get_ref();
            src.bounded(&r.span(), "object.radius", &[v])?;
            if v < 0.0 {
                return Err(src.error(r.span(), "object.radius", BadValue::Negative(v)));
            }
            v
        }
    };
    let model = match &o.model {
        None => ModelKind::default(),
        Some(m) => m
            .get_ref()
            .parse()
            .map_err(|e: crate::model::UnknownModel| {
                src.error(m.span(), "object.model", e.into())
            })?,
    };
    let samples = match &o.samples {
        None => ObjectDescription::DEFAULT_SAMPLES,
        Some(s) => {
            let v = *s.get_ref();
            if !(2..=limits::SAMPLES).contains(&v) {
                return Err(src.error(
                    s.span(),
                    "object.samples",
                    BadValue::CountOutOfRange {
                        value: v,
                        min: 2,
                        max: limits::SAMPLES,
                    },
                ));
            }
            v as usize
        }
    };
    let delta = src.interval(&o.delta, "object.delta")?;
    let phi = src.interval(&o.phi, "object.phi")?;
    let held = held(src, o, model, robot_file.is_some())?;
    let span = match (&o.span, held) {
        (Some(s), Held::Both) => {
            let span = src.interval(s, "object.span")?;
            if let Some(&end) = [span.min, span.max].iter().find(|v| v.abs() >= length) {
                let problem = BadValue::OutsideRange {
                    value: end,
                    range: "span (the far gripper within the object's length)",
                    min: -length,
                    max: length,
                };
                return Err(src.error(s.span(), "object.span", problem));
            }
            span
        }
        (Some(s), Held::One) => {
            return Err(src.error(s.span(), "object.span", BadValue::NeedsHeldBoth));
        }
        (None, Held::Both) => {
            let key = o.held.as_ref().map_or(0..0, |h| h.span());
            return Err(src.error(key, "object.span", BadValue::SpanRequired));
        }
        (None, Held::One) => Interval { min: 0.0, max: 0.0 },
    };
    let forbid_self_contact = match &o.forbid_self_contact {
        Some(f) if *f.get_ref() && held != Held::Both => {
            return Err(src.error(
                f.span(),
                "object.forbid_self_contact",
                BadValue::NeedsHeldBoth,
            ));
        }
        Some(f) => *f.get_ref(),
        None => false,
    };
    let require_stable = match &o.require_stable {
        Some(r) if *r.get_ref() && model != ModelKind::Elastica => {
            return Err(src.error(
                r.span(),
                "object.require_stable",
                BadValue::StabilityNeedsElastica,
            ));
        }
        Some(r) if !*r.get_ref() && held == Held::Both => {
            return Err(src.error(r.span(), "object.require_stable", BadValue::HeldIsStable));
        }
        Some(r) => *r.get_ref(),
        // An object held at both ends is always required to be stable.
        None => held == Held::Both,
    };
    let branch = branch(src, o, held)?;
    let description = ObjectDescription {
        length,
        radius,
        model,
        extensible: o.extensible,
        samples,
        held,
        require_stable,
        forbid_self_contact,
        branch,
        robot: robot_file.map(|r| robot(src, r)).transpose()?,
        contacts: Vec::new(),
    };
    if held == Held::Both && branch != crate::model::HeldBranch::LeastEnergy {
        // The chosen branch is seeded by the analytic held beam, a graph over the span.
        let half_turn = std::f64::consts::FRAC_PI_2;
        let span_key = o.span.as_ref().map_or(0..0, |s| s.span());
        let outside = if span.min <= 0.0 {
            let why = format!("span.min = {} is not above 0", Num(span.min));
            Some(("object.span", span_key, why))
        } else {
            [phi.min, phi.max]
                .iter()
                .find(|v| v.abs() >= half_turn)
                .map(|end| {
                    let why = format!("|phi| = {} is not below pi/2", Num(end.abs()));
                    ("object.phi", o.phi.span(), why)
                })
        };
        if let Some((key, at, why)) = outside {
            return Err(src.error(at, key, BadValue::BranchDomain(why)));
        }
    }
    let built = ObjectModel::new(&description).map_err(|e| {
        let (key, span) = match (&e, &o.model) {
            (ShapeError::ExtensibleElastica, Some(m)) => ("object.model", m.span()),
            _ => ("object.length", o.length.span()),
        };
        src.error(span, key, e.into())
    })?;
    built.check_ranges(delta, phi).map_err(|e| {
        let (key, span) = match e {
            ShapeError::Beam(beam::BeamError::SlopeOutOfRange { .. }) => {
                ("object.phi", o.phi.span())
            }
            _ => ("object.delta", o.delta.span()),
        };
        src.error(span, key, e.into())
    })?;
    Ok((description, Deformations { span, delta, phi }, built))
}

/// `object.branch` (held at both ends only): "upper" (default), "lower" or
/// "least-energy".
fn branch(
    src: &Source,
    o: &ObjectFile,
    held: Held,
) -> Result<crate::model::HeldBranch, SceneError> {
    let Some(b) = &o.branch else {
        return Ok(crate::model::HeldBranch::Upper);
    };
    if held != Held::Both {
        return Err(src.error(b.span(), "object.branch", BadValue::NeedsHeldBoth));
    }
    crate::model::branch_named(b.get_ref()).ok_or_else(|| {
        let problem = BadValue::UnknownBranch(b.get_ref().clone());
        src.error(b.span(), "object.branch", problem)
    })
}

/// `object.held`: "one" (default) or "both", which needs the elastica and no robot.
fn held(src: &Source, o: &ObjectFile, model: ModelKind, robot: bool) -> Result<Held, SceneError> {
    let Some(h) = &o.held else {
        return Ok(Held::One);
    };
    let held = match h.get_ref().as_str() {
        "one" => Held::One,
        "both" => Held::Both,
        other => {
            let problem = BadValue::UnknownHeld(other.to_string());
            return Err(src.error(h.span(), "object.held", problem));
        }
    };
    if held == Held::Both {
        let problem = if model != ModelKind::Elastica || o.extensible {
            Some(BadValue::HeldNeedsElastica)
        } else if robot {
            Some(BadValue::HeldRobot)
        } else {
            None
        };
        if let Some(problem) = problem {
            return Err(src.error(h.span(), "object.held", problem));
        }
    }
    Ok(held)
}

fn robot(src: &Source, r: &RobotFile) -> Result<RobotSpec, SceneError> {
    let modules = *r.modules.get_ref();
    if !(1..=limits::MODULES).contains(&modules) {
        return Err(src.error(
            r.modules.span(),
            "robot.modules",
            BadValue::CountOutOfRange {
                value: modules,
                min: 1,
                max: limits::MODULES,
            },
        ));
    }
    let joint_limit = match &r.joint_limit {
        None => None,
        Some(b) => {
            let v = src.positive(b, "robot.joint_limit")?;
            if v > std::f64::consts::PI {
                return Err(src.error(
                    b.span(),
                    "robot.joint_limit",
                    BadValue::OutsideRange {
                        value: v,
                        range: "joint angle (radians)",
                        min: 0.0,
                        max: std::f64::consts::PI,
                    },
                ));
            }
            Some(v)
        }
    };
    Ok(RobotSpec {
        modules: modules as usize,
        joint_limit,
    })
}

fn obstacle(
    src: &Source,
    index: usize,
    o: &Spanned<ObstacleFile>,
    object: &ObjectDescription,
) -> Result<Obstacle, SceneError> {
    let key = |k: &str| format!("obstacles[{index}].{k}");
    let f = o.get_ref();
    let count = [
        f.circle.is_some(),
        f.rectangle.is_some(),
        f.polygon.is_some(),
    ]
    .iter()
    .filter(|&&b| b)
    .count();
    if count != 1 {
        return Err(src.error(
            o.span(),
            format!("obstacles[{index}]"),
            BadValue::ShapeCount(count),
        ));
    }
    let kind = if let Some(c) = &f.circle {
        ObstacleKind::Circle {
            center: src.point(&c.center, &key("circle.center"))?,
            radius: src.positive(&c.radius, &key("circle.radius"))?,
        }
    } else if let Some(r) = &f.rectangle {
        let he_key = key("rectangle.half_extents");
        let [hx, hy] = src.numbers(&r.half_extents, &he_key)?;
        if let Some(&bad) = [hx, hy].iter().find(|&&h| h <= 0.0) {
            return Err(src.error(r.half_extents.span(), he_key, BadValue::NotPositive(bad)));
        }
        let angle = match &r.angle {
            None => 0.0,
            Some(a) => {
                let v = *a.get_ref();
                if !v.is_finite() {
                    return Err(src.error(
                        a.span(),
                        key("rectangle.angle"),
                        BadValue::NonFinite(v),
                    ));
                }
                wrap_angle(v)
            }
        };
        ObstacleKind::Rectangle {
            center: src.point(&r.center, &key("rectangle.center"))?,
            half_extents: [hx, hy],
            angle,
        }
    } else {
        let p = f.polygon.as_ref().expect("counted above");
        let vertices = p
            .get_ref()
            .iter()
            .map(|v| src.point(v, &key("polygon")))
            .collect::<Result<Vec<Point>, _>>()?;
        check_simple_polygon(&vertices)
            .map_err(|fault| src.error(p.span(), key("polygon"), fault.into()))?;
        ObstacleKind::Polygon { vertices }
    };
    let contact = match &f.contact {
        Some(c) if *c.get_ref() => {
            let problem = if f.polygon.is_some() {
                Some(BadValue::ContactNeedsCircle)
            } else if f.rectangle.is_some() && object.radius <= 0.0 {
                Some(BadValue::ContactNeedsRadius)
            } else if object.model != ModelKind::Cubic {
                Some(BadValue::ContactNeedsCubic(object.model.name()))
            } else if object.robot.is_some() {
                Some(BadValue::ContactWith("a [robot] table"))
            } else if object.held == Held::Both {
                Some(BadValue::ContactWith("held = \"both\""))
            } else {
                None
            };
            if let Some(problem) = problem {
                return Err(src.error(c.span(), key("contact"), problem));
            }
            true
        }
        _ => false,
    };
    Ok(Obstacle {
        index,
        kind,
        contact,
    })
}

/// A configuration in the deformation ranges, with theta0 normalised into `[-pi, pi)`.
fn config(
    src: &Source,
    value: &Numbers,
    key: &str,
    space: &ConfigSpace,
) -> Result<Config, SceneError> {
    let v = value.get_ref();
    let expected = space.config_len();
    let Some(q) = Config::from_numbers(v).filter(|_| v.len() == expected) else {
        let found = v.len();
        return Err(src.error(value.span(), key, BadValue::Length { expected, found }));
    };
    // theta0 is any finite angle; the rest are coordinates.
    let coordinates: Vec<f64> = [&v[..2], &v[3..]].concat();
    src.bounded(&value.span(), key, &coordinates)?;
    if !v[2].is_finite() {
        return Err(src.error(value.span(), key, BadValue::NonFinite(v[2])));
    }
    let q = Config {
        theta: wrap_angle(q.theta),
        ..q
    };
    let ranges = space.deformation_ranges();
    for (v, range, interval) in [
        (q.span, "object.span", ranges.span),
        (q.delta, "object.delta", ranges.delta),
        (q.phi, "object.phi", ranges.phi),
    ] {
        if !interval.contains(v) {
            return Err(src.error(
                value.span(),
                key,
                BadValue::OutsideRange {
                    value: v,
                    range,
                    min: interval.min,
                    max: interval.max,
                },
            ));
        }
    }
    Ok(q)
}

fn planner(
    src: &Source,
    p: Option<&PlannerFile>,
    object: &ObjectDescription,
    model: &ObjectModel,
    start: &Config,
) -> Result<PlannerSettings, SceneError> {
    // A model that bounds no motion has its motions checked at the resolution.
    let unbounded = motion_bounds(model, start).err();
    let mut settings = PlannerSettings {
        algorithm: PlannerSettings::DEFAULT_ALGORITHM,
        seed: 0,
        time_limit: PlannerSettings::DEFAULT_TIME_LIMIT,
        resolution: 0.01 * object.length,
        motion_check: if unbounded.is_some() {
            MotionCheck::Discrete
        } else {
            MotionCheck::default()
        },
    };
    let Some(p) = p else { return Ok(settings) };
    if let Some(a) = &p.algorithm {
        settings.algorithm = a
            .get_ref()
            .parse()
            .map_err(|e: crate::planning::UnknownName| {
                src.error(a.span(), "planner.algorithm", e.into())
            })?;
    }
    if let Some(seed) = p.seed {
        settings.seed = seed;
    }
    if let Some(t) = &p.time_limit {
        settings.time_limit = BadValue::positive(*t.get_ref())
            .map_err(|e| src.error(t.span(), "planner.time_limit", e))?;
    }
    if let Some(r) = &p.resolution {
        let resolution = src.positive(r, "planner.resolution")?;
        let (min, max) = (limits::RESOLUTION_TO_LENGTH * object.length, object.length);
        if !(min..=max).contains(&resolution) {
            return Err(src.error(
                r.span(),
                "planner.resolution",
                BadValue::OutsideRange {
                    value: resolution,
                    range: "resolution (1e-6 to 1 object length)",
                    min,
                    max,
                },
            ));
        }
        settings.resolution = resolution;
    }
    if let Some(m) = &p.motion_check {
        settings.motion_check =
            m.get_ref()
                .parse()
                .map_err(|e: crate::planning::UnknownName| {
                    src.error(m.span(), "planner.motion_check", e.into())
                })?;
        if let Some(why) = unbounded.filter(|_| settings.motion_check != MotionCheck::Discrete) {
            let mode = settings.motion_check.name();
            let problem = BadValue::Uncertifiable { mode, why };
            return Err(src.error(m.span(), "planner.motion_check", problem));
        }
    }
    Ok(settings)
}
