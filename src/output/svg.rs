//! Pictures without the viewer: a scene, its start and goal curves, and optionally a path
//! (a few ghosted curves along it and the traces of both ends), as a standalone SVG. An
//! object held at both ends is drawn with both grippers.

use std::fmt::Write;
use std::time::Instant;

use crate::geometry::Point;
use crate::model::{ShapeError, ShapeModel, world_curve};
use crate::num::Nums;
use crate::scene::Scene;
use crate::space::{Config, StateSpace};
use crate::validity::ObstacleKind;

/// Why a picture could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// The scene's start or goal has no shape for its object.
    #[error("the {end} {} has no shape for this object: {error}", Nums(.q))]
    End {
        /// `start` or `goal`.
        end: &'static str,
        /// Its numbers.
        q: Vec<f64>,
        /// Why.
        error: ShapeError,
    },
    /// A state along the path has no shape (a path planned on another scene or object,
    /// or a motion that crosses a state where the object cannot rest on a peg).
    #[error(
        "motion {motion} (waypoint {motion} to {}) at t = {t:.6}, {}, has no shape for this object: {error}",
        motion + 1,
        Nums(.q)
    )]
    Along {
        /// The motion's index along the path (from waypoint `motion` to `motion + 1`).
        motion: usize,
        /// Where along it, in `[0, 1]`.
        t: f64,
        /// The state's numbers.
        q: Vec<f64>,
        /// Why.
        error: ShapeError,
    },
    /// The deadline passed before the picture was drawn.
    #[error("the time limit passed after {drawn} of the path's {states} drawn states")]
    Deadline {
        /// States drawn.
        drawn: usize,
        /// States to draw.
        states: usize,
    },
}

/// The path's states drawn: every motion cut into steps of at most `spacing`, each state
/// with its motion's index and where along it (as [`crate::space::densify`] cuts them).
fn labelled_densify(
    space: &impl StateSpace,
    path: &[Config],
    spacing: f64,
) -> Vec<(Config, usize, f64)> {
    let mut dense: Vec<(Config, usize, f64)> =
        path.first().map(|&q| (q, 0, 0.0)).into_iter().collect();
    for (motion, w) in path.windows(2).enumerate() {
        let steps = (space.distance(&w[0], &w[1]) / spacing).ceil().max(1.0) as usize;
        dense.extend((1..=steps).map(|i| {
            let t = i as f64 / steps as f64;
            (space.interpolate(&w[0], &w[1], t), motion, t)
        }));
    }
    dense
}

/// Width of the picture in pixels; the height follows the workspace's aspect ratio.
const WIDTH_PX: f64 = 800.0;
/// Points per drawn curve.
const CURVE_POINTS: usize = 64;

/// How a picture is drawn.
#[derive(Debug, Clone, Copy)]
pub struct Style {
    /// Ghosted curves drawn along a path (at equal configuration distances), ends excluded.
    pub ghosts: usize,
}

impl Default for Style {
    fn default() -> Self {
        Style { ghosts: 8 }
    }
}

/// `&`, `<`, `>` and `"` escaped, for text and attribute values.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn points(curve: &[Point]) -> String {
    let mut out = String::new();
    for p in curve {
        let _ = write!(out, "{:.5},{:.5} ", p.x, p.y);
    }
    out.trim_end().to_string()
}

/// The picture of `scene`, with `path` (start to goal) when given.
///
/// # Errors
/// When a state of the path, or the start or goal, has no shape for the scene's object (a
/// path planned on this scene always has): [`RenderError::Along`] names the motion and
/// where along it.
pub fn render(scene: &Scene, path: Option<&[Config]>, style: Style) -> Result<String, RenderError> {
    render_within(scene, path, style, None)
}

