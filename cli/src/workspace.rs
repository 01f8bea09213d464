//! `swingarm workspace`: the guaranteed post-failure workspaces of a planar arm (Sec. 6.1.1,
//! Fig. 4) — areas per joint and for any joint, JSON, and the figure as SVG.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::workspace::{Kind, WorkspaceOptions, workspaces};
use swingarm_bridge::{WithDof, reference, with_dof};
use swingarm_codegen::Model;

use crate::args::DescriptionArgs;
use crate::draw::{self, DrawError};
use crate::files::{Inputs, Outputs};
use crate::{CliError, figure, json_or_text, load};

/// The areas of one kind of failure.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KindAreas {
    /// The intersection over joints: what survives any single failure (m²).
    pub any: f64,
    /// One per joint, base to hand (m²).
    pub per_joint: Vec<f64>,
}

/// What `workspace` computed; serialised, the `--json` output.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorkspaceReport {
    /// The arm's name.
    pub robot: String,
    /// The joint swings freely.
    pub free_swinging: KindAreas,
    /// The joint is stuck at an unknown value.
    pub locking: KindAreas,
    /// The brake can lock the joint anywhere in `K_i`.
    pub switching: KindAreas,
    /// The figure (Fig. 4), when asked for.
    #[serde(skip)]
    pub svg: Option<Result<String, DrawError>>,
}

/// `swingarm workspace`'s arguments.
#[derive(Clone, Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct WorkspaceArgs {
    /// `workspace merge`: shards' results assembled.
    #[command(subcommand)]
    pub command: Option<WorkspaceCommand>,
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    #[arg(required = true)]
    pub file: Option<PathBuf>,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also draw the regions as SVG (like Fig. 4; planar arms).
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
    /// The voxel lattice's step (m, 0.005 to 2; default 0.2): the spatial computation,
    /// volumes (a planar arm: its section z = 0, areas). Spatial arms always use it.
    #[arg(long, allow_hyphen_values = true, value_name = "H", value_parser = crate::spatial::voxel, conflicts_with = "svg")]
    pub voxel: Option<f64>,
    /// With the voxel lattice: also at H/2 and H/4, with an error estimate.
    #[arg(long, conflicts_with = "svg")]
    pub convergence: bool,
    /// With the voxel lattice: write each region's voxel centres as a PLY point cloud
    /// into this folder, one file per mode and joint (`locking-joint2.ply`, `switching-any.ply`).
    #[arg(long, value_name = "DIR", conflicts_with = "svg")]
    pub ply: Option<PathBuf>,
    /// With the voxel lattice: draw the regions cut by the planes x–y, x–z and y–z (only
    /// x–y for a planar arm) as SVG into this folder, one figure per plane
    /// (`slice-xy.svg`), a panel per mode and joint.
    #[arg(long, value_name = "DIR", conflicts_with = "svg")]
    pub slices: Option<PathBuf>,
    /// Where the slices cut, x,y or x,y,z in frame 0, metres (default the base, 0,0,0).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y[,Z]", value_parser = crate::args::point, requires = "slices")]
    pub through: Option<crate::args::Point>,
    /// Compute only shard K of N (by joint and lock value) and write its results to
    /// `--output`; `swingarm workspace merge` assembles the shards.
    #[arg(long, value_name = "K/N", value_parser = crate::shard::shard, requires = "output", conflicts_with_all = ["svg", "convergence", "ply", "slices", "json"])]
    pub shard: Option<crate::shard::Shard>,
    /// The shard file `--shard` writes.
    #[arg(short, long, value_name = "FILE", requires = "shard")]
    pub output: Option<PathBuf>,
    /// With the voxel lattice: keep each finished unit of the computation in this folder,
    /// and reuse those already there, so an interrupted run resumes where it stopped.
    #[arg(long, value_name = "DIR", conflicts_with = "svg")]
    pub work: Option<PathBuf>,
}

/// `swingarm workspace`'s subcommands.
#[derive(Clone, Debug, clap::Subcommand)]
pub enum WorkspaceCommand {
    /// Assemble the shards of one spatial computation (`workspace --shard K/N -o FILE`)
    /// into its result, exactly that of the unsharded run.
    Merge(Box<MergeArgs>),
}

