//! Freshness of checked-in output (`generated/`, the compiled test fixtures), as
//! rust-analyzer keeps its generated files: a test computes what the file should hold,
//! and when the file differs it is rewritten and the test fails, naming it, so that the
//! next run passes and the change is there to review and commit.

use std::path::{Path, PathBuf};

/// A checked-in file that did not hold what it should (and has been rewritten).
#[derive(Debug, thiserror::Error)]
pub enum Stale {
    /// The file differed and now holds what it should.
    #[error(
        "{} was not up to date and has been rewritten (as `{command}` writes it); review the \
         change, commit it and run the tests again",
        path.display()
    )]
    Rewritten {
        /// The file.
        path: PathBuf,
        /// The command that writes it.
        command: String,
    },
    /// The file differed and could not be rewritten.
    #[error("{} is not up to date and cannot be rewritten ({error}); run `{command}`", path.display())]
    Unwritable {
        /// The file.
        path: PathBuf,
        /// The command that writes it.
        command: String,
        /// Why it could not be written.
        error: std::io::Error,
    },
}

/// `Ok` when the file at `path` holds `contents`; otherwise rewrites it with `contents`
/// and says so (`command` is how a user writes it).
pub fn ensure_file_contents(path: &Path, contents: &str, command: &str) -> Result<(), Stale> {
    if std::fs::read_to_string(path).is_ok_and(|actual| actual == contents) {
        return Ok(());
    }
    let (path, command) = (path.to_path_buf(), command.to_string());
    match std::fs::write(&path, contents) {
        Ok(()) => Err(Stale::Rewritten { path, command }),
        Err(error) => Err(Stale::Unwritable {
            path,
            command,
            error,
        }),
    }
}

/// Every file of `files` (`(path, contents, command)`) made fresh; an error lists those
/// that were not, one per line.
pub fn ensure_all<'a>(
    files: impl IntoIterator<Item = (&'a Path, &'a str, &'a str)>,
) -> Result<(), String> {
    let stale: Vec<String> = (files.into_iter())
        .filter_map(|(path, contents, command)| ensure_file_contents(path, contents, command).err())
        .map(|stale| stale.to_string())
        .collect();
    if stale.is_empty() {
        Ok(())
    } else {
        Err(stale.join("\n"))
    }
}
