//! Tabulated post-failure configurations (Sec. 5.2): for each joint and each 1° bin of
//! `K_i`, a configuration within limits with `θ̂_i = 0` that places `q_i` within half a
//! degree of the bin's centre — the paper's 360 × 6 × 7 table — so a failed joint can be
//! set to any value by starting local methods from a tabulated configuration.
//!
//! Built by continuation along each segment from its lower witness, Newton filling any
//! hole from the nearest found entry. Stored as a documented text file naming the robot
//! and a hash of its description; [`Table::lookup`] refuses a table built for another.
//!
//! The file format (version 1), one record a line, numbers in Rust's shortest exact form:
//!
//! ```text
//! swingarm-table 1
//! robot K1207i
//! description 9f3c5e7a1b2d4c60
//! dof 7
//! joint 2 bins 60
//! entry 2 -130 q1 q2 … q7
//! …
//! ```
//!
//! `joint I bins B` says joint `I` (from 1) has `B` bins meeting `K_I`; each `entry I D q…`
//! is the configuration for the bin centred at `D` degrees.

use std::fmt::{self, Write as _};

use crate::chain::Chain;
use crate::joint::Joint;
use crate::ranges::{JointRange, configuration_for};
use crate::traits::{Config, SwingAngles};

/// The format version written and read.
pub const FORMAT_VERSION: u32 = 1;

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
    let frame = |eat: &mut dyn FnMut(f64), f: &crate::chain::Frame| {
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
            crate::chain::JointLimits::Free => eat(f64::INFINITY),
            crate::chain::JointLimits::Range { lower, upper } => {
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

/// Why a lookup or a file has no answer.
#[derive(Clone, Debug, PartialEq)]
pub enum TableError {
    /// The table was built for another description.
    OtherDescription {
        /// The robot the table names.
        robot: String,
        /// The hash it carries.
        table: u64,
        /// The hash of the arm asked about.
        arm: u64,
    },
    /// The value is in no tabulated bin of the joint (outside `K_i`).
    NotTabulated {
        /// The joint, from 1.
        joint: usize,
        /// The value asked for (rad).
        value: f64,
    },
    /// The file is malformed.
    Format {
        /// Line, from 1.
        line: usize,
        /// What is wrong.
        message: String,
    },
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TableError::OtherDescription { robot, table, arm } => write!(
                f,
                "the table was built for {robot} with description hash {table:016x}, not for this arm ({arm:016x}); rebuild it"
            ),
            TableError::NotTabulated { joint, value } => {
                write!(
                    f,
                    "joint {joint} has no tabulated configuration within half a degree of {value:.6} rad (outside K_{joint}?)"
                )
            }
            TableError::Format { line, message } => write!(f, "line {line}: {message}"),
        }
    }
}

impl std::error::Error for TableError {}

/// Bins (integer degrees) whose half-degree neighbourhood meets `[lower, upper]` (rad).
fn bins(lower: f64, upper: f64) -> impl Iterator<Item = i32> {
    let (a, b) = (
        (lower.to_degrees() - 0.5).ceil() as i32,
        (upper.to_degrees() + 0.5).floor() as i32,
    );
    a..=b
}

impl<const N: usize> Table<N> {
    /// Builds the table of `arm` from its ranges (one per joint, as
    /// [`crate::ranges::joint_ranges`] gives them).
    pub fn build<A: SwingAngles<N>>(arm: &A, robot: &str, ranges: &[JointRange<N>]) -> Self {
        let joints = ranges.iter().map(|range| tabulate(arm, range)).collect();
        Table {
            robot: robot.to_owned(),
            description: description_hash(arm.chain()),
            joints,
        }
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
        let hash = description_hash(arm.chain());
        if hash != self.description {
            return Err(TableError::OtherDescription {
                robot: self.robot.clone(),
                table: self.description,
                arm: hash,
            });
        }
        let missing = TableError::NotTabulated {
            joint: joint.number(),
            value,
        };
        let table = self
            .joints
            .iter()
            .find(|t| t.joint == joint)
            .ok_or(missing.clone())?;
        let bin = value.to_degrees().round() as i32;
        table
            .entries
            .binary_search_by_key(&bin, |(b, _)| *b)
            .map(|k| &table.entries[k].1)
            .map_err(|_| missing)
    }

    /// The table in the file format of this module.
    pub fn to_text(&self) -> String {
        let mut out = format!(
            "swingarm-table {FORMAT_VERSION}\nrobot {}\ndescription {:016x}\ndof {N}\n",
            self.robot, self.description
        );
        for table in &self.joints {
            let _ = writeln!(out, "joint {} bins {}", table.joint.number(), table.bins);
            for (bin, q) in &table.entries {
                let _ = write!(out, "entry {} {bin}", table.joint.number());
                for x in q.iter() {
                    let _ = write!(out, " {x:?}");
                }
                out.push('\n');
            }
        }
        out
    }

