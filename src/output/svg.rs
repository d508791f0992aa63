//! Pictures without the viewer: a scene, its start and goal curves, and optionally a path
//! (a few ghosted curves along it and the traces of both ends), as a standalone SVG. An
//! object held at both ends is drawn with both grippers.

use std::fmt::Write;

use crate::geometry::Point;
use crate::model::{ShapeError, ShapeModel, world_curve};
use crate::scene::Scene;
use crate::space::{Config, StateSpace, densify};
use crate::validity::ObstacleKind;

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
/// When a configuration of the path has no shape for the scene's object (a path planned on
/// this scene always has).
pub fn render(scene: &Scene, path: Option<&[Config]>, style: Style) -> Result<String, ShapeError> {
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
        let dense = densify(&space, path, (length / 200.0).max(1e-9));
        let mut free = Vec::with_capacity(dense.len());
        for q in &dense {
            free.push(
                *world_curve(model, q, 2)?
                    .last()
                    .unwrap_or(&Point::new(q.x, q.y)),
            );
        }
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
            let curve = world_curve(model, &dense[at], CURVE_POINTS)?;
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
        let curve = world_curve(model, q, CURVE_POINTS)?;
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
