//! Rerun recordings: where a run's log goes (an atomic `.rrd` file, a spawned viewer, a
//! running viewer, or several), and what beamplan logs ([`PlanLog`]).
//!
//! Everything is logged through one [`rerun::RecordingStream`]; a disabled stream
//! (`RecordingStream::disabled()`) makes every call a no-op, so tests and unrecorded runs
//! pay nothing.

mod log;

use std::path::{Path, PathBuf};

use rerun::external::re_uri::ProxyUri;
use rerun::sink::{FileSink, GrpcSink, LogSink};
use rerun::{RecordingStream, RecordingStreamBuilder};

pub use log::{PlanLog, SearchRecorder, entity};

use super::staging::{OutputFile, register_temporary, release_temporary};

/// Application id under which every beamplan recording is filed in the viewer.
pub const APPLICATION_ID: &str = "beamplan";

/// The address `rerun` listens on by default (what `--connect` uses without a URL).
pub const DEFAULT_VIEWER_URL: &str = "rerun+http://127.0.0.1:9876/proxy";

/// Why a recording could not be made or kept.
#[derive(Debug, thiserror::Error)]
pub enum RecordingError {
    #[error(
        "cannot create the recording {path}: {reason}; check that its directory exists and is writable"
    )]
    /// The recording's file cannot be created.
    Create {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    #[error(
        "cannot start the recording stream: {0}; this is a Rerun SDK failure, please report it"
    )]
    /// The Rerun SDK cannot start a stream.
    Stream(String),
    #[error(
        "cannot start the Rerun viewer: {0}; install it with `pip install rerun-sdk==0.36.3` so that `rerun` is on PATH, or use --rrd FILE"
    )]
    /// The viewer cannot be started.
    Spawn(String),
    #[error("'{url}' is not a viewer address: {reason}; use the form {DEFAULT_VIEWER_URL}")]
    /// A viewer address that cannot be used.
    Url {
        /// The address given.
        url: String,
        /// Why.
        reason: String,
    },
    /// The recording's file is refused (what stands at its path, or its directory).
    #[error(transparent)]
    Output(#[from] super::OutputError),
    #[error(
        "cannot finish the recording {path}: {reason}; the previous file, if any, is untouched"
    )]
    /// The recording cannot be flushed or moved into place.
    Finish {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
}

/// Where a recording goes: any of a file, a viewer spawned for it, a running viewer.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Destinations {
    /// A file to write the recording to (atomically, or in place into a device), as
    /// [`super::prepare`] decided it.
    pub file: Option<OutputFile>,
    /// Whether to start a viewer and stream to it.
    pub spawn: bool,
    /// A viewer's gRPC proxy address, e.g. [`DEFAULT_VIEWER_URL`].
    pub connect: Option<String>,
}

impl Destinations {
    /// Whether the recording goes nowhere.
    pub fn is_empty(&self) -> bool {
        self.file.is_none() && !self.spawn && self.connect.is_none()
    }
}

/// A recording in progress. A file is written to a temporary file (beside its path, or
/// for a device in the system's temporary directory) and moved or copied into place only
/// when committed ([`Recording::finish`], [`super::Outputs::adopt`]), so that an
/// interrupted or failed run never leaves a truncated `.rrd` where an earlier good one
/// was, and never renames a file over a device.
pub struct Recording {
    stream: RecordingStream,
    file: Option<(PathBuf, OutputFile)>,
}

impl Recording {
    /// A recording to a file only (as [`super::classify`] says what stands there).
    ///
    /// # Errors
    /// [`RecordingError::Output`] when the path is refused, [`RecordingError::Create`] when
    /// the file cannot be created.
    pub fn create(path: &Path) -> Result<Recording, RecordingError> {
        Recording::open(&Destinations {
            file: Some(super::classify("the recording", path)?),
            ..Destinations::default()
        })
    }

