//! `swingarm workspace` for spatial arms (issue 22): post-failure volumes on a voxel
//! lattice per mode and joint and for any joint, the volumes at a few lock values, a
//! convergence table at `h`, `h/2`, `h/4`, and the regions as PLY point clouds.

use std::fmt::Write as _;

use serde::Serialize;
use swingarm::Arm;
use swingarm::workspace::Kind;
use swingarm::workspace::spatial::{
    Convergence, Measures, SpatialOptions, SpatialWorkspaces, Voxels, is_planar, spatial_workspaces,
};
use swingarm_bridge::{WithDof, reference, with_dof};
use swingarm_codegen::Model;

use crate::args::{EntryError, ValueError};
use crate::files::{Folder, Inputs, Outputs};
use crate::workspace::{KindAreas, WorkspaceArgs};
use crate::{CliError, json_or_text, note};

/// The default voxel (m): coarse enough that a seven-joint arm takes seconds.
pub const DEFAULT_VOXEL: f64 = 0.2;

/// The voxel sizes accepted (m).
pub const VOXELS: (f64, f64) = (0.005, 2.0);

/// `--voxel`: metres within [`VOXELS`].
pub fn voxel(text: &str) -> Result<f64, ValueError> {
    let (lower, upper) = VOXELS;
    let unit = "m";
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && (lower..=upper).contains(&v) => Ok(v),
        Ok(value) if value.is_finite() => Err(ValueError::Single(EntryError::Outside {
            value,
            lower,
            upper,
            unit,
        })),
        _ => Err(ValueError::Single(EntryError::NotANumber {
            lower,
            upper,
            unit,
        })),
    }
}

/// One lock value's region.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LockReport {
    /// The lock value (rad).
    pub at: f64,
    /// The region's volume (m³; m² for a section).
    pub measure: f64,
}

/// One failed joint's details.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JointReport {
    /// From 1.
    pub joint: usize,
    /// The lock values the locking intersection runs over (rad).
    pub lock_range: [f64; 2],
    /// Lock values sampled for it.
    pub locks: usize,
    /// Its erosion radius (m).
    pub margin: f64,
    /// Voxels reached at every sampled lock value, before the erosion.
    pub sampled_voxels: usize,
    /// The region locked at a few lock values.
    pub per_lock: Vec<LockReport>,
    /// K_i's segments (rad).
    pub k_segments: Vec<[f64; 2]>,
}

/// One resolution of the convergence table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RowReport {
    /// The voxel (m).
    pub voxel: f64,
    /// Free-swinging.
    pub free_swinging: KindAreas,
    /// Locking.
    pub locking: KindAreas,
    /// Switching.
    pub switching: KindAreas,
}

impl RowReport {
    fn of(m: &Measures) -> RowReport {
        let kind = |k: Kind| KindAreas {
            any: m.any[k as usize],
            per_joint: m.joints[k as usize].clone(),
        };
        RowReport {
            voxel: m.voxel,
            free_swinging: kind(Kind::FreeSwinging),
            locking: kind(Kind::Locking),
            switching: kind(Kind::Switching),
        }
    }
}

/// The convergence table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConvergenceReport {
    /// `h`, `h/2`, `h/4`.
    pub rows: Vec<RowReport>,
    /// The estimated error of the finest row, `|V(h/4) − V(h/2)|`.
    pub error: RowReport,
}

/// What `workspace` computed for a spatial arm; serialised, the `--json` output.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpatialReport {
    /// The arm's name.
    pub robot: String,
    /// The voxel side (m).
    pub voxel: f64,
    /// Whether these are sections `z = 0` (areas) rather than volumes.
    pub section: bool,
    /// `m³`, or `m²` for a section.
    pub unit: &'static str,
    /// Free-swinging: any joint and per joint.
    pub free_swinging: KindAreas,
    /// Locking (guaranteed over every lock value).
    pub locking: KindAreas,
    /// Switching.
    pub switching: KindAreas,
    /// Per joint: lock values, margins, K_i.
    pub joints: Vec<JointReport>,
    /// With `--convergence`, else null.
    pub convergence: Option<ConvergenceReport>,
}

