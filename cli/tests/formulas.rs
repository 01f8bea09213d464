//! `swingarm formulas` as a user runs it on a description with run-time parameters
//! (issue 19, §1): the parameters as symbols with their names and defaults, θ̂_7 ≡ 0 of
//! the K-1207i as a run-time state; `--fixed` the formulas at the defaults, with Eq. 7
//! proven for joint 7 as the fixed-value entry points use it.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{stderr, stdout, swingarm};

/// What `swingarm ARGS` printed, after checking it succeeded.
fn printed(args: &[&str]) -> String {
    let output = swingarm(args);
    assert!(output.status.success(), "{args:?}: {}", stderr(&output));
    stdout(&output)
}

#[test]
fn the_payload_enters_as_symbols_and_joint_7_is_a_run_time_state() {
    let text = printed(&["formulas", "robots/k1207i.toml", "--joint", "7"]);
    for expected in [
        "m_p = payload_mass (default 0 kg)",
        "c_p,y = payload_com.y (default 0 m, in frame 7)",
        "s*_x = m_p·c_p,x·cos(q7) - m_p·c_p,y·sin(q7)",
        "θ̂_7 ≡ 0 (Eq. 7) while m_p·c_p,x = m_p·c_p,y = 0, as at the defaults",
        "joint 7's axis",
    ] {
        assert!(text.contains(expected), "lacks {expected:?}:\n{text}");
    }
    let latex = printed(&["formulas", "robots/k1207i.toml", "--joint", "7", "--latex"]);
    assert!(
        latex.contains("%   m_{p} = payload_mass (default 0 kg)"),
        "{latex}"
    );
    assert!(latex.contains("m_{p} c_{p,x} \\cos(q_7)"), "{latex}");
}

#[test]
fn fixed_prints_the_formulas_at_the_defaults() {
    let fixed = printed(&["formulas", "robots/k1207i.toml", "--fixed"]);
    assert!(
        fixed.contains("θ̂_7 ≡ 0 (Eq. 7: s*_6 is parallel to z_6 everywhere)"),
        "{fixed}"
    );
    assert!(!fixed.contains("payload_mass") && !fixed.contains("m_p"));
    // An arm without parameters prints the same either way.
    let fixed_arm = "tests/fixtures/random_arm_1.toml";
    assert_eq!(
        printed(&["formulas", fixed_arm, "--fixed"]),
        printed(&["formulas", fixed_arm])
    );
}
