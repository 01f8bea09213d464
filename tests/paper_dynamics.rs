//! The dynamics of Secs. 2.2, 2.3 and 6.1.3: Eq. 9's terms on both bundled robots, the
//! settling figures of Eqs. 13–15 along the line of Sec. 6.1.3, the simulations behind
//! Figs. 6 and 7, and the release experiment of Fig. 3.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::sync::OnceLock;

use common::{Sampler, hanging_start, joint_one, reference, sec_6_1_3_line};
use nalgebra::{Matrix3, SMatrix, Vector3};
use swingarm::dynamics::{
    DynamicsError, Gravity, JointSpline, JointVector, Motor, ReleaseOptions, Settling,
    SimulationOptions, Tracking, forward_dynamics, gravity_torques, kinetic_energy, mass_matrix,
    motion_terms, oscillation_period, potential_energy, release, rk4, rnea, settling, track,
};
use swingarm::failure::{FailedJoint, Mode, Weight};
use swingarm::trajectory::{Sample, Tracer, Trapezoid};
use swingarm::{Arm, Chain, Config, Joint, ParameterError, Reference, SwingAngles};
use swingarm_generated::Planar3R;

fn ok<T>(result: Result<T, DynamicsError>) -> T {
    result.unwrap_or_else(|why| panic!("{why}"))
}

/// Random configurations of a bundled robot within its limits.
fn configurations<const N: usize>(arm: &Reference<N>, seed: u64, count: usize) -> Vec<Config<N>> {
    let mut sampler = Sampler::new(seed);
    (0..count)
        .map(|_| sampler.config(&arm.chain().limits()))
        .collect()
}

#[test]
fn eq_9_gravity_torque_is_the_swing_stiffness_times_minus_sin_swing_angle() {
    // Eq. 9's g(q) = ∂P/∂q holds the arm still; Eqs. 4–6 give g_i = −k sin θ̂_i with
    // k = ‖s*_{i−1} × ẑ‖ ‖ẑ × g‖ = |(u_i1, u_i2)|. The sign: a positive swing angle means
    // gravity would turn the joint forward, so holding it takes a negative torque. With
    // q_i = θ̂_i|_{q_i=0} + ε_i (Eq. 10) θ̂_i = −ε_i, so g_i = k sin ε_i, Eq. 11's restoring
    // term, and sin θ̂_i = −g_i/k is Eq. 30.
    check_gravity(&reference::<3>("planar3r.toml"), 9);
    check_gravity(&reference::<7>("k1207i.toml"), 1207);
}

fn check_gravity<const N: usize>(arm: &Reference<N>, seed: u64) {
    for q in configurations(arm, seed, 100) {
        let g = ok(gravity_torques(arm.chain(), &q));
        for joint in Joint::<N>::all() {
            let terms = arm.swing_terms(joint, &q);
            let k = terms.u1.hypot(terms.u2);
            let expected = -k * arm.swing_angle(joint, &q).angle().sin();
            let i = joint.index();
            assert!(
                (g[i] - expected).abs() < 1e-9 * k.max(1.0),
                "{joint} at {q:?}: g = {}, −k sin θ̂ = {expected}",
                g[i]
            );
        }
    }
}

/// The smallest eigenvalue of a symmetric matrix.
fn smallest_eigenvalue<const N: usize>(m: &SMatrix<f64, N, N>) -> f64 {
    let dynamic = nalgebra::DMatrix::from_iterator(N, N, m.iter().copied());
    dynamic.symmetric_eigen().eigenvalues.min()
}

#[test]
fn eq_9_mass_matrix_is_symmetric_positive_definite_on_the_planar_arm() {
    let arm = reference::<3>("planar3r.toml");
    for q in configurations(&arm, 12, 100) {
        let m = ok(mass_matrix(arm.chain(), &q));
        assert!(
            (m - m.transpose()).abs().max() < 1e-12,
            "M symmetric at {q:?}"
        );
        let smallest = smallest_eigenvalue(&m);
        assert!(
            smallest > 0.1,
            "M positive definite at {q:?}: λ_min = {smallest}"
        );
        // Forward dynamics inverts Eq. 9.
        let (qd, qdd) = (
            JointVector::<3>::new(0.3, -1.0, 2.0),
            JointVector::<3>::new(1.0, 0.5, -2.0),
        );
        let tau = ok(motion_terms(arm.chain(), &q, &qd)).torques(&qdd);
        let back = ok(forward_dynamics(arm.chain(), &q, &qd, &tau));
        assert!((back - qdd).norm() < 1e-9, "forward dynamics at {q:?}");
    }
}

