pub mod beam;
pub mod cli;
pub mod output;
pub mod planning;
pub mod recording;
pub mod scene;
pub mod space;
pub mod validity;
