//! Output files: one place decides how each is written, before a command does any
//! work ([`prepare`]), and outputs of one run are staged, then committed together.
//!
//! What stands at an output's path decides how it is written:
//!
//! - a regular file, or nothing: written to a temporary file beside it (`.NAME.tmp-PID`)
//!   and renamed into place only when the whole run has produced every output, so a
//!   failed, refused or interrupted run never replaces an earlier good file, and never
//!   leaves a new file beside a stale one. Temporary files are removed on every error,
//!   and on SIGINT, SIGTERM and SIGHUP; those a killed process (`kill -9`) left are
//!   removed by the next run that writes the same output, once no live process owns
//!   them ([`remove_stale_temporaries`]);
//! - a character device (`/dev/null`, a terminal, `/dev/full`): written in place, no
//!   temporary file beside it and no rename over it; a write error is reported;
//! - a symbolic link: followed, and these rules applied to what it points to (a regular
//!   file is replaced and the link kept); a dangling link is refused, so that it is never
//!   silently replaced by a regular file;
//! - anything else (a directory, a FIFO, a socket, a block device): refused.
//!
//! An output that names one of the command's inputs (by file identity: device and inode
//! when it exists, else its canonical directory and name), or the same file as another
//! output of the command, is refused too. Every refusal comes before any work, and
//! nothing is written.

use std::ffi::OsString;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::scene::FileKind;

/// How an output's bytes reach it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placement {
    /// A regular file, or none yet: a temporary file beside it, renamed over it.
    Replace,
    /// A character device: written in place.
    InPlace,
}

/// Which file a path names: the same identity is the same file, however it is spelt
/// (relative or absolute, through links, hard links).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FileIdentity {
    /// An existing file: its device and inode.
    Inode {
        /// The device it is on.
        dev: u64,
        /// Its inode.
        ino: u64,
    },
    /// A file not there yet: its directory, canonical, and its name.
    Name {
        /// The directory, symbolic links resolved.
        dir: PathBuf,
        /// The file's name in it.
        name: OsString,
    },
}

fn inode(metadata: &std::fs::Metadata) -> FileIdentity {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        FileIdentity::Inode {
            dev: metadata.dev(),
            ino: metadata.ino(),
        }
    }
    #[cfg(not(unix))]
    {
        let _ = metadata;
        FileIdentity::Inode { dev: 0, ino: 0 }
    }
}

/// The identity of an existing file (symbolic links followed); `None` when `path` names
/// nothing that can be inspected.
pub fn existing_identity(path: &Path) -> Option<FileIdentity> {
    std::fs::metadata(path).ok().map(|m| inode(&m))
}

/// One output of a command, as [`prepare`] decided it: where its bytes go and how.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutputFile {
    flag: &'static str,
    path: PathBuf,
    target: PathBuf,
    placement: Placement,
    identity: FileIdentity,
    exists: bool,
}

impl OutputFile {
    /// The flag (or what it is, for an output without one) that named it, for messages.
    pub fn flag(&self) -> &'static str {
        self.flag
    }

    /// The path as it was given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Where the bytes go: the path, or what its symbolic links point to.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// How they go there.
    pub fn placement(&self) -> Placement {
        self.placement
    }

    /// Which file it is.
    pub fn identity(&self) -> &FileIdentity {
        &self.identity
    }

    /// Whether a regular file stands at the target already (one that a run replaces).
    pub fn replaces_a_file(&self) -> bool {
        self.exists && self.placement == Placement::Replace
    }

    /// A temporary file for this process to write this output to, with the stale ones of
    /// dead processes removed first: beside the target (`.NAME.tmp-PID`, so that the
    /// rename is atomic), or for a device in the system's temporary directory
    /// (`.beamplan-NAME.tmp-PID`; the bytes are copied into the device at commit).
    pub fn temporary(&self) -> PathBuf {
        let temporary = match self.placement {
            Placement::Replace => temporary_path(&self.target),
            Placement::InPlace => {
                let name = self
                    .target
                    .file_name()
                    .map_or_else(|| "output".into(), |n| n.to_string_lossy());
                temporary_path(&std::env::temp_dir().join(format!("beamplan-{name}")))
            }
        };
        remove_stale_temporaries(&temporary);
        temporary
    }
}

