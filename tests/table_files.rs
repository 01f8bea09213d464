//! Table files are checked, not trusted (`swingarm::table`): a file cut short, with an
//! entry duplicated or shuffled, edited by hand, out of the limits, with a bad checksum or
//! of another version is refused with the line that is wrong; each class is refused both
//! as damage would leave it (the checksum no longer matches) and resealed, as a writer
//! that meant it would leave it (then the check of the class itself speaks).

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::table_fuzz::{body, planar_text, sealed};
use swingarm::ranges::{RangeOptions, joint_ranges};
use swingarm::table::{ENTRY_TOLERANCE, FileProblem, Table, TableError};
use swingarm::{Arm, JointLimits, Reference};
use swingarm_generated::{K1207i, Planar3R};

/// The body of the planar table as lines, each with its newline.
fn lines() -> Vec<String> {
    body(planar_text())
        .split_inclusive('\n')
        .map(str::to_owned)
        .collect()
}

/// The index of the `nth` entry of `joint` in `lines`.
fn entry(lines: &[String], joint: usize, nth: usize) -> usize {
    let prefix = format!("entry {joint} ");
    let mut entries = lines
        .iter()
        .enumerate()
        .filter(|(_, l)| l.starts_with(&prefix));
    entries
        .nth(nth)
        .map(|(k, _)| k)
        .unwrap_or_else(|| panic!("no entry {nth} of joint {joint}"))
}

/// `lines[at]` with word `word` replaced by `f` of it.
fn edit(lines: &mut [String], at: usize, word: usize, f: impl Fn(&str) -> String) {
    let mut words: Vec<String> = lines[at].split_whitespace().map(str::to_owned).collect();
    words[word] = f(&words[word]);
    lines[at] = words.join(" ") + "\n";
}

/// The lines as damage leaves them (the original checksum line kept) and resealed.
fn both(lines: &[String]) -> (String, String) {
    let checksum = planar_text()
        .split_inclusive('\n')
        .next_back()
        .unwrap_or("");
    (lines.concat() + checksum, sealed(&lines.concat()))
}

/// The error reading `text` for the planar arm: its line and problem.
fn refused(text: &str) -> (usize, FileProblem) {
    match Table::<3>::read(text, &Planar3R) {
        Err(TableError::File { line, problem }) => (line, problem),
        other => panic!("expected a file error, got {other:?}"),
    }
}

/// `text` is refused at its checksum line, `line`, as changed.
fn refused_by_checksum(text: &str, line: usize) {
    let (at, problem) = refused(text);
    assert_eq!(at, line, "{problem}");
    assert!(matches!(problem, FileProblem::Checksum { .. }), "{problem}");
    assert!(
        problem.to_string().contains("changed or damaged"),
        "{problem}"
    );
}

#[test]
fn a_table_written_reads_back_as_itself() {
    let table = Table::<3>::read(planar_text(), &Planar3R).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(table.to_text(), planar_text());
    let (filled, bins) = table.coverage();
    assert!(filled == bins && bins > 700, "{filled} of {bins}");
}

#[test]
fn truncated_files_are_refused() {
    let all = lines();
    // Cut at a line boundary, anywhere: the checksum line is gone.
    for keep in [1, 4, 5, all.len() / 2, all.len()] {
        let text: String = all[..keep].concat();
        let (line, problem) = refused(&text);
        assert_eq!(
            (line, problem),
            (keep + 1, FileProblem::Truncated),
            "kept {keep}"
        );
    }
    // Cut within a line: a shorter last line, or a last number cut short.
    let whole = all.concat();
    let (line, problem) = refused(&whole[..whole.len() - 7]);
    assert!(
        matches!(problem, FileProblem::Truncated | FileProblem::Syntax(_)),
        "{problem}"
    );
    assert!((all.len()..=all.len() + 1).contains(&line), "line {line}");
    // Cut, then resealed: the last section holds fewer entries than it states.
    let cut = all.len() - 10;
    let (line, problem) = refused(&sealed(&all[..cut].concat()));
    assert_eq!(
        line,
        all.iter()
            .rposition(|l| l.starts_with("joint"))
            .map(|k| k + 1)
            .unwrap_or(0)
    );
    assert!(
        matches!(problem, FileProblem::Count { joint: 3, .. }),
        "{problem}"
    );
    // Whole sections cut and resealed: a joint without a section.
    let section = all
        .iter()
        .position(|l| l.starts_with("joint 3"))
        .unwrap_or(0);
    let (line, problem) = refused(&sealed(&all[..section].concat()));
    assert_eq!(line, section + 1);
    assert!(
        problem.to_string().contains("joint 3 has no section"),
        "{problem}"
    );
}