#[test]
fn eq_9_the_k1207i_point_masses_leave_joint_7_without_inertia() {
    // The K-1207i's description has no inertia tensors (point masses), and link 7's
    // centre of mass lies on joint 7's axis (c = (0, 0, −0.02) in frame 7, a_7 = α_7 = 0):
    // M is only positive semi-definite, with M_77 = 0. What can be checked: symmetry,
    // no negative eigenvalue, M_77 = 0, and the leading 6×6 block positive definite.
    let arm = reference::<7>("k1207i.toml");
    for q in configurations(&arm, 7, 100) {
        let m = ok(mass_matrix(arm.chain(), &q));
        let scale = m.diagonal().max();
        assert!((m - m.transpose()).abs().max() < 1e-12 * scale);
        assert!(smallest_eigenvalue(&m) > -1e-12 * scale, "M semi-definite");
        assert!(m[(6, 6)].abs() < 1e-15 * scale, "M_77 = {}", m[(6, 6)]);
        let leading = smallest_eigenvalue(&m.fixed_view::<6, 6>(0, 0).into_owned());
        assert!(
            leading > 1e-6 * scale,
            "6×6 block at {q:?}: λ_min = {leading}"
        );
        let zero = JointVector::zeros();
        let stuck = forward_dynamics(arm.chain(), &q, &zero, &zero);
        assert_eq!(stuck, Err(DynamicsError::SingularMass { joint: 7 }));
    }
}

/// The kinetic energy `Σ ½ m v_c² + ½ ωᵀ I ω` from the reference's frames: centre-of-mass
/// velocities by central differences along `qd`, angular velocities `Σ ẑ_{j−1} q̇_j`.
fn kinetic_energy_from_frames<const N: usize>(
    arm: &Reference<N>,
    q: &Config<N>,
    qd: &Config<N>,
) -> f64 {
    let centres = |q: &Config<N>| -> Vec<Vector3<f64>> {
        arm.frames(q)
            .iter()
            .zip(arm.chain().links.iter())
            .map(|(frame, link)| {
                Vector3::from(frame.translation)
                    + Matrix3::from(frame.rotation).transpose() * Vector3::from(link.com)
            })
            .collect()
    };
    let h = 1e-6;
    let (ahead, behind) = (centres(&(q + qd * h)), centres(&(q - qd * h)));
    let frames = arm.frames(q);
    let mut omega = Vector3::zeros();
    let mut energy = 0.0;
    for (k, link) in arm.chain().links.iter().enumerate() {
        let previous = k.checked_sub(1).map_or(arm.chain().base, |j| frames[j]);
        omega += Matrix3::from(previous.rotation).transpose().column(2) * qd[k];
        let r = Matrix3::from(frames[k].rotation).transpose();
        let inertia = r * Matrix3::from(link.inertia).transpose() * r.transpose();
        let v = (ahead[k] - behind[k]) / (2.0 * h);
        energy += 0.5 * link.mass * v.norm_squared() + 0.5 * omega.dot(&(inertia * omega));
    }
    energy
}

#[test]
fn eq_9_mass_matrix_gives_the_kinetic_energy_and_rnea_agrees() {
    check_mass(&reference::<3>("planar3r.toml"), 3);
    check_mass(&reference::<7>("k1207i.toml"), 7);
}

