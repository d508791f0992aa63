//! Rerun recordings: where a run's log goes, and atomic `.rrd` files.
//!
//! The planners and examples log through a [`rerun::RecordingStream`]; a disabled stream
//! (`RecordingStream::disabled()`) makes every call a no-op, so tests pay nothing.

use std::path::{Path, PathBuf};

use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::output::temporary_path;

/// Application id under which every beamplan recording is filed in the viewer.
pub const APPLICATION_ID: &str = "beamplan";

/// Why a recording could not be made or kept.
#[derive(Debug, thiserror::Error)]
pub enum RecordingError {
    #[error("cannot start the recording {path}: {source}")]
    Start {
        path: PathBuf,
        #[source]
        source: rerun::RecordingStreamError,
    },
    #[error(
        "cannot finish the recording {path}: {reason}; the previous file, if any, is untouched"
    )]
    Finish { path: PathBuf, reason: String },
}

/// A recording being written to a temporary file beside `path`, moved into place only by
/// [`FileRecording::finish`], so that an interrupted or failed run never leaves a
/// truncated `.rrd` where an earlier good one was.
pub struct FileRecording {
    stream: RecordingStream,
    temporary: PathBuf,
    path: PathBuf,
}

impl FileRecording {
    /// # Errors
    /// [`RecordingError::Start`] when the file cannot be created.
    pub fn create(path: &Path) -> Result<FileRecording, RecordingError> {
        let temporary = temporary_path(path);
        let stream = RecordingStreamBuilder::new(APPLICATION_ID)
            .save(&temporary)
            .map_err(|source| RecordingError::Start {
                path: path.to_path_buf(),
                source,
            })?;
        Ok(FileRecording {
            stream,
            temporary,
            path: path.to_path_buf(),
        })
    }

    pub fn stream(&self) -> &RecordingStream {
        &self.stream
    }

    /// Flushes everything to disk and renames the file into place.
    ///
    /// # Errors
    /// [`RecordingError::Finish`] when flushing or renaming fails (the temporary file is
    /// removed).
    pub fn finish(self) -> Result<PathBuf, RecordingError> {
        let fail = |reason: String| RecordingError::Finish {
            path: self.path.clone(),
            reason,
        };
        let flushed = self
            .stream
            .flush_blocking()
            .map_err(|e| fail(e.to_string()));
        drop(self.stream);
        let result = flushed.and_then(|()| {
            std::fs::rename(&self.temporary, &self.path).map_err(|e| fail(e.to_string()))
        });
        if result.is_err() {
            let _ = std::fs::remove_file(&self.temporary);
        }
        result.map(|()| self.path)
    }
}
