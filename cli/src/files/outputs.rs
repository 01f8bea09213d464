//! Outputs: each resolved (its symbolic links followed), refused when it is an input or
//! another output of the run, and written atomically.

use std::ffi::OsString;
use std::fs;
use std::io;
use std::path::{Component, Path, PathBuf};

use super::atomic::atomic_write;
use super::{FileError, FileId, Inputs, kind};

/// The most symbolic links followed from one output path.
const MAX_LINKS: usize = 40;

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
            && let Some(input) = self.inputs.named(id)
        {
            return Err(FileError::SameAsInput {
                argument,
                output: path,
                input: input.to_path_buf(),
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

    /// Checks that the folder `path`, named by `argument`, is a folder or can be made
    /// one; the files written into it are named with [`Outputs::created`].
    pub fn folder(&mut self, argument: &'static str, path: &Path) -> Result<(), FileError> {
        match fs::metadata(path) {
            Ok(metadata) if !metadata.is_dir() => Err(FileError::NotWritable {
                argument,
                path: path.to_path_buf(),
                kind: "not a folder",
            }),
            _ => Ok(()),
        }
    }

    /// As [`Outputs::folder`], and refuses a folder holding one of the inputs at any
    /// depth (a report's folder, whose files are named after the arms).
    pub fn folder_without_inputs(
        &mut self,
        argument: &'static str,
        path: &Path,
    ) -> Result<(), FileError> {
        self.folder(argument, path)?;
        let folder = absolute(path).map_err(|source| FileError::Write {
            argument,
            path: path.to_path_buf(),
            source,
        })?;
        match self.inputs.inside(&folder) {
            Some(input) => Err(FileError::FolderHoldsInput {
                argument,
                folder: path.to_path_buf(),
                input: input.to_path_buf(),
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
