//! `swingarm workspace` for spatial arms (issue 22): post-failure volumes on a voxel
//! lattice per mode and joint and for any joint, the volumes at a few lock values, a
//! convergence table at `h`, `h/2`, `h/4`, and the regions as PLY point clouds.

use std::fmt::Write as _;
use std::path::Path;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use swingarm::Arm;
use swingarm::workspace::Kind;
use swingarm::workspace::spatial::{
    Convergence, Measures, Plan, SpatialOptions, SpatialWorkspaces, UnitResult, Voxels, is_planar,
};
use swingarm_bridge::{WithDof, batch_reference, reference, with_dof};
use swingarm_codegen::Model;

use crate::args::{EntryError, ValueError};
use crate::error::ArgumentError;
use crate::files::{Folder, Inputs, Outputs};
use crate::shard::{self, Shard, UnitFile, Work};
use crate::slices::{self, Cut, Plane};
use crate::workspace::{KindAreas, MergeArgs, WorkspaceArgs};
use crate::{CliError, draw, json_or_text, note};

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
    /// The estimated error of the finest row: `|V(h/4) − V(h/2)|`, or more where the
    /// changes shrink slower than by half; null where they do not shrink (not converged).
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

/// What to do with the regions once computed: print them as JSON or text, write PLY
/// point clouds, draw slices.
struct Pictures<'a> {
    json: bool,
    ply: Option<&'a Path>,
    slices: Option<&'a Path>,
    through: [f64; 3],
}

/// The pictures' folders, planned before anything is computed.
struct Planned {
    ply: Option<Folder>,
    slices: Option<Folder>,
}

impl Pictures<'_> {
    /// Checks and plans every file the pictures write.
    fn plan(
        &self,
        outputs: &mut Outputs<'_>,
        dof: usize,
        section: bool,
    ) -> Result<Planned, CliError> {
        let mut folder = |argument: &'static str, dir: Option<&Path>, names: &[String]| {
            dir.map(|dir| -> Result<Folder, CliError> {
                outputs.folder_without_inputs(argument, dir)?;
                Ok(Folder::plan(outputs, argument, dir, names)?)
            })
            .transpose()
        };
        let slices: Vec<String> = Plane::of(section)
            .iter()
            .map(|p| p.file().to_owned())
            .collect();
        Ok(Planned {
            ply: folder("--ply", self.ply, &ply_names(dof))?,
            slices: folder("--slices", self.slices, &slices)?,
        })
    }

    /// Writes the planned files of `found`, then the text or JSON to print.
    fn finish(
        &self,
        planned: Planned,
        robot: &str,
        report: &SpatialReport,
        found: &SpatialWorkspaces,
    ) -> Result<String, CliError> {
        if let (Some(mut folder), Some(dir)) = (planned.ply, self.ply) {
            let names = ply_names(found.joints.len());
            for (name, voxels) in names.iter().zip(regions(found)) {
                folder.put(name, ply(robot, name, voxels))?;
            }
            folder.write()?;
            note(format!(
                "wrote {} PLY files to {}",
                names.len(),
                dir.display()
            ));
        }
        if let (Some(mut folder), Some(dir)) = (planned.slices, self.slices) {
            let Some(cut) = Cut::nearest(found.any(Kind::Locking), self.through) else {
                let [x, y, z] = self.through;
                let edge = found.any(Kind::Locking).half() as f64 * found.voxel;
                return Err(ArgumentError::Refused {
                    argument: "--through",
                    message: format!(
                        "{x},{y},{z} is beyond the voxels, which reach {edge} m from the base along each axis; give a point within them"
                    ),
                }
                .into());
            };
            for plane in Plane::of(found.section) {
                let path = folder.path(plane.file());
                let svg = draw::drawn(
                    slices::figure(robot, found, *plane, &cut),
                    "--slices",
                    &path,
                )?;
                folder.put(plane.file(), svg)?;
            }
            folder.write()?;
            note(format!("wrote the slices to {}", dir.display()));
        }
        json_or_text(self.json, report, render_text)
    }
}

