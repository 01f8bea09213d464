//! Degenerate configurations give defined results or explicit "undefined" values, never
//! NaN or infinity: at and toward (10⁻¹ down to 10⁻¹² rad, from both sides) each case the
//! paper names — `θ̂_i = π`, `s*_{i−1}` parallel to the axis and `g` parallel to the axis
//! (Eq. 7), an arm folded onto itself — every generated entry point, every control-rate
//! runtime function ([`swingarm_nostd_check::cycle`]) and the numeric reference return
//! finite numbers or an error value; and at the case itself the swing angle says which
//! case it is. A configuration that is not finite is its own case, `Invalid`, from
//! generated code (the flat entry points then write zeros) and the reference alike.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::f64::consts::{FRAC_PI_2, PI};

use swingarm::{Config, Joint, Kinematics, Reference, Swing, SwingAngles, SwingState};
use swingarm_generated::{K1207i, Planar3R};
use swingarm_nostd_check::cycle;

swingarm::robot! {
    /// Designed to reach Eq. 7 both ways: the distal centre of mass lies on joint 1's
    /// axis at `q2 = π/2`, and joint 2's axis `(sin q1, −cos q1, 0)` is parallel to
    /// gravity at `q1 = 0`.
    pub struct Tower {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 0.0, d: 0.0, alpha: "pi/2", mass: 0.0, com: [0.0, 0.0, 0.0], limits: free },
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 2.0, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

/// Offsets toward a case: ±10⁻ᵏ for k = 1 … 12, then the case itself.
fn offsets() -> impl Iterator<Item = f64> {
    (1..=12)
        .flat_map(|k| {
            let e = 10f64.powi(-k);
            [e, -e]
        })
        .chain([0.0])
}

/// Everything at `q` is finite, generated and reference alike.
fn all_finite<const N: usize, A>(arm: &A, q: &Config<N>, case: &str)
where
    A: Kinematics<N> + SwingAngles<N>,
{
    let reference = Reference::new(arm.name(), *arm.chain());
    for (which, tally) in [
        ("generated", cycle(arm, q)),
        ("reference", cycle(&reference, q)),
    ] {
        assert_eq!(
            tally.non_finite,
            0,
            "{case}: the {which} {} computed {} non-finite numbers at q = {q:?}",
            arm.name(),
            tally.non_finite
        );
    }
}

/// Sweeps joint `moved` (1-based) of `arm` from `at` toward the case there.
fn sweep<const N: usize, A>(arm: &A, at: Config<N>, moved: usize, case: &str)
where
    A: Kinematics<N> + SwingAngles<N>,
{
    for e in offsets() {
        let mut q = at;
        q[moved - 1] += e;
        all_finite(arm, &q, &format!("{case}, q{moved} offset by {e:e}"));
    }
}

/// `q` with joint `i` turned so that its swing angle is π: `∂θ̂_i/∂q_i = −1` (Sec. 3.2),
/// so turning it by `θ̂_i − π` does it.
fn inverted<const N: usize, A: SwingAngles<N>>(
    arm: &A,
    joint: Joint<N>,
    q: Config<N>,
) -> Config<N> {
    let mut q = q;
    let angle = arm.swing_angle(joint, &q).angle();
    q[joint.index()] += angle - PI;
    q
}

fn kind<D>(swing: &Swing<D>) -> &'static str {
    match swing {
        Swing::Regular { .. } => "regular",
        Swing::AxisAligned => "axis-aligned",
        Swing::Inverted => "inverted",
        Swing::Invalid => "invalid",
    }
}

/// At the case itself, joint `joint` of the arm and of its reference is `expected`.
fn classified<const N: usize, A: SwingAngles<N>>(
    arm: &A,
    joint: usize,
    q: &Config<N>,
    expected: &str,
) {
    let reference = Reference::new(arm.name(), *arm.chain());
    let Some(joint) = Joint::<N>::new(joint) else {
        panic!("the arm has {N} joints");
    };
    for (which, swing) in [
        ("generated", arm.swing_hessian(joint, q)),
        ("reference", reference.swing_hessian(joint, q)),
    ] {
        assert_eq!(
            kind(&swing),
            expected,
            "{which} {} {joint} at q = {q:?}",
            arm.name()
        );
    }
}

