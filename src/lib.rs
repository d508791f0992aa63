pub mod beam;
pub mod cli;
pub mod recording;
