//! `swingarm compile`: a description to a formatted Rust source file.

use std::path::PathBuf;

use crate::args::DescriptionArgs;
use crate::files::{Inputs, Outputs};
use crate::{CliError, load, note};

/// `swingarm compile`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct CompileArgs {
    /// The robot description (D-H TOML, TOML pointer or URDF).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// Where to write the source file (standard output if absent).
    #[arg(short, long, value_name = "OUT.rs")]
    pub output: Option<PathBuf>,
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
