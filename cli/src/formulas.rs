//! `swingarm formulas`: each joint's swing angle and gradient as formulas, in text or
//! LaTeX, from the compiler's canonical trig form; for a description with run-time
//! parameters, the parameters as symbols where they enter (`--fixed`: the formulas at
//! the defaults, as the fixed-value entry points are derived).

use std::path::PathBuf;

use swingarm_codegen::Model;
use swingarm_codegen::formulas::{Style, formulas, parameterised};

use crate::args::DescriptionArgs;
use crate::error::joint_of;
use crate::files::Inputs;
use crate::{CliError, load};

/// `swingarm formulas`' arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct FormulasArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// Only this joint (numbered from 1).
    #[arg(long)]
    pub joint: Option<usize>,
    /// LaTeX instead of text.
    #[arg(long)]
    pub latex: bool,
    /// The formulas at the parameters' defaults (what the fixed-value entry points
    /// compute), with numbers in place of the run-time parameters' symbols.
    #[arg(long)]
    pub fixed: bool,
}

/// Which formulas of a description with run-time parameters are printed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Values {
    /// The parameters as symbols, with their names and defaults.
    Symbols,
    /// The defaults' numbers in their place.
    Defaults,
}

/// Runs `formulas`: the text to print.
pub fn run(args: &FormulasArgs) -> Result<String, CliError> {
    let model = load(&args.file, &args.chain, &mut Inputs::new())?;
    let values = if args.fixed {
        Values::Defaults
    } else {
        Values::Symbols
    };
    render_values(&model, args.joint, args.latex, values)
}

/// The formulas of `model`, of joint `joint` only (numbered from 1, as the user typed
/// it) or of every joint for `None`, in LaTeX when `latex` is set; its run-time
/// parameters as symbols.
///
/// A joint that does not exist is an error naming the valid range.
pub fn render(model: &Model, joint: Option<usize>, latex: bool) -> Result<String, CliError> {
    render_values(model, joint, latex, Values::Symbols)
}

/// [`render`] with the run-time parameters as `values` says.
pub fn render_values(
    model: &Model,
    joint: Option<usize>,
    latex: bool,
    values: Values,
) -> Result<String, CliError> {
    let joint = match joint {
        None => None,
        Some(j) => Some(joint_of(model, "--joint", j)? - 1),
    };
    let style = if latex { Style::Latex } else { Style::Text };
    match values {
        Values::Symbols => parameterised(model, joint, style),
        Values::Defaults => formulas(&model.at_defaults(), joint, style),
    }
    .map_err(|source| derive_error(model, source))
}

/// The error of an arm the compiler cannot derive.
pub fn derive_error(model: &Model, source: swingarm_codegen::DeriveError) -> CliError {
    CliError::Derive {
        robot: model.name.clone(),
        source,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joints_are_numbered_from_one() -> Result<(), CliError> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/planar3r.toml");
        let model = load(&path, &DescriptionArgs::default(), &mut Inputs::new())?;
        let first = render(&model, Some(1), false)?;
        assert!(first.contains("\nJoint 1\n") && !first.contains("Joint 2"));
        assert!(render(&model, None, true)?.contains("\\operatorname{Atan2}"));
        for wrong in [0, 4] {
            assert_eq!(
                render(&model, Some(wrong), false).map_err(|e| e.to_string()),
                Err(format!(
                    "--joint {wrong} is not a joint of Planar3R: give a joint from 1 to 3"
                ))
            );
        }
        Ok(())
    }
}
