//! Curves that implement [`crate::Curve`]: the analytic beams (graphs `y = v(x)` of the
//! `beam` crate's shapes), exact circular arcs (which can curl through any number of
//! turns), and polylines.

mod arc;
mod beam_curve;
mod polyline;

pub use arc::CircularArc;
pub use beam_curve::BeamCurve;
pub use polyline::Polyline;
