//! `swingarm ranges`, `swingarm table` and `swingarm lookup` as a user runs them: the
//! planar K_1 (Sec. 6.1.1) and Table 5 of the K-1207i (Sec. 6.2) from the command line,
//! the JSON shapes scripts depend on, a table written and read back (Sec. 5.2), and clear
//! errors with a non-zero exit for bad arguments and bad files.

#![allow(clippy::panic, reason = "a test helper fails the test by panicking")]
#![allow(
    clippy::approx_constant,
    reason = "Table 3 prints limits such as 3.1410 and 6.28; they are the paper's numbers, not pi"
)]

mod common;

use common::{json, keys, number, stderr, stdout, swingarm};

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use serde_json::Value;

fn pair(value: &Value) -> (f64, f64) {
    match value.as_array().map(Vec::as_slice) {
        Some([lower, upper]) => (number(lower), number(upper)),
        _ => panic!("{value} is not [lower, upper]"),
    }
}

/// A fresh directory under the system's temporary directory, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Self {
        let path =
            std::env::temp_dir().join(format!("swingarm-cli-ranges-{}-{name}", std::process::id()));
        if let Err(why) = std::fs::create_dir_all(&path) {
            panic!("cannot create {}: {why}", path.display());
        }
        Scratch(path)
    }

    fn file(&self, name: &str) -> String {
        self.0.join(name).display().to_string()
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn read(path: &str) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|why| panic!("cannot read {path}: {why}"))
}

fn write(path: &str, text: &str) {
    if let Err(why) = std::fs::write(path, text) {
        panic!("cannot write {path}: {why}");
    }
}

/// Every witness of `joint` puts it at a segment end, lower then upper, with one value per
/// joint.
fn check_witnesses(joint: &Value, dof: usize) {
    let witnesses = joint["witnesses"].as_array().cloned().unwrap_or_default();
    let ends: Vec<f64> = joint["postfailure"]
        .as_array()
        .cloned()
        .unwrap_or_default()
        .iter()
        .flat_map(|segment| {
            let (lower, upper) = pair(segment);
            [lower, upper]
        })
        .collect();
    let i = joint["joint"].as_u64().unwrap_or(0) as usize - 1;
    for witness in &witnesses {
        let q = witness.as_array().cloned().unwrap_or_default();
        assert_eq!(q.len(), dof, "{witness}");
        assert!(
            ends.contains(&number(&q[i])),
            "joint {}: witness {witness} is at no end of {ends:?}",
            i + 1
        );
    }
}

#[test]
fn planar_k1_is_bounded_by_atan_three_quarters() {
    let output = swingarm(&["ranges", "robots/planar3r.toml", "--json"]);
    let json = json(&output);
    assert_eq!(keys(&json), ["robot", "joints"]);
    assert_eq!(json["robot"], "Planar3R");
    let joints = json["joints"].as_array().cloned().unwrap_or_default();
    assert_eq!(joints.len(), 3);
    for (k, joint) in joints.iter().enumerate() {
        assert_eq!(
            keys(joint),
            [
                "joint",
                "limits",
                "full_range",
                "postfailure",
                "witnesses",
                "degenerate"
            ]
        );
        assert_eq!(joint["joint"], k + 1, "joints are numbered from 1");
        assert!(
            joint["limits"].is_null(),
            "the planar arm's joints are free"
        );
        check_witnesses(joint, 3);
    }
    // Sec. 6.1.1 prints K_1 = [atan(3/4) − π, −atan(−3/4)]; the upper end is a misprint:
    // physics (the arm hangs below joint one) and Fig. 4's 19.8 m² give −atan(3/4).
    let k1 = &joints[0];
    assert_eq!(k1["full_range"], false);
    let segments = k1["postfailure"].as_array().cloned().unwrap_or_default();
    assert_eq!(segments.len(), 1, "{k1}");
    let (lower, upper) = pair(&segments[0]);
    assert!(
        (lower - (0.75f64.atan() - PI)).abs() < 1e-6,
        "lower end {lower}, expected -2.498092"
    );
    assert!(
        (upper + 0.75f64.atan()).abs() < 1e-6,
        "upper end {upper}, expected -0.643501"
    );
    assert_eq!(k1["witnesses"].as_array().map(Vec::len), Some(2));
    // Eqs. 45–46 never vanish: K_2 and K_3 are the whole turn, which has no ends.
    for joint in &joints[1..] {
        assert_eq!(joint["full_range"], true, "{joint}");
        assert_eq!(joint["witnesses"].as_array().map(Vec::len), Some(0));
    }
}

