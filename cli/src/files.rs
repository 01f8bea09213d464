//! Every file the command line reads or writes goes through here: inputs are remembered
//! by identity (device and inode), outputs are checked against them before any work is
//! done, and every output is written atomically (a temporary file in the same folder,
//! synced, then renamed over the old one), so that a failed or interrupted run leaves what
//! was there before and never a half-written file, and no run writes over a file it reads.

use std::ffi::OsString;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Read, Write};
use std::path::{Component, Path, PathBuf};

use swingarm_codegen::describe::MAX_DESCRIPTION_BYTES;

/// The most bytes read from a table file: the cap on descriptions (1 MiB).
pub const MAX_TABLE_BYTES: u64 = MAX_DESCRIPTION_BYTES;

/// The most symbolic links followed from one output path.
const MAX_LINKS: usize = 40;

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
        "{} is {bytes} bytes, more than the {MAX_TABLE_BYTES} bytes (1 MiB) swingarm reads",
        path.display()
    )]
    TooLarge {
        /// The path, as given.
        path: PathBuf,
        /// Its size, or the cap plus one when it grew while read.
        bytes: u64,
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
struct FileId(#[cfg(unix)] (u64, u64), #[cfg(not(unix))] PathBuf);

impl FileId {
    #[cfg(unix)]
    fn of(metadata: &fs::Metadata, _path: &Path) -> io::Result<FileId> {
        use std::os::unix::fs::MetadataExt;
        Ok(FileId((metadata.dev(), metadata.ino())))
    }

    #[cfg(not(unix))]
    fn of(_metadata: &fs::Metadata, path: &Path) -> io::Result<FileId> {
        fs::canonicalize(path).map(FileId)
    }
}

/// What a path that is not a regular file names, in words.
fn kind(metadata: &fs::Metadata) -> &'static str {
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
        self.add(path)?;
        let read = |source| FileError::Read {
            path: path.to_path_buf(),
            source,
        };
        let size = fs::metadata(path).map_err(read)?.len();
        let too_large = |bytes| FileError::TooLarge {
            path: path.to_path_buf(),
            bytes,
        };
        if size > MAX_TABLE_BYTES {
            return Err(too_large(size));
        }
        let mut bytes = Vec::new();
        File::open(path)
            .and_then(|file| file.take(MAX_TABLE_BYTES + 1).read_to_end(&mut bytes))
            .map_err(read)?;
        if bytes.len() as u64 > MAX_TABLE_BYTES {
            return Err(too_large(MAX_TABLE_BYTES + 1));
        }
        String::from_utf8(bytes).map_err(|e| read(io::Error::new(io::ErrorKind::InvalidData, e)))
    }
}

/// Where an output resolves to.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Place {
    /// An existing regular file.
    Existing(FileId),
    /// A file to be created: its absolute path, normalised, in lower case (so that names
    /// differing only in case count as one on any file system).
    New(String),
}

/// An output, checked: not an input, not another output of the run.
#[derive(Clone, Debug)]
pub struct Output {
    argument: &'static str,
    shown: PathBuf,
    /// The file written: the path with every symbolic link of its last component followed.
    target: PathBuf,
    place: Place,
}

impl Output {
    /// The path as given.
    pub fn path(&self) -> &Path {
        &self.shown
    }

    /// The argument that named it.
    pub fn argument(&self) -> &'static str {
        self.argument
    }

    /// Writes `contents` atomically: a temporary file beside the target, written, synced,
    /// given the old file's permissions, renamed over it, and the folder synced. On any
    /// error the temporary file is removed and the old file is untouched. Creates the
    /// folder when it is missing.
    pub fn write(&self, contents: &[u8]) -> Result<(), FileError> {
        atomic_write(&self.target, contents).map_err(|source| FileError::Write {
            argument: self.argument,
            path: self.shown.clone(),
            source,
        })
    }
}

/// The outputs of one run, checked as they are named, before anything is computed.
#[derive(Debug)]
pub struct Outputs<'a> {
    inputs: &'a Inputs,
    planned: Vec<Output>,
}