    /// Reads a table written by [`Table::to_text`].
    pub fn from_text(text: &str) -> Result<Self, TableError> {
        let bad = |line: usize, message: String| TableError::Format { line, message };
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(k, l)| (k + 1, l.split_whitespace().collect::<Vec<_>>()));
        let mut header = |key: &str| -> Result<(usize, String), TableError> {
            match lines.next() {
                Some((n, words)) if words.len() == 2 && words[0] == key => {
                    Ok((n, words[1].to_owned()))
                }
                Some((n, _)) => Err(bad(n, format!("expected `{key} …`"))),
                None => Err(bad(0, format!("the file ends before `{key}`"))),
            }
        };
        let (n, version) = header("swingarm-table")?;
        if version != FORMAT_VERSION.to_string() {
            return Err(bad(
                n,
                format!("format version {version}; this swingarm reads version {FORMAT_VERSION}"),
            ));
        }
        let (_, robot) = header("robot")?;
        let (n, hash) = header("description")?;
        let description = u64::from_str_radix(&hash, 16)
            .map_err(|_| bad(n, format!("`{hash}` is not a hexadecimal hash")))?;
        let (n, dof) = header("dof")?;
        if dof != N.to_string() {
            return Err(bad(
                n,
                format!("the table is for {dof} joints, the arm has {N}"),
            ));
        }
        let mut joints: Vec<JointTable<N>> = Vec::new();
        for (n, words) in lines {
            let number = |k: usize| -> Result<i64, TableError> {
                words
                    .get(k)
                    .and_then(|w| w.parse().ok())
                    .ok_or_else(|| bad(n, format!("word {} is not an integer", k + 1)))
            };
            let joint = |k: usize| -> Result<Joint<N>, TableError> {
                let j = number(k)?;
                usize::try_from(j)
                    .ok()
                    .and_then(Joint::new)
                    .ok_or_else(|| bad(n, format!("there is no joint {j}")))
            };
            match words.first().copied() {
                Some("joint") if words.len() == 4 && words[2] == "bins" => {
                    let bins = usize::try_from(number(3)?)
                        .map_err(|_| bad(n, "a negative bin count".to_owned()))?;
                    joints.push(JointTable {
                        joint: joint(1)?,
                        bins,
                        entries: Vec::new(),
                    });
                }
                Some("entry") if words.len() == 3 + N => {
                    let j = joint(1)?;
                    let bin = i32::try_from(number(2)?)
                        .map_err(|_| bad(n, "the bin is out of range".to_owned()))?;
                    let mut q = Config::<N>::zeros();
                    for k in 0..N {
                        q[k] = words[3 + k]
                            .parse::<f64>()
                            .ok()
                            .filter(|x| x.is_finite())
                            .ok_or_else(|| bad(n, format!("q{} is not a finite number", k + 1)))?;
                    }
                    let table = joints.last_mut().filter(|t| t.joint == j).ok_or_else(|| {
                        bad(
                            n,
                            format!(
                                "an entry of joint {} outside its `joint` section",
                                j.number()
                            ),
                        )
                    })?;
                    table.entries.push((bin, q));
                }
                None => {}
                Some(_) => {
                    return Err(bad(
                        n,
                        "expected `joint I bins B` or `entry I D q…`".to_owned(),
                    ));
                }
            }
        }
        Ok(Table {
            robot,
            description,
            joints,
        })
    }
}

/// One joint's table: continuation up each segment of `K_i` from its lower end and down
/// from its upper end, then Newton from the nearest entries for any bin still empty.
fn tabulate<A: SwingAngles<N>, const N: usize>(arm: &A, range: &JointRange<N>) -> JointTable<N> {
    let joint = range.joint;
    let mut table: std::collections::BTreeMap<i32, Config<N>> = std::collections::BTreeMap::new();
    let mut wanted: Vec<(i32, f64)> = Vec::new();
    for segment in &range.segments {
        let seeds = [
            segment.lower_witness,
            segment.upper_witness,
            settled_origin(arm, joint),
        ];
        let Some(seed) = seeds.iter().flatten().next().copied() else {
            continue;
        };
        let values: Vec<(i32, f64)> = bins(segment.lower, segment.upper)
            .map(|bin| {
                (
                    bin,
                    f64::from(bin)
                        .to_radians()
                        .clamp(segment.lower, segment.upper),
                )
            })
            .collect();
        wanted.extend(values.iter().copied());
        let up = segment.lower_witness.unwrap_or(seed);
        let down = segment.upper_witness.unwrap_or(seed);
        for (order, start) in [
            (values.clone(), up),
            (values.iter().rev().copied().collect::<Vec<_>>(), down),
        ] {
            let mut previous = start;
            for (bin, value) in order {
                if let Some(q) = table.get(&bin) {
                    previous = *q;
                    continue;
                }
                if let Some(q) = configuration_for(arm, joint, value, &previous) {
                    table.insert(bin, q);
                    previous = q;
                }
            }
        }
    }
    wanted.sort_by_key(|w| w.0);
    wanted.dedup_by_key(|w| w.0);
    for &(bin, value) in &wanted {
        if table.contains_key(&bin) {
            continue;
        }
        let mut near: Vec<(i32, Config<N>)> = table.iter().map(|(b, q)| (*b, *q)).collect();
        near.sort_by_key(|(b, _)| (b - bin).abs());
        if let Some(q) = near
            .iter()
            .take(32)
            .find_map(|(_, start)| configuration_for(arm, joint, value, start))
        {
            table.insert(bin, q);
        }
    }
    JointTable {
        joint,
        bins: wanted.len(),
        entries: table.into_iter().collect(),
    }
}

/// The zero configuration with joint `joint` where gravity settles it, if its swing
/// angle is defined there: a seed for a full-turn joint, whose range has no ends.
fn settled_origin<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
) -> Option<Config<N>> {
    let mut q = Config::<N>::zeros();
    match arm.swing_angle(joint, &q) {
        crate::swing::Swing::Regular { angle, .. } => {
            q[joint.index()] = angle;
            Some(q)
        }
        _ => None,
    }
}
