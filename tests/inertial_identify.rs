//! Identification of inertial parameters from static poses (issue 19, §4): the gravity
//! regressor against the dynamics, and a perturbed K-1207i identified from noisy torques,
//! its swing angles recovered to the accuracy the noise allows.

#![allow(
    clippy::panic,
    clippy::unwrap_used,
    reason = "a test fails by panicking"
)]

use std::f64::consts::{FRAC_PI_2, PI};

use swingarm::dynamics::{gravity_regressor, gravity_torques};
use swingarm::inertial::Inertials;
use swingarm::inertial::identify::{IdentifyOptions, StaticPose, identify, parameter_names};
use swingarm::sample::Sampler;
use swingarm::{Arm, Chain, Joint, Payload, Reference, SwingAngles};

fn k1207i() -> Chain<7> {
    *swingarm_generated::K1207i.chain()
}

/// A standard normal number (Box–Muller).
fn normal(sampler: &mut Sampler) -> f64 {
    let (a, b) = (sampler.unit().max(1e-300), sampler.unit());
    (-2.0 * a.ln()).sqrt() * (2.0 * PI * b).cos()
}

#[test]
fn the_regressor_gives_the_holding_torques_of_the_dynamics() {
    let mut chain = k1207i();
    let mut sampler = Sampler::new(7);
    for link in &mut chain.links {
        link.com = [0.05, -0.03, link.com[2]];
    }
    let payload = Payload::point(2.0, [0.01, 0.02, 0.1]);
    for _ in 0..100 {
        let q = sampler.config(&chain.limits());
        let y = gravity_regressor(&chain, &q).unwrap();
        let expected = gravity_torques(&chain.carrying(&payload), &q).unwrap();
        let got = y.torques(&chain, &payload);
        assert!(
            (got - expected).norm() <= 1e-10 * expected.norm().max(1.0),
            "{got} {expected}"
        );
    }
}

/// The K-1207i with every mass off by up to 20 % and every centre of mass by up to 2 cm.
fn perturbed(sampler: &mut Sampler) -> Chain<7> {
    let mut chain = k1207i();
    for link in &mut chain.links {
        link.mass *= 1.0 + sampler.between(-0.2, 0.2);
        link.com = link.com.map(|c| c + sampler.between(-0.02, 0.02));
    }
    chain
}

#[test]
fn a_perturbed_k1207i_is_identified_from_noisy_torques_to_the_accuracy_the_noise_allows() {
    let mut sampler = Sampler::new(0x1de7);
    let truth = perturbed(&mut sampler);
    // 400 static poses within the limits, torques with Gaussian noise of σ = 0.01 N·m.
    let sigma = 0.01;
    let poses: Vec<StaticPose<7>> = (0..400)
        .map(|_| {
            let q = sampler.config(&truth.limits());
            let exact = gravity_torques(&truth, &q).unwrap();
            let tau = exact.map(|t| t + sigma * normal(&mut sampler));
            StaticPose { q, tau }
        })
        .collect();
    let prior = Inertials::empty(k1207i());
    let fit = identify(&prior, &poses, &IdentifyOptions::default()).unwrap();
    assert!(
        fit.residual_rms < 1.5 * sigma && fit.residual_rms > 0.5 * sigma,
        "{}",
        fit.residual_rms
    );
    assert!(
        fit.prior_rms > 10.0 * sigma,
        "the perturbation is visible: {}",
        fit.prior_rms
    );
    assert!(
        (fit.noise - sigma).abs() < 0.2 * sigma,
        "noise estimated {}",
        fit.noise
    );
    // Every combination the poses cannot see changes no holding torque anywhere.
    assert_eq!(fit.rank + fit.null_space.len(), 28);
    assert!(
        !fit.null_space.is_empty(),
        "joint 1's torque does not see link 1's moment along its axis"
    );
    let names = parameter_names::<7>();
    for _ in 0..50 {
        let q = sampler.config(&truth.limits());
        let y = gravity_regressor(&truth, &q).unwrap();
        for combination in &fit.null_space {
            let torque: Vec<f64> = (0..7)
                .map(|i| {
                    combination
                        .terms
                        .iter()
                        .map(|(name, c)| {
                            let k = names.iter().position(|n| n == name).unwrap();
                            c * y.links[k / 4][i][k % 4]
                        })
                        .sum()
                })
                .collect();
            assert!(
                torque.iter().all(|t| t.abs() < 1e-8),
                "{combination}: {torque:?}"
            );
        }
    }
    // The swing angles: θ̂_i = atan2(−g_i(q), g_i(q + π/2 e_i)) with |u_i| the gravity
    // stiffness, so an error δg in the identified holding torques moves θ̂_i by at most
    // (|δg(q)| + |δg(q')|) / |u_i|. Each δg is Gaussian with the standard deviation
    // σ · torque_spread; the bound is six of them at both configurations.
    let (true_arm, fitted) = (
        Reference::new("truth", truth),
        Reference::new("fitted", fit.inertials.loaded()),
    );
    let nominal = Reference::new("nominal", k1207i());
    let (mut checked, mut nominal_outside, mut worst) = (0, 0, 0.0_f64);
    for _ in 0..1000 {
        let q = sampler.config(&truth.limits());
        let spread = fit.torque_spread(&q).unwrap();
        for joint in Joint::<7>::all() {
            let terms = true_arm.swing_terms(joint, &q);
            let stiffness = terms.u1.hypot(terms.u2);
            let mut turned = q;
            *joint.entry_mut(&mut turned) += FRAC_PI_2;
            let spread_turned = fit.torque_spread(&turned).unwrap();
            let bound =
                6.0 * sigma * (joint.entry(&spread) + joint.entry(&spread_turned)) / stiffness;
            if bound.is_nan() || bound >= 0.5 {
                continue;
            }
            let angle = |arm: &Reference<7>| arm.swing_angle(joint, &q).angle();
            let wrap = |a: f64| (a + PI).rem_euclid(2.0 * PI) - PI;
            let error = wrap(angle(&fitted) - angle(&true_arm)).abs();
            assert!(
                error <= bound,
                "joint {joint} at {q}: |δθ̂| = {error:e} > {bound:e}"
            );
            worst = worst.max(error / bound);
            checked += 1;
            if wrap(angle(&nominal) - angle(&true_arm)).abs() > bound {
                nominal_outside += 1;
            }
        }
    }
    assert!(checked > 5000, "{checked} angles checked");
    // The bound is tight enough to tell: the description's own angles break it mostly.
    assert!(
        nominal_outside > checked / 2,
        "{nominal_outside} of {checked}"
    );
    println!(
        "{checked} swing angles within the bound, the worst at {worst:.3} of it; the nominal arm outside it at {nominal_outside}"
    );
}
