//! The spatial workspaces' units in files. A shard file (`workspace --shard K/N -o FILE`)
//! holds the results of one shard's units; `workspace merge` reads every shard and
//! assembles the run's result exactly. A work folder (`--work DIR`) holds one file per
//! finished unit, so an interrupted run resumes where it stopped. Every file carries the
//! computation's fingerprint (the arm's numbers and the options) and is checked when read,
//! never trusted; a file in the way that is not a unit of this computation is refused,
//! never written over.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};
use swingarm::workspace::spatial::{AssembleError, Plan, REVISION, UnitResult, Voxels};

use crate::args::ValueError;
use crate::files::{FileError, Inputs, Output, Outputs};

/// The first field of every unit file.
pub const FORMAT: &str = "swingarm spatial workspace units 1";

/// The most bytes read from one unit file (256 MiB: the largest raster's runs, many times).
pub const MAX_UNIT_BYTES: u64 = 256 << 20;

/// `--shard K/N`: shard `K` of `N`, `K` from 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// From 1 to `of`.
    pub k: usize,
    /// How many shards (1 to 4096).
    pub of: usize,
}

/// Parses `K/N` with `1 ≤ K ≤ N ≤ 4096`.
pub fn shard(text: &str) -> Result<Shard, ValueError> {
    let bad = || ValueError::Whole("K/N, two whole numbers with 1 ≤ K ≤ N ≤ 4096 (as 2/4)".into());
    let (k, n) = text.trim().split_once('/').ok_or_else(bad)?;
    let (k, of) = (
        k.trim().parse::<usize>().map_err(|_| bad())?,
        n.trim().parse::<usize>().map_err(|_| bad())?,
    );
    if (1..=of).contains(&k) && of <= 4096 {
        Ok(Shard { k, of })
    } else {
        Err(bad())
    }
}

