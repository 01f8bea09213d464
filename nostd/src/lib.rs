//! A `#![no_std]` controller library, as a real-time loop would embed swingarm: the
//! runtime and the generated arms with `default-features = false`, libm for the maths,
//! no allocator. [`cycle`] calls every generated entry point and every control-rate
//! runtime function (Eqs. 18–32, the dynamics of Eqs. 9–15) once; the allocation test
//! runs it under a counting allocator.
//!
//! With the `prove-no-std` feature the crate defines its own `#[panic_handler]`, which
//! compiles only when no crate in its graph links std: that build is the proof that the
//! runtime and `swingarm-generated` need neither std nor `alloc`.

#![no_std]

use swingarm::dynamics::{Motor, forward_dynamics, gravity_torques, mass_matrix, settling};
use swingarm::failure::{
    FailedJoint, FailureKinematics, Mode, Task, Tolerances, Weight, free_jacobian, free_weight,
    locked_jacobian, locked_weight, rates_for_joint_rate, rates_for_swing_rate, reduced_gradient,
    swing_from_torque, weighted_min_norm,
};
use swingarm::nalgebra::{SVector, Vector3};
use swingarm::trajectory::{Segment, Tracer, Trapezoid};
use swingarm::{Carry, Config, Joint, Kinematics, Payload, Swing, SwingAngles};
use swingarm_generated::{
    K1207i, K1207iParameterised, K1207iParams, Planar3R, Planar3RParameterised, Planar3RParams,
};

/// What a [`cycle`] computed: the sum of its finite results, so that no call can be
/// optimised away, and how many results were NaN or infinite (an error value, such as
/// "the swing angle has no gradient here", is no result and counts in neither).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tally {
    /// The sum of every finite number computed.
    pub sum: f64,
    /// How many numbers computed were NaN or infinite.
    pub non_finite: usize,
}

impl Tally {
    fn add(&mut self, x: f64) {
        if x.is_finite() {
            self.sum += x;
        } else {
            self.non_finite += 1;
        }
    }

    fn merge(&mut self, other: Tally) {
        self.sum += other.sum;
        self.non_finite += other.non_finite;
    }

    fn all<'a>(&mut self, xs: impl IntoIterator<Item = &'a f64>) {
        xs.into_iter().for_each(|&x| self.add(x));
    }

    fn swing<D>(&mut self, swing: &Swing<D>, entries: impl Fn(&D) -> &[f64]) {
        self.add(swing.angle());
        if let Some(d) = swing.derivatives() {
            self.all(entries(d));
        }
    }
}

/// One control cycle's worth of calls on `arm` at `q`: every swing-angle entry point
/// (each joint's terms, value, gradient and Hessian, and the all-joint forms), the hand
/// pose and Jacobian, and, with each joint failed in turn, the failure-mode functions of
/// Sec. 3 and the settling figures of Eqs. 12–15.
pub fn cycle<const N: usize, A>(arm: &A, q: &Config<N>) -> Tally
where
    A: Kinematics<N> + SwingAngles<N>,
{
    let mut sum = Tally::default();
    sum.add(arm.name().len() as f64);
    sum.all(&arm.chain().gravity_up);
    let pose = arm.hand_pose(q);
    sum.all(pose.position.iter().chain(pose.rotation.iter()));
    sum.all(arm.jacobian(q).iter());
    for swing in arm.swing_angles(q) {
        sum.add(swing.angle());
    }
    for swing in arm.swing_gradients(q) {
        sum.swing(&swing, |g| g.as_slice());
    }
    for swing in arm.swing_hessians(q) {
        sum.swing(&swing, |d| d.hessian.as_slice());
    }
    for joint in Joint::<N>::all() {
        let terms = arm.swing_terms(joint, q);
        sum.all(&[terms.u1, terms.u2, terms.scale]);
        sum.add(arm.swing_angle(joint, q).angle());
        sum.swing(&arm.swing_gradient(joint, q), |g| g.as_slice());
        sum.swing(&arm.swing_hessian(joint, q), |d| d.hessian.as_slice());
        sum.merge(failure_modes(arm, joint, q));
    }
    sum.merge(dynamics(arm, q));
    sum
}