/// As [`render`], giving up once `deadline` (if any) passes.
///
/// # Errors
/// As [`render`], and [`RenderError::Deadline`].
pub fn render_within(
    scene: &Scene,
    path: Option<&[Config]>,
    style: Style,
    deadline: Option<Instant>,
) -> Result<String, RenderError> {
    let model = &scene.model;
    let (min, max) = (scene.problem.workspace.min, scene.problem.workspace.max);
    let (w, h) = (max.x - min.x, max.y - min.y);
    let pad = 0.03 * w.max(h);
    let scale = WIDTH_PX / (w + 2.0 * pad);
    // One pixel in scene units, for strokes that do not depend on the scene's size.
    let px = 1.0 / scale;
    let object_width = if scene.object.radius > 0.0 {
        (2.0 * scene.object.radius).max(1.5 * px)
    } else {
        1.5 * px
    };
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.0}" height="{:.0}" viewBox="{} {} {} {}">"#,
        WIDTH_PX,
        (h + 2.0 * pad) * scale,
        min.x - pad,
        -(max.y + pad),
        w + 2.0 * pad,
        h + 2.0 * pad
    );
    let _ = writeln!(svg, "<title>{}</title>", escape(&scene.name));
    if let Some(d) = &scene.description {
        let _ = writeln!(svg, "<desc>{}</desc>", escape(d));
    }
    // The scene's y points up; SVG's points down.
    let _ = writeln!(
        svg,
        r#"<g transform="scale(1,-1)" fill="none" stroke-linecap="round" stroke-linejoin="round">"#
    );
    let _ = writeln!(
        svg,
        r##"<rect x="{}" y="{}" width="{w}" height="{h}" fill="#ffffff" stroke="#202020" stroke-width="{}"/>"##,
        min.x,
        min.y,
        1.5 * px
    );
    let _ = writeln!(
        svg,
        r##"<g class="obstacles" fill="#9a9aa6" stroke="#5a5a66" stroke-width="{px}">"##
    );
    for obstacle in &scene.problem.obstacles {
        match &obstacle.kind {
            ObstacleKind::Circle { center, radius } => {
                let _ = writeln!(
                    svg,
                    r#"<circle cx="{}" cy="{}" r="{radius}"/>"#,
                    center.x, center.y
                );
            }
            _ => {
                let _ = writeln!(
                    svg,
                    r#"<polygon points="{}"/>"#,
                    // Polygons and rectangles: their own vertices (no circle to approximate).
                    points(&obstacle.outline(0))
                );
            }
        }
    }
    let _ = writeln!(svg, "</g>");
    if let Some(path) = path {
        let space = scene.space;
        let length: f64 = path.windows(2).map(|w| space.distance(&w[0], &w[1])).sum();
        let labelled = labelled_densify(&space, path, (length / 200.0).max(1e-9));
        let states = labelled.len();
        let passed = |drawn: usize| -> Result<(), RenderError> {
            match deadline {
                Some(d) if Instant::now() >= d => Err(RenderError::Deadline { drawn, states }),
                _ => Ok(()),
            }
        };
        let along = |&(q, motion, t): &(Config, usize, f64), points: usize| {
            world_curve(model, &q, points).map_err(|error| RenderError::Along {
                motion,
                t,
                q: scene.numbers(&q),
                error,
            })
        };
        let mut free = Vec::with_capacity(states);
        for (i, state) in labelled.iter().enumerate() {
            passed(i)?;
            let q = state.0;
            free.push(*along(state, 2)?.last().unwrap_or(&Point::new(q.x, q.y)));
        }
        let dense: Vec<Config> = labelled.iter().map(|s| s.0).collect();
        let clamped: Vec<Point> = dense.iter().map(|q| Point::new(q.x, q.y)).collect();
        let _ = writeln!(svg, r#"<g class="path">"#);
        let _ = writeln!(
            svg,
            r##"<polyline class="clamped-end" points="{}" stroke="#202020" stroke-width="{}"/>"##,
            points(&clamped),
            1.5 * px
        );
        let _ = writeln!(
            svg,
            r##"<polyline class="free-end" points="{}" stroke="#963caa" stroke-width="{}" stroke-dasharray="{} {}"/>"##,
            points(&free),
            1.5 * px,
            6.0 * px,
            4.0 * px
        );
        let ghosts = style.ghosts;
        for i in 1..=ghosts {
            let at = (i * (dense.len() - 1)) / (ghosts + 1);
            passed(states)?;
            let curve = along(&labelled[at], CURVE_POINTS)?;
            let _ = writeln!(
                svg,
                r##"<polyline class="ghost" points="{}" stroke="#3c64b4" stroke-opacity="0.35" stroke-width="{object_width}"/>"##,
                points(&curve)
            );
            for jaw in model.grippers(&dense[at]).into_iter().flatten() {
                let _ = writeln!(
                    svg,
                    r##"<polyline class="ghost-gripper" points="{}" stroke="#3c64b4" stroke-opacity="0.5" stroke-width="{px}"/>"##,
                    points(&jaw)
                );
            }
        }
        let _ = writeln!(svg, "</g>");
    }
    for (class, q, color) in [
        ("start", &scene.start, "#28a046"),
        ("goal", &scene.goal, "#c83c32"),
    ] {
        let curve = world_curve(model, q, CURVE_POINTS).map_err(|error| RenderError::End {
            end: class,
            q: scene.numbers(q),
            error,
        })?;
        let _ = writeln!(
            svg,
            r#"<polyline class="{class}" points="{}" stroke="{color}" stroke-width="{object_width}"/>"#,
            points(&curve)
        );
        let _ = writeln!(
            svg,
            r#"<circle class="{class}-clamp" cx="{}" cy="{}" r="{}" fill="{color}"/>"#,
            q.x,
            q.y,
            3.0 * px
        );
        for jaw in model.grippers(q).into_iter().flatten() {
            let _ = writeln!(
                svg,
                r#"<polyline class="{class}-gripper" points="{}" stroke="{color}" stroke-width="{}"/>"#,
                points(&jaw),
                2.0 * px
            );
        }
    }
    let _ = writeln!(svg, "</g>");
    let _ = writeln!(
        svg,
        r##"<text x="{}" y="{}" font-family="sans-serif" font-size="{}" fill="#202020">{}</text>"##,
        min.x,
        -(max.y + 0.25 * pad),
        11.0 * px,
        escape(&scene.name)
    );
    svg.push_str("</svg>\n");
    Ok(svg)
}
