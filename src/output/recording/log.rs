//! What beamplan logs, and where: the scene (static), the search (on the `iteration`
//! timeline), the solution (on the `step` timeline), and a blueprint that opens the viewer
//! on the 2D plan beside the energy plot.

use rerun::blueprint::{
    Blueprint, BlueprintActivation, Horizontal, Spatial2DView, TimePanel, TimeSeriesView,
};
use rerun::{LineStrips2D, Points2D, Radius, RecordingStream, Scalars, Transform3D};

use crate::geometry::{Point, place};
use crate::model::{ChainModel, ObjectModel, ShapeModel, world_curve};
use crate::planning::SearchObserver;
use crate::scene::Scene;
use crate::space::{Config, StateSpace, densify};

/// The entity paths of a plan's recording.
pub mod entity {
    /// Parent of everything drawn in the plane (it flips the viewer's y axis up).
    pub const WORLD: &str = "world";
    /// The workspace's outline.
    pub const WORKSPACE: &str = "world/scene/workspace";
    /// The obstacles' outlines.
    pub const OBSTACLES: &str = "world/scene/obstacles";
    /// The start's curve.
    pub const START: &str = "world/scene/start";
    /// The goal's curve.
    pub const GOAL: &str = "world/scene/goal";
    /// Batches `world/search/samples/NNNN`: clamped ends of sampled configurations.
    pub const SAMPLES: &str = "world/search/samples";
    /// Batches `world/search/edges/NNNN`: clamped-end traces of the graph's motions.
    pub const EDGES: &str = "world/search/edges";
    /// Now and then, the whole curve of the latest sample.
    pub const SAMPLE_SHAPE: &str = "world/search/sample_shape";
    /// The path as planned, before post-processing: end traces and waypoint curves.
    pub const RAW: &str = "world/raw";
    /// The final path: end traces (static) and, per step, the curve and its ends.
    pub const TRACES: &str = "world/solution/traces";
    /// The curve at each step.
    pub const CURVE: &str = "world/solution/curve";
    /// Its two ends at each step.
    pub const ENDS: &str = "world/solution/ends";
    /// A robot fitted onto the curve at each step (`plan --record-chain N`): modules and
    /// joints.
    pub const CHAIN: &str = "world/solution/chain";
    /// Both grippers of an object held at both ends, at each step (and in the scene's
    /// start and goal: `world/scene/{start,goal}/grippers`).
    pub const GRIPPERS: &str = "world/solution/grippers";
    /// Curvature energy of the curve at each step.
    pub const ENERGY: &str = "energy";
    /// An object held at both ends: its stability margin at each step (the Jacobi
    /// determinant at the far end, scaled by the straight rod's; positive: stable).
    pub const STABILITY: &str = "stability";
    /// An object that may rest on pegs: the contact point at each step (cleared while the
    /// object is free).
    pub const CONTACT: &str = "world/solution/contact";
    /// ... and the peg's reaction per unit EI (0 while free).
    pub const REACTION: &str = "reaction";
    /// The search's timeline.
    pub const ITERATION: &str = "iteration";
    /// The solution's timeline.
    pub const STEP: &str = "step";
}

// Colours, RGBA.
const OBSTACLE: [u8; 4] = [120, 120, 130, 255];
const START: [u8; 4] = [40, 160, 70, 255];
const GOAL: [u8; 4] = [200, 60, 50, 255];
const SEARCH: [u8; 4] = [90, 130, 200, 140];
const RAW: [u8; 4] = [230, 150, 40, 110];
const SOLUTION: [u8; 4] = [30, 30, 30, 255];
const FREE_END: [u8; 4] = [150, 60, 170, 255];
const CHAIN: [u8; 4] = [60, 140, 200, 200];

/// Draw order, back to front: what matters most is drawn last.
mod layer {
    pub const RAW: f32 = 20.0;
    pub const SCENE: f32 = 30.0;
    pub const TRACES: f32 = 40.0;
    pub const ENDS: f32 = 50.0;
    pub const CURVE: f32 = 60.0;
    pub const CHAIN: f32 = 70.0;
}

/// Steps the solution's animation has at most.
const MAX_STEPS: f64 = 400.0;

fn xy(p: &Point) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

/// Logs one plan: scene, search and solution, through a stream that may be disabled.
///
/// Logging never changes the plan: the search is observed, not steered. Rerun's `log`
/// only fails on malformed component data, which finite coordinates cannot be; I/O errors
/// surface when the recording is finished.
#[derive(Clone, Copy)]
pub struct PlanLog<'r> {
    stream: &'r RecordingStream,
    model: &'r ObjectModel,
    samples: usize,
    chain: Option<&'r ChainModel>,
}