/// Whether `model` is a planar arm the raster code of Fig. 4 answers.
pub fn planar(model: &Model) -> Result<bool, CliError> {
    struct Check<'a>(&'a Model);
    impl WithDof for Check<'_> {
        type Output = Option<bool>;
        fn run<const N: usize>(self) -> Option<bool> {
            Some(is_planar(reference::<N>(self.0)?.chain()))
        }
    }
    with_dof(model.dof(), Check(model))
        .flatten()
        .ok_or_else(|| CliError::too_many(model))
}

/// Runs `workspace` on the voxel lattice, writing `--ply`: the text or JSON to print.
pub fn run(model: &Model, args: &WorkspaceArgs, inputs: &Inputs) -> Result<String, CliError> {
    let mut outputs = Outputs::new(inputs);
    let section = planar(model)?;
    let voxel = args.voxel.unwrap_or(DEFAULT_VOXEL);
    let names = ply_names(model.dof());
    let mut folder = match &args.ply {
        Some(dir) => {
            outputs.folder_without_inputs("--ply", dir)?;
            Some(Folder::plan(&mut outputs, "--ply", dir, &names)?)
        }
        None => None,
    };
    let (report, found) = compute(model, voxel, section, args.convergence)?;
    if let (Some(folder), Some(dir)) = (&mut folder, &args.ply) {
        for (name, voxels) in names.iter().zip(regions(&found)) {
            folder.put(name, ply(&model.name, name, voxels))?;
        }
        folder.write()?;
        note(format!(
            "wrote {} PLY files to {}",
            names.len(),
            dir.display()
        ));
    }
    json_or_text(args.json, &report, render_text)
}

/// The regions of `model` on voxels of side `voxel` (sections `z = 0` when `section`),
/// with the convergence table when asked: the report and the regions.
pub fn compute(
    model: &Model,
    voxel: f64,
    section: bool,
    convergence: bool,
) -> Result<(SpatialReport, SpatialWorkspaces), CliError> {
    let job = Job {
        model,
        voxel,
        section,
        convergence,
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(model)))
}

/// The PLY files: each kind per joint, then for any joint.
fn ply_names(dof: usize) -> Vec<String> {
    Kind::ALL
        .iter()
        .flat_map(|kind| {
            (1..=dof)
                .map(move |j| format!("{kind}-joint{j}.ply"))
                .chain(std::iter::once(format!("{kind}-any.ply")))
        })
        .collect()
}

/// The regions in the order of [`ply_names`].
fn regions(found: &SpatialWorkspaces) -> Vec<&Voxels> {
    Kind::ALL
        .iter()
        .flat_map(|&kind| {
            found
                .joints
                .iter()
                .map(move |j| j.get(kind))
                .chain(std::iter::once(found.any(kind)))
        })
        .collect()
}

/// An ASCII PLY point cloud of the voxel centres (m), which 3-D viewers open.
pub fn ply(robot: &str, name: &str, voxels: &Voxels) -> String {
    let mut out = format!(
        "ply\nformat ascii 1.0\ncomment {robot} {} voxel centres, {} m voxels\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
        name.trim_end_matches(".ply"),
        voxels.cell,
        voxels.count()
    );
    for cell in voxels.cells() {
        let [x, y, z] = voxels.centre(cell);
        let _ = writeln!(out, "{x:.6} {y:.6} {z:.6}");
    }
    out
}

/// The computation, once the joint count is a const generic.
struct Job<'a> {
    model: &'a Model,
    voxel: f64,
    section: bool,
    convergence: bool,
}