#[test]
fn duplicated_entries_are_refused() {
    let mut all = lines();
    let at = entry(&all, 2, 100);
    all.insert(at, all[at].clone());
    let (damaged, resealed) = both(&all);
    for text in [damaged, resealed] {
        let (line, problem) = refused(&text);
        assert_eq!(line, at + 2);
        assert!(
            matches!(problem, FileProblem::Duplicate { joint: 2, first, .. } if first == at + 1),
            "{problem}"
        );
    }
    // A section twice.
    let mut all = lines();
    let (two, three) = (
        all.iter()
            .position(|l| l.starts_with("joint 2"))
            .unwrap_or(0),
        all.iter()
            .position(|l| l.starts_with("joint 3"))
            .unwrap_or(0),
    );
    let section: Vec<String> = all[two..three].to_vec();
    all.extend(section);
    let (line, problem) = refused(&sealed(&all.concat()));
    assert!(line > three, "line {line}");
    assert_eq!(
        problem,
        FileProblem::SectionOrder {
            joint: 2,
            previous: 3
        }
    );
}

#[test]
fn shuffled_entries_are_refused() {
    let mut all = lines();
    let at = entry(&all, 3, 40);
    all.swap(at, at + 1);
    let (damaged, resealed) = both(&all);
    for text in [damaged, resealed] {
        let (line, problem) = refused(&text);
        assert_eq!(line, at + 2);
        assert!(
            matches!(problem, FileProblem::EntryOrder { joint: 3, .. }),
            "{problem}"
        );
    }
    // Sections swapped.
    let mut all = lines();
    let two = all
        .iter()
        .position(|l| l.starts_with("joint 2"))
        .unwrap_or(0);
    let three = all
        .iter()
        .position(|l| l.starts_with("joint 3"))
        .unwrap_or(0);
    let section: Vec<String> = all.drain(two..three).collect();
    all.extend(section);
    let (line, problem) = refused(&sealed(&all.concat()));
    assert_eq!(line, two + 1);
    assert!(
        problem.to_string().contains("joint 2 has no section"),
        "{problem}"
    );
}

#[test]
fn an_edited_angle_is_refused() {
    // q1 + 0.14 turns the whole arm against gravity: θ̂_2 = −0.14 rad there.
    let mut all = lines();
    let at = entry(&all, 2, 50);
    edit(&mut all, at, 3, |q1| {
        format!("{:?}", q1.parse::<f64>().unwrap_or(0.0) + 0.14)
    });
    let (damaged, resealed) = both(&all);
    refused_by_checksum(&damaged, all.len() + 1);
    let (line, problem) = refused(&resealed);
    assert_eq!(line, at + 1);
    match problem {
        FileProblem::Swing { joint: 2, angle } => assert!((angle + 0.14).abs() < 1e-9, "{angle}"),
        other => panic!("{other}"),
    }
    // An edit of 1e-6 rad is found too: the tolerance is 1e-9.
    const { assert!(ENTRY_TOLERANCE < 1e-6) };
    let mut all = lines();
    let at = entry(&all, 1, 20);
    edit(&mut all, at, 3, |q1| {
        format!("{:?}", q1.parse::<f64>().unwrap_or(0.0) + 1e-6)
    });
    let (line, problem) = refused(&sealed(&all.concat()));
    assert_eq!(line, at + 1);
    assert!(
        matches!(problem, FileProblem::Swing { joint: 1, .. }),
        "{problem}"
    );
    // So is the bin of an entry moved off its value.
    let mut all = lines();
    let at = entry(&all, 1, 0);
    edit(&mut all, at, 2, |bin| {
        format!("{}", bin.parse::<i32>().unwrap_or(0) - 3)
    });
    let (line, problem) = refused(&sealed(&all.concat()));
    assert_eq!(line, at + 1);
    assert!(
        matches!(problem, FileProblem::OffBin { joint: 1, .. }),
        "{problem}"
    );
}