/// Drawn width of curves: a fixed on-screen width, since the object's own radius is
/// usually below a pixel at the scene's scale.
fn curve_width() -> Radius {
    Radius::new_ui_points(2.0)
}

impl<'r> PlanLog<'r> {
    /// Logs into `stream`, drawing curves with `model`.
    pub fn new(stream: &'r RecordingStream, model: &'r ObjectModel) -> PlanLog<'r> {
        PlanLog {
            stream,
            model,
            samples: model.samples().max(32),
            chain: None,
        }
    }

    /// The same log, also drawing `chain` fitted onto the solution's curve at every step.
    pub fn with_chain(self, chain: Option<&'r ChainModel>) -> PlanLog<'r> {
        PlanLog { chain, ..self }
    }

    fn curve(&self, q: &Config) -> Vec<[f32; 2]> {
        world_curve(self.model, q, self.samples)
            .map(|c| c.iter().map(xy).collect())
            .unwrap_or_default()
    }

    /// The blueprint and the static scene: workspace, obstacles, start and goal curves.
    pub fn scene(&self, scene: &Scene) {
        let mut views = vec![
            Spatial2DView::new(format!("{} (plane)", scene.name))
                .with_origin("/")
                .with_contents(["/world/**"])
                .into(),
            TimeSeriesView::new("curvature energy")
                .with_origin("/")
                .with_contents([format!("/{}", entity::ENERGY)])
                .into(),
        ];
        if self.model.stability_margin(&scene.start).is_some() {
            views.push(
                TimeSeriesView::new("stability margin")
                    .with_origin("/")
                    .with_contents([format!("/{}", entity::STABILITY)])
                    .into(),
            );
        }
        if self.model.contacts(&scene.start).is_some() {
            views.push(
                TimeSeriesView::new("contact reaction")
                    .with_origin("/")
                    .with_contents([format!("/{}", entity::REACTION)])
                    .into(),
            );
        }
        // The plane three times as wide as each time series.
        let shares: Vec<f32> = (0..views.len())
            .map(|i| if i == 0 { 3.0 } else { 1.0 })
            .collect();
        let layout = Horizontal::new(views).with_column_shares(shares);
        let blueprint =
            Blueprint::new(layout).with_time_panel(TimePanel::new().with_timeline(entity::STEP));
        blueprint
            .send(self.stream, BlueprintActivation::default())
            .ok();
        let s = self.stream;
        // The viewer's 2D views point y down; the scene's y points up.
        s.log_static(entity::WORLD, &Transform3D::from_scale([1.0, -1.0, 1.0]))
            .ok();
        let (min, max) = (scene.problem.workspace.min, scene.problem.workspace.max);
        let corners = [
            (min.x, min.y),
            (max.x, min.y),
            (max.x, max.y),
            (min.x, max.y),
        ];
        let mut frame: Vec<[f32; 2]> = corners.iter().map(|&(x, y)| [x as f32, y as f32]).collect();
        frame.push(frame[0]);
        s.log_static(
            entity::WORKSPACE,
            &LineStrips2D::new([frame]).with_colors([SOLUTION]),
        )
        .ok();
        let obstacles = &scene.problem.obstacles;
        let outlines = obstacles.iter().map(|o| {
            let mut outline: Vec<[f32; 2]> = o.outline(64).iter().map(xy).collect();
            outline.push(outline[0]);
            outline
        });
        s.log_static(
            entity::OBSTACLES,
            &LineStrips2D::new(outlines)
                .with_colors([OBSTACLE])
                .with_draw_order(layer::SCENE)
                .with_show_labels(false)
                .with_radii([Radius::new_ui_points(2.0)])
                .with_labels(obstacles.iter().map(|o| format!("obstacle {}", o.index))),
        )
        .ok();
        for (path, q, color) in [
            (entity::START, &scene.start, START),
            (entity::GOAL, &scene.goal, GOAL),
        ] {
            s.log_static(
                path,
                &LineStrips2D::new([self.curve(q)])
                    .with_colors([color])
                    .with_radii([curve_width()])
                    .with_draw_order(layer::ENDS),
            )
            .ok();
            if let Some(jaws) = self.jaws(q) {
                s.log_static(
                    format!("{path}/grippers"),
                    &jaws.with_colors([color]).with_draw_order(layer::ENDS),
                )
                .ok();
            }
        }
    }

    /// The grippers' outlines at `q` (an object held at both ends only).
    fn jaws(&self, q: &Config) -> Option<LineStrips2D> {
        let [first, far] = self
            .model
            .grippers(q)?
            .map(|jaw| jaw.iter().map(xy).collect::<Vec<_>>());
        Some(LineStrips2D::new([first, far]).with_radii([Radius::new_ui_points(2.5)]))
    }

    /// For an object that may rest on pegs: `q`'s contact point (world) and reaction, or
    /// `Some(None)` while free; `None` for other objects.
    fn contact(&self, q: &Config) -> Option<Option<(Point, f64)>> {
        let contacts = self.model.contacts(q)?;
        Some(contacts.first().map(|c| {
            let point = place(&c.point, q.x, q.y, q.theta.sin_cos());
            (point, c.reaction)
        }))
    }

    /// An observer that logs the search on the `iteration` timeline.
    pub fn search(&self) -> SearchRecorder<'r> {
        SearchRecorder {
            log: *self,
            iteration: 0,
            samples: Vec::new(),
            edges: Vec::new(),
            batches: 0,
            logged: 0,
            latest: None,
        }
    }

    /// The path as planned (`raw`) and after post-processing (`path`), the latter
    /// animated on the `step` timeline, interpolated at most `spacing` apart (or in at
    /// most 400 steps).
    pub fn solution(&self, space: &impl StateSpace, raw: &[Config], path: &[Config], spacing: f64) {
        let s = self.stream;
        s.reset_time();
        let length: f64 = path.windows(2).map(|w| space.distance(&w[0], &w[1])).sum();
        let spacing = spacing.max(length / MAX_STEPS);
        let traces = |path: &[Config]| {
            let dense = densify(space, path, spacing);
            let curves: Vec<Vec<[f32; 2]>> = dense.iter().map(|q| self.curve(q)).collect();
            let clamped: Vec<[f32; 2]> = dense.iter().map(|q| [q.x as f32, q.y as f32]).collect();
            let free: Vec<[f32; 2]> = curves.iter().filter_map(|c| c.last().copied()).collect();
            (dense, curves, clamped, free)
        };
        let (_, _, raw_clamped, raw_free) = traces(raw);
        s.log_static(
            format!("{}/traces", entity::RAW),
            &LineStrips2D::new([raw_clamped, raw_free])
                .with_colors([RAW])
                .with_radii([Radius::new_ui_points(1.0)])
                .with_draw_order(layer::RAW)
                .with_labels(["raw clamped end", "raw free end"])
                .with_show_labels(false),
        )
        .ok();
        s.log_static(
            format!("{}/waypoints", entity::RAW),
            &LineStrips2D::new(raw.iter().map(|q| self.curve(q)))
                .with_colors([RAW])
                .with_radii([Radius::new_ui_points(0.5)])
                .with_draw_order(layer::RAW),
        )
        .ok();
        let (dense, curves, clamped, free) = traces(path);
        s.log_static(
            entity::TRACES,
            &LineStrips2D::new([clamped, free])
                .with_colors([SOLUTION, FREE_END])
                .with_draw_order(layer::TRACES)
                .with_labels(["clamped end", "free end"])
                .with_show_labels(false),
        )
        .ok();
        for (step, (q, curve)) in dense.iter().zip(curves).enumerate() {
            s.set_time_sequence(entity::STEP, step as i64);
            let energy = self.model.energy(q);
            if let (Some(&first), Some(&last)) = (curve.first(), curve.last()) {
                s.log(
                    entity::ENDS,
                    &Points2D::new([first, last])
                        .with_colors([SOLUTION, FREE_END])
                        .with_radii([Radius::new_ui_points(4.0)])
                        .with_draw_order(layer::CURVE),
                )
                .ok();
            }
            s.log(
                entity::CURVE,
                &LineStrips2D::new([curve])
                    .with_colors([SOLUTION])
                    .with_radii([curve_width()])
                    .with_draw_order(layer::CURVE),
            )
            .ok();
            if let Some(chain) = self.chain {
                self.log_chain(chain, q);
            }
            if let Some(jaws) = self.jaws(q) {
                s.log(
                    entity::GRIPPERS,
                    &jaws.with_colors([SOLUTION]).with_draw_order(layer::CURVE),
                )
                .ok();
            }
            if let Some(margin) = self.model.stability_margin(q) {
                s.log(entity::STABILITY, &Scalars::new([margin])).ok();
            }
            if let Some(contact) = self.contact(q) {
                match contact {
                    Some((point, reaction)) => {
                        s.log(
                            entity::CONTACT,
                            &Points2D::new([xy(&point)])
                                .with_colors([GOAL])
                                .with_radii([Radius::new_ui_points(5.0)])
                                .with_draw_order(layer::CHAIN),
                        )
                        .ok();
                        s.log(entity::REACTION, &Scalars::new([reaction])).ok();
                    }
                    None => {
                        s.log(entity::CONTACT, &rerun::Clear::flat()).ok();
                        s.log(entity::REACTION, &Scalars::new([0.0])).ok();
                    }
                }
            }
            // Every state of a valid path has a shape.
            if let Ok(energy) = energy {
                s.log(entity::ENERGY, &Scalars::new([energy])).ok();
            }
        }
        s.reset_time();
    }
}