fn check_mass<const N: usize>(arm: &Reference<N>, seed: u64) {
    let chain = arm.chain();
    let mut sampler = Sampler::new(seed);
    for q in configurations(arm, seed, 30) {
        let qd = Config::<N>::from_fn(|_, _| sampler.between(-2.0, 2.0));
        let qdd = Config::<N>::from_fn(|_, _| sampler.between(-2.0, 2.0));
        let m = ok(mass_matrix(chain, &q));
        let scale = m.diagonal().max().max(1.0);
        // ½ q̇ᵀ M q̇ against the energy of the moving bodies.
        let energy = kinetic_energy_from_frames(arm, &q, &qd);
        assert!(
            (ok(kinetic_energy(chain, &q, &qd)) - energy).abs() < 1e-6 * scale,
            "½ q̇ᵀMq̇ vs Σ ½ m v² + ½ ωᵀIω at {q:?}"
        );
        // RNEA with gravity off and q̇ = 0 is M q̈ (the two algorithms are independent).
        let rnea_m = ok(rnea(chain, &q, &JointVector::zeros(), &qdd, Gravity::Off));
        assert!(
            (rnea_m - m * qdd).norm() < 1e-10 * scale,
            "RNEA vs CRBA at {q:?}"
        );
        // Power balance: q̇ᵀ C q̇ = ½ q̇ᵀ Ṁ q̇ (Ṁ − 2C is skew), Ṁ by central differences.
        let c = ok(rnea(chain, &q, &qd, &JointVector::zeros(), Gravity::Off));
        let h = 1e-6;
        let m_dot = (ok(mass_matrix(chain, &(q + qd * h))) - ok(mass_matrix(chain, &(q - qd * h))))
            / (2.0 * h);
        let (power, expected) = (qd.dot(&c), 0.5 * qd.dot(&(m_dot * qd)));
        assert!(
            (power - expected).abs() < 1e-6 * scale,
            "q̇ᵀCq̇ {power} vs {expected}"
        );
    }
}

#[test]
fn planar_m11_is_the_thin_rod_formula() {
    // Thin rods of 10 kg and 1 m, centres at mid-link, I_zz = mL²/12 = 5/6 (Eq. 43):
    // M_11 = Σ_k (I_zz + m |r_ck|²) with |r_c1|² = 1/4, |r_c2|² = 5/4 + cos q2,
    // |r_c3|² = 9/4 + 2 cos q2 + cos q3 + cos(q2 + q3), so
    // M_11 = 5/2 + 10 (15/4 + 3 cos q2 + cos q3 + cos(q2 + q3))
    //      = 40 + 30 cos q2 + 10 cos q3 + 10 cos(q2 + q3): the formula, confirmed.
    let arm = reference::<3>("planar3r.toml");
    for q in configurations(&arm, 11, 100) {
        let m = ok(mass_matrix(arm.chain(), &q));
        let expected = 40.0 + 30.0 * q[1].cos() + 10.0 * q[2].cos() + 10.0 * (q[1] + q[2]).cos();
        assert!((m[(0, 0)] - expected).abs() < 1e-10, "M_11 at {q:?}");
    }
}

#[test]
fn eq_9_energy_is_conserved_without_friction_or_input() {
    let mut chain: Chain<3> = *reference::<3>("planar3r.toml").chain();
    for link in &mut chain.links {
        link.friction = 0.0;
    }
    let energy = |(q, qd): &(Config<3>, JointVector<3>)| {
        ok(kinetic_energy(&chain, q, qd)) + ok(potential_energy(&chain, q))
    };
    let zero = JointVector::zeros();
    let free = |_: f64, q: &Config<3>, qd: &JointVector<3>| forward_dynamics(&chain, q, qd, &zero);
    let mut state = (
        Config::<3>::new(-0.3, 1.1, -0.7),
        JointVector::<3>::new(0.5, -1.0, 1.5),
    );
    let initial = energy(&state);
    let dt = 1e-3;
    for step in 0..5000 {
        state = ok(rk4(step as f64 * dt, dt, state, free));
    }
    // 5 s of chaotic swinging; RK4's energy drift at 1 ms stays below 1e-6 relative.
    let drift = (energy(&state) - initial).abs() / initial.abs();
    assert!(
        drift < 1e-6,
        "energy {initial} → {} after 5 s",
        energy(&state)
    );
}

/// Duration the line is traced for once; other durations rescale its times (the
/// trapezoid's progress depends on `t / T` only, so the configurations are the same).
const TRACED_FOR: f64 = 8.0;

