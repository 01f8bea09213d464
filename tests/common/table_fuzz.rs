//! The table-file fuzz target, [`fuzz_table`]: any bytes read as a table of the planar
//! arm and of the K-1207i must give an answer, never a panic, and a table accepted must
//! pass every check again, here, independently of the reader. It depends on `swingarm`
//! and `swingarm-generated` only, so a cargo-fuzz target can include this file as it is
//! (`#[path = "…/tests/common/table_fuzz.rs"] mod table_fuzz;`) and call
//! `table_fuzz::fuzz_table(data)`.

#![allow(
    dead_code,
    unreachable_pub,
    clippy::panic,
    reason = "shared by the property tests and a fuzz target; a failed check panics"
)]

use std::sync::OnceLock;

use swingarm::ranges::{RangeOptions, joint_ranges};
use swingarm::table::{ENTRY_TOLERANCE, MAX_BINS, Table};
use swingarm::{JointLimits, Swing, SwingAngles};
use swingarm_generated::{K1207i, Planar3R};

/// The planar arm's table file, built once: the seed of the mutations and the corpus.
pub fn planar_text() -> &'static str {
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| {
        let ranges = joint_ranges(&Planar3R, &RangeOptions::default());
        let ranges = ranges.unwrap_or_else(|e| panic!("the planar arm is admissible: {e}"));
        let table = Table::build(&Planar3R, "Planar3R", &ranges);
        table
            .unwrap_or_else(|e| panic!("its ranges are its own: {e}"))
            .to_text()
    })
}

/// CRC-32 (IEEE, reflected `0xEDB88320`), bit by bit: written apart from the reader's
/// table-driven one, so the two check each other.
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &byte in bytes {
        crc ^= u32::from(byte);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// `body` (every line before the checksum, each ending in a newline) with its checksum
/// line: how a writer that means it seals a table.
pub fn sealed(body: &str) -> String {
    format!("{body}checksum crc32 {:08x}\n", crc32(body.as_bytes()))
}

/// The lines of `text` before its last line (the checksum, in a table file), each with
/// its newline.
pub fn body(text: &str) -> String {
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    lines[..lines.len().saturating_sub(1)].concat()
}

/// Every check of a table file, made again on an accepted `table` read from `text` for
/// `arm`: the checksum line is last and right, sections ascend by joint, entries ascend
/// strictly by bin, counts are within bounds, every entry is within the limits, on its
/// bin and settled, and the table writes back to a file read as the same table.
pub fn check_accepted<const N: usize, A: SwingAngles<N>>(arm: &A, text: &str, table: &Table<N>) {
    let mut start = 0;
    let mut last = (0, "");
    for line in text.split_inclusive('\n') {
        if !line.trim().is_empty() {
            last = (start, line);
        }
        start += line.len();
    }
    let stated = last.1.split_whitespace().collect::<Vec<_>>().join(" ");
    let computed = crc32(&text.as_bytes()[..last.0]);
    assert_eq!(
        stated,
        format!("checksum crc32 {computed:08x}"),
        "accepted a file whose checksum is wrong"
    );
    assert_eq!(
        table.joints.len(),
        N,
        "accepted a table without a section per joint"
    );
    let limits = arm.chain().limits();
    for (k, joint) in table.joints.iter().enumerate() {
        assert_eq!(joint.joint.index(), k, "sections out of order");
        assert!(
            joint.bins <= MAX_BINS && joint.entries.len() <= joint.bins,
            "counts"
        );
        for pair in joint.entries.windows(2) {
            assert!(
                pair[0].0 < pair[1].0,
                "entries of {} not ascending",
                joint.joint
            );
        }
        for (bin, q) in &joint.entries {
            for (limit, &x) in limits.iter().zip(q.iter()) {
                let inside = match limit {
                    JointLimits::Free => x.abs() <= 4.0 * std::f64::consts::PI,
                    range => range.contains(x),
                };
                assert!(inside, "{} bin {bin}: {x} outside its limits", joint.joint);
            }
            let at = q[joint.joint.index()].to_degrees();
            assert!(
                (at - f64::from(*bin)).abs() <= 0.5 + 1e-9,
                "bin {bin} holds {at}°"
            );
            match arm.swing_angle(joint.joint, q) {
                Swing::Regular { angle, .. } => {
                    assert!(angle.abs() <= ENTRY_TOLERANCE, "bin {bin}: θ̂ = {angle}");
                }
                other => panic!("{} bin {bin}: swing angle {other:?}", joint.joint),
            }
        }
    }
    let again = table.to_text();
    match Table::<N>::read(&again, arm) {
        Ok(back) => assert_eq!(&back, table, "the table does not write back as itself"),
        Err(why) => panic!("the table written back is refused: {why}"),
    }
}

/// The fuzz target: `data` read as a table of the planar arm and of the K-1207i. Never
/// panics on its own; panics (a finding) when the reader panics or accepts a table that
/// fails a check.
pub fn fuzz_table(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(table) = Table::<3>::read(text, &Planar3R) {
        check_accepted(&Planar3R, text, &table);
    }
    if let Ok(table) = Table::<7>::read(text, &K1207i) {
        check_accepted(&K1207i, text, &table);
    }
}
