//! Tabulated post-failure configurations (Sec. 5.2): for each joint and each 1° bin of
//! `K_i`, a configuration within limits with `θ̂_i = 0` that places `q_i` within half a
//! degree of the bin's centre — the paper's 360 × 6 × 7 table — so a failed joint can be
//! set to any value by starting local methods from a tabulated configuration.
//!
//! Built by continuation along each segment from its lower witness, Newton filling any
//! hole from the nearest found entry. Stored as a documented text file naming the robot
//! and a hash of its description; a file is checked, not trusted, when it is read
//! ([`Table::read`]), and [`Table::lookup`] refuses a table built for another description.
//!
//! # The file format (version 2)
//!
//! One record a line, words separated by spaces, numbers in Rust's shortest exact form:
//!
//! ```text
//! swingarm-table 2
//! robot K1207i
//! description 9f3c5e7a1b2d4c60
//! dof 7
//! joint 1 bins 360 entries 360
//! entry 1 -180 q1 q2 … q7
//! …
//! joint 2 bins 60 entries 60
//! entry 2 -131 q1 q2 … q7
//! …
//! checksum crc32 1a2b3c4d
//! ```
//!
//! `joint I bins B entries E` opens joint `I`'s section (from 1): `B` bins meet `K_I`, and
//! `E` entries follow; each `entry I D q…` is the configuration for the bin centred at `D`
//! degrees. The last line is the CRC-32 (IEEE, as zlib computes it) of every byte before
//! it, in eight hexadecimal digits.
//!
//! # What reading checks
//!
//! [`Table::read`] accepts a file only when all of this holds, and otherwise names the
//! line and the problem ([`TableError::File`]):
//!
//! - the first line is `swingarm-table 2` (a version-1 file, which has no checksum, is
//!   refused with advice to rebuild it), the header names the arm's joint count, and every
//!   line is a record of the format with finite numbers;
//! - the file ends with its checksum line, and the checksum matches: a file cut short (at a
//!   line boundary too) or edited by hand is refused;
//! - sections ascend by joint, each joint at most once; entries ascend strictly by bin
//!   within their joint's section (no duplicate, no shuffled entry), as many as the
//!   section states, at most as many as its bins;
//! - the description hash is the arm's (else [`TableError::OtherDescription`]);
//! - every entry lies within every joint's limits (a free joint within ±4π), places the
//!   failed joint within half a degree of its bin's centre, and its swing angle
//!   re-evaluates, on the arm the table is read for, to a regular angle of magnitude at
//!   most [`ENTRY_TOLERANCE`].
//!
//! Reading takes time and memory linear in the file's size.

mod build;
mod check;
mod crc;
mod text;

use std::fmt::Write as _;

use crate::chain::{Chain, ChainError, Frame, JointLimits};
use crate::joint::Joint;
use crate::ranges::JointRange;
use crate::traits::{Config, SwingAngles};

/// The format version written and read.
pub const FORMAT_VERSION: u32 = 2;

/// The largest `|θ̂_i|` of an entry read back (rad): entries are written settled to 1e-12
/// rad, and generated code and the numeric reference agree to 1e-10.
pub const ENTRY_TOLERANCE: f64 = 1e-9;

/// The most bins of one joint: its limits span at most eight turns (±4π), 1440°.
pub const MAX_BINS: usize = 1442;

/// The most segments of one joint's range a table is built from.
pub const MAX_SEGMENTS: usize = 64;