/// Why an output cannot be written: each is found before any work, and nothing is
/// written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// What stands at the path is not a regular file or a character device.
    #[error(
        "{flag} {}: it is {kind}; beamplan writes an output only to a regular file (replaced atomically) or a character device (written in place), so nothing was written", path.display()
    )]
    Refused {
        /// The flag.
        flag: &'static str,
        /// The path given.
        path: PathBuf,
        /// What it is.
        kind: FileKind,
    },
    /// A symbolic link to what is not a regular file or a character device.
    #[error(
        "{flag} {}: it is a symbolic link to {}, which is {kind}; beamplan writes an output only to a regular file (replaced atomically) or a character device (written in place), so nothing was written", path.display(), to.display()
    )]
    RefusedLink {
        /// The flag.
        flag: &'static str,
        /// The path given.
        path: PathBuf,
        /// What the link points to, resolved.
        to: PathBuf,
        /// What that is.
        kind: FileKind,
    },
    /// A symbolic link to nothing.
    #[error(
        "{flag} {}: it is a symbolic link to {}, which does not exist; beamplan writes through a link only to an existing file or device, and does not replace the link: remove it, or create its target", path.display(), to.display()
    )]
    DanglingLink {
        /// The flag.
        flag: &'static str,
        /// The path given.
        path: PathBuf,
        /// What the link says.
        to: PathBuf,
    },
    /// The path's directory does not exist.
    #[error("{flag} {}: its directory does not exist", path.display())]
    MissingDirectory {
        /// The flag.
        flag: &'static str,
        /// The path given.
        path: PathBuf,
    },
    /// The path cannot be inspected (permissions, a loop of links, ...).
    #[error("{flag} {}: cannot inspect it: {source}", path.display())]
    Inspect {
        /// The flag.
        flag: &'static str,
        /// The path given.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The output is one of the command's inputs.
    #[error(
        "{flag} {} names {input} {}: beamplan will not write over its own input, so nothing was written; choose another file", path.display(), input_path.display()
    )]
    NamesInput {
        /// The flag.
        flag: &'static str,
        /// The path given.
        path: PathBuf,
        /// Which input (`the scene`, `the path file`).
        input: &'static str,
        /// Its path.
        input_path: PathBuf,
    },
    /// Two outputs of one command name one file.
    #[error(
        "{flag} {} and {other_flag} {} name the same file, so nothing was written; give each output its own file", path.display(), other_path.display()
    )]
    SameFile {
        /// The first flag.
        flag: &'static str,
        /// Its path.
        path: PathBuf,
        /// The other flag.
        other_flag: &'static str,
        /// Its path.
        other_path: PathBuf,
    },
}

/// The directory a path's file is in (`.` for a bare name).
fn directory_of(path: &Path) -> &Path {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    }
}

/// Whether a character device can be written by this process.
fn writable(path: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let c = std::ffi::CString::new(path.as_os_str().as_bytes())
            .map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidInput, e))?;
        // SAFETY: a valid C string; access only reads it.
        if unsafe { libc::access(c.as_ptr(), libc::W_OK) } != 0 {
            return Err(std::io::Error::last_os_error());
        }
    }
    let _ = path;
    Ok(())
}

/// How the output `path` (named by `flag`) is written: see the module's rules.
///
/// # Errors
/// [`OutputError`]: what stands there is refused, its directory is missing, or it cannot
/// be inspected.
pub fn classify(flag: &'static str, path: &Path) -> Result<OutputFile, OutputError> {
    let inspect = |source| OutputError::Inspect {
        flag,
        path: path.to_path_buf(),
        source,
    };
    let refused = |kind| OutputError::Refused {
        flag,
        path: path.to_path_buf(),
        kind,
    };
    let output = |target: PathBuf, placement, identity, exists| OutputFile {
        flag,
        path: path.to_path_buf(),
        target,
        placement,
        identity,
        exists,
    };
    // `dir/` names a directory whether or not one is there.
    if path
        .as_os_str()
        .to_string_lossy()
        .ends_with(std::path::MAIN_SEPARATOR)
    {
        return Err(refused(FileKind::Directory));
    }
    let metadata = match std::fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let dir = directory_of(path);
            if !std::fs::metadata(dir).is_ok_and(|m| m.is_dir()) {
                return Err(OutputError::MissingDirectory {
                    flag,
                    path: path.to_path_buf(),
                });
            }
            let name = path
                .file_name()
                .ok_or_else(|| refused(FileKind::Directory))?
                .to_os_string();
            let dir = std::fs::canonicalize(dir).map_err(inspect)?;
            let identity = FileIdentity::Name { dir, name };
            return Ok(output(
                path.to_path_buf(),
                Placement::Replace,
                identity,
                false,
            ));
        }
        Err(e) => return Err(inspect(e)),
    };
    let linked = metadata.file_type().is_symlink();
    let metadata = if linked {
        match std::fs::metadata(path) {
            Ok(m) => m,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(OutputError::DanglingLink {
                    flag,
                    path: path.to_path_buf(),
                    to: std::fs::read_link(path).map_err(inspect)?,
                });
            }
            Err(e) => return Err(inspect(e)),
        }
    } else {
        metadata
    };
    let target = if linked {
        std::fs::canonicalize(path).map_err(inspect)?
    } else {
        path.to_path_buf()
    };
    let identity = inode(&metadata);
    match FileKind::of(metadata.file_type()) {
        FileKind::Regular => Ok(output(target, Placement::Replace, identity, true)),
        FileKind::CharDevice => {
            writable(path).map_err(inspect)?;
            Ok(output(
                path.to_path_buf(),
                Placement::InPlace,
                identity,
                true,
            ))
        }
        kind if linked => Err(OutputError::RefusedLink {
            flag,
            path: path.to_path_buf(),
            to: target,
            kind,
        }),
        kind => Err(refused(kind)),
    }
}

