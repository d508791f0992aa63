//! Output files are staged, then committed together: each is written to a temporary
//! file beside its target and renamed into place only when the whole run has produced
//! every output, so a failed, refused or interrupted run never replaces an earlier good
//! file, and never leaves a new file beside a stale one. Temporary files are removed on
//! every error, and on SIGINT, SIGTERM and SIGHUP.

use std::io::Write;
use std::path::{Path, PathBuf};

/// `dir/.name.tmp-PID`: same directory (so the rename is atomic), hidden, per process.
pub fn temporary_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy());
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

/// Whether `path` can be written: its directory exists. Checked before a run starts, so
/// that a long run does not end in an unwritable output.
///
/// # Errors
/// When the directory is missing or `path` names a directory.
pub fn check_writable(path: &Path) -> std::io::Result<()> {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
    if dir.is_some_and(|d| !d.is_dir()) {
        return Err(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            "its directory does not exist",
        ));
    }
    if path.is_dir() {
        return Err(std::io::Error::new(
            std::io::ErrorKind::IsADirectory,
            "it is a directory",
        ));
    }
    Ok(())
}

/// Outputs of one run, staged in temporary files until [`Outputs::commit`]; dropping it
/// uncommitted removes them.
#[derive(Debug, Default)]
pub struct Outputs {
    /// `(temporary, target)`.
    staged: Vec<(PathBuf, PathBuf)>,
}

impl Outputs {
    /// Writes `bytes` to a temporary file for `target`.
    ///
    /// # Errors
    /// The I/O error (the temporary file is removed).
    pub fn stage(&mut self, target: &Path, bytes: &[u8]) -> std::io::Result<()> {
        let temporary = temporary_path(target);
        cleanup::register(&temporary);
        let written = std::fs::File::create(&temporary)
            .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()));
        self.staged.push((temporary, target.to_path_buf()));
        written
    }

    /// Adopts a temporary file written by someone else (a recording) for `target`.
    pub fn adopt(&mut self, temporary: PathBuf, target: &Path) {
        cleanup::register(&temporary);
        self.staged.push((temporary, target.to_path_buf()));
    }

    /// Moves every staged file into place.
    ///
    /// # Errors
    /// The first rename that fails, with its target (later files stay uncommitted and are
    /// removed).
    pub fn commit(mut self) -> Result<(), (PathBuf, std::io::Error)> {
        for (temporary, target) in std::mem::take(&mut self.staged) {
            let renamed = std::fs::rename(&temporary, &target);
            cleanup::release(&temporary);
            if let Err(e) = renamed {
                let _ = std::fs::remove_file(&temporary);
                return Err((target, e));
            }
        }
        Ok(())
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        for (temporary, _) in &self.staged {
            let _ = std::fs::remove_file(temporary);
            cleanup::release(temporary);
        }
    }
}

/// Writes `bytes` to `path` atomically (a one-file [`Outputs`]).
///
/// # Errors
/// The I/O error; `path` is untouched.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut outputs = Outputs::default();
    outputs.stage(path, bytes)?;
    outputs.commit().map_err(|(_, e)| e)
}

pub use cleanup::{
    install_signal_cleanup, register as register_temporary, release as release_temporary,
};

/// Temporary files to remove when a signal ends the process: a fixed table of C strings
/// that the signal handler reads without locks or allocation.
mod cleanup {
    use std::path::Path;

    #[cfg(unix)]
    mod imp {
        use std::ffi::{CString, c_char, c_int};
        use std::os::unix::ffi::OsStrExt;
        use std::path::Path;
        use std::sync::atomic::{AtomicPtr, Ordering};

        const SLOTS: usize = 16;
        static TEMPORARIES: [AtomicPtr<c_char>; SLOTS] =
            [const { AtomicPtr::new(std::ptr::null_mut()) }; SLOTS];

        pub fn register(path: &Path) {
            let Ok(c) = CString::new(path.as_os_str().as_bytes()) else {
                return;
            };
            let raw = c.into_raw();
            for slot in &TEMPORARIES {
                if slot
                    .compare_exchange(
                        std::ptr::null_mut(),
                        raw,
                        Ordering::AcqRel,
                        Ordering::Acquire,
                    )
                    .is_ok()
                {
                    return;
                }
            }
            // The table is full (never with beamplan's few outputs): not cleaned on signals.
            drop(unsafe { CString::from_raw(raw) });
        }

        pub fn release(path: &Path) {
            for slot in &TEMPORARIES {
                let raw = slot.load(Ordering::Acquire);
                if raw.is_null() {
                    continue;
                }
                // SAFETY: non-null slots hold pointers from `CString::into_raw`.
                let same = unsafe { std::ffi::CStr::from_ptr(raw) }.to_bytes()
                    == path.as_os_str().as_bytes();
                if same
                    && slot
                        .compare_exchange(
                            raw,
                            std::ptr::null_mut(),
                            Ordering::AcqRel,
                            Ordering::Acquire,
                        )
                        .is_ok()
                {
                    // SAFETY: taken out of the table, so no one else frees it.
                    drop(unsafe { CString::from_raw(raw) });
                }
            }
        }

        extern "C" fn on_signal(signal: c_int) {
            for slot in &TEMPORARIES {
                let raw = slot.load(Ordering::Acquire);
                if !raw.is_null() {
                    // SAFETY: unlink is async-signal-safe; the pointer is a live C string.
                    unsafe { libc::unlink(raw) };
                }
            }
            // SAFETY: restore the default action and re-raise, so the exit status says
            // which signal ended the process.
            unsafe {
                libc::signal(signal, libc::SIG_DFL);
                libc::raise(signal);
            }
        }

        pub fn install() {
            for signal in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
                // SAFETY: the handler only reads the table and calls async-signal-safe
                // functions.
                unsafe {
                    libc::signal(signal, on_signal as *const () as libc::sighandler_t);
                }
            }
        }
    }

    #[cfg(not(unix))]
    mod imp {
        pub fn register(_: &std::path::Path) {}
        pub fn release(_: &std::path::Path) {}
        pub fn install() {}
    }

    /// Remembers a temporary file to remove if a signal ends the process.
    pub fn register(path: &Path) {
        imp::register(path);
    }

    /// Forgets it (it was renamed or removed).
    pub fn release(path: &Path) {
        imp::release(path);
    }

    /// Installs the handler for SIGINT, SIGTERM and SIGHUP.
    pub fn install_signal_cleanup() {
        imp::install();
    }
}