/// Sec. 6.1.3's line traced with joint 1 free-swinging, W = diag(9, 4, 1) (Eq. 48), 200 steps.
fn line_samples() -> &'static [Sample<3>] {
    static SAMPLES: OnceLock<Vec<Sample<3>>> = OnceLock::new();
    SAMPLES.get_or_init(|| {
        let line = sec_6_1_3_line();
        let free = FailedJoint {
            joint: joint_one(),
            mode: Mode::FreeSwinging,
        };
        let profile = Trapezoid::new(TRACED_FOR).expect("a valid profile");
        let weight = Weight::from_diagonal(&Vector3::new(9.0, 4.0, 1.0));
        let start = hanging_start();
        Tracer::new(&Planar3R, &line, profile, free, weight, start, 200)
            .unwrap_or_else(|why| panic!("a valid tracer: {why}"))
            .map(|sample| sample.unwrap_or_else(|why| panic!("tracing failed: {why}")))
            .collect()
    })
}

#[test]
fn eqs_13_14_damping_ratio_and_natural_frequency_along_the_line_of_sec_6_1_3() {
    // Sec. 6.1.3: V_11 = 15 (planar3r.toml), the motor disconnected (link inertia only):
    // ζ ∈ [0.046, 0.145] and ω_n ∈ [2.40, 3.08], both starting low and finishing high.
    let figures: Vec<_> = line_samples()
        .iter()
        .map(|s| ok(settling(&Planar3R, joint_one(), &s.q, Motor::NONE)))
        .collect();
    let zeta: Vec<f64> = figures.iter().map(|f| f.damping_ratio).collect();
    let omega: Vec<f64> = figures.iter().map(|f| f.natural_frequency).collect();
    let round = |x: f64, places: i32| (x * 10f64.powi(places)).round() / 10f64.powi(places);
    let (start, end) = (&figures[0], &figures[figures.len() - 1]);
    println!(
        "ζ ∈ [{:.5}, {:.5}], ω_n ∈ [{:.5}, {:.5}] rad/s, τ_c {:.3} → {:.3} s",
        start.damping_ratio,
        end.damping_ratio,
        start.natural_frequency,
        end.natural_frequency,
        start.time_constant,
        end.time_constant
    );
    let ends = |f: &Settling| (round(f.damping_ratio, 3), round(f.natural_frequency, 2));
    assert_eq!((ends(start), ends(end)), ((0.046, 2.40), (0.145, 3.08)));
    for w in zeta.windows(2).chain(omega.windows(2)) {
        assert!(w[1] >= w[0] - 1e-12, "ζ and ω_n rise: {} → {}", w[0], w[1]);
    }
    assert!(
        (start.time_constant - 2.0 * start.inertia / 15.0).abs() < 1e-12,
        "Eq. 15"
    );
    // "2.0 to 2.6 seconds per cycle (with the lower value at the end)": 2π/ω_n, 2.04 to
    // 2.62 s; damping lengthens the period only to 2π/(ω_n √(1 − ζ²)) = 2.06 to 2.62 s.
    let cycle = |f: &Settling| round(std::f64::consts::TAU / f.natural_frequency, 1);
    assert_eq!((cycle(end), cycle(start)), (2.0, 2.6));
    let damped = (end.damped_period(), start.damped_period());
    let (Some(low), Some(high)) = damped else {
        panic!("underdamped along the path: {damped:?}");
    };
    assert_eq!(
        (round(low, 2), round(high, 2)),
        (2.06, 2.62),
        "{low} to {high} s"
    );
}

/// Figs. 6 and 7: the line traced in 4, 8, 16 and 32 s, simulated until 8 s after it stops.
fn simulations() -> &'static [Tracking<3>] {
    static RUNS: OnceLock<Vec<Tracking<3>>> = OnceLock::new();
    RUNS.get_or_init(|| {
        std::thread::scope(|scope| {
            let runs = [4.0, 8.0, 16.0, 32.0].map(|d| scope.spawn(move || simulate(d)));
            let joined = runs.map(|run| run.join().unwrap_or_else(|_| panic!("panicked")));
            joined.into()
        })
    })
}