/// Runs `workspace` on the voxel lattice, writing `--ply`, `--slices`, `--work` and the
/// shard file: the text or JSON to print.
pub fn run(model: &Model, args: &WorkspaceArgs, inputs: &Inputs) -> Result<String, CliError> {
    let mut read = inputs.clone();
    let mut outputs = Outputs::new(inputs);
    let section = planar(model)?;
    let voxel = args.voxel.unwrap_or(DEFAULT_VOXEL);
    let pictures = Pictures {
        json: args.json,
        ply: args.ply.as_deref(),
        slices: args.slices.as_deref(),
        through: args.through.map_or([0.0; 3], |p| p.0),
    };
    let planned = pictures.plan(&mut outputs, model.dof(), section)?;
    let shard_file = match (&args.shard, &args.output) {
        (Some(_), Some(path)) => Some(outputs.file("--output", path)?),
        _ => None,
    };
    if let Some(dir) = &args.work {
        outputs.folder_without_inputs("--work", dir)?;
    }
    let job = Job {
        model,
        voxel,
        section,
        convergence: args.convergence,
        shard: args.shard,
        work: args.work.as_deref(),
        inputs: &mut read,
    };
    match with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(model)))? {
        Outcome::Shard { text, units, of } => {
            let (Some(output), Some(shard)) = (shard_file, args.shard) else {
                return Err(CliError::Internal("a shard without its file"));
            };
            output.write(text.as_bytes())?;
            note(format!("wrote {}", output.path().display()));
            Ok(format!(
                "{}: shard {}/{} of the spatial workspaces on {voxel} m voxels, {units} of {of} units\n",
                model.name, shard.k, shard.of
            ))
        }
        Outcome::Found(found) => pictures.finish(planned, &model.name, &found.0, &found.1),
    }
}

/// `workspace merge`: the shards' results assembled, printed and drawn as the unsharded
/// run would.
pub fn merge(args: &MergeArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = crate::load(&args.file, &args.chain, &mut inputs)?;
    let mut files = Vec::with_capacity(args.shards.len());
    for path in &args.shards {
        files.push((path.clone(), shard::read(&mut inputs, path)?));
    }
    let mut outputs = Outputs::new(&inputs);
    let pictures = Pictures {
        json: args.json,
        ply: args.ply.as_deref(),
        slices: args.slices.as_deref(),
        through: args.through.map_or([0.0; 3], |p| p.0),
    };
    let section = files.first().is_some_and(|(_, f)| f.section);
    let planned = pictures.plan(&mut outputs, model.dof(), section)?;
    let job = Merge {
        model: &model,
        files,
    };
    let (report, found) =
        with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(&model)))?;
    pictures.finish(planned, &model.name, &report, &found)
}

/// The regions of `model` on voxels of side `voxel` (sections `z = 0` when `section`),
/// with the convergence table when asked: the report and the regions.
pub fn compute(
    model: &Model,
    voxel: f64,
    section: bool,
    convergence: bool,
) -> Result<(SpatialReport, SpatialWorkspaces), CliError> {
    let mut inputs = Inputs::new();
    let job = Job {
        model,
        voxel,
        section,
        convergence,
        shard: None,
        work: None,
        inputs: &mut inputs,
    };
    match with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(model)))? {
        Outcome::Found(found) => Ok(*found),
        Outcome::Shard { .. } => Err(CliError::Internal("a shard computed unasked")),
    }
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

/// What a computation gives: the whole result, or one shard's unit file.
enum Outcome {
    Found(Box<(SpatialReport, SpatialWorkspaces)>),
    Shard {
        /// The shard file's text.
        text: String,
        /// Units it holds.
        units: usize,
        /// Of how many.
        of: usize,
    },
}

/// The computation, once the joint count is a const generic.
struct Job<'a> {
    model: &'a Model,
    voxel: f64,
    section: bool,
    convergence: bool,
    shard: Option<Shard>,
    work: Option<&'a Path>,
    inputs: &'a mut Inputs,
}

impl WithDof for Job<'_> {
    type Output = Result<Outcome, CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let model = self.model;
        let arm = batch_reference::<N>(model).ok_or_else(|| CliError::too_many(model))?;
        let failed = |source| CliError::Workspace {
            robot: model.name.clone(),
            source,
        };
        let at = |voxel: f64| SpatialOptions {
            voxel,
            section: self.section,
            ..SpatialOptions::default()
        };
        let plan = Plan::new(&arm, &at(self.voxel)).map_err(failed)?;
        let every: Vec<usize> = (0..plan.units().len()).collect();
        let indices = match self.shard {
            Some(s) => plan.shard(s.k - 1, s.of),
            None => every,
        };
        let label = format!("{} m voxels", self.voxel);
        let results = execute(&model.name, &plan, &indices, self.work, self.inputs, &label)?;
        if let Some(s) = self.shard {
            let mut header = shard::header(&model.name, &plan);
            header.shard = Some([s.k, s.of]);
            return Ok(Outcome::Shard {
                text: shard::text(header, &results)?,
                units: indices.len(),
                of: plan.units().len(),
            });
        }
        let found = plan.assemble(results).map_err(|e| failed(e.into()))?;
        let convergence = if self.convergence {
            let mut rows = vec![Measures::of(&found)];
            for level in 1..3 {
                let voxel = self.voxel / f64::from(1u32 << level);
                let finer = Plan::new(&arm, &at(voxel)).map_err(failed)?;
                let all: Vec<usize> = (0..finer.units().len()).collect();
                let label = format!("{voxel} m voxels");
                let results = execute(&model.name, &finer, &all, self.work, self.inputs, &label)?;
                rows.push(Measures::of(
                    &finer.assemble(results).map_err(|e| failed(e.into()))?,
                ));
            }
            Convergence::from_rows(rows).map(|table| ConvergenceReport {
                rows: table.rows.iter().map(RowReport::of).collect(),
                error: RowReport::of(&table.error),
            })
        } else {
            None
        };
        Ok(Outcome::Found(Box::new((
            report(&model.name, &found, convergence),
            found,
        ))))
    }
}

