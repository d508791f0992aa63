//! Reading an input file (a scene, a path file) safely: only a regular file (after
//! following symbolic links), checked from its metadata before it is opened, so that a
//! FIFO with no writer is refused instead of blocking; at most [`MAX_INPUT_BYTES`], read
//! through a bounded reader, so that `/dev/zero` or a file that grows while it is read
//! cannot exhaust memory.

use std::io::Read;
use std::path::Path;

/// The largest input file read: 64 MiB. A scene of a 300 000-vertex polygon is about
/// 10 MB of TOML; a path file of 100 000 six-number waypoints about 20 MB.
pub const MAX_INPUT_BYTES: u64 = 64 * 1024 * 1024;

/// What kind of file a path names (after following symbolic links, unless it is
/// [`FileKind::Symlink`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A regular file.
    Regular,
    /// A directory.
    Directory,
    /// A FIFO (named pipe).
    Fifo,
    /// A Unix domain socket.
    Socket,
    /// A block device.
    BlockDevice,
    /// A character device (`/dev/null`, a terminal, ...).
    CharDevice,
    /// A symbolic link (not followed).
    Symlink,
    /// Anything else the platform has.
    Other,
}

impl FileKind {
    /// The kind of a file type.
    pub fn of(file_type: std::fs::FileType) -> FileKind {
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            if file_type.is_fifo() {
                return FileKind::Fifo;
            }
            if file_type.is_socket() {
                return FileKind::Socket;
            }
            if file_type.is_block_device() {
                return FileKind::BlockDevice;
            }
            if file_type.is_char_device() {
                return FileKind::CharDevice;
            }
        }
        if file_type.is_symlink() {
            FileKind::Symlink
        } else if file_type.is_dir() {
            FileKind::Directory
        } else if file_type.is_file() {
            FileKind::Regular
        } else {
            FileKind::Other
        }
    }
}

impl std::fmt::Display for FileKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FileKind::Regular => "a regular file",
            FileKind::Directory => "a directory",
            FileKind::Fifo => "a FIFO (named pipe)",
            FileKind::Socket => "a socket",
            FileKind::BlockDevice => "a block device",
            FileKind::CharDevice => "a character device",
            FileKind::Symlink => "a symbolic link",
            FileKind::Other => "a special file",
        })
    }
}

/// Why an input file was not read.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// The operating system's error (missing, unreadable, not UTF-8).
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// Not a regular file (what it is).
    #[error("it is {0}, not a regular file")]
    NotRegular(FileKind),
    /// Larger than [`MAX_INPUT_BYTES`].
    #[error(
        "it is larger than the {cap} bytes (64 MiB) an input file may have ({size} bytes or more)"
    )]
    TooLarge {
        /// Its size in bytes, or how many were read before the cap stopped the read.
        size: u64,
        /// The cap, [`MAX_INPUT_BYTES`].
        cap: u64,
    },
}

/// Refuses what is not a regular file of at most [`MAX_INPUT_BYTES`].
fn admit(metadata: &std::fs::Metadata) -> Result<(), InputError> {
    let kind = FileKind::of(metadata.file_type());
    if kind != FileKind::Regular {
        return Err(InputError::NotRegular(kind));
    }
    if metadata.len() > MAX_INPUT_BYTES {
        return Err(InputError::TooLarge {
            size: metadata.len(),
            cap: MAX_INPUT_BYTES,
        });
    }
    Ok(())
}

/// Opens `path` for reading without waiting: a FIFO swapped in after the metadata check
/// opens at once (and is then refused) instead of blocking until a writer comes.
fn open(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

/// The text of the input file `path`: a regular file (symbolic links followed) of at most
/// [`MAX_INPUT_BYTES`], in UTF-8.
///
/// # Errors
/// [`InputError::NotRegular`] and [`InputError::TooLarge`] before anything is read (the
/// file type and size from its metadata, then again from the opened file); a file that
/// grows past the cap while it is read is [`InputError::TooLarge`] too;
/// [`InputError::Io`] for the operating system's errors and text that is not UTF-8.
pub fn read_input(path: &Path) -> Result<String, InputError> {
    admit(&std::fs::metadata(path)?)?;
    let file = open(path)?;
    let metadata = file.metadata()?;
    admit(&metadata)?;
    let mut bytes = Vec::with_capacity(metadata.len() as usize + 1);
    file.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(InputError::TooLarge {
            size: bytes.len() as u64,
            cap: MAX_INPUT_BYTES,
        });
    }
    String::from_utf8(bytes).map_err(|_| {
        InputError::Io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        ))
    })
}