#[test]
fn out_of_limits_values_are_refused() {
    for (joint, word, value) in [(2, 3, "1e308"), (1, 5, "-1e308"), (3, 4, "13")] {
        let mut all = lines();
        let at = entry(&all, joint, 10);
        edit(&mut all, at, word, |_| value.to_owned());
        let (damaged, resealed) = both(&all);
        refused_by_checksum(&damaged, all.len() + 1);
        let (line, problem) = refused(&resealed);
        assert_eq!(line, at + 1);
        assert!(
            matches!(problem, FileProblem::Limits { joint, free: true, .. } if joint == word - 2),
            "{problem}"
        );
    }
    // A joint with limits: the planar arm with joint 3 held to [−3, 3], its own table.
    let mut chain = *Planar3R.chain();
    chain.links[2].limits = JointLimits::Range {
        lower: -3.0,
        upper: 3.0,
    };
    let limited = Reference::new("Limited", chain);
    let ranges = joint_ranges(&limited, &RangeOptions::default()).expect("admissible");
    let text = Table::build(&limited, "Limited", &ranges)
        .expect("its ranges")
        .to_text();
    let mut all: Vec<String> = body(&text)
        .split_inclusive('\n')
        .map(str::to_owned)
        .collect();
    let at = entry(&all, 1, 10);
    edit(&mut all, at, 5, |_| "3.0000001".to_owned());
    match Table::<3>::read(&sealed(&all.concat()), &limited) {
        Err(TableError::File { line, problem }) => {
            assert_eq!(line, at + 1);
            assert!(
                matches!(
                    problem,
                    FileProblem::Limits {
                        joint: 3,
                        free: false,
                        ..
                    }
                ),
                "{problem}"
            );
        }
        other => panic!("{other:?}"),
    }
    // Not a number at all.
    for value in ["NaN", "inf", "1e999", "0x10"] {
        let mut all = lines();
        let at = entry(&all, 1, 3);
        edit(&mut all, at, 4, |_| value.to_owned());
        let (line, problem) = refused(&sealed(&all.concat()));
        assert_eq!(line, at + 1);
        assert!(problem.to_string().contains("q2"), "{value}: {problem}");
    }
}

#[test]
fn a_bad_checksum_is_refused() {
    let all = lines();
    let digits = planar_text()
        .trim_end()
        .rsplit(' ')
        .next()
        .unwrap_or("")
        .to_owned();
    let flipped: String = digits.chars().rev().collect();
    for last in [
        format!("checksum crc32 {flipped}\n"),
        "checksum crc32 00000000\n".to_owned(),
        format!("checksum crc32 {}\n", &digits[..7]),
        format!("checksum md5 {digits}\n"),
    ] {
        let text = all.concat() + &last;
        let (line, problem) = refused(&text);
        assert_eq!(line, all.len() + 1, "{last}");
        assert!(
            matches!(
                problem,
                FileProblem::Checksum { .. } | FileProblem::Syntax(_)
            ),
            "{last}: {problem}"
        );
    }
    // A checksum line in the middle, or a line after it.
    let mut middle = all.clone();
    middle.insert(10, "checksum crc32 00000000\n".to_owned());
    assert_eq!(refused(&sealed(&middle.concat())).0, 11);
    let after = planar_text().to_owned() + "entry 1 0 0 0 0\n";
    assert_eq!(refused(&after).0, all.len() + 1);
    // The checksum is CRC-32 as zlib computes it, over every byte before its line.
    let stated = u32::from_str_radix(&digits, 16).unwrap_or(0);
    assert_eq!(stated, common::table_fuzz::crc32(all.concat().as_bytes()));
}