/// A 4 ms step keeps RK4 far inside its stability limit (ω ≤ 10 rad/s for the feedback,
/// 3.1 rad/s for the swing) and its error (∝ (ω dt)⁴ per cycle) below 1e-8 rad, while
/// the four runs stay fast in debug builds.
fn simulate(duration: f64) -> Tracking<3> {
    let scale = duration / TRACED_FOR;
    let samples: Vec<Sample<3>> = line_samples()
        .iter()
        .map(|s| Sample {
            t: s.t * scale,
            ..*s
        })
        .collect();
    let spline = ok(JointSpline::from_samples(&samples));
    let options = SimulationOptions {
        step: 4e-3,
        settle: 8.0,
        record_interval: 0.02,
        ..SimulationOptions::default()
    };
    ok(track(&Planar3R, joint_one(), &spline, &options))
}

#[test]
fn figs_6_7_errors_shrink_as_the_trajectory_slows() {
    let runs = simulations();
    for run in runs {
        println!(
            "{:>4} s: max |q1 − q1 kinematic| = {:.5} rad, max hand error = {:.5} m, healthy {:.1e} rad",
            run.duration, run.max_failed_error, run.max_hand_error, run.max_healthy_error
        );
        // Computed torque on the coupled system tracks the healthy joints exactly but for
        // RK4's error at 4 ms (the spline's jerk jumps at its knots).
        assert!(run.max_healthy_error < 1e-8, "healthy joints off");
    }
    for pair in runs.windows(2) {
        assert!(
            pair[1].max_failed_error < pair[0].max_failed_error
                && pair[1].max_hand_error < pair[0].max_hand_error,
            "{} s → {} s: errors must shrink",
            pair[0].duration,
            pair[1].duration
        );
    }
}

#[test]
fn fig_6_the_failed_joint_oscillates_with_the_damped_period_of_eqs_13_14() {
    // After the trajectory stops the healthy joints are held, so the failed joint follows
    // Eq. 11 about the final configuration. Its error crosses zero every half period; the
    // measured period is compared with 2π / (ω_n √(1 − ζ²)) there (ζ = 0.145, ω_n = 3.08).
    let last = line_samples()[line_samples().len() - 1].q;
    let figures = ok(settling(&Planar3R, joint_one(), &last, Motor::NONE));
    let predicted = figures
        .damped_period()
        .unwrap_or_else(|| panic!("underdamped"));
    for run in simulations() {
        let measured = oscillation_period(&run.time, &run.failed_error, run.duration)
            .unwrap_or_else(|| panic!("{} s: no oscillation after the stop", run.duration));
        println!(
            "{:>4} s: period {measured:.4} s, predicted {predicted:.4} s",
            run.duration
        );
        assert!(
            (measured / predicted - 1.0).abs() < 0.05,
            "{} s: period {measured} vs {predicted}",
            run.duration
        );
    }
}

#[test]
fn fig_3_release_from_25_degrees_linear_and_nonlinear_agree() {
    // Sec. 2.3: the joint let go 25° from its lowest-energy value, the other joints held.
    // Here joint 1 of the planar arm at the end of Sec. 6.1.3's line (ζ = 0.145,
    // ω_n = 3.08), nonlinear (Eq. 11 through the full Eq. 9) beside Eq. 12.
    let q = line_samples()[line_samples().len() - 1].q;
    let options = ReleaseOptions {
        duration: 25.0,
        ..ReleaseOptions::default()
    };
    let run = ok(release(
        &Planar3R,
        joint_one(),
        &q,
        25f64.to_radians(),
        &options,
    ));
    let predicted = run.settling.damped_period().unwrap_or(f64::NAN);
    // The period over the whole run, and over the first cycle (crossings before 2.8 s),
    // where the amplitude is largest. The pendulum's period grows with amplitude
    // (≈ 1 + ε₀²/16, 1.2 % undamped at 25°; less here, as the swing decays within a cycle).
    let first = run.time.partition_point(|&t| t < 2.8);
    for (window, n) in [("whole run", run.time.len()), ("first cycle", first)] {
        let period = |e: &[f64]| oscillation_period(&run.time[..n], &e[..n], 0.0);
        let (nonlinear, linear) = (period(&run.nonlinear), period(&run.linear));
        let (Some(nonlinear), Some(linear)) = (nonlinear, linear) else {
            panic!("{window}: no oscillation: {nonlinear:?}, {linear:?}");
        };
        println!(
            "release, {window}: nonlinear {nonlinear:.4} s, linear {linear:.4} s, Eq. 14 {predicted:.4} s"
        );
        assert!(
            (linear / predicted - 1.0).abs() < 1e-3,
            "Eq. 12 integrated vs its formula"
        );
        assert!(
            nonlinear > linear && nonlinear / linear < 1.03,
            "{nonlinear} vs {linear}"
        );
    }
    for (name, series) in [("nonlinear", &run.nonlinear), ("linear", &run.linear)] {
        let tail = series[series.len() * 4 / 5..]
            .iter()
            .fold(0.0f64, |m, e| m.max(e.abs()));
        assert!(
            tail < 1e-2f64.to_radians(),
            "{name} settles to 0: |ε| ≤ {tail} in the last 5 s"
        );
    }
}

