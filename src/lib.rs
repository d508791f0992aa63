//! beamplan plans quasi-static motions of planar elastic linear objects (cables, rods,
//! sutures, planar hyper-redundant robots) among obstacles. A configuration is where the
//! clamped end is and how the free end is deflected; the shape in between is a shape
//! model's equilibrium (the analytic optimal beam of Koh and Liu, the cubic, the exact
//! elastica, an object held at both ends, a robot's chain, a cable resting on pegs).
//!
//! # The layers
//! Each module uses only the ones listed before it (and the workspace's crates):
//!
//! | module | what it holds |
//! |---|---|
//! | [`num`] | numbers in messages, in shortest round-trip form (a leaf: uses nothing) |
//! | [`beam`] | (the `crates/beam` crate) the analytic beams: models, span solve, quadrature, sampling |
//! | [`geometry`] | points, frames, angles, segment distances |
//! | [`space`] | configurations, their ranges, and the configuration space |
//! | [`model`] | every shape model behind [`model::ShapeModel`], and the one factory |
//! | [`validity`] | a [`validity::Problem`]'s state checks and motion validators |
//! | [`planning`] | the planners, their termination, and the [`planning::plan`] entry point |
//! | [`scene`] | the scene file format, parsed into the layers' inputs |
//! | [`output`] | recordings, pictures, path files, atomic writes |
//! | [`cli`] | the `beamplan` command line |
//!
//! Below them, `crates/elastica` (the exact rod), `crates/contacts` (supports, surfaces,
//! pegs) and `crates/fitting` (rigid-module chains) hold the models' math.
//! `docs/architecture.md` says where a new planner, model, obstacle shape or output goes.
//!
//! # Example
//! ```
//! use beamplan::scene::Scene;
//! let scene = Scene::load(std::path::Path::new("scenes/wall-gap.toml")).unwrap();
//! let planned = scene.plan(&scene.request(), None).unwrap();
//! assert!(planned.solved());
//! // Every motion of the path is certified: the whole curve keeps its clearance.
//! assert!(planned.certified_margin.unwrap() > 0.0);
//! ```
#![warn(missing_docs)]

pub use ::beam;
pub mod cli;
pub mod geometry;
pub mod model;
pub mod num;
pub mod output;
pub mod planning;
pub mod scene;
pub mod space;
pub mod validity;