#[test]
fn k1207i_ranges_are_table_5() {
    let json = json(&swingarm(&["ranges", "robots/k1207i.toml", "--json"]));
    assert_eq!(json["robot"], "K1207i");
    let joints = json["joints"].as_array().cloned().unwrap_or_default();
    assert_eq!(joints.len(), 7);
    // Table 3's limits, [lower, upper].
    let table_3 = [
        (-3.1410, 3.1410),
        (-3.0510, -0.0543),
        (-6.2800, 0.0000),
        (-3.0510, 0.0000),
        (-6.2800, 6.2800),
        (-2.9670, 0.6100),
        (-6.2800, 6.2800),
    ];
    for (joint, limits) in joints.iter().zip(table_3) {
        assert_eq!(pair(&joint["limits"]), limits, "{joint}");
        check_witnesses(joint, 7);
    }
    // Table 5, joint 2: [−2.2801, −1.2476] (the paper rounds one end and truncates the
    // other), a segment with a witness at each end (Eqs. 53–54).
    let k2 = &joints[1];
    assert_eq!(k2["full_range"], false);
    let segments = k2["postfailure"].as_array().cloned().unwrap_or_default();
    assert_eq!(segments.len(), 1, "{k2}");
    let (lower, upper) = pair(&segments[0]);
    assert!((lower + 2.2801).abs() < 2e-4, "K_2 lower end {lower}");
    assert!((upper + 1.2476).abs() < 2e-4, "K_2 upper end {upper}");
    assert_eq!(k2["witnesses"].as_array().map(Vec::len), Some(2));
    // Table 5, joints 1 and 3–6: their Table 3 limits.
    for k in [0, 2, 3, 4, 5] {
        let joint = &joints[k];
        assert_eq!(joint["full_range"], true, "{joint}");
        let segments = joint["postfailure"].as_array().cloned().unwrap_or_default();
        assert_eq!(segments.len(), 1, "{joint}");
        assert_eq!(pair(&segments[0]), table_3[k], "{joint}");
    }
    // Table 5, joint 7: none (Sec. 6.2.3, the swing angle is identically zero).
    assert_eq!(joints[6]["full_range"], false);
    assert_eq!(joints[6]["postfailure"].as_array().map(Vec::len), Some(0));
    assert_eq!(joints[6]["witnesses"].as_array().map(Vec::len), Some(0));
}