/// A 64-bit FNV-1a hash of every number of a chain: two descriptions with the same
/// numbers have the same hash, and a table carries the hash of the one it was built for.
pub fn description_hash<const N: usize>(chain: &Chain<N>) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |x: f64| {
        for byte in x.to_bits().to_le_bytes() {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    let frame = |eat: &mut dyn FnMut(f64), f: &Frame| {
        f.rotation
            .iter()
            .flatten()
            .chain(f.translation.iter())
            .for_each(|&x| eat(x));
    };
    frame(&mut eat, &chain.base);
    for link in &chain.links {
        frame(&mut eat, &link.fixed);
        eat(link.mass);
        link.com
            .iter()
            .chain(link.inertia.iter().flatten())
            .for_each(|&x| eat(x));
        match link.limits {
            JointLimits::Free => eat(f64::INFINITY),
            JointLimits::Range { lower, upper } => {
                eat(lower);
                eat(upper);
            }
        }
        eat(link.friction);
    }
    chain.gravity_up.iter().for_each(|&x| eat(x));
    hash
}

/// The tabulated configurations of one joint.
#[derive(Clone, Debug, PartialEq)]
pub struct JointTable<const N: usize> {
    /// The joint.
    pub joint: Joint<N>,
    /// How many 1° bins meet `K_i`.
    pub bins: usize,
    /// `(bin centre in degrees, configuration)`, ascending.
    pub entries: Vec<(i32, Config<N>)>,
}

/// A table for one arm.
#[derive(Clone, Debug, PartialEq)]
pub struct Table<const N: usize> {
    /// The robot's name.
    pub robot: String,
    /// [`description_hash`] of the chain it was built for.
    pub description: u64,
    /// One per joint, base to hand.
    pub joints: Vec<JointTable<N>>,
}

/// What is wrong with one line of a table file.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FileProblem {
    /// The line is not a record of the format.
    #[error("{0}")]
    Syntax(String),
    /// The file is of another format version.
    #[error(
        "format version {found}; this swingarm reads version {FORMAT_VERSION} (version 1 had no checksum): rebuild the table with `swingarm table`"
    )]
    Version {
        /// The version the file states.
        found: String,
    },
    /// The table is for another number of joints.
    #[error("the table is for {found} joints, the arm has {expected}")]
    Dof {
        /// What the file states.
        found: String,
        /// The arm's joint count.
        expected: usize,
    },
    /// The file ends before its checksum line.
    #[error("the file ends here, without its `checksum` line: it was cut short")]
    Truncated,
    /// A line follows the checksum line.
    #[error("the checksum line must be the last")]
    AfterChecksum,
    /// The checksum does not match the bytes before it.
    #[error(
        "the checksum is {stated:08x} but the lines before it have CRC-32 {computed:08x}: the file was changed or damaged"
    )]
    Checksum {
        /// The checksum the file states.
        stated: u32,
        /// The CRC-32 of the bytes before the checksum line.
        computed: u32,
    },
    /// A joint's section comes twice, or after a later joint's.
    #[error(
        "joint {joint}'s section comes after joint {previous}'s: sections ascend by joint, each once"
    )]
    SectionOrder {
        /// The joint of this section, from 1.
        joint: usize,
        /// The joint of the section before, from 1.
        previous: usize,
    },
    /// An entry repeats the bin of the entry before it.
    #[error("a second entry for bin {bin} of joint {joint} (the first is on line {first})")]
    Duplicate {
        /// The joint, from 1.
        joint: usize,
        /// The bin (degrees).
        bin: i32,
        /// The line of the first entry.
        first: usize,
    },
    /// An entry's bin is below the bin of the entry before it.
    #[error("bin {bin} of joint {joint} comes after bin {previous}: entries ascend by bin")]
    EntryOrder {
        /// The joint, from 1.
        joint: usize,
        /// The bin of this entry (degrees).
        bin: i32,
        /// The bin of the entry before (degrees).
        previous: i32,
    },
    /// A section holds another number of entries than it states, or more than its bins.
    #[error("joint {joint}'s section states {stated} entries of {bins} bins but holds {found}")]
    Count {
        /// The joint, from 1.
        joint: usize,
        /// The entries it states.
        stated: usize,
        /// The bins it states.
        bins: usize,
        /// The entries it holds.
        found: usize,
    },
    /// An entry leaves a joint's limits.
    #[error("q{joint} = {value} is outside joint {joint}'s limits{}", if *.free { " (±4π for a free joint)" } else { "" })]
    Limits {
        /// The joint left, from 1.
        joint: usize,
        /// Its value (rad).
        value: f64,
        /// Whether the joint is free.
        free: bool,
    },
    /// An entry does not place the failed joint within half a degree of its bin.
    #[error("q{joint} = {value} rad is not within half a degree of bin {bin}°")]
    OffBin {
        /// The failed joint, from 1.
        joint: usize,
        /// Its value (rad).
        value: f64,
        /// The bin (degrees).
        bin: i32,
    },
    /// An entry's swing angle is not defined (Eq. 7, or not finite): it is no settled
    /// configuration.
    #[error(
        "the swing angle of joint {joint} is not defined here (Eq. 7): the entry is no settled configuration"
    )]
    Undefined {
        /// The failed joint, from 1.
        joint: usize,
    },
    /// An entry's swing angle does not re-evaluate to zero.
    #[error(
        "the swing angle of joint {joint} re-evaluates to {angle:e} rad here, not 0 (tolerance {ENTRY_TOLERANCE:e})"
    )]
    Swing {
        /// The failed joint, from 1.
        joint: usize,
        /// The swing angle (rad).
        angle: f64,
    },
}