/// Sec. 3 with `joint` failed at `q`: the reduced Jacobians and weights (Eqs. 22, 26,
/// 27), resolved rates locked and free-swinging (Eqs. 18, 21, 24, 25), the mode switches
/// (Eqs. 29, 30, 32), the brake, a Newton reach and two samples of a traced line.
fn failure_modes<const N: usize, A>(arm: &A, joint: Joint<N>, q: &Config<N>) -> Tally
where
    A: Kinematics<N> + SwingAngles<N>,
{
    let mut sum = Tally::default();
    let weight = Weight::<N>::identity();
    let jacobian = arm.jacobian(q);
    sum.all(locked_jacobian(&jacobian, joint).iter());
    let locked = locked_weight(&weight, joint);
    sum.all(locked.iter());
    let xdot = SVector::<f64, 6>::new(0.01, -0.02, 0.005, 0.0, 0.0, 0.0);
    let rows = jacobian.fixed_rows::<3>(0).into_owned();
    if let Ok(rates) = weighted_min_norm(&rows, &weight, &Vector3::new(0.01, 0.0, 0.0), None) {
        sum.all(rates.iter());
    }
    if let Ok(gradient) = arm.swing_gradient_of(joint, q) {
        let reduced = reduced_gradient(&gradient, joint);
        sum.all(free_jacobian(&jacobian, joint, &gradient).iter());
        let free = free_weight(&weight, joint, &gradient);
        sum.all(free.iter());
        if let Ok(rates) = rates_for_swing_rate(&locked, &reduced, 0.1) {
            sum.all(rates.iter());
        }
        if let Ok(rates) = rates_for_joint_rate(&free, &reduced, 0.1) {
            sum.all(rates.iter());
        }
    }
    let terms = arm.swing_terms(joint, q);
    let stiffness = libm::hypot(terms.u1, terms.u2);
    if let Ok(angle) = swing_from_torque(-0.5 * stiffness, stiffness) {
        sum.add(angle);
    }
    let modes = [
        Mode::Locked {
            at: q[joint.index()],
        },
        Mode::FreeSwinging,
    ];
    for mode in modes {
        let mut failed = FailedJoint { joint, mode };
        if let Ok(rates) = arm.failure_rates(&failed, q, &weight, Task::Pose, &xdot, None) {
            sum.all(rates.iter());
        }
        sum.all(arm.settle(joint, q).iter());
        let tolerances = Tolerances {
            max_iterations: 3,
            ..Tolerances::default()
        };
        let mut target = arm.hand_pose(q);
        target.position.x += 0.01;
        if let Ok(reached) = arm.reach(&failed, q, &weight, Task::Position, &target, &tolerances) {
            sum.all(reached.iter());
        }
        if arm.release_brake(&mut failed, q, 10.0).is_ok() {
            arm.apply_brake(&mut failed, q);
        }
        sum.merge(traced(arm, failed, q, &target.position, tolerances));
    }
    sum
}

/// Two samples of a straight hand line to `to` (Sec. 6.1.3's trapezoid).
fn traced<const N: usize, A>(
    arm: &A,
    failed: FailedJoint<N>,
    q: &Config<N>,
    to: &Vector3<f64>,
    tolerances: Tolerances,
) -> Tally
where
    A: Kinematics<N> + SwingAngles<N>,
{
    let mut sum = Tally::default();
    let Ok(profile) = Trapezoid::new(1.0) else {
        return sum;
    };
    let line = Segment {
        from: arm.hand_pose(q).position,
        to: *to,
    };
    let weight = Weight::<N>::identity();
    let tracer = Tracer::new(arm, &line, profile, failed, weight, *q, 1)
        .and_then(|tracer| tracer.with_tolerances(tolerances));
    for sample in tracer.into_iter().flatten().flatten() {
        sum.add(sample.t + sample.swing_angle);
        sum.all(sample.q.iter().chain(sample.hand.iter()));
    }
    sum
}