/// Runs the units `indices` of `plan` on all cores with a progress bar (on stderr, when
/// it is a terminal), first taking those a work folder holds and keeping there each one
/// finished.
fn execute<A, const N: usize>(
    robot: &str,
    plan: &Plan<'_, A, N>,
    indices: &[usize],
    work: Option<&Path>,
    inputs: &mut Inputs,
    label: &str,
) -> Result<Vec<UnitResult>, CliError>
where
    A: swingarm::failure::FailureKinematics<N> + Sync,
{
    let (work, mut done) = match work {
        Some(dir) => {
            let (work, done) = Work::open(dir, shard::header(robot, plan), indices, inputs)?;
            (Some(work), done)
        }
        None => (None, Vec::new()),
    };
    if let Some(stale) = work.as_ref().and_then(Work::stale) {
        note(stale.to_owned());
    }
    let finished: Vec<usize> = done.iter().map(|r| r.unit).collect();
    let pending: Vec<usize> = indices
        .iter()
        .copied()
        .filter(|k| !finished.contains(k))
        .collect();
    if !finished.is_empty() {
        note(format!(
            "resuming: {} of {} units ({label}) read back from the work folder",
            finished.len(),
            indices.len()
        ));
    }
    let bar = progress(indices.len(), finished.len(), label);
    let ran = plan.run(&pending, &|result| {
        if let Some(work) = &work {
            work.save(result);
        }
        bar.inc(1);
    });
    bar.finish_and_clear();
    if let Some(work) = work {
        work.finish()?;
    }
    done.extend(ran);
    Ok(done)
}

/// A progress bar of `len` units, `done` of them already, drawn on stderr only when it is
/// a terminal.
fn progress(len: usize, done: usize, label: &str) -> ProgressBar {
    use std::io::IsTerminal as _;
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(Some(len as u64), target);
    if let Ok(style) = ProgressStyle::with_template(
        "{bar:30} {pos}/{len} units {msg} ({elapsed}, about {eta} left)",
    ) {
        bar.set_style(style);
    }
    bar.set_message(label.to_owned());
    bar.set_position(done as u64);
    bar
}

/// `workspace merge`, once the joint count is a const generic.
struct Merge<'a> {
    model: &'a Model,
    files: Vec<(std::path::PathBuf, UnitFile)>,
}

impl WithDof for Merge<'_> {
    type Output = Result<(SpatialReport, SpatialWorkspaces), CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let model = self.model;
        let arm = batch_reference::<N>(model).ok_or_else(|| CliError::too_many(model))?;
        let failed = |source| CliError::Workspace {
            robot: model.name.clone(),
            source,
        };
        let Some((_, first)) = self.files.first() else {
            return Err(CliError::Internal("a merge of no shards"));
        };
        let options = SpatialOptions {
            voxel: first.voxel,
            section: first.section,
            ..SpatialOptions::default()
        };
        let advice =
            "; merge the shards of one computation, made with the same description and options";
        let plan = match Plan::new(&arm, &options) {
            Ok(plan) => plan,
            Err(_) if !(first.voxel.is_finite() && first.voxel > 0.0) => {
                let path = self.files[0].0.clone();
                return Err(shard::ShardError::Malformed {
                    path,
                    why: format!("its voxel {} is not a length", first.voxel),
                }
                .into());
            }
            Err(e) => return Err(failed(e)),
        };
        let expected = shard::header(&model.name, &plan);
        let mut results = Vec::new();
        for (path, file) in self.files {
            results.extend(shard::results(&path, file, &expected, advice)?);
        }
        let found = plan
            .assemble(results)
            .map_err(shard::ShardError::Incomplete)?;
        Ok((report(&model.name, &found, None), found))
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
