//! The cost of run-time parameters (issue 19, §1), counted: the all-joint entry points of
//! the K-1207i holding the payload of the `parameterised/…` variants (2 kg off joint 7's
//! axis) cost at most 1.25× the instructions of the same arm with that payload compiled
//! in (`baked/…`, `bench/k1207i_held.toml`), and the Hessians at most 1.40× those of the
//! empty hand (`generated/…`), where θ̂_7 ≡ 0 and every `∂θ̂_i/∂q7 ≡ 0` skip work a payload
//! off the axis makes real, in the baked code too.
//!
//! Counted as `bench/instructions.sh` counts (callgrind, inside `swingarm_bench::evaluate`,
//! the difference of two runs so that one-time costs cancel), in this test's build of the
//! `instructions` binary: its profile's optimisation gives other counts than a release
//! build, so the ratios are asserted, not the counts. Needs valgrind; without it the test
//! says what it skipped, unless `SWINGARM_CI` is set (`.ci/run` installs it).

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::process::Command;

/// The most instructions of a parameterised entry point per one of the baked arm's.
const BAKED_BOUND: f64 = 1.25;
/// The most instructions of the parameterised Hessians per one of the empty hand's.
const EMPTY_HAND_BOUND: f64 = 1.40;

/// Instructions per evaluation of `variant`, or why they cannot be counted.
fn instructions(variant: &str) -> Result<f64, String> {
    let collected = |calls: usize| -> Result<u64, String> {
        let output = Command::new("valgrind")
            .args([
                "--tool=callgrind",
                "--callgrind-out-file=/dev/null",
                "--toggle-collect=swingarm_bench::evaluate",
                env!("CARGO_BIN_EXE_instructions"),
                variant,
                &calls.to_string(),
            ])
            .output()
            .map_err(|e| format!("valgrind cannot run: {e}"))?;
        let stderr = String::from_utf8_lossy(&output.stderr);
        let line = (stderr.lines())
            .find_map(|l| l.split("Collected :").nth(1))
            .ok_or_else(|| format!("callgrind said no count for {variant}:\n{stderr}"))?;
        (line.trim().parse::<u64>()).map_err(|e| format!("callgrind's count {line:?}: {e}"))
    };
    let (a, b) = (collected(200)?, collected(400)?);
    Ok(b.saturating_sub(a) as f64 / 200.0)
}

#[test]
fn parameterised_entry_points_are_within_their_bounds() {
    let orders = ["values", "gradients", "hessians"];
    let counted: Result<Vec<[f64; 3]>, String> = orders
        .iter()
        .map(|order| {
            Ok([
                instructions(&format!("parameterised/{order}"))?,
                instructions(&format!("baked/{order}"))?,
                instructions(&format!("generated/{order}"))?,
            ])
        })
        .collect();
    let counted = match counted {
        Ok(counted) => counted,
        Err(why) if std::env::var_os("SWINGARM_CI").is_some() => {
            panic!("SWINGARM_CI is set but the instructions cannot be counted: {why}")
        }
        Err(why) => {
            println!("skipped: {why}");
            return;
        }
    };
    for (order, [parameterised, baked, empty]) in orders.iter().zip(&counted) {
        println!(
            "{order}: parameterised {parameterised:.0}, baked {baked:.0} ({:.2}×), empty hand \
             {empty:.0} ({:.2}×)",
            parameterised / baked,
            parameterised / empty
        );
        assert!(
            *parameterised <= BAKED_BOUND * baked,
            "{order}: {parameterised} instructions with the payload at run time, more than \
             {BAKED_BOUND}× the {baked} with it compiled in"
        );
    }
    let [parameterised, _, empty] = counted[2];
    assert!(
        parameterised <= EMPTY_HAND_BOUND * empty,
        "Hessians: {parameterised} instructions with the payload at run time, more than \
         {EMPTY_HAND_BOUND}× the empty hand's {empty}"
    );
}
