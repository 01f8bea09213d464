//! `swingarm compile`: a description to a formatted Rust source file.

use std::path::Path;

/// The source file for the description at `file`; written to `output` when given (the
/// header's regeneration command names both as the user wrote them), else returned.
/// With `stats`, the line count and each entry point's operation counts go to stderr.
pub fn compile(file: &Path, output: Option<&Path>, stats: bool) -> Result<String, String> {
    let described = swingarm_codegen::load(file).map_err(|errors| errors.to_string())?;
    for warning in &described.warnings {
        eprintln!("{warning}");
    }
    let source = file.display().to_string();
    let command = match output {
        Some(out) => format!("cargo swingarm compile {source} -o {}", out.display()),
        None => format!("cargo swingarm compile {source}"),
    };
    let model = &described.model;
    let derivation = swingarm_codegen::derive(model)
        .map_err(|e| format!("error: {source}: {}: {e}", model.name))?;
    let text = swingarm_codegen::emit::source_file(&derivation, &source, &command)
        .map_err(|e| format!("error: {e}"))?;
    if stats {
        eprintln!("{}: {} lines of Rust", source, text.lines().count());
        eprintln!(
            "{:<22} {:>12} {:>12} {:>12}",
            "entry point", "as trees", "shared", "after CSE"
        );
        for entry in derivation.statistics() {
            let ops = entry.operations;
            let tree = ops.tree.map_or_else(|| "-".to_string(), |t| t.to_string());
            eprintln!(
                "{:<22} {:>12} {:>12} {:>12}",
                entry.name, tree, ops.shared, ops.emitted
            );
        }
    }
    match output {
        Some(out) => {
            std::fs::write(out, &text)
                .map_err(|why| format!("error: cannot write {}: {why}", out.display()))?;
            Ok(String::new())
        }
        None => Ok(text),
    }
}
