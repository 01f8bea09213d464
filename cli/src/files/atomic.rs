//! Atomic writes: a temporary file in the target's folder, written, synced, given the
//! old file's permissions and renamed over it; removed on any error.

use std::ffi::OsString;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Writes `contents` to `target` through a temporary file in its folder.
pub(super) fn atomic_write(target: &Path, contents: &[u8]) -> io::Result<()> {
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
