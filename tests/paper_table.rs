//! The post-failure table of Sec. 5.2: for each joint and each 1° bin of K_i a
//! configuration within limits with θ̂_i = 0 and q_i within half a degree of the bin's
//! centre; the file round-trips and refuses other descriptions. How a damaged or edited
//! file is refused is `tests/table_files.rs`.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use swingarm::ranges::{RangeOptions, joint_ranges};
use swingarm::table::{Table, TableError};
use swingarm::{Arm, Joint, Reference, SwingAngles};
use swingarm_generated::{K1207i, Planar3R};

fn k1207i_table() -> Table<7> {
    let ranges =
        joint_ranges(&K1207i, &RangeOptions::default()).expect("the K-1207i is admissible");
    Table::build(&K1207i, "K1207i", &ranges).expect("its ranges are its own")
}

#[test]
fn k1207i_table_covers_every_bin_of_every_range() {
    let table = k1207i_table();
    let (filled, bins) = table.coverage();
    assert_eq!(filled, bins, "Sec. 5.2 target: 100 % coverage");
    assert!(
        bins > 1800,
        "the K-1207i's ranges span {bins} one-degree bins"
    );
    let limits = K1207i.chain().limits();
    for joint_table in &table.joints {
        for (bin, q) in &joint_table.entries {
            let i = joint_table.joint.index();
            assert!(
                (q[i].to_degrees() - f64::from(*bin)).abs() <= 0.5 + 1e-9,
                "{} bin {bin}: q = {}",
                joint_table.joint,
                q[i]
            );
            let swing = K1207i.swing_angle(joint_table.joint, q).angle();
            assert!(
                swing.abs() < 1e-9,
                "{} bin {bin}: θ̂ = {swing}",
                joint_table.joint
            );
            for (k, limit) in limits.iter().enumerate() {
                assert!(
                    limit.contains(q[k]),
                    "{} bin {bin}: joint {} outside its limits",
                    joint_table.joint,
                    k + 1
                );
            }
        }
    }
    // Joint 7 (Sec. 6.2.3) has nothing to tabulate; joint 2 only its Table 5 range.
    assert!(table.joints[6].entries.is_empty());
    assert_eq!(table.joints[1].entries.first().map(|e| e.0), Some(-131));
    assert_eq!(table.joints[1].entries.last().map(|e| e.0), Some(-71));
}

#[test]
fn planar_table_is_complete() {
    let ranges = joint_ranges(&Planar3R, &RangeOptions::default()).expect("admissible");
    let table = Table::build(&Planar3R, "Planar3R", &ranges).expect("its ranges are its own");
    let (filled, bins) = table.coverage();
    assert_eq!(filled, bins);
}

#[test]
fn the_file_round_trips_and_lookups_refuse_other_descriptions() {
    let table = k1207i_table();
    let text = table.to_text();
    assert!(text.starts_with("swingarm-table 2\nrobot K1207i\ndescription "));
    let back = Table::<7>::read(&text, &K1207i).unwrap_or_else(|why| panic!("{why}"));
    assert_eq!(back, table);
    let two = Joint::<7>::new(2).expect("joint 2");
    let q = back
        .lookup(&K1207i, two, -2.0)
        .unwrap_or_else(|why| panic!("{why}"));
    assert!((q[1] + 2.0).abs() <= 0.5f64.to_radians() + 1e-12);
    assert_eq!(
        back.lookup(&K1207i, two, 0.5),
        Err(TableError::NotTabulated {
            joint: 2,
            value: 0.5
        })
    );
    // The same arm with one mass changed is another description.
    let mut chain = *K1207i.chain();
    chain.links[3].mass += 0.001;
    let other = Reference::new("K1207i", chain);
    assert!(matches!(
        back.lookup(&other, two, -2.0),
        Err(TableError::OtherDescription { .. })
    ));
}
