//! Reading the table file: the version, the checksum over the bytes before its line, the
//! header, then the sections and entries line by line, each error naming its line.

use super::crc::crc32;
use super::{FORMAT_VERSION, FileProblem, JointTable, MAX_BINS, Table, TableError};
use crate::joint::Joint;
use crate::traits::Config;

/// A table as read, with the line of every entry, per joint.
pub(super) struct Parsed<const N: usize> {
    /// The table.
    pub(super) table: Table<N>,
    /// `lines[j][e]`: the line of entry `e` of `table.joints[j]`.
    pub(super) lines: Vec<Vec<usize>>,
}

/// One line: its number from 1, the byte offset where it starts, and its words.
struct Line<'a> {
    number: usize,
    start: usize,
    words: Vec<&'a str>,
}

/// An error on line `line`.
fn at(line: usize, problem: FileProblem) -> TableError {
    TableError::File { line, problem }
}

/// A syntax error on line `line`.
fn syntax(line: usize, message: impl Into<String>) -> TableError {
    at(line, FileProblem::Syntax(message.into()))
}

/// Every line of `text` with its number and offset.
fn lines(text: &str) -> impl Iterator<Item = Line<'_>> {
    text.split_inclusive('\n')
        .scan(0, |start, line| {
            let here = *start;
            *start += line.len();
            Some((here, line))
        })
        .enumerate()
        .map(|(k, (start, line))| Line {
            number: k + 1,
            start,
            words: line.split_whitespace().collect(),
        })
}

/// Reads a table file: every line in order, the first problem named by its line, then
/// the checksum; the arm's checks come after.
pub(super) fn parse<const N: usize>(text: &str) -> Result<Parsed<N>, TableError> {
    let all: Vec<Line<'_>> = lines(text).collect();
    version(all.first())?;
    let (robot, description) = header::<N>(&all)?;
    let last = all.iter().rposition(|line| !line.words.is_empty());
    let mut body = Body::<N>::default();
    for (k, line) in all.iter().enumerate().skip(4) {
        if line.words.first() != Some(&"checksum") {
            body.line(line)?;
            continue;
        }
        if Some(k) != last {
            return Err(syntax(line.number, "the checksum line must be the last"));
        }
        body.finish(line.number)?;
        checksum(text, line)?;
        let table = Table {
            robot,
            description,
            joints: body.joints,
        };
        let lines = body.lines;
        return Ok(Parsed { table, lines });
    }
    let end = all.last().map_or(1, |line| line.number + 1);
    Err(at(end, FileProblem::Truncated))
}

/// `Ok` when the first line states this format version.
fn version(first: Option<&Line<'_>>) -> Result<(), TableError> {
    match first.map(|line| line.words.as_slice()) {
        Some(["swingarm-table", found]) if *found == FORMAT_VERSION.to_string() => Ok(()),
        Some(["swingarm-table", found]) => Err(at(
            1,
            FileProblem::Version {
                found: (*found).to_owned(),
            },
        )),
        None => Err(at(1, FileProblem::Truncated)),
        _ => Err(syntax(
            1,
            format!("expected `swingarm-table {FORMAT_VERSION}`: this is not a swingarm table"),
        )),
    }
}

/// `Ok` when the checksum `line` states the CRC-32 of the bytes before it.
fn checksum(text: &str, line: &Line<'_>) -> Result<(), TableError> {
    let stated = match line.words.as_slice() {
        ["checksum", "crc32", hex] if hex.len() == 8 => u32::from_str_radix(hex, 16).ok(),
        _ => None,
    };
    let stated = stated.ok_or_else(|| {
        syntax(
            line.number,
            "expected `checksum crc32 XXXXXXXX` (eight hexadecimal digits)",
        )
    })?;
    let computed = crc32(&text.as_bytes()[..line.start]);
    if stated != computed {
        return Err(at(line.number, FileProblem::Checksum { stated, computed }));
    }
    Ok(())
}

