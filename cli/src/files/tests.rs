//! The file guarantees one by one: an output is never an input, by whatever path; every
//! write is atomic and leaves no temporary file; inputs are regular files of bounded size.

use super::atomic::atomic_write;
use super::*;
use std::fs::File;

/// A fresh folder for one test, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let dir =
            std::env::temp_dir().join(format!("swingarm-files-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        let made = fs::create_dir_all(&dir);
        assert!(made.is_ok(), "{made:?}");
        Scratch(dir)
    }

    fn file(&self, name: &str, contents: &str) -> PathBuf {
        let path = self.0.join(name);
        let written = fs::write(&path, contents);
        assert!(written.is_ok(), "{written:?}");
        path
    }

    /// The names in the folder, sorted.
    fn names(&self) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(&self.0)
            .map(|entries| {
                entries
                    .filter_map(Result::ok)
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        names.sort();
        names
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn inputs(paths: &[&Path]) -> Inputs {
    let mut inputs = Inputs::new();
    for path in paths {
        let added = inputs.add(path);
        assert!(added.is_ok(), "{added:?}");
    }
    inputs
}

fn refused_as_input(inputs: &Inputs, output: &Path) -> bool {
    matches!(
        Outputs::new(inputs).file("-o", output),
        Err(FileError::SameAsInput { .. })
    )
}

#[test]
fn output_same_as_input_by_its_own_path() {
    let dir = Scratch::new("same");
    let input = dir.file("arm.toml", "name = 1");
    let inputs = inputs(&[&input]);
    let error = Outputs::new(&inputs).file("-o", &input);
    let message = error.map(|_| ()).map_err(|e| e.to_string());
    let expected = format!(
        "-o {0} is the same file as the input {0}: swingarm never writes over a file it reads; choose another output",
        input.display()
    );
    assert_eq!(message, Err(expected));
    assert!(refused_as_input(&inputs, &dir.0.join("./arm.toml")));
}

#[cfg(unix)]
#[test]
fn output_same_as_input_through_links() {
    use std::os::unix::fs::symlink;
    let dir = Scratch::new("links");
    let input = dir.file("arm.toml", "name = 1");
    let inputs = inputs(&[&input]);
    let symbolic = dir.0.join("link.svg");
    let hard = dir.0.join("hard.svg");
    let chained = dir.0.join("chain.svg");
    let folder = dir.0.join("folder");
    assert!(symlink(&input, &symbolic).is_ok());
    assert!(fs::hard_link(&input, &hard).is_ok());
    assert!(symlink("link.svg", &chained).is_ok());
    assert!(symlink(&dir.0, &folder).is_ok());
    for output in [&symbolic, &hard, &chained, &folder.join("arm.toml")] {
        assert!(refused_as_input(&inputs, output), "{}", output.display());
    }
    // The input named through a link is caught when the output is its real path.
    let through_link = inputs_of(&symbolic);
    assert!(refused_as_input(&through_link, &input));
    assert_eq!(fs::read_to_string(&input).ok().as_deref(), Some("name = 1"));
}

#[cfg(unix)]
fn inputs_of(path: &Path) -> Inputs {
    inputs(&[path])
}

#[cfg(unix)]
#[test]
fn output_same_as_input_dangling_link_writes_its_target() {
    use std::os::unix::fs::symlink;
    let dir = Scratch::new("dangling");
    let input = dir.file("arm.toml", "name = 1");
    let inputs = inputs(&[&input]);
    let link = dir.0.join("out.svg");
    assert!(symlink("made.svg", &link).is_ok());
    let loop_link = dir.0.join("loop.svg");
    assert!(symlink("loop.svg", &loop_link).is_ok());
    let mut outputs = Outputs::new(&inputs);
    assert!(matches!(
        outputs.file("--svg", &loop_link),
        Err(FileError::Write { .. })
    ));
    let output = outputs.file("--svg", &link);
    // A second output to the file the link names is the same file.
    assert!(matches!(
        outputs.file("--csv", &dir.0.join("made.svg")),
        Err(FileError::SameOutput { .. })
    ));
    assert!(
        output.as_ref().is_ok_and(|o| o.write(b"<svg/>").is_ok()),
        "{output:?}"
    );
    assert_eq!(
        fs::read_to_string(dir.0.join("made.svg")).ok().as_deref(),
        Some("<svg/>")
    );
    assert!(
        fs::symlink_metadata(&link).is_ok_and(|m| m.is_symlink()),
        "the link stays"
    );
    // Now that the file exists, the link to it is caught as an input would be.
    let made = inputs_of(&dir.0.join("made.svg"));
    assert!(refused_as_input(&made, &link));
}

#[test]
fn output_same_as_input_twice_in_one_run() {
    let dir = Scratch::new("twice");
    let inputs = Inputs::new();
    let mut outputs = Outputs::new(&inputs);
    assert!(outputs.file("--svg", &dir.0.join("a.svg")).is_ok());
    let error = outputs.file("--csv", &dir.0.join("A.SVG")).map(|_| ());
    assert!(
        matches!(error, Err(FileError::SameOutput { .. })),
        "{error:?}"
    );
    assert!(outputs.file("--csv", &dir.0.join("b.csv")).is_ok());
}

#[test]
fn output_same_as_input_inside_an_output_folder() {
    let dir = Scratch::new("folder");
    let input = dir.file("arm.toml", "name = 1");
    let inputs = inputs(&[&input]);
    let mut outputs = Outputs::new(&inputs);
    assert!(
        outputs.folder("--csv", &dir.0).is_ok(),
        "a CSV folder may hold inputs"
    );
    let error = outputs
        .folder_without_inputs("-o", &dir.0)
        .map_err(|e| e.to_string());
    assert!(
        error
            .as_ref()
            .is_err_and(|m| m.contains("contains the input")),
        "{error:?}"
    );
    assert!(
        outputs
            .folder_without_inputs("-o", &dir.0.join("report"))
            .is_ok()
    );
    assert!(matches!(
        outputs.folder("-o", &input),
        Err(FileError::NotWritable { .. })
    ));
}

#[cfg(unix)]
#[test]
fn output_same_as_input_special_files_are_not_written() {
    let inputs = Inputs::new();
    let error = Outputs::new(&inputs)
        .file("--svg", Path::new("/dev/null"))
        .map(|_| ());
    assert!(
        matches!(error, Err(FileError::NotWritable { .. })),
        "{error:?}"
    );
    let error = Outputs::new(&inputs)
        .file("-o", &std::env::temp_dir())
        .map(|_| ());
    assert!(
        matches!(
            error,
            Err(FileError::NotWritable {
                kind: "a folder",
                ..
            })
        ),
        "{error:?}"
    );
}

#[test]
fn atomic_write_replaces_the_file_whole() {
    let dir = Scratch::new("atomic");
    let old = dir.file("out.rs", "old contents");
    let inputs = Inputs::new();
    let output = Outputs::new(&inputs).file("-o", &old);
    assert!(
        output.as_ref().is_ok_and(|o| o.write(b"new").is_ok()),
        "{output:?}"
    );
    assert_eq!(fs::read_to_string(&old).ok().as_deref(), Some("new"));
    assert_eq!(dir.names(), ["out.rs"], "no temporary file stays");
}

#[cfg(unix)]
#[test]
fn atomic_write_keeps_the_permissions() {
    use std::os::unix::fs::PermissionsExt;
    let dir = Scratch::new("permissions");
    let old = dir.file("run.sh", "old");
    assert!(fs::set_permissions(&old, fs::Permissions::from_mode(0o750)).is_ok());
    assert!(atomic_write(&old, b"new").is_ok());
    let mode = fs::metadata(&old).map(|m| m.permissions().mode() & 0o777);
    assert_eq!(mode.ok(), Some(0o750));
}

#[test]
fn atomic_write_failure_leaves_the_old_file_and_no_temporary() {
    let dir = Scratch::new("failure");
    let folder = dir.0.join("taken");
    assert!(fs::create_dir(&folder).is_ok());
    assert!(fs::write(folder.join("inside"), "kept").is_ok());
    // Renaming a file over a non-empty folder fails after the temporary file is written.
    assert!(atomic_write(&folder, b"new").is_err());
    assert_eq!(dir.names(), ["taken"], "the temporary file is removed");
    assert_eq!(
        fs::read_to_string(folder.join("inside")).ok().as_deref(),
        Some("kept")
    );
}

#[test]
fn atomic_write_creates_the_missing_folder() {
    let dir = Scratch::new("missing");
    let path = dir.0.join("a/b/out.csv");
    let inputs = Inputs::new();
    assert!(matches!(
        Outputs::new(&inputs).file("-o", &path),
        Err(FileError::Write { .. })
    ));
    let output = Outputs::new(&inputs).created("--csv", &path);
    assert!(
        output.as_ref().is_ok_and(|o| o.write(b"t\n").is_ok()),
        "{output:?}"
    );
    assert_eq!(fs::read_to_string(&path).ok().as_deref(), Some("t\n"));
}

#[test]
fn inputs_are_regular_files_of_bounded_size() {
    let dir = Scratch::new("inputs");
    let mut inputs = Inputs::new();
    assert!(matches!(
        inputs.read(&dir.0),
        Err(FileError::NotReadable {
            kind: "a folder",
            ..
        })
    ));
    let big = dir.0.join("big.table");
    let grown = File::create(&big).and_then(|f| f.set_len(MAX_TABLE_BYTES + 1));
    assert!(grown.is_ok());
    assert!(matches!(inputs.read(&big), Err(FileError::TooLarge { .. })));
    let small = dir.file("small.table", "swingarm-table 1\n");
    assert_eq!(
        inputs.read(&small).ok().as_deref(),
        Some("swingarm-table 1\n")
    );
    #[cfg(unix)]
    {
        assert!(matches!(
            inputs.read(Path::new("/dev/zero")),
            Err(FileError::NotReadable { .. })
        ));
        let fifo = dir.0.join("fifo");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if made.is_ok_and(|s| s.success()) {
            assert!(matches!(
                inputs.read(&fifo),
                Err(FileError::NotReadable { .. })
            ));
        }
    }
}
