//! `swingarm inspect FILE.urdf`: the kinematic tree of a URDF — links with their masses,
//! joints with their types, axes and limits, the roots and the leaves — so that a user can
//! choose the chain's `--base` and `--tip`.

use std::fmt::Write as _;
use std::path::PathBuf;

use swingarm_codegen::describe::urdf::{self, Inspection};
use swingarm_codegen::{Diagnostic, Errors};

use crate::CliError;
use crate::files::Inputs;

/// `swingarm inspect`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct InspectArgs {
    /// The URDF file.
    pub file: PathBuf,
}

/// The deepest indentation printed: deeper links are printed at this depth (their
/// parent joints still say where they hang).
const MAX_INDENT: usize = 32;

/// Runs `inspect`: the tree as text.
pub fn run(args: &InspectArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    inputs.add(&args.file)?;
    let shown = args.file.display().to_string();
    let text =
        swingarm_codegen::describe::read_file(&args.file, &shown).map_err(|error| match error {
            Ok(refused) => refused,
            Err(error) => Errors::from(Diagnostic::whole_file(
                &shown,
                format!("cannot read the URDF: {error}"),
            )),
        })?;
    let inspection = urdf::inspect(&text).map_err(|problems| {
        let diagnostics = urdf::diagnostics(&problems, &shown, &text);
        Errors::new(diagnostics).unwrap_or_else(|| {
            Errors::from(Diagnostic::whole_file(&shown, "the URDF was rejected"))
        })
    })?;
    Ok(render(&inspection, &shown))
}

/// One line to print: a link, or the joint above a link.
enum Item {
    Link(usize, usize),
    Joint(usize, usize),
}

/// The tree as text: each joint under its parent link and above its child, indented by
/// depth; then the leaves with the moving joints a chain from the root to them has.
pub fn render(tree: &Inspection, shown: &str) -> String {
    let moving = tree.joints.iter().filter(|j| j.moving).count();
    let mut out = format!(
        "Robot {:?} ({shown}): {} links, {} joints, {moving} of them revolute or continuous\n\n",
        tree.robot,
        tree.links.len(),
        tree.joints.len()
    );
    let mut stack: Vec<Item> = tree.roots.iter().rev().map(|&l| Item::Link(l, 0)).collect();
    while let Some(item) = stack.pop() {
        match item {
            Item::Link(l, depth) => {
                let link = &tree.links[l];
                let mass = match link.mass {
                    Some(mass) => format!("{mass} kg"),
                    None => "no mass".to_owned(),
                };
                let _ = writeln!(out, "{}{} ({mass})", indent(depth), link.name);
                stack.extend(
                    link.children
                        .iter()
                        .rev()
                        .map(|&j| Item::Joint(j, depth + 1)),
                );
            }
            Item::Joint(j, depth) => {
                let joint = &tree.joints[j];
                let _ = writeln!(out, "{}{}", indent(depth), joint_line(tree, j));
                stack.push(Item::Link(joint.child, depth + 1));
            }
        }
    }
    out.push_str("\nLeaves (tips a chain may end at), with the revolute and continuous joints from the root:\n");
    for &(leaf, moving) in &tree.leaves {
        let _ = writeln!(out, "  {} ({moving})", tree.links[leaf].name);
    }
    out.push_str(
        "\nChoose a chain with --base LINK and --tip LINK (or `base`, `tip` in a TOML \
         description that points to this URDF).\n",
    );
    out
}

fn indent(depth: usize) -> String {
    "  ".repeat(depth.min(MAX_INDENT))
}

/// `└ joint1: revolute about (0, 0, 1), limits [-2.8973, 2.8973]`.
fn joint_line(tree: &Inspection, j: usize) -> String {
    let joint = &tree.joints[j];
    let mut line = format!("└ {}: {}", joint.name, joint.kind);
    if joint.kind != "fixed" {
        let [x, y, z] = joint.axis;
        let _ = write!(line, " about ({x}, {y}, {z})");
        if let Some((lower, upper)) = joint.limit {
            let _ = write!(line, ", limits [{lower}, {upper}]");
        }
        if !joint.moving && joint.kind != "prismatic" {
            line.push_str(" (mimics another joint)");
        }
    }
    line
}
