//! `swingarm compile`: a description to a formatted Rust source file, or with
//! `--lang c` to a C99 header and source file in a folder.

use std::path::{Path, PathBuf};

use crate::args::DescriptionArgs;
use crate::files::{Folder, Inputs, Outputs};
use crate::{CliError, load, note};

/// The language `swingarm compile` prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Lang {
    /// One Rust source file implementing the runtime's traits.
    #[default]
    Rust,
    /// `DIR/<name>.h` and `DIR/<name>.c`: C99 needing `<math.h>` only.
    C,
}

/// `swingarm compile`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct CompileArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// Where to write the source file (standard output if absent); with `--lang c`, the
    /// folder the header and source file are written to (required).
    #[arg(short, long, value_name = "OUT.rs|DIR", required_if_eq("lang", "c"))]
    pub output: Option<PathBuf>,
    /// The language to print: `rust`, or `c` for `DIR/<name>.h` and `DIR/<name>.c`.
    #[arg(long, value_enum, default_value_t = Lang::Rust)]
    pub lang: Lang,
    /// Print the line count and each entry point's operation counts to stderr.
    #[arg(long)]
    pub stats: bool,
}

/// The source file for the description `args.file`; written to `args.output` when given
/// (the header's regeneration command names both as the user wrote them), else returned.
/// With `args.stats`, the line count and each entry point's operation counts go to stderr.
pub fn run(args: &CompileArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(&args.file, &args.chain, &mut inputs)?;
    if let (Lang::C, Some(dir)) = (args.lang, &args.output) {
        return run_c(args, &model, &inputs, dir);
    }
    let output = match &args.output {
        Some(path) => Some(Outputs::new(&inputs).file("-o", path)?),
        None => None,
    };
    let source = args.file.display().to_string();
    let command = match &args.output {
        Some(out) => format!("cargo swingarm compile {source} -o {}", out.display()),
        None => format!("cargo swingarm compile {source}"),
    };
    let derivation = swingarm_codegen::derive(&model).map_err(|source| CliError::Derive {
        robot: model.name.clone(),
        source,
    })?;
    within_precision(&derivation);
    let text = swingarm_codegen::emit::source_file(&derivation, &source, &command)?;
    if args.stats {
        note(format_args!(
            "{}: {} lines of Rust",
            source,
            text.lines().count()
        ));
        note(format_args!(
            "{:<22} {:>12} {:>12} {:>12}",
            "entry point", "as trees", "shared", "after CSE"
        ));
        for entry in derivation.statistics() {
            let ops = entry.operations;
            let tree = ops.tree.map_or_else(|| "-".to_string(), |t| t.to_string());
            note(format_args!(
                "{:<22} {:>12} {:>12} {:>12}",
                entry.name, tree, ops.shared, ops.emitted
            ));
        }
    }
    match output {
        Some(output) => {
            output.write(text.as_bytes())?;
            note(format_args!("wrote {}", output.path().display()));
            Ok(String::new())
        }
        None => Ok(text),
    }
}

/// Names, on stderr, each joint compiled as degenerate to within the description's
/// precision (its code answers "axis-aligned" at every configuration).
fn within_precision(derivation: &swingarm_codegen::derive::Derivation) {
    for facts in derivation.facts() {
        if facts.within_precision.is_some()
            && let Some(why) = facts.degeneracy()
        {
            note(format_args!(
                "joint {}: degenerate {why}; compiled so (θ̂_{} ≡ 0, Eq. 7)",
                facts.joint + 1,
                facts.joint + 1
            ));
        }
    }
}

/// `--lang c`: the header and the source file, planned in `dir` (created when missing)
/// before anything is derived and written together.
fn run_c(
    args: &CompileArgs,
    model: &swingarm_codegen::Model,
    inputs: &Inputs,
    dir: &Path,
) -> Result<String, CliError> {
    let mut outputs = Outputs::new(inputs);
    outputs.folder("-o", dir)?;
    let stem = swingarm_codegen::c::stem(model);
    let names = [format!("{stem}.h"), format!("{stem}.c")];
    let mut folder = Folder::plan(&mut outputs, "-o", dir, &names)?;
    let source = args.file.display().to_string();
    let command = format!(
        "cargo swingarm compile {source} --lang c -o {}",
        dir.display()
    );
    let derivation = swingarm_codegen::derive(model).map_err(|source| CliError::Derive {
        robot: model.name.clone(),
        source,
    })?;
    within_precision(&derivation);
    let files = swingarm_codegen::c::files(&derivation, &source, &command);
    if args.stats {
        note(format_args!(
            "{}: {} lines of C ({} in the header)",
            source,
            files.header.lines().count() + files.source.lines().count(),
            files.header.lines().count()
        ));
    }
    folder.put(&names[0], files.header)?;
    folder.put(&names[1], files.source)?;
    folder.write()?;
    for name in &names {
        note(format_args!("wrote {}", folder.path(name).display()));
    }
    Ok(String::new())
}