/// The robot and the description hash from the four header lines, checking the joint
/// count against `N`.
fn header<const N: usize>(lines: &[Line<'_>]) -> Result<(String, u64), TableError> {
    let value = |k: usize, key: &str| -> Result<&str, TableError> {
        match lines.get(k) {
            Some(line) if matches!(line.words.as_slice(), [word, _] if *word == key) => {
                Ok(line.words[1])
            }
            Some(line) => Err(syntax(line.number, format!("expected `{key} …`"))),
            None => Err(at(k + 1, FileProblem::Truncated)),
        }
    };
    let robot = value(1, "robot")?.to_owned();
    let hash = value(2, "description")?;
    let description = u64::from_str_radix(hash, 16)
        .ok()
        .filter(|_| hash.len() == 16)
        .ok_or_else(|| {
            syntax(
                3,
                format!("`{hash}` is not a hash of 16 hexadecimal digits"),
            )
        })?;
    let dof = value(3, "dof")?;
    if dof != N.to_string() {
        let found = dof.to_owned();
        return Err(at(4, FileProblem::Dof { found, expected: N }));
    }
    Ok((robot, description))
}

/// The sections read so far.
struct Body<const N: usize> {
    joints: Vec<JointTable<N>>,
    lines: Vec<Vec<usize>>,
    /// Per section: its line and the entries it states.
    stated: Vec<(usize, usize)>,
}

impl<const N: usize> Default for Body<N> {
    fn default() -> Self {
        Body {
            joints: Vec::new(),
            lines: Vec::new(),
            stated: Vec::new(),
        }
    }
}

impl<const N: usize> Body<N> {
    /// Reads one line of the body.
    fn line(&mut self, line: &Line<'_>) -> Result<(), TableError> {
        match line.words.as_slice() {
            [] => Ok(()),
            ["joint", joint, "bins", bins, "entries", entries] => {
                self.section(line.number, joint, bins, entries)
            }
            ["entry", joint, bin, q @ ..] if q.len() == N => self.entry(line.number, joint, bin, q),
            ["entry", ..] => Err(syntax(
                line.number,
                format!("expected `entry I D` and {N} joint values"),
            )),
            _ => Err(syntax(
                line.number,
                "expected `joint I bins B entries E` or `entry I D q…`",
            )),
        }
    }

    /// Closes the last section and checks that every joint has one; `end` is the
    /// checksum line.
    fn finish(&mut self, end: usize) -> Result<(), TableError> {
        self.close()?;
        match Joint::<N>::from_index(self.joints.len()) {
            Some(missing) => Err(syntax(
                end,
                format!("{missing} has no section: a table has one per joint"),
            )),
            None => Ok(()),
        }
    }

    /// Checks the entry count of the last section.
    fn close(&self) -> Result<(), TableError> {
        let (Some(table), Some(&(line, stated))) = (self.joints.last(), self.stated.last()) else {
            return Ok(());
        };
        let found = table.entries.len();
        if found != stated || stated > table.bins {
            let joint = table.joint.number();
            let bins = table.bins;
            let problem = FileProblem::Count {
                joint,
                stated,
                bins,
                found,
            };
            return Err(at(line, problem));
        }
        Ok(())
    }

    /// Opens the section of `joint`.
    fn section(
        &mut self,
        line: usize,
        joint: &str,
        bins: &str,
        entries: &str,
    ) -> Result<(), TableError> {
        self.close()?;
        let joint = self.joint(line, joint)?;
        let expected = self.joints.len();
        if let Some(previous) = self.joints.last().filter(|_| joint.index() < expected) {
            let problem = FileProblem::SectionOrder {
                joint: joint.number(),
                previous: previous.joint.number(),
            };
            return Err(at(line, problem));
        }
        if joint.index() > expected {
            let message = format!(
                "joint {} has no section, and {joint}'s comes here: a table has one section per \
                 joint, in order",
                expected + 1
            );
            return Err(syntax(line, message));
        }
        let count = |word: &str, what: &str| -> Result<usize, TableError> {
            word.parse::<usize>()
                .ok()
                .filter(|&n| n <= MAX_BINS)
                .ok_or_else(|| {
                    syntax(
                        line,
                        format!("{what} `{word}` is not a count from 0 to {MAX_BINS}"),
                    )
                })
        };
        let bins = count(bins, "the bin count")?;
        let stated = count(entries, "the entry count")?;
        self.joints.push(JointTable {
            joint,
            bins,
            entries: Vec::with_capacity(stated),
        });
        self.lines.push(Vec::with_capacity(stated));
        self.stated.push((line, stated));
        Ok(())
    }

    /// The joint numbered `word`.
    fn joint(&self, line: usize, word: &str) -> Result<Joint<N>, TableError> {
        word.parse::<usize>()
            .ok()
            .and_then(Joint::new)
            .ok_or_else(|| syntax(line, format!("`{word}` is not a joint from 1 to {N}")))
    }

    /// Adds one entry to the open section.
    fn entry(&mut self, line: usize, joint: &str, bin: &str, q: &[&str]) -> Result<(), TableError> {
        let joint = self.joint(line, joint)?;
        let bin: i32 = bin.parse().map_err(|_| {
            syntax(
                line,
                format!("the bin `{bin}` is not a whole number of degrees"),
            )
        })?;
        let mut config = Config::<N>::zeros();
        for (k, word) in q.iter().enumerate() {
            config[k] = word
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    syntax(line, format!("q{} `{word}` is not a finite number", k + 1))
                })?;
        }
        let (Some(table), Some(lines)) = (self.joints.last_mut(), self.lines.last_mut()) else {
            return Err(syntax(
                line,
                format!("an entry of {joint} before any `joint` section"),
            ));
        };
        if table.joint != joint {
            let section = table.joint;
            return Err(syntax(
                line,
                format!("an entry of {joint} in the section of {section}"),
            ));
        }
        if let (Some(&(previous, _)), Some(&first)) = (table.entries.last(), lines.last()) {
            let joint = joint.number();
            if bin == previous {
                return Err(at(line, FileProblem::Duplicate { joint, bin, first }));
            }
            if bin < previous {
                return Err(at(
                    line,
                    FileProblem::EntryOrder {
                        joint,
                        bin,
                        previous,
                    },
                ));
            }
        }
        let stated = self.stated.last().map_or(0, |&(_, stated)| stated);
        if table.entries.len() >= stated {
            let (joint, bins) = (joint.number(), table.bins);
            let found = table.entries.len() + 1;
            return Err(at(
                line,
                FileProblem::Count {
                    joint,
                    stated,
                    bins,
                    found,
                },
            ));
        }
        table.entries.push((bin, config));
        lines.push(line);
        Ok(())
    }
}
