//! The library behind the `swingarm` command line: turning a validated description into
//! the runtime's numbers, and the commands themselves.

pub mod compile;
pub mod draw;
pub mod eval;
pub mod formulas;
pub mod plan;
pub mod plots;
pub mod ranges;
pub mod report;
pub mod scenario;
pub mod settle;
pub mod showcase;
pub mod simulate;
pub mod table;
pub mod trace;
pub mod workspace;

use std::path::Path;

use swingarm_codegen::Model;

/// Reads and validates a description, printing its warnings to stderr.
pub fn load(file: &Path) -> Result<Model, String> {
    let described = swingarm_codegen::load(file).map_err(|errors| errors.to_string())?;
    for warning in &described.warnings {
        eprintln!("{warning}");
    }
    Ok(described.model)
}

/// Pretty JSON with a final newline.
pub fn to_json(value: &impl serde::Serialize) -> Result<String, String> {
    serde_json::to_string_pretty(value)
        .map(|text| text + "\n")
        .map_err(|why| format!("error: {why}"))
}