/// Eq. 9's mass matrix, gravity torques and forward dynamics, and each joint's settling
/// figures (Eqs. 12–15).
fn dynamics<const N: usize, A>(arm: &A, q: &Config<N>) -> Tally
where
    A: Kinematics<N> + SwingAngles<N>,
{
    let mut sum = Tally::default();
    let chain = arm.chain();
    if let Ok(mass) = mass_matrix(chain, q) {
        sum.all(mass.iter());
    }
    if let Ok(torques) = gravity_torques(chain, q) {
        sum.all(torques.iter());
        let rates = SVector::<f64, N>::repeat(0.1);
        if let Ok(accelerations) = forward_dynamics(chain, q, &rates, &torques) {
            sum.all(accelerations.iter());
        }
    }
    for joint in Joint::<N>::all() {
        if let Ok(figures) = settling(arm, joint, q, Motor::default()) {
            sum.all(&[figures.damping_ratio, figures.natural_frequency]);
        }
    }
    sum
}

/// [`cycle`] on the planar arm of Sec. 6.1, as generated.
pub fn planar3r_cycle(q: &Config<3>) -> Tally {
    cycle(&Planar3R, q)
}

/// [`cycle`] on the K-1207i of Sec. 6.2, as generated.
pub fn k1207i_cycle(q: &Config<7>) -> Tally {
    cycle(&K1207i, q)
}

/// `$name(q, mass, com)`: [`cycle`] on arm `$arm` with run-time parameters: a grasp of
/// `mass` at `com` in the hand (`Carry`), the cycle on the arm as it is then, the
/// parameters set back and forth through their array form, the partials of the swing
/// angles by the parameters (`$partials` of them) and the gravity regressor.
macro_rules! parameterised_cycle {
    ($(#[$doc:meta])* $name:ident, $fixed:ident, $value:ident, $params:ident, $n:literal, $partials:literal) => {
        $(#[$doc])*
        pub fn $name(q: &Config<$n>, mass: f64, com: [f64; 3]) -> Tally {
            let mut sum = Tally::default();
            let mut arm = $value::default();
            if arm.carry(Payload::point(mass, com)).is_err() {
                sum.non_finite += 1;
                return sum;
            }
            sum.merge(cycle(&arm, q));
            let params = $params::from_array(arm.params().to_array());
            if params.check().is_ok() && arm.set_params(params).is_ok() {
                sum.add(arm.params().payload_mass);
            }
            if let Ok(again) = $value::new(params) {
                sum.add(again.payload().mass);
            }
            let (mut theta, mut gradient) = ([0.0; $n], [0.0; $partials]);
            let _states =
                $fixed::parameter_gradients_into(&params, &(*q).into(), &mut theta, &mut gradient);
            sum.all(theta.iter().chain(gradient.iter()));
            let mut regressor = [0.0; $n * 4 * $n];
            if $fixed::gravity_regressor_into(&(*q).into(), &mut regressor).is_ok() {
                sum.all(regressor.iter());
            }
            sum
        }
    };
}

parameterised_cycle!(
    /// [`cycle`] on the K-1207i with a payload at run time, its parameters and its
    /// regressor.
    k1207i_parameterised_cycle, K1207i, K1207iParameterised, K1207iParams, 7, 28
);

parameterised_cycle!(
    /// [`cycle`] on the planar arm with a payload at run time, its parameters (the
    /// payload and link 3's) and its regressor.
    planar3r_parameterised_cycle, Planar3R, Planar3RParameterised, Planar3RParams, 3, 24
);

/// The panic handler a bare-metal controller provides. Defining one is an error (a
/// duplicate `panic_impl` lang item) wherever std is linked, so this build fails if the
/// runtime or the generated code ever pulls std in.
#[cfg(feature = "prove-no-std")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {
        core::hint::spin_loop();
    }
}