#[test]
fn a_wrong_version_is_refused() {
    let text = planar_text();
    let old = text.replacen("swingarm-table 2", "swingarm-table 1", 1);
    let (line, problem) = refused(&old);
    assert_eq!(line, 1);
    assert_eq!(problem, FileProblem::Version { found: "1".into() });
    let message = problem.to_string();
    assert!(
        message.contains("version 1") && message.contains("rebuild"),
        "{message}"
    );
    for (text, expected) in [
        (
            text.replacen("swingarm-table 2", "swingarm-table 3", 1),
            "version 3",
        ),
        ("".to_owned(), "cut short"),
        ("robot K\n".to_owned(), "not a swingarm table"),
        ("\u{0}\u{1}\u{2}".to_owned(), "not a swingarm table"),
    ] {
        let (line, problem) = refused(&text);
        assert_eq!(line, 1, "{text:?}");
        assert!(
            problem.to_string().contains(expected),
            "{text:?}: {problem}"
        );
    }
}

#[test]
fn a_table_of_another_arm_is_refused() {
    // Seven joints: the header says three.
    match Table::<7>::read(planar_text(), &K1207i) {
        Err(TableError::File { line: 4, problem }) => {
            assert_eq!(
                problem,
                FileProblem::Dof {
                    found: "3".into(),
                    expected: 7
                }
            );
        }
        other => panic!("{other:?}"),
    }
    // The same joint count, one mass changed: another description.
    let mut chain = *Planar3R.chain();
    chain.links[1].mass = 10.5;
    let heavier = Reference::new("Planar3R", chain);
    let read = Table::<3>::read(planar_text(), &heavier);
    assert!(
        matches!(read, Err(TableError::OtherDescription { .. })),
        "{read:?}"
    );
    // An arm outside the admissible ranges is refused before the file is read.
    chain.links[1].mass = f64::NAN;
    let broken = Reference::new("Planar3R", chain);
    let read = Table::<3>::read(planar_text(), &broken);
    assert!(matches!(read, Err(TableError::Chain(_))), "{read:?}");
}

#[test]
fn malformed_lines_name_the_line() {
    let header = "swingarm-table 2\nrobot K\ndescription 00000000000000ff\ndof 3\n";
    let cases = [
        (
            "swingarm-table 2\nrobot K\ndescription xyz\ndof 3\n",
            3,
            "hexadecimal",
        ),
        (
            "swingarm-table 2\nrobot K\ndescription 00ff\ndof 3\n",
            3,
            "16 hexadecimal",
        ),
        ("swingarm-table 2\nrobot K\n", 3, "expected `description"),
        (
            &format!("{header}entry 1 10 0 0 0\n"),
            5,
            "before any `joint` section",
        ),
        (
            &format!("{header}joint 9 bins 3 entries 0\n"),
            5,
            "not a joint from 1 to 3",
        ),
        (
            &format!("{header}joint 1 bins 3\n"),
            5,
            "expected `joint I bins B entries E`",
        ),
        (
            &format!("{header}joint 1 bins 99999999999 entries 0\n"),
            5,
            "bin count",
        ),
        (
            &format!("{header}joint 1 bins 3 entries 1\nentry 1 x 0 0 0\n"),
            6,
            "whole number",
        ),
        (
            &format!("{header}joint 1 bins 3 entries 1\nentry 1 1 0 0\n"),
            6,
            "3 joint values",
        ),
        (
            &format!("{header}joint 1 bins 1 entries 1\nentry 1 1 0 0 0\nentry 1 2 0 0 0\n"),
            7,
            "states 1 entries",
        ),
        (
            &format!("{header}joint 2 bins 0 entries 0\n"),
            5,
            "joint 1 has no section",
        ),
    ];
    for (text, line, expected) in cases {
        let text = sealed(text);
        let (at, problem) = refused(&text);
        assert_eq!(at, line, "{text:?}: {problem}");
        assert!(
            problem.to_string().contains(expected),
            "{text:?}: {problem}"
        );
    }
}
