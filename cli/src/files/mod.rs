//! Every file the command line reads or writes goes through here: inputs are remembered
//! by identity (device and inode), outputs are checked against them before any work is
//! done, and every output is written atomically (a temporary file in the same folder,
//! synced, then renamed over the old one), so that a failed or interrupted run leaves what
//! was there before and never a half-written file, and no run writes over a file it reads.

mod atomic;
mod outputs;

use std::fs::{self, File};
use std::io::{self, Read};
use std::path::{Path, PathBuf};

use swingarm_codegen::describe::MAX_DESCRIPTION_BYTES;

pub use self::outputs::{Folder, Output, Outputs};

/// The most bytes read from a table file: the cap on descriptions (1 MiB).
pub const MAX_TABLE_BYTES: u64 = MAX_DESCRIPTION_BYTES;

/// Why a file could not be read or written, or may not be written.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// An output that is one of the files the command reads.
    #[error(
        "{argument} {} is the same file as the input {}: swingarm never writes over a file it reads; choose another output",
        output.display(),
        input.display()
    )]
    SameAsInput {
        /// The argument naming the output.
        argument: &'static str,
        /// The output, as given.
        output: PathBuf,
        /// The input, as given.
        input: PathBuf,
    },
    /// Two outputs of one run that are one file.
    #[error(
        "{argument} {} and {first_argument} {} are the same file: one run writes each file once",
        output.display(),
        first.display()
    )]
    SameOutput {
        /// The argument naming the later output.
        argument: &'static str,
        /// The later output, as given.
        output: PathBuf,
        /// The argument naming the earlier one.
        first_argument: &'static str,
        /// The earlier output, as given.
        first: PathBuf,
    },
    /// An output folder that holds an input.
    #[error(
        "{argument} {} contains the input {}: write the output to a folder that holds none of the files it reads",
        folder.display(),
        input.display()
    )]
    FolderHoldsInput {
        /// The argument naming the folder.
        argument: &'static str,
        /// The folder, as given.
        folder: PathBuf,
        /// The input inside it, as given.
        input: PathBuf,
    },
    /// An output path that names something other than a regular file (a folder, a
    /// device, a pipe): swingarm writes regular files only.
    #[error("{argument} {} is {kind}, not a file swingarm can write", path.display())]
    NotWritable {
        /// The argument naming it.
        argument: &'static str,
        /// The path, as given.
        path: PathBuf,
        /// What it is ("a folder", "a device or pipe", …).
        kind: &'static str,
    },
    /// An input that is not a regular file.
    #[error("{} is {kind}: swingarm reads regular files only", path.display())]
    NotReadable {
        /// The path, as given.
        path: PathBuf,
        /// What it is.
        kind: &'static str,
    },
    /// An input above the size cap, refused unread.
    #[error(
        "{} is {bytes} bytes, more than the {cap} bytes ({} MiB) swingarm reads from such a file",
        path.display(),
        cap / (1 << 20)
    )]
    TooLarge {
        /// The path, as given.
        path: PathBuf,
        /// Its size, or the cap plus one when it grew while read.
        bytes: u64,
        /// The cap (bytes).
        cap: u64,
    },
    /// Reading failed.
    #[error("cannot read {}: {source}", path.display())]
    Read {
        /// The path, as given.
        path: PathBuf,
        /// Why.
        #[source]
        source: io::Error,
    },
    /// A file written without being planned first: a bug.
    #[error("internal error, please report it: {} was not checked before the run", .0.display())]
    Unplanned(PathBuf),
    /// Writing failed; what was there before is untouched.
    #[error("{argument}: cannot write {}: {source}", path.display())]
    Write {
        /// The argument naming the output.
        argument: &'static str,
        /// The path, as given.
        path: PathBuf,
        /// Why.
        #[source]
        source: io::Error,
    },
}