impl WithDof for Job<'_> {
    type Output = Result<(SpatialReport, SpatialWorkspaces), CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let arm = reference::<N>(self.model).ok_or_else(|| CliError::too_many(self.model))?;
        let failed = |source| CliError::Workspace {
            robot: self.model.name.clone(),
            source,
        };
        let at = |voxel: f64| SpatialOptions {
            voxel,
            section: self.section,
            ..SpatialOptions::default()
        };
        let found = spatial_workspaces(&arm, &at(self.voxel)).map_err(failed)?;
        let convergence = if self.convergence {
            let mut rows = vec![Measures::of(&found)];
            for level in 1..3 {
                let finer = at(self.voxel / f64::from(1u32 << level));
                rows.push(Measures::of(
                    &spatial_workspaces(&arm, &finer).map_err(failed)?,
                ));
            }
            Convergence::from_rows(rows).map(|table| ConvergenceReport {
                rows: table.rows.iter().map(RowReport::of).collect(),
                error: RowReport::of(&table.error),
            })
        } else {
            None
        };
        Ok((report(&self.model.name, &found, convergence), found))
    }
}

fn report(
    robot: &str,
    found: &SpatialWorkspaces,
    convergence: Option<ConvergenceReport>,
) -> SpatialReport {
    let row = RowReport::of(&Measures::of(found));
    SpatialReport {
        robot: robot.to_owned(),
        voxel: found.voxel,
        section: found.section,
        unit: if found.section { "m²" } else { "m³" },
        free_swinging: row.free_swinging,
        locking: row.locking,
        switching: row.switching,
        joints: found
            .joints
            .iter()
            .map(|j| JointReport {
                joint: j.joint,
                lock_range: [j.lock_range.0, j.lock_range.1],
                locks: j.locks,
                margin: j.margin,
                sampled_voxels: j.sampled,
                per_lock: j
                    .per_lock
                    .iter()
                    .map(|l| LockReport {
                        at: l.at,
                        measure: l.measure,
                    })
                    .collect(),
                k_segments: j.segments.iter().map(|&(a, b)| [a, b]).collect(),
            })
            .collect(),
        convergence,
    }
}

/// One table of measures: a row per kind, a column per joint and for any joint.
fn table(out: &mut String, label: &str, row: &RowReport, digits: usize) {
    let joints = row.locking.per_joint.len();
    let _ = write!(out, "{label:<15}");
    for j in 1..=joints {
        let _ = write!(out, "{:>9}", format!("joint {j}"));
    }
    let _ = writeln!(out, "{:>9}", "any");
    for (name, areas) in [
        ("free-swinging", &row.free_swinging),
        ("locking", &row.locking),
        ("switching", &row.switching),
    ] {
        let _ = write!(out, "{name:<15}");
        for a in &areas.per_joint {
            let _ = write!(out, "{a:>9.digits$}");
        }
        let _ = writeln!(out, "{:>9.digits$}", areas.any);
    }
}

/// The text report.
pub fn render_text(report: &SpatialReport) -> String {
    let what = if report.section {
        "sections z = 0"
    } else {
        "volumes"
    };
    let mut out = format!(
        "{}: post-failure workspaces, {what} ({}), {} m voxels; every voxel's centre reached by a witness configuration\n\n",
        report.robot, report.unit, report.voxel
    );
    let row = RowReport {
        voxel: report.voxel,
        free_swinging: report.free_swinging.clone(),
        locking: report.locking.clone(),
        switching: report.switching.clone(),
    };
    table(&mut out, "failure", &row, 3);
    let _ = writeln!(
        out,
        "\nlocked at one value ({}), and the locking intersection:",
        report.unit
    );
    for j in &report.joints {
        let values: Vec<String> = j
            .per_lock
            .iter()
            .map(|l| format!("{:.3} at {:.2}", l.measure, l.at))
            .collect();
        let _ = writeln!(
            out,
            "  joint {}: {}; {} lock values over [{:.4}, {:.4}], {} voxels at all, eroded {:.3} m",
            j.joint,
            values.join(", "),
            j.locks,
            j.lock_range[0],
            j.lock_range[1],
            j.sampled_voxels,
            j.margin
        );
    }
    if let Some(c) = &report.convergence {
        let _ = writeln!(out, "\nconvergence ({}):", report.unit);
        for row in &c.rows {
            out.push('\n');
            table(&mut out, &format!("h = {} m", row.voxel), row, 3);
        }
        out.push('\n');
        table(&mut out, "error estimate", &c.error, 3);
    }
    out
}