    /// Starts a recording to `to`; with no destination, a disabled one.
    ///
    /// # Errors
    /// When the file cannot be created, the viewer not spawned, or the URL not parsed.
    pub fn open(to: &Destinations) -> Result<Recording, RecordingError> {
        if to.is_empty() {
            return Ok(Recording {
                stream: RecordingStream::disabled(),
                file: None,
            });
        }
        let mut sinks: Vec<Box<dyn LogSink>> = Vec::new();
        // Addresses first: a bad one must not leave a temporary file behind.
        if let Some(url) = &to.connect {
            sinks.push(Box::new(GrpcSink::new(proxy_uri(url)?)));
        }
        if to.spawn {
            let info = rerun::spawn(&rerun::SpawnOptions::default())
                .map_err(|e| RecordingError::Spawn(e.to_string()))?;
            let url = format!("rerun+http://127.0.0.1:{}/proxy", info.port);
            sinks.push(Box::new(GrpcSink::new(proxy_uri(&url)?)));
        }
        let file = to
            .file
            .as_ref()
            .map(|output| (output.temporary(), output.clone()));
        if let Some((temporary, output)) = &file {
            register_temporary(temporary);
            let sink = FileSink::new(temporary).map_err(|e| {
                let _ = std::fs::remove_file(temporary);
                release_temporary(temporary);
                RecordingError::Create {
                    path: output.path().to_path_buf(),
                    reason: e.to_string(),
                }
            })?;
            sinks.push(Box::new(sink));
        }
        let stream = RecordingStreamBuilder::new(APPLICATION_ID)
            .set_sinks(sinks)
            .map_err(|e| RecordingError::Stream(e.to_string()))?;
        Ok(Recording { stream, file })
    }

    /// The stream to log into.
    pub fn stream(&self) -> &RecordingStream {
        &self.stream
    }

    /// Flushes everything; returns the file's temporary path and its output, if any, for
    /// the caller to commit with the run's other outputs ([`super::Outputs::adopt`]).
    ///
    /// # Errors
    /// [`RecordingError::Finish`] when flushing fails (the temporary file is removed).
    pub fn finish(mut self) -> Result<Option<(PathBuf, OutputFile)>, RecordingError> {
        let flushed = self.stream.flush_blocking().map_err(|e| e.to_string());
        // Dropping the stream closes the file (and writes its footer).
        drop(std::mem::replace(
            &mut self.stream,
            RecordingStream::disabled(),
        ));
        let Some((temporary, output)) = self.file.take() else {
            return Ok(None);
        };
        match flushed {
            Ok(()) => Ok(Some((temporary, output))),
            Err(reason) => {
                let _ = std::fs::remove_file(&temporary);
                release_temporary(&temporary);
                Err(RecordingError::Finish {
                    path: output.path().to_path_buf(),
                    reason,
                })
            }
        }
    }

    /// Flushes everything and moves the file, if any, into place (a recording that is
    /// the run's only output); returns its path.
    ///
    /// # Errors
    /// As [`Recording::finish`], or the rename.
    pub fn finish_alone(self) -> Result<Option<PathBuf>, RecordingError> {
        let Some((temporary, output)) = self.finish()? else {
            return Ok(None);
        };
        let mut outputs = super::Outputs::default();
        outputs.adopt(temporary, &output);
        outputs
            .commit()
            .map(|()| Some(output.path().to_path_buf()))
            .map_err(|e| RecordingError::Finish {
                path: output.path().to_path_buf(),
                reason: std::error::Error::source(&e)
                    .map_or_else(|| e.to_string(), ToString::to_string),
            })
    }
}

impl Drop for Recording {
    /// An unfinished recording (a failed or refused run) leaves no file behind.
    fn drop(&mut self) {
        if let Some((temporary, _)) = self.file.take() {
            drop(std::mem::replace(
                &mut self.stream,
                RecordingStream::disabled(),
            ));
            let _ = std::fs::remove_file(&temporary);
            release_temporary(&temporary);
        }
    }
}

/// The line that tells a user where a recording is and how to open it.
pub fn how_to_open(path: &Path) -> String {
    format!(
        "recording: {} (open it with `rerun {}`)",
        path.display(),
        path.display()
    )
}

/// Whether `path` starts like a Rerun recording (its magic bytes).
pub fn is_recording(path: &Path) -> bool {
    use std::io::Read;
    let mut magic = [0u8; 4];
    std::fs::File::open(path)
        .and_then(|mut f| f.read_exact(&mut magic))
        .is_ok_and(|()| &magic == b"RRF2")
}

fn proxy_uri(url: &str) -> Result<ProxyUri, RecordingError> {
    match url.parse() {
        Ok(rerun::external::re_uri::RedapUri::Proxy(uri)) => Ok(uri),
        Ok(_) => Err(RecordingError::Url {
            url: url.to_string(),
            reason: "it is not a proxy endpoint (it must end in /proxy)".into(),
        }),
        Err(e) => Err(RecordingError::Url {
            url: url.to_string(),
            reason: e.to_string(),
        }),
    }
}