#[test]
fn degenerate_input_is_an_error_never_nan() {
    use DynamicsError::{NonFinite, Parameter, ZeroInertia, ZeroStiffness};
    let planar = reference::<3>("planar3r.toml");
    let (chain, one) = (planar.chain(), joint_one());
    let nan = Config::<3>::new(f64::NAN, 0.0, 0.0);
    let zero = JointVector::<3>::zeros();
    let infinite = JointVector::repeat(f64::INFINITY);
    let motor = |inertia, friction| Motor { inertia, friction };
    let parameter = |name, value, admissible| {
        Parameter(ParameterError {
            name,
            value,
            admissible,
        })
    };
    let samples = "two or more samples at increasing times, one per value";
    let still = JointSpline::<3>::new(vec![0.0, 1.0], vec![hanging_start(); 2]);
    let no_step = SimulationOptions {
        step: 0.0,
        ..SimulationOptions::default()
    };
    let cases = [
        (mass_matrix(chain, &nan).err(), NonFinite { what: "q" }),
        (
            rnea(chain, &zero, &zero, &infinite, Gravity::On).err(),
            NonFinite { what: "q̈" },
        ),
        (
            settling(&planar, one, &nan, Motor::NONE).err(),
            NonFinite { what: "q" },
        ),
        (
            settling(&planar, one, &zero, motor(-1.0, 0.0)).err(),
            parameter("Motor::inertia", -1.0, "from 0 to 1e6 kg m^2"),
        ),
        (
            JointSpline::<3>::new(vec![0.0], vec![zero]).err(),
            parameter("JointSpline::new times", 1.0, samples),
        ),
        (
            JointSpline::<3>::new(vec![0.0; 2], vec![zero; 2]).err(),
            parameter("JointSpline::new times", 2.0, samples),
        ),
        (
            track(&Planar3R, one, &ok(still), &no_step).err(),
            parameter("SimulationOptions::step", 0.0, "from 1e-6 to 1 s"),
        ),
    ];
    for (got, expected) in cases {
        assert_eq!(got, Some(expected));
    }
    // The K-1207i's joint 7: a point mass on its own axis, and an axis along s* (Eq. 7).
    let k1207i = reference::<7>("k1207i.toml");
    let seven = Joint::<7>::new(7).expect("joint 7");
    let q = Config::<7>::from([0.3, -1.5, -1.0, -1.2, 0.4, -1.0, 0.2]);
    let massless = settling(&k1207i, seven, &q, Motor::NONE);
    assert_eq!(massless, Err(ZeroInertia { joint: 7 }));
    let vertical = settling(&k1207i, seven, &q, motor(0.01, 0.1));
    assert_eq!(vertical, Err(ZeroStiffness { joint: 7 }));
    // Without friction the time constant is infinite, not NaN.
    let mut frictionless = *chain;
    frictionless.links[0].friction = 0.0;
    let frictionless = Reference::new("frictionless", frictionless);
    let figures = ok(settling(&frictionless, one, &hanging_start(), Motor::NONE));
    let expected = (f64::INFINITY, 0.0);
    assert_eq!((figures.time_constant, figures.damping_ratio), expected);
}