/// The outputs of one command, each `(flag, path)`, checked against each other and
/// against the command's inputs, each `(what, path)` (`the scene`, `the path file`), before
/// any work: what [`classify`] refuses, an output that names an input, and two outputs
/// that name one file are errors.
///
/// # Errors
/// The first [`OutputError`].
pub fn prepare(
    outputs: &[(&'static str, &Path)],
    inputs: &[(&'static str, &Path)],
) -> Result<Vec<OutputFile>, OutputError> {
    let inputs: Vec<(&'static str, &Path, FileIdentity)> = inputs
        .iter()
        .filter_map(|&(what, path)| existing_identity(path).map(|id| (what, path, id)))
        .collect();
    let mut prepared: Vec<OutputFile> = Vec::with_capacity(outputs.len());
    for &(flag, path) in outputs {
        let output = classify(flag, path)?;
        if let Some((input, input_path, _)) =
            inputs.iter().find(|(_, _, id)| *id == output.identity)
        {
            return Err(OutputError::NamesInput {
                flag,
                path: path.to_path_buf(),
                input,
                input_path: input_path.to_path_buf(),
            });
        }
        if let Some(other) = prepared.iter().find(|o| o.identity == output.identity) {
            return Err(OutputError::SameFile {
                flag: other.flag,
                path: other.path.clone(),
                other_flag: flag,
                other_path: path.to_path_buf(),
            });
        }
        prepared.push(output);
    }
    Ok(prepared)
}

/// `dir/.name.tmp-PID`: same directory (so the rename is atomic), hidden, per process.
pub fn temporary_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy());
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

/// Whether the process `pid` may be alive: only a definite "no such process" says not.
fn alive(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Ok(pid) = libc::pid_t::try_from(pid) else {
            return true;
        };
        if pid <= 0 {
            return true;
        }
        // SAFETY: signal 0 only checks that the process exists.
        if unsafe { libc::kill(pid, 0) } == 0 {
            return true;
        }
        std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// Removes the temporary files of `temporary`'s output (`.NAME.tmp-PID` beside it, for
/// `temporary` = `.NAME.tmp-MYPID`) that processes no longer alive left (a `kill -9`, a
/// crash); never one whose process is alive, never this process's own, never anything
/// but a regular file. Returns how many were removed.
pub fn remove_stale_temporaries(temporary: &Path) -> usize {
    let Some(name) = temporary
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
    else {
        return 0;
    };
    let Some(prefix) = name.strip_suffix(&std::process::id().to_string()) else {
        return 0;
    };
    let Ok(entries) = std::fs::read_dir(directory_of(temporary)) else {
        return 0;
    };
    let mut removed = 0;
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let Some(pid) = file_name
            .to_str()
            .and_then(|n| n.strip_prefix(prefix))
            .filter(|digits| !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()))
            .and_then(|digits| digits.parse::<u32>().ok())
        else {
            continue;
        };
        if pid == std::process::id() || alive(pid) {
            continue;
        }
        let path = entry.path();
        if std::fs::symlink_metadata(&path).is_ok_and(|m| m.file_type().is_file())
            && std::fs::remove_file(&path).is_ok()
        {
            removed += 1;
        }
    }
    removed
}

/// An output that could not be committed.
#[derive(Debug, thiserror::Error)]
pub enum CommitError {
    /// A regular file's rename (or its temporary's write) failed; the earlier file there
    /// is untouched.
    #[error("cannot write {}: {source}; any earlier file there is untouched", path.display())]
    Replace {
        /// The output's path.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A device's write failed (it may have received part of the output).
    #[error("cannot write {flag} {} (a character device, written in place): {source}", path.display())]
    InPlace {
        /// The output's flag.
        flag: &'static str,
        /// Its path.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

impl CommitError {
    fn of(output: &OutputFile, source: std::io::Error) -> CommitError {
        match output.placement {
            Placement::Replace => CommitError::Replace {
                path: output.path.clone(),
                source,
            },
            Placement::InPlace => CommitError::InPlace {
                flag: output.flag,
                path: output.path.clone(),
                source,
            },
        }
    }
}

/// One staged output.
#[derive(Debug)]
enum Staged {
    /// A temporary file to rename over its (regular) target.
    Rename(PathBuf, OutputFile),
    /// Bytes to write into a device.
    Bytes(Vec<u8>, OutputFile),
    /// A temporary file to copy into a device, then remove.
    Copy(PathBuf, OutputFile),
}

/// Opens a device for writing in place: never creating a file, never truncating, and
/// never making a terminal the process's controlling terminal.
fn open_in_place(output: &OutputFile) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.write(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NOCTTY);
    }
    options.open(&output.target)
}

/// Outputs of one run, staged until [`Outputs::commit`]; dropping it uncommitted removes
/// the temporary files.
#[derive(Debug, Default)]
pub struct Outputs {
    staged: Vec<Staged>,
}

impl Outputs {
    /// Stages `bytes` for `output`: written to a temporary file now (a regular target),
    /// or kept to write in place at commit (a device).
    ///
    /// # Errors
    /// The temporary file's I/O error (it is removed).
    pub fn stage(&mut self, output: &OutputFile, bytes: &[u8]) -> Result<(), CommitError> {
        if output.placement == Placement::InPlace {
            self.staged
                .push(Staged::Bytes(bytes.to_vec(), output.clone()));
            return Ok(());
        }
        let temporary = output.temporary();
        cleanup::register(&temporary);
        let written = std::fs::File::create(&temporary)
            .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()));
        self.staged.push(Staged::Rename(temporary, output.clone()));
        written.map_err(|e| CommitError::of(output, e))
    }

    /// Adopts a temporary file written by someone else (a recording) for `output`, from
    /// [`OutputFile::temporary`].
    pub fn adopt(&mut self, temporary: PathBuf, output: &OutputFile) {
        cleanup::register(&temporary);
        self.staged.push(match output.placement {
            Placement::Replace => Staged::Rename(temporary, output.clone()),
            Placement::InPlace => Staged::Copy(temporary, output.clone()),
        });
    }

    /// Writes every staged output into place: the devices first (a write there can fail,
    /// a device full), then the renames, so that a device's failure replaces no file.
    ///
    /// # Errors
    /// The first that fails (later ones stay uncommitted and their temporaries are
    /// removed).
    pub fn commit(mut self) -> Result<(), CommitError> {
        let staged = std::mem::take(&mut self.staged);
        let (devices, files): (Vec<Staged>, Vec<Staged>) = staged
            .into_iter()
            .partition(|s| !matches!(s, Staged::Rename(..)));
        // Whatever is not reached is dropped with `self` (its temporaries removed).
        self.staged = files;
        let mut devices = devices.into_iter();
        while let Some(staged) = devices.next() {
            let result = match &staged {
                Staged::Bytes(bytes, output) => open_in_place(output)
                    .and_then(|mut f| f.write_all(bytes).and_then(|()| f.flush()))
                    .map_err(|e| CommitError::of(output, e)),
                Staged::Copy(temporary, output) => {
                    let copied = std::fs::File::open(temporary).and_then(|mut from| {
                        let mut to = open_in_place(output)?;
                        std::io::copy(&mut from, &mut to)?;
                        to.flush()
                    });
                    let _ = std::fs::remove_file(temporary);
                    cleanup::release(temporary);
                    copied.map_err(|e| CommitError::of(output, e))
                }
                Staged::Rename(..) => Ok(()),
            };
            if let Err(e) = result {
                self.staged.extend(devices);
                return Err(e);
            }
        }
        let mut files = std::mem::take(&mut self.staged).into_iter();
        while let Some(staged) = files.next() {
            let Staged::Rename(temporary, output) = staged else {
                continue;
            };
            let renamed = std::fs::rename(&temporary, &output.target);
            cleanup::release(&temporary);
            if let Err(e) = renamed {
                let _ = std::fs::remove_file(&temporary);
                self.staged.extend(files);
                return Err(CommitError::of(&output, e));
            }
        }
        Ok(())
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        for staged in &self.staged {
            if let Staged::Rename(temporary, _) | Staged::Copy(temporary, _) = staged {
                let _ = std::fs::remove_file(temporary);
                cleanup::release(temporary);
            }
        }
    }
}

/// Writes `bytes` to `output` as the rules say (a one-file [`Outputs`]).
///
/// # Errors
/// As [`Outputs::stage`] and [`Outputs::commit`].
pub fn write_output(output: &OutputFile, bytes: &[u8]) -> Result<(), CommitError> {
    let mut outputs = Outputs::default();
    outputs.stage(output, bytes)?;
    outputs.commit()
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