impl<'a> Outputs<'a> {
    /// No outputs yet; each will be checked against `inputs`.
    pub fn new(inputs: &'a Inputs) -> Outputs<'a> {
        Outputs {
            inputs,
            planned: Vec::new(),
        }
    }

    /// The output file `path`, named by `argument`: refused when it is an input (the same
    /// file by any path: a symbolic or hard link too), an earlier output of this run, or
    /// not something a regular file can be written to.
    pub fn file(&mut self, argument: &'static str, path: &Path) -> Result<Output, FileError> {
        let output = resolve(argument, path)?;
        let folder = match output.target.parent() {
            Some(folder) if !folder.as_os_str().is_empty() => folder,
            _ => Path::new("."),
        };
        if !folder.is_dir() {
            return Err(FileError::Write {
                argument,
                path: path.to_path_buf(),
                source: io::Error::new(
                    io::ErrorKind::NotFound,
                    format!("the folder {} does not exist", folder.display()),
                ),
            });
        }
        self.check(output)
    }

    /// As [`Outputs::file`], for a file in a folder the run creates when it is missing
    /// (a report's folders, `--csv DIR`).
    pub fn created(&mut self, argument: &'static str, path: &Path) -> Result<Output, FileError> {
        let output = resolve(argument, path)?;
        self.check(output)
    }

    /// Refuses `output` when it is an input or an earlier output of the run.
    fn check(&mut self, output: Output) -> Result<Output, FileError> {
        let (argument, path) = (output.argument, output.shown.clone());
        if let Place::Existing(id) = &output.place
            && let Some(input) = self.inputs.files.iter().find(|f| f.id == *id)
        {
            return Err(FileError::SameAsInput {
                argument,
                output: path,
                input: input.path.clone(),
            });
        }
        if let Some(first) = self.planned.iter().find(|o| o.place == output.place) {
            return Err(FileError::SameOutput {
                argument,
                output: path,
                first_argument: first.argument,
                first: first.shown.clone(),
            });
        }
        self.planned.push(output.clone());
        Ok(output)
    }

    /// Checks that the folder `path`, named by `argument`, holds none of the inputs (at
    /// any depth) and is not a file; the files written into it are named with
    /// [`Outputs::file`].
    pub fn folder(&mut self, argument: &'static str, path: &Path) -> Result<(), FileError> {
        if let Ok(metadata) = fs::metadata(path)
            && !metadata.is_dir()
        {
            return Err(FileError::NotWritable {
                argument,
                path: path.to_path_buf(),
                kind: "not a folder",
            });
        }
        let folder = absolute(path).map_err(|source| FileError::Write {
            argument,
            path: path.to_path_buf(),
            source,
        })?;
        match self
            .inputs
            .files
            .iter()
            .find(|f| f.canonical.starts_with(&folder))
        {
            Some(input) => Err(FileError::FolderHoldsInput {
                argument,
                folder: path.to_path_buf(),
                input: input.path.clone(),
            }),
            None => Ok(()),
        }
    }
}

/// Files planned in one folder, by name, with their contents once computed; written
/// together by [`Folder::write`], so a run that fails part-way writes none of them.
#[derive(Debug)]
pub struct Folder {
    dir: PathBuf,
    files: Vec<(String, Output, Option<Vec<u8>>)>,
}

impl Folder {
    /// Plans the files `names` in the folder `dir`, named by `argument`.
    pub fn plan(
        outputs: &mut Outputs<'_>,
        argument: &'static str,
        dir: &Path,
        names: &[String],
    ) -> Result<Folder, FileError> {
        let files = names
            .iter()
            .map(|name| {
                Ok((
                    name.clone(),
                    outputs.created(argument, &dir.join(name))?,
                    None,
                ))
            })
            .collect::<Result<_, FileError>>()?;
        Ok(Folder {
            dir: dir.to_path_buf(),
            files,
        })
    }

    /// The path of the file `name` in the folder, as given.
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// Sets the contents of the planned file `name`.
    pub fn put(&mut self, name: &str, contents: impl Into<Vec<u8>>) -> Result<(), FileError> {
        match self
            .files
            .iter_mut()
            .find(|(planned, _, _)| planned == name)
        {
            Some((_, _, slot)) => {
                *slot = Some(contents.into());
                Ok(())
            }
            None => Err(FileError::Unplanned(self.path(name))),
        }
    }

