//! `swingarm::batch::BatchReference` against the numeric reference: every entry point of
//! every joint at 1000 configurations to 1e-10 (`tests/common/cross.rs`), on the bundled
//! arms, the URDF arms and the random fixtures; the batch methods equal one-at-a-time
//! evaluation at every lane, bit for bit, for counts that fill the lanes and counts that do not, and refuse a length
//! mismatch.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use swingarm::batch::{BatchReference, LANES};
use swingarm::{Config, Joint, Reference, Swing, SwingAngles};

use common::Sampler;
use common::cross::cross_check;

fn batch<const N: usize>(reference: &Reference<N>) -> BatchReference<N> {
    BatchReference::from_reference(reference.clone())
}

fn configurations<const N: usize>(reference: &Reference<N>, count: usize) -> Vec<Config<N>> {
    let mut sampler = Sampler::new(0xba7c);
    let limits = swingarm::Arm::chain(reference).limits();
    (0..count).map(|_| sampler.config(&limits)).collect()
}

/// The batch and single evaluations agree with the reference, and with each other bit for
/// bit.
fn check<const N: usize>(file: &str) {
    let reference = common::reference::<N>(file);
    let arm = batch(&reference);
    cross_check(&arm, &reference, 0x5eed);
    for count in [0, 1, LANES - 1, LANES, 4 * LANES + 3] {
        let mut q = configurations(&reference, count);
        if let Some(first) = q.first_mut() {
            first[0] = f64::NAN;
        }
        for joint in Joint::<N>::all() {
            let mut values = vec![Swing::Invalid; count];
            let mut gradients = vec![Swing::Invalid; count];
            let mut hessians = vec![Swing::Invalid; count];
            let answers = [
                arm.swing_angles_batch(joint, &q, &mut values),
                arm.swing_gradients_batch(joint, &q, &mut gradients),
                arm.swing_hessians_batch(joint, &q, &mut hessians),
            ];
            assert!(
                answers.iter().all(Result::is_ok),
                "{file} {joint}: {answers:?}"
            );
            for (r, q) in q.iter().enumerate() {
                let want = reference.swing_angle(joint, q);
                assert_eq!(
                    values[r],
                    arm.swing_angle(joint, q),
                    "{file} {joint} at {r}"
                );
                assert_eq!(gradients[r], arm.swing_gradient(joint, q));
                assert_eq!(hessians[r], arm.swing_hessian(joint, q));
                assert_eq!(values[r].state(), want.state(), "{file} {joint} at {r}");
                assert!(common::close(values[r].angle(), want.angle(), 1e-12) || r == 0);
            }
            if count > 0 {
                assert!(values[0].is_invalid(), "a NaN joint is Invalid");
            }
        }
    }
}

#[test]
fn the_bundled_arms_agree_with_the_reference() {
    check::<3>("planar3r.toml");
    check::<7>("k1207i.toml");
    check::<7>("panda.toml");
    check::<6>("ur5.toml");
    check::<7>("xarm7.toml");
}

#[test]
fn random_arms_agree_with_the_reference() {
    for number in 1..=4 {
        let path =
            common::robot_path("../tests/fixtures").join(format!("random_arm_{number}.toml"));
        let described = swingarm_codegen::load(&path)
            .unwrap_or_else(|errors| panic!("{}: {errors}", path.display()));
        struct Job(swingarm_codegen::model::Model);
        impl swingarm_bridge::WithDof for Job {
            type Output = ();
            fn run<const N: usize>(self) {
                let reference = swingarm_bridge::reference::<N>(&self.0).expect("its joints");
                cross_check(&batch(&reference), &reference, 0xf1);
            }
        }
        swingarm_bridge::with_dof(described.model.dof(), Job(described.model));
    }
}

#[test]
fn flat_arrays_are_rows_of_configurations() {
    let reference = common::reference::<7>("k1207i.toml");
    let arm = batch(&reference);
    let q = configurations(&reference, 6);
    let flat: Vec<f64> = q.iter().flat_map(|q| q.iter().copied()).collect();
    let joint = Joint::new(2).expect("joint 2");
    let (mut theta, mut gradient) = (vec![0.0; 6], vec![0.0; 42]);
    assert!(
        arm.swing_gradients_into(joint, &flat, &mut theta, &mut gradient)
            .is_ok()
    );
    for (r, q) in q.iter().enumerate() {
        let want = reference.swing_gradient(joint, q);
        assert!(
            common::close(theta[r], want.angle(), 1e-12),
            "{} vs {}",
            theta[r],
            want.angle()
        );
        let g = want
            .gradient()
            .map(|g| g.iter().copied().collect::<Vec<_>>());
        let g = g.unwrap_or_else(|| vec![0.0; 7]);
        for (x, y) in gradient[7 * r..7 * r + 7].iter().zip(&g) {
            assert!((x - y).abs() <= 1e-10 * y.abs().max(1.0), "{x} vs {y}");
        }
    }
    let short = arm.swing_gradients_into(joint, &flat[..41], &mut theta, &mut gradient);
    assert!(short.is_err(), "a partial configuration is refused");
    let mut one = vec![Swing::Invalid; 5];
    assert!(arm.swing_angles_batch(joint, &q, &mut one).is_err());
}