/// `swingarm workspace merge`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct MergeArgs {
    /// The robot description the shards were computed for.
    pub file: PathBuf,
    /// The shard files, every shard of the computation once.
    #[arg(required = true, value_name = "SHARD")]
    pub shards: Vec<PathBuf>,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Write each region's voxel centres as PLY into this folder.
    #[arg(long, value_name = "DIR")]
    pub ply: Option<PathBuf>,
    /// Draw the regions' slices as SVG into this folder.
    #[arg(long, value_name = "DIR")]
    pub slices: Option<PathBuf>,
    /// Where the slices cut, x,y or x,y,z (m).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y[,Z]", value_parser = crate::args::point, requires = "slices")]
    pub through: Option<crate::args::Point>,
}

/// Runs `workspace`, writing `--svg`: the text or JSON to print.
pub fn run(args: &WorkspaceArgs) -> Result<String, CliError> {
    let file = match (&args.command, &args.file) {
        (Some(WorkspaceCommand::Merge(merge)), _) => return crate::spatial::merge(merge),
        (None, Some(file)) => file,
        (None, None) => return Err(CliError::Internal("workspace without a description")),
    };
    let mut inputs = Inputs::new();
    let model = load(file, &args.chain, &mut inputs)?;
    let voxels = args.voxel.is_some()
        || args.convergence
        || args.ply.is_some()
        || args.slices.is_some()
        || args.shard.is_some()
        || args.work.is_some();
    if voxels || !crate::spatial::planar(&model)? {
        return crate::spatial::run(&model, args, &inputs);
    }
    let svg = match &args.svg {
        Some(path) => Some(Outputs::new(&inputs).file("--svg", path)?),
        None => None,
    };
    let report = compute(&model, svg.is_some())?;
    if let (Some(output), Some(figure)) = (&svg, &report.svg) {
        draw::write_svg(figure.clone(), output)?;
    }
    json_or_text(args.json, &report, render_text)
}

/// The computation, once the joint count is a const generic.
struct Job<'a> {
    model: &'a Model,
    draw: bool,
}

impl WithDof for Job<'_> {
    type Output = Result<WorkspaceReport, CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let arm = reference::<N>(self.model).ok_or_else(|| CliError::too_many(self.model))?;
        let regions = workspaces(&arm, &WorkspaceOptions::default()).map_err(|source| {
            CliError::Workspace {
                robot: self.model.name.clone(),
                source,
            }
        })?;
        let areas = |kind: Kind| {
            let w = regions.get(kind);
            KindAreas {
                any: w.any.area,
                per_joint: w.joints.iter().map(|r| r.area).collect(),
            }
        };
        Ok(WorkspaceReport {
            robot: self.model.name.clone(),
            free_swinging: areas(Kind::FreeSwinging),
            locking: areas(Kind::Locking),
            switching: areas(Kind::Switching),
            svg: self
                .draw
                .then(|| figure::workspaces(&self.model.name, &regions)),
        })
    }
}

/// The workspaces of `model` (a planar arm; a spatial one is a clear error).
pub fn compute(model: &Model, draw: bool) -> Result<WorkspaceReport, CliError> {
    with_dof(model.dof(), Job { model, draw }).unwrap_or_else(|| Err(CliError::too_many(model)))
}

/// The text report, like the Fig. 4 caption.
pub fn render_text(report: &WorkspaceReport) -> String {
    let mut out = format!(
        "{}: guaranteed post-failure workspaces (m²), Fig. 4\n\n",
        report.robot
    );
    let joints = report.locking.per_joint.len();
    let _ = write!(out, "{:<15}", "failure");
    for j in 1..=joints {
        let _ = write!(out, "{:>10}", format!("joint {j}"));
    }
    let _ = writeln!(out, "{:>10}", "any");
    for (name, areas) in [
        ("free-swinging", &report.free_swinging),
        ("locking", &report.locking),
        ("switching", &report.switching),
    ] {
        let _ = write!(out, "{name:<15}");
        for a in &areas.per_joint {
            let _ = write!(out, "{a:>10.3}");
        }
        let _ = writeln!(out, "{:>10.3}", areas.any);
    }
    out
}