impl PlanLog<'_> {
    /// `chain` fitted onto `q`'s curve, or nothing where it cannot be fitted (the
    /// fitting's own errors: no exact fit on a curve that curls back).
    fn log_chain(&self, chain: &ChainModel, q: &Config) {
        let Ok(joints) = world_curve(chain, q, 2) else {
            self.stream
                .log(entity::CHAIN, &rerun::Clear::recursive())
                .ok();
            return;
        };
        let joints: Vec<[f32; 2]> = joints.iter().map(xy).collect();
        self.stream
            .log(
                format!("{}/modules", entity::CHAIN),
                &LineStrips2D::new([joints.clone()])
                    .with_colors([CHAIN])
                    .with_radii([Radius::new_ui_points(3.0)])
                    .with_draw_order(layer::CHAIN),
            )
            .ok();
        self.stream
            .log(
                format!("{}/joints", entity::CHAIN),
                &Points2D::new(joints)
                    .with_colors([SOLUTION])
                    .with_radii([Radius::new_ui_points(3.0)])
                    .with_draw_order(layer::CHAIN + 1.0),
            )
            .ok();
    }
}

/// Logs a search as it happens, in batches (a new entity per batch, so that the viewer
/// shows everything up to the time cursor): samples, graph motions, and now and then a
/// sampled curve. Batches grow with what is logged (at least 32 events and an eighth of the
/// total), so a long search makes a few dozen of them, not one per iteration.
pub struct SearchRecorder<'r> {
    log: PlanLog<'r>,
    iteration: u64,
    samples: Vec<[f32; 2]>,
    edges: Vec<[[f32; 2]; 2]>,
    batches: usize,
    /// Samples and edges logged so far.
    logged: usize,
    latest: Option<Config>,
}