    /// Writes every file given contents, each atomically.
    pub fn write(&self) -> Result<(), FileError> {
        for (_, output, contents) in &self.files {
            if let Some(contents) = contents {
                output.write(contents)?;
            }
        }
        Ok(())
    }
}

/// Where `path` leads: its last component's symbolic links followed (a dangling one to
/// the file it would create), then an existing regular file or a new one.
fn resolve(argument: &'static str, path: &Path) -> Result<Output, FileError> {
    let write = |source| FileError::Write {
        argument,
        path: path.to_path_buf(),
        source,
    };
    let mut target = path.to_path_buf();
    for _ in 0..=MAX_LINKS {
        match fs::symlink_metadata(&target) {
            Err(error) if error.kind() == io::ErrorKind::NotFound => {
                let absolute = absolute(&target).map_err(write)?;
                let place = Place::New(absolute.display().to_string().to_lowercase());
                return Ok(Output {
                    argument,
                    shown: path.to_path_buf(),
                    target,
                    place,
                });
            }
            Err(error) => return Err(write(error)),
            Ok(metadata) if metadata.is_symlink() => {
                let link = fs::read_link(&target).map_err(write)?;
                target = match target.parent() {
                    Some(folder) if link.is_relative() => folder.join(link),
                    _ => link,
                };
            }
            Ok(metadata) if metadata.is_file() => {
                let id = FileId::of(&metadata, &target).map_err(write)?;
                return Ok(Output {
                    argument,
                    shown: path.to_path_buf(),
                    target,
                    place: Place::Existing(id),
                });
            }
            Ok(metadata) => {
                return Err(FileError::NotWritable {
                    argument,
                    path: path.to_path_buf(),
                    kind: kind(&metadata),
                });
            }
        }
    }
    Err(write(io::Error::other(format!(
        "more than {MAX_LINKS} symbolic links"
    ))))
}

/// `path` made absolute: its deepest existing ancestor canonicalised, the rest appended
/// with `.` and `..` applied.
fn absolute(path: &Path) -> io::Result<PathBuf> {
    let path = std::path::absolute(path)?;
    let mut existing = path.as_path();
    let mut rest: Vec<OsString> = Vec::new();
    let mut base = loop {
        match fs::canonicalize(existing) {
            Ok(base) => break base,
            Err(_) => match (existing.parent(), existing.file_name()) {
                (Some(parent), Some(name)) => {
                    rest.push(name.to_os_string());
                    existing = parent;
                }
                _ => break PathBuf::from(existing),
            },
        }
    };
    for name in rest.iter().rev() {
        match Path::new(name).components().next() {
            Some(Component::ParentDir) => {
                base.pop();
            }
            Some(Component::CurDir) | None => {}
            Some(_) => base.push(name),
        }
    }
    Ok(base)
}

/// Writes `contents` to `target` through a temporary file in its folder.
fn atomic_write(target: &Path, contents: &[u8]) -> io::Result<()> {
    let folder = match target.parent() {
        Some(folder) if !folder.as_os_str().is_empty() => folder,
        _ => Path::new("."),
    };
    fs::create_dir_all(folder)?;
    let name = target
        .file_name()
        .ok_or_else(|| io::Error::other("the path names no file"))?;
    let permissions = fs::metadata(target).ok().map(|m| m.permissions());
    let (temporary, mut file) = create_temporary(folder, name)?;
    let written = (|| {
        file.write_all(contents)?;
        if let Some(permissions) = permissions {
            file.set_permissions(permissions)?;
        }
        file.sync_all()?;
        drop(file);
        fs::rename(&temporary, target)
    })();
    if written.is_err() {
        let _ = fs::remove_file(&temporary);
        return written;
    }
    // The rename is durable once the folder's entry is; some systems cannot sync a folder.
    if let Ok(folder) = File::open(folder) {
        let _ = folder.sync_all();
    }
    Ok(())
}

/// A new file `.NAME.PID.K.swingarm-tmp` in `folder`, never one that exists.
fn create_temporary(folder: &Path, name: &std::ffi::OsStr) -> io::Result<(PathBuf, File)> {
    let mut last = io::Error::other("no temporary name was free");
    for attempt in 0..100 {
        let mut file_name = OsString::from(".");
        file_name.push(name);
        file_name.push(format!(".{}.{attempt}.swingarm-tmp", std::process::id()));
        let path = folder.join(file_name);
        match OpenOptions::new().write(true).create_new(true).open(&path) {
            Ok(file) => return Ok((path, file)),
            Err(error) if error.kind() == io::ErrorKind::AlreadyExists => last = error,
            Err(error) => return Err(error),
        }
    }
    Err(last)
}

#[cfg(test)]
#[path = "files_tests.rs"]
mod tests;
