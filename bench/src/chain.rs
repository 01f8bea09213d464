//! General spatial chains for the compile-cost benchmark (`bench/compile_cost.sh`) and the
//! test that holds the compiler's cost to polynomial growth (`tests/compile_growth.rs`).
//!
//! Joint `k` (from 1) turns about z when `k` is odd and about y when it is even, behind a
//! fixed `rpy` rotation with no component a quarter turn and an offset off every axis; each
//! link has a mass and a centre of mass off its axis. No twist is a multiple of π/2, so no
//! product of cosines and sines vanishes: the expanded swing terms of joint 1 have about
//! `3ⁿ/2` frequencies, the worst case of the canonical form.

use std::fmt::Write as _;

/// The URDF text of the general chain of `joints` joints (named `ChainN`).
pub fn urdf(joints: usize) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\"?>");
    let _ = writeln!(out, "<robot name=\"chain{joints}\">");
    let _ = writeln!(out, "  <link name=\"base\"/>");
    for k in 1..=joints {
        let x = k as f64;
        let axis = if k % 2 == 0 { "0 1 0" } else { "0 0 1" };
        let parent = if k == 1 {
            "base".to_string()
        } else {
            format!("l{}", k - 1)
        };
        let _ = writeln!(
            out,
            "  <joint name=\"j{k}\" type=\"revolute\">\n    \
             <origin rpy=\"{:.3} {:.3} {:.3}\" xyz=\"0.050 {:.3} 0.200\"/>\n    \
             <parent link=\"{parent}\"/>\n    <child link=\"l{k}\"/>\n    \
             <axis xyz=\"{axis}\"/>\n    \
             <limit effort=\"10\" lower=\"-3\" upper=\"3\" velocity=\"1\"/>\n  </joint>",
            0.1 * x,
            -0.2 + 0.05 * x,
            0.3 - 0.03 * x,
            0.02 * x,
        );
        let _ = writeln!(
            out,
            "  <link name=\"l{k}\">\n    <inertial>\n      \
             <origin rpy=\"0 0 0\" xyz=\"0.010 {:.3} 0.050\"/>\n      \
             <mass value=\"{:.2}\"/>\n      \
             <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>\n    \
             </inertial>\n  </link>",
            0.01 * x,
            2.0 - 0.1 * x,
        );
    }
    let _ = writeln!(out, "</robot>");
    out
}
