pub mod beam;
pub mod cli;
pub mod output;
pub mod recording;
pub mod scene;
pub mod planning;
pub mod space;
pub mod validity;