#[test]
fn toward_a_swing_angle_of_pi() {
    let planar = Config::<3>::new(-1.2, 0.4, 0.3);
    for joint in Joint::<3>::all() {
        let q = inverted(&Planar3R, joint, planar);
        classified(&Planar3R, joint.number(), &q, "inverted");
        sweep(&Planar3R, q, joint.number(), "θ̂ = π on the planar arm");
    }
    let k1207i = Config::<7>::from([0.3, -1.9, -2.0, -1.1, 1.0, -0.4, 0.7]);
    for joint in Joint::<7>::all().take(6) {
        let q = inverted(&K1207i, joint, k1207i);
        classified(&K1207i, joint.number(), &q, "inverted");
        sweep(&K1207i, q, joint.number(), "θ̂ = π on the K-1207i");
    }
}

#[test]
fn toward_the_centre_of_mass_on_the_axis() {
    let q = Config::<2>::new(0.4, FRAC_PI_2);
    classified(&Tower, 1, &q, "axis-aligned");
    sweep(&Tower, q, 2, "s*_0 parallel to the axis of joint 1 (Eq. 7)");
}

#[test]
fn toward_gravity_along_the_axis() {
    let q = Config::<2>::new(0.0, 0.7);
    classified(&Tower, 2, &q, "axis-aligned");
    sweep(&Tower, q, 1, "g parallel to the axis of joint 2 (Eq. 7)");
    // The K-1207i's joint 2 turns about (−sin q1, cos q1, 0), parallel to its gravity
    // (9.8, 0, 0) at q1 = π/2.
    let q = Config::<7>::from([FRAC_PI_2, -1.9, -2.0, -1.1, 1.0, -0.4, 0.7]);
    classified(&K1207i, 2, &q, "axis-aligned");
    sweep(
        &K1207i,
        q,
        1,
        "g parallel to the axis of joint 2 of the K-1207i (Eq. 7)",
    );
}

#[test]
fn toward_an_arm_folded_onto_itself() {
    for q1 in [-2.0, 0.0, FRAC_PI_2] {
        let q = Config::<3>::new(q1, PI, PI);
        sweep(&Planar3R, q, 2, "the planar arm folded (q2 = q3 = π)");
        sweep(&Planar3R, q, 3, "the planar arm folded (q2 = q3 = π)");
    }
    // The K-1207i's elbow folded: joints 4 and 6 at their limits' ends.
    let q = Config::<7>::from([0.3, -1.9, -2.0, -3.051, 1.0, -2.967, 0.7]);
    sweep(&K1207i, q, 4, "the K-1207i folded at joints 4 and 6");
}

#[test]
fn a_configuration_that_is_not_finite_is_invalid() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in 0..7 {
            let mut q = [0.3, -1.9, -2.0, -1.1, 1.0, -0.4, 0.7];
            q[k] = bad;
            let config = Config::<7>::from(q);
            for joint in Joint::<7>::all() {
                classified(&K1207i, joint.number(), &config, "invalid");
                assert_eq!(K1207i.swing_angle(joint, &config), Swing::Invalid);
                assert_eq!(K1207i.swing_gradient(joint, &config), Swing::Invalid);
            }
            let (mut theta, mut gradient, mut hessian) = ([1.0; 7], [1.0; 49], [1.0; 343]);
            let states = K1207i::hessians_into(&q, &mut theta, &mut gradient, &mut hessian);
            assert_eq!(states, [SwingState::Invalid; 7], "q = {q:?}");
            let written = theta.iter().chain(&gradient).chain(&hessian);
            assert!(written.into_iter().all(|&x| x == 0.0), "zeros at q = {q:?}");
            let mut theta = [1.0; 7];
            assert_eq!(
                K1207i::values_into(&q, &mut theta),
                [SwingState::Invalid; 7]
            );
            assert_eq!(theta, [0.0; 7]);
        }
        let q = Config::<2>::new(0.4, bad);
        classified(&Tower, 1, &q, "invalid");
        classified(&Tower, 2, &q, "invalid");
        let q = Config::<3>::new(bad, 0.4, 0.3);
        classified(&Planar3R, 3, &q, "invalid");
    }
}