/// Why a table, a file or a lookup has no answer.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TableError {
    /// The chain is outside the admissible ranges.
    #[error(transparent)]
    Chain(#[from] ChainError),
    /// A range handed to [`Table::build`] is not one of the arm's.
    #[error(
        "the range of joint {joint} is not a range of this arm: {reason} (give one `JointRange` per joint, base to hand, as `joint_ranges` returns them)"
    )]
    Range {
        /// The joint, from 1.
        joint: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// The file is not a valid table: line `line` (from 1) says why.
    #[error("line {line}: {problem}")]
    File {
        /// The line, from 1.
        line: usize,
        /// What is wrong.
        problem: FileProblem,
    },
    /// The table was built for another description.
    #[error(
        "the table was built for {robot} with description hash {table:016x}, not for this arm ({arm:016x}); rebuild it"
    )]
    OtherDescription {
        /// The robot the table names.
        robot: String,
        /// The hash it carries.
        table: u64,
        /// The hash of the arm asked about.
        arm: u64,
    },
    /// The value is in no tabulated bin of the joint (outside `K_i`).
    #[error(
        "joint {joint} has no tabulated configuration within half a degree of {} rad (outside K_{joint}?)",
        radians(*.value)
    )]
    NotTabulated {
        /// The joint, from 1.
        joint: usize,
        /// The value asked for (rad).
        value: f64,
    },
}

/// `value` to six decimals, or in scientific notation when it is not of a joint's size.
fn radians(value: f64) -> String {
    if value.abs() < 1e6 {
        format!("{value:.6}")
    } else {
        format!("{value:e}")
    }
}

impl<const N: usize> Table<N> {
    /// Builds the table of `arm` from its ranges (one per joint, base to hand, as
    /// [`crate::ranges::joint_ranges`] gives them), after checking the chain and the
    /// ranges (segments ordered, finite, within the joint's limits, at most
    /// [`MAX_SEGMENTS`] a joint). Bounded work: at most [`MAX_BINS`] bins a joint, each
    /// found by continuation or by at most 32 Newton solves.
    pub fn build<A: SwingAngles<N>>(
        arm: &A,
        robot: &str,
        ranges: &[JointRange<N>],
    ) -> Result<Self, TableError> {
        arm.chain().check()?;
        build::check_ranges(arm.chain(), ranges)?;
        let joints = ranges
            .iter()
            .map(|range| build::tabulate(arm, range))
            .collect();
        Ok(Table {
            robot: robot.to_owned(),
            description: description_hash(arm.chain()),
            joints,
        })
    }

    /// `(bins filled, bins meeting K_i)` over all joints.
    pub fn coverage(&self) -> (usize, usize) {
        self.joints
            .iter()
            .fold((0, 0), |(f, t), j| (f + j.entries.len(), t + j.bins))
    }

    /// The tabulated configuration for `joint` nearest `value` (within half a degree of
    /// its bin's centre), refusing a table built for another description than `arm`'s.
    pub fn lookup<A: SwingAngles<N>>(
        &self,
        arm: &A,
        joint: Joint<N>,
        value: f64,
    ) -> Result<&Config<N>, TableError> {
        arm.chain().check()?;
        self.same_description(arm.chain())?;
        let missing = TableError::NotTabulated {
            joint: joint.number(),
            value,
        };
        let table = self
            .joints
            .iter()
            .find(|t| t.joint == joint)
            .ok_or(missing.clone())?;
        let degrees = value.to_degrees().round();
        if degrees.is_nan() || degrees.abs() > f64::from(i32::MAX) {
            return Err(missing);
        }
        let bin = degrees as i32;
        table
            .entries
            .binary_search_by_key(&bin, |(b, _)| *b)
            .map(|k| &table.entries[k].1)
            .map_err(|_| missing)
    }

    /// `Ok` when the table was built for `chain`.
    fn same_description(&self, chain: &Chain<N>) -> Result<(), TableError> {
        let hash = description_hash(chain);
        if hash == self.description {
            Ok(())
        } else {
            Err(TableError::OtherDescription {
                robot: self.robot.clone(),
                table: self.description,
                arm: hash,
            })
        }
    }

    /// The table in the file format of this module, its checksum line last.
    pub fn to_text(&self) -> String {
        let mut out = format!(
            "swingarm-table {FORMAT_VERSION}\nrobot {}\ndescription {:016x}\ndof {N}\n",
            self.robot, self.description
        );
        for table in &self.joints {
            let number = table.joint.number();
            let (bins, entries) = (table.bins, table.entries.len());
            let _ = writeln!(out, "joint {number} bins {bins} entries {entries}");
            for (bin, q) in &table.entries {
                let _ = write!(out, "entry {number} {bin}");
                for x in q.iter() {
                    let _ = write!(out, " {x:?}");
                }
                out.push('\n');
            }
        }
        let _ = writeln!(out, "checksum crc32 {:08x}", crc::crc32(out.as_bytes()));
        out
    }

    /// Reads a table written by [`Table::to_text`] for `arm`, checking everything the
    /// module documentation lists; an error names the line.
    pub fn read<A: SwingAngles<N>>(text: &str, arm: &A) -> Result<Self, TableError> {
        arm.chain().check()?;
        let parsed = text::parse::<N>(text)?;
        parsed.table.same_description(arm.chain())?;
        check::entries(arm, &parsed)?;
        Ok(parsed.table)
    }
}