/// Why a unit file cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ShardError {
    /// Not a unit file, or a damaged one.
    #[error("{}: not a file of swingarm's spatial workspace units ({why})", path.display())]
    Malformed {
        /// The file, as given.
        path: PathBuf,
        /// What is wrong.
        why: String,
    },
    /// A unit file of another computation (another arm, voxel or options).
    #[error(
        "{}: its units were computed for {robot} with fingerprint {found}, not for this computation ({expected}){advice}",
        path.display()
    )]
    Other {
        /// The file, as given.
        path: PathBuf,
        /// The arm it names.
        robot: String,
        /// Its fingerprint.
        found: String,
        /// This computation's.
        expected: String,
        /// What to do.
        advice: &'static str,
    },
    /// A unit file an older (or newer) build of the algorithm computed.
    #[error(
        "{}: its units were computed by {} of the spatial workspaces' algorithm, not by this build's revision {expected}{advice}",
        path.display(),
        revision_name(*found)
    )]
    Revision {
        /// The file, as given.
        path: PathBuf,
        /// Its revision.
        found: u32,
        /// This build's, [`REVISION`].
        expected: u32,
        /// What to do.
        advice: &'static str,
    },
    /// A unit whose region is not on the computation's voxels.
    #[error("{}: unit {unit}'s region does not fit this computation's voxels", path.display())]
    Region {
        /// The file, as given.
        path: PathBuf,
        /// The unit.
        unit: usize,
    },
    /// The shards do not make the computation.
    #[error("the shards given do not make the whole computation: {0}; merge every shard once")]
    Incomplete(#[from] AssembleError),
    /// Writing a unit file failed.
    #[error(transparent)]
    File(#[from] FileError),
}

/// A unit file: a header and the results it holds.
#[derive(Clone, Debug, Deserialize, Serialize)]
pub struct UnitFile {
    /// [`FORMAT`].
    pub format: String,
    /// The arm's name.
    pub robot: String,
    /// The computation's fingerprint (hex): the arm, the options and the algorithm's
    /// revision.
    pub fingerprint: String,
    /// The algorithm's revision ([`REVISION`]) that computed the units; 0 in files of
    /// builds before revisions were recorded.
    #[serde(default)]
    pub revision: u32,
    /// The voxel side (m).
    pub voxel: f64,
    /// A section `z = 0` rather than volumes.
    pub section: bool,
    /// Units of the whole computation.
    pub units: usize,
    /// The shard `[K, N]` it holds, or null for a work folder's unit.
    pub shard: Option<[usize; 2]>,
    /// The results.
    pub results: Vec<Record>,
}

/// One unit's result.
#[derive(Clone, Debug, Deserialize, Serialize)]
pub struct Record {
    /// Its index in the computation.
    pub unit: usize,
    /// Witness searches it ran.
    pub searches: u64,
    /// Lattice steps from the base to the raster's edge.
    pub half: usize,
    /// The raster's run lengths: not set, set, not set, … (`Voxels::runs`).
    pub runs: Vec<usize>,
}

impl Record {
    fn of(result: &UnitResult) -> Record {
        Record {
            unit: result.unit,
            searches: result.searches,
            half: result.voxels.half(),
            runs: result.voxels.runs(),
        }
    }
}

/// The header of a unit file of `plan`.
pub fn header<A, const N: usize>(robot: &str, plan: &Plan<'_, A, N>) -> UnitFile
where
    A: swingarm::failure::FailureKinematics<N> + Sync,
{
    let voxels = plan.voxels();
    UnitFile {
        format: FORMAT.to_owned(),
        robot: robot.to_owned(),
        fingerprint: format!("{:016x}", plan.fingerprint()),
        revision: REVISION,
        voxel: voxels.cell,
        section: voxels.is_section(),
        units: plan.units().len(),
        shard: None,
        results: Vec::new(),
    }
}

/// `file` with `results` as compact JSON.
pub fn text(mut file: UnitFile, results: &[UnitResult]) -> Result<String, serde_json::Error> {
    file.results = results.iter().map(Record::of).collect();
    serde_json::to_string(&file).map(|t| t + "\n")
}

/// Reads and parses a unit file (checking only its form).
pub fn read(inputs: &mut Inputs, path: &Path) -> Result<UnitFile, ShardError> {
    let text = inputs.read_up_to(path, MAX_UNIT_BYTES)?;
    let file: UnitFile = serde_json::from_str(&text).map_err(|e| ShardError::Malformed {
        path: path.to_path_buf(),
        why: e.to_string(),
    })?;
    if file.format != FORMAT {
        return Err(ShardError::Malformed {
            path: path.to_path_buf(),
            why: format!("its format is {:?}, not {FORMAT:?}", file.format),
        });
    }
    Ok(file)
}

/// The results of `file`, checked against the computation whose header is `expected`.
pub fn results(
    path: &Path,
    file: UnitFile,
    expected: &UnitFile,
    advice: &'static str,
) -> Result<Vec<UnitResult>, ShardError> {
    if file.revision != expected.revision {
        return Err(ShardError::Revision {
            path: path.to_path_buf(),
            found: file.revision,
            expected: expected.revision,
            advice,
        });
    }
    if file.fingerprint != expected.fingerprint || file.units != expected.units {
        return Err(ShardError::Other {
            path: path.to_path_buf(),
            robot: file.robot,
            found: file.fingerprint,
            expected: expected.fingerprint.clone(),
            advice,
        });
    }
    file.results
        .into_iter()
        .map(|r| {
            let region = || ShardError::Region {
                path: path.to_path_buf(),
                unit: r.unit,
            };
            let voxels = Voxels::from_runs(expected.voxel, r.half, expected.section, &r.runs)
                .ok_or_else(region)?;
            Ok(UnitResult {
                unit: r.unit,
                voxels,
                searches: r.searches,
            })
        })
        .collect()
}

/// A work folder's part in one computation: the units already there, and an output for
/// each one still to run.
pub struct Work {
    header: UnitFile,
    /// `(unit, its file)` still to be written.
    pending: Vec<(usize, Output)>,
    /// The first failure writing one.
    failed: Mutex<Option<FileError>>,
    /// What the folder holds of other computations, to tell the user.
    stale: Option<String>,
}

impl Work {
    /// Looks in `dir` for the units `indices` of the computation `header` describes:
    /// those finished are read back (and checked); the rest are planned as outputs. A
    /// file in the way that is not this computation's unit is an error.
    pub fn open(
        dir: &Path,
        header: UnitFile,
        indices: &[usize],
        inputs: &mut Inputs,
    ) -> Result<(Work, Vec<UnitResult>), ShardError> {
        Outputs::new(inputs).folder_without_inputs("--work", dir)?;
        let mut done = Vec::new();
        let mut paths = Vec::new();
        for &k in indices {
            let path = dir.join(format!("unit-{}-{k}.json", header.fingerprint));
            if path.exists() {
                let file = read(inputs, &path)?;
                let advice =
                    "; it is not this run's, so it is left as it is: choose another --work folder";
                let found = results(&path, file, &header, advice)?;
                if found.len() != 1 || found[0].unit != k {
                    return Err(ShardError::Malformed {
                        path,
                        why: format!("it should hold unit {k} alone"),
                    });
                }
                done.extend(found);
            } else {
                paths.push((k, path));
            }
        }
        // The unit files read back are inputs now; none of them is written.
        let mut outputs = Outputs::new(inputs);
        let pending = paths
            .into_iter()
            .map(|(k, path)| Ok((k, outputs.created("--work", &path)?)))
            .collect::<Result<_, FileError>>()?;
        let stale = stale(dir, &header, inputs);
        Ok((
            Work {
                header,
                pending,
                failed: Mutex::new(None),
                stale,
            },
            done,
        ))
    }

    /// A note on the folder's unit files of other computations (another build's
    /// algorithm, another arm or options), which are neither reused nor touched.
    pub fn stale(&self) -> Option<&str> {
        self.stale.as_deref()
    }

    /// Writes a finished unit's file (atomically); the first failure is kept for
    /// [`Work::finish`].
    pub fn save(&self, result: &UnitResult) {
        let Some((_, output)) = self.pending.iter().find(|(k, _)| *k == result.unit) else {
            return;
        };
        let written = match text(self.header.clone(), std::slice::from_ref(result)) {
            Ok(text) => output.write(text.as_bytes()),
            Err(e) => Err(FileError::Write {
                argument: "--work",
                path: output.path().to_path_buf(),
                source: std::io::Error::other(e),
            }),
        };
        if let (Err(error), Ok(mut failed)) = (written, self.failed.lock())
            && failed.is_none()
        {
            *failed = Some(error);
        }
    }

    /// The first failure to write a unit, if any.
    pub fn finish(self) -> Result<(), ShardError> {
        match self.failed.into_inner().ok().flatten() {
            Some(error) => Err(error.into()),
            None => Ok(()),
        }
    }
}

/// A note on the unit files in `dir` that are not of the computation `header` describes
/// (named for another fingerprint), naming the algorithm's revision of the first one when
/// it differs; `None` when there are none. They are read (as inputs, so never written)
/// only to say so.
fn stale(dir: &Path, header: &UnitFile, inputs: &mut Inputs) -> Option<String> {
    let own = format!("unit-{}-", header.fingerprint);
    let mut others: Vec<PathBuf> = std::fs::read_dir(dir)
        .ok()?
        .flatten()
        .map(|entry| entry.path())
        .filter(|path| {
            path.file_name()
                .and_then(|name| name.to_str())
                .is_some_and(|name| {
                    name.starts_with("unit-") && name.ends_with(".json") && !name.starts_with(&own)
                })
        })
        .collect();
    others.sort();
    let first = others.first()?;
    let why = match read(inputs, first) {
        Ok(file) if file.revision != header.revision => format!(
            "{} of the algorithm, this build's is {}",
            revision_name(file.revision),
            header.revision
        ),
        Ok(file) => format!(
            "fingerprint {}, this computation's is {}",
            file.fingerprint, header.fingerprint
        ),
        Err(_) => "not a readable unit file".to_owned(),
    };
    Some(format!(
        "{}: {} unit file(s) of another computation ({}: {why}) are not reused and left as they are",
        dir.display(),
        others.len(),
        first
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
    ))
}

/// "revision R", saying what revision 0 means.
fn revision_name(revision: u32) -> String {
    match revision {
        0 => "revision 0 (a build from before revisions were recorded)".to_owned(),
        r => format!("revision {r}"),
    }
}