/// What identifies a file whatever the path to it: its device and inode (elsewhere than
/// Unix, its canonical path).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct FileId(#[cfg(unix)] (u64, u64), #[cfg(not(unix))] PathBuf);

impl FileId {
    #[cfg(unix)]
    pub(crate) fn of(metadata: &fs::Metadata, _path: &Path) -> io::Result<FileId> {
        use std::os::unix::fs::MetadataExt;
        Ok(FileId((metadata.dev(), metadata.ino())))
    }

    #[cfg(not(unix))]
    pub(crate) fn of(_metadata: &fs::Metadata, path: &Path) -> io::Result<FileId> {
        fs::canonicalize(path).map(FileId)
    }
}

/// What a path that is not a regular file names, in words.
pub(crate) fn kind(metadata: &fs::Metadata) -> &'static str {
    if metadata.is_dir() {
        "a folder"
    } else if metadata.is_symlink() {
        "a symbolic link"
    } else {
        "a device, pipe or socket"
    }
}

/// One file read.
#[derive(Clone, Debug)]
struct Input {
    /// As given.
    path: PathBuf,
    id: FileId,
    /// Canonical, to tell whether an output folder holds it.
    canonical: PathBuf,
}

/// The files a command reads, by identity.
#[derive(Clone, Debug, Default)]
pub struct Inputs {
    files: Vec<Input>,
}

impl Inputs {
    /// The input that is the file `id`, as given.
    fn named(&self, id: &FileId) -> Option<&Path> {
        self.files
            .iter()
            .find(|f| f.id == *id)
            .map(|f| f.path.as_path())
    }

    /// The first input inside the folder `folder` (canonical), as given.
    fn inside(&self, folder: &Path) -> Option<&Path> {
        let input = self.files.iter().find(|f| f.canonical.starts_with(folder));
        input.map(|f| f.path.as_path())
    }

    /// No files yet.
    pub fn new() -> Inputs {
        Inputs::default()
    }

    /// Remembers `path` (following symbolic links); it must be a regular file.
    pub fn add(&mut self, path: &Path) -> Result<(), FileError> {
        let read = |source| FileError::Read {
            path: path.to_path_buf(),
            source,
        };
        let metadata = fs::metadata(path).map_err(read)?;
        if !metadata.is_file() {
            return Err(FileError::NotReadable {
                path: path.to_path_buf(),
                kind: kind(&metadata),
            });
        }
        let id = FileId::of(&metadata, path).map_err(read)?;
        let canonical = fs::canonicalize(path).map_err(read)?;
        if !self.files.iter().any(|f| f.id == id) {
            self.files.push(Input {
                path: path.to_path_buf(),
                id,
                canonical,
            });
        }
        Ok(())
    }

    /// Reads a regular file of at most [`MAX_TABLE_BYTES`] (checked before it is opened,
    /// so a pipe or a device never blocks or floods the command), remembering it.
    pub fn read(&mut self, path: &Path) -> Result<String, FileError> {
        self.read_up_to(path, MAX_TABLE_BYTES)
    }

    /// As [`Inputs::read`], for a file of at most `cap` bytes.
    pub fn read_up_to(&mut self, path: &Path, cap: u64) -> Result<String, FileError> {
        self.add(path)?;
        let read = |source| FileError::Read {
            path: path.to_path_buf(),
            source,
        };
        let size = fs::metadata(path).map_err(read)?.len();
        let too_large = |bytes| FileError::TooLarge {
            path: path.to_path_buf(),
            bytes,
            cap,
        };
        if size > cap {
            return Err(too_large(size));
        }
        let mut bytes = Vec::new();
        File::open(path)
            .and_then(|file| file.take(cap + 1).read_to_end(&mut bytes))
            .map_err(read)?;
        if bytes.len() as u64 > cap {
            return Err(too_large(cap + 1));
        }
        String::from_utf8(bytes).map_err(|e| read(io::Error::new(io::ErrorKind::InvalidData, e)))
    }
}

#[cfg(test)]
mod tests;