#[test]
fn text_is_laid_out_like_table_5() {
    let output = swingarm(&["ranges", "robots/planar3r.toml"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(
        text.starts_with("Planar3R: post-failure joint ranges K_i (Sec. 5.1, Table 5)"),
        "{text}"
    );
    for line in [
        "joint  upper limit  lower limit  post-failure K_i",
        "    1         free         free  [-2.4981, -0.6435]",
        "    2         free         free  full",
        "    3         free         free  full",
        "  joint 1, lower end -2.4981: q = [-2.498092,  2.498092,",
        "  joint 1, upper end -0.6435: q = [-0.643501, -2.498092,",
        "  joint 2: a full turn has no ends",
    ] {
        assert!(text.contains(line), "expected {line:?} in:\n{text}");
    }
}

#[test]
fn k1207i_table_then_lookup_round_trips() {
    let scratch = Scratch::new("k1207i");
    let table = scratch.file("k1207i.table");
    let output = swingarm(&["table", "robots/k1207i.toml", "-o", &table]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stderr(&output).contains(&table), "{}", stderr(&output));
    // Sec. 5.2: every 1° bin of every K_i is tabulated; K_7 is empty.
    let coverage = stdout(&output);
    let rows: Vec<&str> = coverage
        .lines()
        .skip_while(|line| !line.starts_with("joint  filled"))
        .skip(1)
        .collect();
    assert_eq!(rows.len(), 8, "seven joints and the total:\n{coverage}");
    for row in &rows[..6] {
        assert!(row.ends_with(" 100.0 %"), "{row}\n{coverage}");
    }
    assert!(rows[6].contains("K_i is empty"), "{coverage}");
    assert!(
        rows[7].starts_with("total") && rows[7].ends_with(" 100.0 %"),
        "{coverage}"
    );
    assert!(read(&table).starts_with("swingarm-table 2\nrobot K1207i\ndescription "));
    // Joint 2 at −120°, inside Table 5's [−2.2801, −1.2476].
    let lookup = |extra: &[&str]| {
        let mut args = vec![
            "lookup",
            &table,
            "--description",
            "robots/k1207i.toml",
            "--joint",
            "2",
            "--value",
            "-120deg",
        ];
        args.extend(extra);
        swingarm(&args)
    };
    let json = json(&lookup(&["--json"]));
    assert_eq!(keys(&json), ["joint", "value", "q"]);
    assert_eq!(json["joint"], 2);
    let value = number(&json["value"]);
    assert!((value + 2.0 * PI / 3.0).abs() < 1e-15, "{value}");
    let q = json["q"].as_array().cloned().unwrap_or_default();
    assert_eq!(q.len(), 7);
    assert!(
        (number(&q[1]) - value).abs() <= 0.5f64.to_radians(),
        "q2 = {} is within half a degree of -120°",
        q[1]
    );
    // Every joint within its Table 3 limits.
    let table_3 = [
        (-3.141, 3.141),
        (-3.051, -0.0543),
        (-6.28, 0.0),
        (-3.051, 0.0),
        (-6.28, 6.28),
        (-2.967, 0.61),
        (-6.28, 6.28),
    ];
    for (k, (lower, upper)) in table_3.into_iter().enumerate() {
        assert!(
            (lower..=upper).contains(&number(&q[k])),
            "q{} = {}",
            k + 1,
            q[k]
        );
    }
    let output = lookup(&[]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        stdout(&output).starts_with("K1207i: joint 2 at -2.094395 rad (-120.00°)")
            && stdout(&output).contains("every joint within its limits"),
        "{}",
        stdout(&output)
    );
}

#[test]
fn the_robot_name_is_recorded() {
    let scratch = Scratch::new("name");
    let table = scratch.file("planar.table");
    let output = swingarm(&[
        "table",
        "robots/planar3r.toml",
        "-o",
        &table,
        "--robot-name",
        "Fig4Arm",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        stdout(&output).starts_with("Fig4Arm: "),
        "{}",
        stdout(&output)
    );
    assert!(read(&table).starts_with("swingarm-table 2\nrobot Fig4Arm\n"));
}

#[test]
fn bad_arguments_and_files_fail_with_a_clear_message() {
    let scratch = Scratch::new("errors");
    let table = scratch.file("planar.table");
    let output = swingarm(&["table", "robots/planar3r.toml", "-o", &table]);
    assert!(output.status.success(), "{}", stderr(&output));
    // A table with line 7 broken.
    let bad = scratch.file("bad.table");
    let text: Vec<String> = read(&table)
        .lines()
        .enumerate()
        .map(|(k, line)| {
            if k == 6 {
                "entry 1 -2 zero 0 0".to_owned()
            } else {
                line.to_owned()
            }
        })
        .collect();
    write(&bad, &(text.join("\n") + "\n"));
    // The planar arm with one mass changed is another description.
    let heavier = scratch.file("heavier.toml");
    let description = read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robots/planar3r.toml"
    ));
    assert!(description.contains("mass = 10.0"));
    write(
        &heavier,
        &description.replacen("mass = 10.0", "mass = 10.5", 1),
    );
    let lookup = |table: &str, description: &str, joint: &str, value: &str| -> Vec<String> {
        [
            "lookup",
            table,
            "--description",
            description,
            "--joint",
            joint,
            "--value",
            value,
        ]
        .iter()
        .map(|s| (*s).to_owned())
        .collect()
    };
    let planar = "robots/planar3r.toml";
    let nowhere = scratch.file("nowhere.table");
    let strings = |args: &[&str]| args.iter().map(|s| (*s).to_owned()).collect::<Vec<_>>();
    let cases: Vec<(Vec<String>, Vec<String>)> = vec![
        (
            strings(&["ranges", "robots/nowhere.toml"]),
            strings(&["robots/nowhere.toml"]),
        ),
        (
            strings(&["table", "robots/nowhere.toml", "-o", &scratch.file("x")]),
            strings(&["robots/nowhere.toml"]),
        ),
        (
            strings(&["table", planar, "-o", &scratch.file("no/such/dir/x")]),
            strings(&["cannot write", "no/such/dir/x"]),
        ),
        (
            strings(&[
                "table",
                planar,
                "-o",
                &scratch.file("x"),
                "--robot-name",
                "two words",
            ]),
            strings(&["--robot-name", "one word"]),
        ),
        (lookup(&nowhere, planar, "1", "-2"), vec![nowhere.clone()]),
        (
            lookup(&table, "robots/nowhere.toml", "1", "-2"),
            strings(&["robots/nowhere.toml"]),
        ),
        (
            lookup(&table, planar, "4", "-2"),
            strings(&["--joint 4", "1 to 3"]),
        ),
        (
            lookup(&table, planar, "0", "-2"),
            strings(&["--joint 0", "1 to 3"]),
        ),
        (
            lookup(&table, planar, "1", "minus two"),
            strings(&["for '--value <X>'", "`minus two`"]),
        ),
        (
            lookup(&table, planar, "1", "-2,-1"),
            strings(&["for '--value <X>'", "give one angle"]),
        ),
        (
            lookup(&bad, planar, "1", "-2"),
            vec![format!("{bad}:7:"), "q1".to_owned()],
        ),
        // Another robot's description: the K-1207i has seven joints, the table three.
        (
            lookup(&table, "robots/k1207i.toml", "2", "-2"),
            strings(&["built for Planar3R", "rebuild"]),
        ),
        // The same arm with one mass changed: the description hash differs.
        (
            lookup(&table, &heavier, "1", "-2"),
            strings(&["rebuild", &heavier]),
        ),
        // K_1 is [−2.4981, −0.6435]: 0.5 rad is outside it.
        (
            lookup(&table, planar, "1", "0.5"),
            strings(&["--value 0.5", "K_1"]),
        ),
    ];
    for (args, expected) in &cases {
        let output = swingarm(&args.iter().map(String::as_str).collect::<Vec<_>>());
        let message = stderr(&output);
        assert!(!output.status.success(), "{args:?} succeeded");
        for part in expected {
            assert!(
                message.contains(part.as_str()),
                "{args:?}: expected {part:?} in:\n{message}"
            );
        }
        assert!(
            !message.contains("panicked"),
            "{args:?} panicked:\n{message}"
        );
    }
    assert!(Path::new(&table).exists());
}
