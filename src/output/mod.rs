//! Everything beamplan writes: Rerun recordings ([`recording`]), SVG pictures ([`svg`]),
//! path files ([`path_file`]), and the staging that writes them atomically
//! ([`staging`]).

pub mod path_file;
pub mod recording;
pub mod staging;
pub mod svg;

pub use staging::{
    CommitError, OutputError, OutputFile, Outputs, Placement, classify, prepare, write_output,
};
