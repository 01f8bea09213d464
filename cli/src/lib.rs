//! The library behind the `swingarm` command line: one module per command, each with its
//! clap arguments (the typed request) and its `run`; the typed values of the arguments
//! (`args`), the one way files are read and written (`files`), the one error type
//! (`error`), and the drawings (`draw`, `plots`, `figure`).

pub mod args;
pub mod compile;
pub mod draw;
pub mod error;
pub mod eval;
pub mod figure;
pub mod files;
pub mod formulas;
pub mod identify;
pub mod inertial;
pub mod inspect;
pub mod plan;
pub mod plots;
pub mod ranges;
pub mod reach;
pub mod report;
pub mod scenario;
pub mod settle;
pub mod shard;
pub mod showcase;
pub mod simulate;
pub mod slices;
pub mod spatial;
pub mod table;
pub mod trace;
pub mod workspace;

use std::io::Write as _;
use std::path::Path;

use swingarm_codegen::Model;

use args::DescriptionArgs;
pub use error::CliError;
use files::Inputs;

/// Reads and validates the description at `path` with the chain `choice` chooses,
/// printing its warnings (and what snapping changed) to stderr and remembering every file
/// it read in `inputs` (so no output can be one of them).
pub fn load(path: &Path, choice: &DescriptionArgs, inputs: &mut Inputs) -> Result<Model, CliError> {
    inputs.add(path)?;
    let loaded = swingarm_bridge::load_chosen(path, &choice.choice())?;
    for warning in &loaded.warnings {
        note(warning);
    }
    if let Some(snapped) = &loaded.snapped {
        note(format!("{}: note: {snapped}", path.display()));
    }
    for file in &loaded.files {
        inputs.add(file)?;
    }
    Ok(loaded.model)
}

/// Prints one line on stderr: a warning, or where a file was written. A stderr that
/// cannot be written is no reason to fail the command, so errors are ignored.
pub fn note(line: impl std::fmt::Display) {
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// Pretty JSON with a final newline.
pub fn to_json(value: &impl serde::Serialize) -> Result<String, CliError> {
    Ok(serde_json::to_string_pretty(value)? + "\n")
}

/// `report` as JSON when `json` is set, else as `text` renders it.
pub fn json_or_text<T: serde::Serialize>(
    json: bool,
    report: &T,
    text: impl FnOnce(&T) -> String,
) -> Result<String, CliError> {
    if json {
        to_json(report)
    } else {
        Ok(text(report))
    }
}
