//! The scene file's TOML form (`docs/SCENES.md`) and its validation into a
//! [`Scene`](super::Scene). Values that are checked keep their spans, so that every
//! problem is reported with its line and column. Arrays have exactly their documented
//! length, angles are normalised, and every size and coordinate is bounded (see
//! [`limits`]) so that no derived quantity can overflow or lose the precision the
//! checks need.

use std::ops::Range;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::error::{Problem, SceneError};
use super::index::ObstacleIndex;
use super::obstacle::{Obstacle, ObstacleKind, check_simple_polygon};
use super::{Held, ObjectSpec, PlannerSettings, RobotSpec, Scene};
use crate::geometry::{Point, wrap_angle};
use crate::model::{ModelKind, ShapeModel};
use crate::settings::MotionCheck;
use crate::space::{Config, Interval, Workspace};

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
    fn error(&self, span: Range<usize>, key: impl Into<String>, problem: Problem) -> SceneError {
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
                return Err(self.error(span.clone(), key, Problem::NonFinite(v)));
            }
            if v.abs() > limits::COORDINATE {
                return Err(self.error(
                    span.clone(),
                    key,
                    Problem::OutOfScale {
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
                Problem::Length {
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
            Problem::positive(*value.get_ref()).map_err(|p| self.error(value.span(), key, p))?;
        self.bounded(&value.span(), key, &[v])?;
        Ok(v)
    }

    fn interval(&self, value: &Numbers, key: &str) -> Result<Interval, SceneError> {
        let [min, max] = self.numbers(value, key)?;
        if min > max {
            return Err(self.error(value.span(), key, Problem::InvertedRange(min, max)));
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
    let object = object(&src, &file.object, file.robot.as_ref(), &workspace)?;

    let obstacles = file
        .obstacles
        .iter()
        .enumerate()
        .map(|(i, o)| obstacle(&src, i, o, &object))
        .collect::<Result<Vec<_>, _>>()?;

    let start = config(&src, &file.query.start, "query.start", &object)?;
    let goal = config(&src, &file.query.goal, "query.goal", &object)?;

    let contacts = obstacles.iter().any(|o| o.contact);
    let planner = planner(&src, file.planner.as_ref(), &object, contacts)?;

    // Distances come from coordinates of at most this magnitude; a few dozen roundings
    // of it bound their error.
    let magnitude = obstacles
        .iter()
        .flat_map(|o| o.outline(4))
        .chain([workspace.min, workspace.max])
        .map(|p| p.coords.amax())
        .fold(object.length, f64::max);
    Ok(Scene {
        path: path.to_path_buf(),
        name: file.name,
        description: file.description,
        workspace,
        object,
        // The polyline's segments, and the clearance they need.
        index: ObstacleIndex::new(
            &obstacles,
            object.length / object.samples as f64 + 2.0 * object.radius,
        ),
        precision: 64.0 * f64::EPSILON * magnitude,
        obstacles,
        start,
        goal,
        planner,
    })
}

fn workspace(src: &Source, w: &WorkspaceFile) -> Result<Workspace, SceneError> {
    let key = "workspace.bounds";
    let corners = w.bounds.get_ref();
    if corners.len() != 2 {
        return Err(src.error(
            w.bounds.span(),
            key,
            Problem::Length {
                expected: 2,
                found: corners.len(),
            },
        ));
    }
    let [x0, y0] = src.numbers(&corners[0], key)?;
    let [x1, y1] = src.numbers(&corners[1], key)?;
    if x1 <= x0 || y1 <= y0 {
        return Err(src.error(w.bounds.span(), key, Problem::EmptyBounds(x0, y0, x1, y1)));
    }
    Ok(Workspace {
        min: Point::new(x0, y0),
        max: Point::new(x1, y1),
    })
}

fn object(
    src: &Source,
    o: &ObjectFile,
    robot_file: Option<&RobotFile>,
    workspace: &Workspace,
) -> Result<ObjectSpec, SceneError> {
    let length = src.positive(&o.length, "object.length")?;
    let shortest = limits::LENGTH_TO_EXTENT * workspace.extent();
    if length < shortest {
        return Err(src.error(
            o.length.span(),
            "object.length",
            Problem::TooSmall {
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
                return Err(src.error(r.span(), "object.radius", Problem::Negative(v)));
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
        None => ObjectSpec::DEFAULT_SAMPLES,
        Some(s) => {
            let v = *s.get_ref();
            if !(2..=limits::SAMPLES).contains(&v) {
                return Err(src.error(
                    s.span(),
                    "object.samples",
                    Problem::CountOutOfRange {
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
                let problem = Problem::OutsideRange {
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
            return Err(src.error(s.span(), "object.span", Problem::NeedsHeldBoth));
        }
        (None, Held::Both) => {
            let key = o.held.as_ref().map_or(0..0, |h| h.span());
            return Err(src.error(key, "object.span", Problem::SpanRequired));
        }
        (None, Held::One) => Interval { min: 0.0, max: 0.0 },
    };
    let forbid_self_contact = match &o.forbid_self_contact {
        Some(f) if *f.get_ref() && held != Held::Both => {
            return Err(src.error(
                f.span(),
                "object.forbid_self_contact",
                Problem::NeedsHeldBoth,
            ));
        }
        Some(f) => *f.get_ref(),
        None => false,
    };
    let spec = ObjectSpec {
        length,
        radius,
        model,
        extensible: o.extensible,
        samples,
        delta,
        phi,
        robot: robot_file.map(|r| robot(src, r)).transpose()?,
        require_stable: match &o.require_stable {
            Some(r) if *r.get_ref() && model != ModelKind::Elastica => {
                return Err(src.error(
                    r.span(),
                    "object.require_stable",
                    Problem::StabilityNeedsElastica,
                ));
            }
            Some(r) if !*r.get_ref() && held == Held::Both => {
                return Err(src.error(r.span(), "object.require_stable", Problem::HeldIsStable));
            }
            Some(r) => *r.get_ref(),
            None => false,
        },
        held,
        span,
        forbid_self_contact,
        branch: branch(src, o, held)?,
    };
    if spec.held == Held::Both && spec.branch != elastica::HeldBranch::LeastEnergy {
        // The chosen branch is seeded by the analytic held beam, a graph over the span.
        let half_turn = std::f64::consts::FRAC_PI_2;
        let span_key = o.span.as_ref().map_or(0..0, |s| s.span());
        let outside = if span.min <= 0.0 {
            let why = format!("span.min = {} is not above 0", span.min);
            Some(("object.span", span_key, why))
        } else {
            [phi.min, phi.max]
                .iter()
                .find(|v| v.abs() >= half_turn)
                .map(|end| {
                    let why = format!("|phi| = {} is not below pi/2", end.abs());
                    ("object.phi", o.phi.span(), why)
                })
        };
        if let Some((key, at, why)) = outside {
            return Err(src.error(at, key, Problem::BranchDomain(why)));
        }
    }
    let built = spec.model().map_err(|e| {
        let (key, span) = match (&e, &o.model) {
            (crate::model::ShapeError::ExtensibleElastica, Some(m)) => ("object.model", m.span()),
            _ => ("object.length", o.length.span()),
        };
        src.error(span, key, e.into())
    })?;
    built.check_ranges(delta, phi).map_err(|e| {
        let (key, span) = match e {
            crate::model::ShapeError::SlopeOutOfRange { .. } => ("object.phi", o.phi.span()),
            _ => ("object.delta", o.delta.span()),
        };
        src.error(span, key, e.into())
    })?;
    Ok(spec)
}

/// `object.branch` (held at both ends only): "upper" (default), "lower" or
/// "least-energy".
fn branch(src: &Source, o: &ObjectFile, held: Held) -> Result<elastica::HeldBranch, SceneError> {
    let Some(b) = &o.branch else {
        return Ok(elastica::HeldBranch::Upper);
    };
    if held != Held::Both {
        return Err(src.error(b.span(), "object.branch", Problem::NeedsHeldBoth));
    }
    super::branch_named(b.get_ref()).ok_or_else(|| {
        let problem = Problem::UnknownBranch(b.get_ref().clone());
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
            let problem = Problem::UnknownHeld(other.to_string());
            return Err(src.error(h.span(), "object.held", problem));
        }
    };
    if held == Held::Both {
        let problem = if model != ModelKind::Elastica || o.extensible {
            Some(Problem::HeldNeedsElastica)
        } else if robot {
            Some(Problem::HeldRobot)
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
            Problem::CountOutOfRange {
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
                    Problem::OutsideRange {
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
    object: &ObjectSpec,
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
            Problem::ShapeCount(count),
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
            return Err(src.error(r.half_extents.span(), he_key, Problem::NotPositive(bad)));
        }
        let angle = match &r.angle {
            None => 0.0,
            Some(a) => {
                let v = *a.get_ref();
                if !v.is_finite() {
                    return Err(src.error(a.span(), key("rectangle.angle"), Problem::NonFinite(v)));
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
            .map_err(|problem| src.error(p.span(), key("polygon"), problem))?;
        ObstacleKind::Polygon { vertices }
    };
    let contact = match &f.contact {
        Some(c) if *c.get_ref() => {
            let problem = if f.polygon.is_some() {
                Some(Problem::ContactNeedsCircle)
            } else if f.rectangle.is_some() && object.radius <= 0.0 {
                Some(Problem::ContactNeedsRadius)
            } else if object.model != ModelKind::Cubic {
                Some(Problem::ContactNeedsCubic(object.model.name()))
            } else if object.robot.is_some() {
                Some(Problem::ContactWith("a [robot] table"))
            } else if object.held == Held::Both {
                Some(Problem::ContactWith("held = \"both\""))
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
    object: &ObjectSpec,
) -> Result<Config, SceneError> {
    let v = value.get_ref();
    let expected = object.config_len();
    let Some(q) = Config::from_numbers(v).filter(|_| v.len() == expected) else {
        let found = v.len();
        return Err(src.error(value.span(), key, Problem::Length { expected, found }));
    };
    // theta0 is any finite angle; the rest are coordinates.
    let coordinates: Vec<f64> = [&v[..2], &v[3..]].concat();
    src.bounded(&value.span(), key, &coordinates)?;
    if !v[2].is_finite() {
        return Err(src.error(value.span(), key, Problem::NonFinite(v[2])));
    }
    let q = Config {
        theta: wrap_angle(q.theta),
        ..q
    };
    for (v, range, interval) in [
        (q.span, "object.span", object.span),
        (q.delta, "object.delta", object.delta),
        (q.phi, "object.phi", object.phi),
    ] {
        if !interval.contains(v) {
            return Err(src.error(
                value.span(),
                key,
                Problem::OutsideRange {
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
    object: &ObjectSpec,
    contacts: bool,
) -> Result<PlannerSettings, SceneError> {
    let mut settings = PlannerSettings::defaults_for(object);
    if contacts {
        settings.motion_check = MotionCheck::Discrete;
    }
    let Some(p) = p else { return Ok(settings) };
    if let Some(a) = &p.algorithm {
        settings.algorithm = a
            .get_ref()
            .parse()
            .map_err(|e: crate::settings::UnknownName| {
                src.error(a.span(), "planner.algorithm", e.into())
            })?;
    }
    if let Some(seed) = p.seed {
        settings.seed = seed;
    }
    if let Some(t) = &p.time_limit {
        settings.time_limit = Problem::positive(*t.get_ref())
            .map_err(|e| src.error(t.span(), "planner.time_limit", e))?;
    }
    if let Some(r) = &p.resolution {
        let resolution = src.positive(r, "planner.resolution")?;
        let (min, max) = (limits::RESOLUTION_TO_LENGTH * object.length, object.length);
        if !(min..=max).contains(&resolution) {
            return Err(src.error(
                r.span(),
                "planner.resolution",
                Problem::OutsideRange {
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
                .map_err(|e: crate::settings::UnknownName| {
                    src.error(m.span(), "planner.motion_check", e.into())
                })?;
        let uncertifiable = if object.robot.is_some() {
            Some("a robot")
        } else if contacts {
            Some(super::RESTING)
        } else {
            None
        };
        if let Some(model) =
            uncertifiable.filter(|_| settings.motion_check != MotionCheck::Discrete)
        {
            let problem = crate::model::ShapeError::Uncertifiable { model };
            return Err(src.error(m.span(), "planner.motion_check", problem.into()));
        }
    }
    Ok(settings)
}