impl SearchRecorder<'_> {
    fn flush(&mut self) {
        if self.samples.is_empty() && self.edges.is_empty() {
            return;
        }
        let s = self.log.stream;
        s.set_time_sequence(entity::ITERATION, self.iteration as i64);
        let batch = self.batches;
        self.logged += self.samples.len() + self.edges.len();
        if !self.samples.is_empty() {
            s.log(
                format!("{}/{batch:04}", entity::SAMPLES),
                &Points2D::new(self.samples.drain(..))
                    .with_colors([SEARCH])
                    .with_radii([Radius::new_ui_points(1.5)]),
            )
            .ok();
        }
        if !self.edges.is_empty() {
            s.log(
                format!("{}/{batch:04}", entity::EDGES),
                &LineStrips2D::new(self.edges.drain(..))
                    .with_colors([SEARCH])
                    .with_radii([Radius::new_ui_points(0.75)]),
            )
            .ok();
        }
        if let Some(q) = self.latest.take() {
            s.log(
                entity::SAMPLE_SHAPE,
                &LineStrips2D::new([self.log.curve(&q)])
                    .with_colors([SEARCH])
                    .with_radii([curve_width()]),
            )
            .ok();
        }
        self.batches += 1;
    }

    /// Logs what is pending; call when the search has ended.
    pub fn finish(mut self) {
        self.flush();
        self.log.stream.reset_time();
    }
}

impl SearchObserver for SearchRecorder<'_> {
    fn iteration(&mut self, iteration: u64) {
        // Batches of at least 32 events and an eighth of what is logged.
        if self.samples.len() + self.edges.len() >= (self.logged / 8).max(32) {
            self.flush();
        }
        self.iteration = iteration;
    }

    fn sampled(&mut self, q: &Config) {
        self.samples.push([q.x as f32, q.y as f32]);
        self.latest = Some(*q);
    }

    fn connected(&mut self, from: &Config, to: &Config) {
        self.edges
            .push([[from.x as f32, from.y as f32], [to.x as f32, to.y as f32]]);
    }
}
