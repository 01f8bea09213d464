//! The compiled fixture set: random arms from fixed seeds (`tests/common/fixtures.rs`),
//! compiled to Rust and checked in (`tests/fixtures/`, kept fresh by
//! `tests/fixtures_fresh.rs`), held to the numeric reference at 1000 configurations each:
//! every entry point, value, gradient and Hessian, the hand pose and the Jacobian.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

#[rustfmt::skip]
#[allow(dead_code, unreachable_pub, reason = "generated items this test does not all use")]
#[path = "fixtures/random_arm_1.rs"]
mod random_arm_1;
#[rustfmt::skip]
#[allow(dead_code, unreachable_pub, reason = "generated items this test does not all use")]
#[path = "fixtures/random_arm_2.rs"]
mod random_arm_2;
#[rustfmt::skip]
#[allow(dead_code, unreachable_pub, reason = "generated items this test does not all use")]
#[path = "fixtures/random_arm_3.rs"]
mod random_arm_3;
#[rustfmt::skip]
#[allow(dead_code, unreachable_pub, reason = "generated items this test does not all use")]
#[path = "fixtures/random_arm_4.rs"]
mod random_arm_4;

use swingarm::Reference;

use common::cross::cross_check;
use common::fixtures::{FIXTURES, fixture};

/// The reference for fixture `number`, from its checked-in description.
fn reference<const N: usize>(number: usize) -> Reference<N> {
    let f = fixture(number, FIXTURES[number - 1]);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&f.toml_path);
    let model = match swingarm_codegen::load(&path) {
        Ok(described) => described.model,
        Err(errors) => panic!("{}: {errors}", f.toml_path),
    };
    match swingarm_bridge::reference::<N>(&model) {
        Some(arm) => arm,
        None => panic!("{} has {N} joints", f.toml_path),
    }
}

#[test]
fn fixture_1_equals_the_reference() {
    cross_check(&random_arm_1::RandomArm1, &reference::<2>(1), 101);
}

#[test]
fn fixture_2_equals_the_reference() {
    cross_check(&random_arm_2::RandomArm2, &reference::<3>(2), 102);
}

#[test]
fn fixture_3_equals_the_reference() {
    cross_check(&random_arm_3::RandomArm3, &reference::<4>(3), 103);
}

#[test]
fn fixture_4_equals_the_reference() {
    cross_check(&random_arm_4::RandomArm4, &reference::<5>(4), 104);
}
