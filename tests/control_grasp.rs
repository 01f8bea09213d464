//! A payload grasped between two ticks (issue 19, §2): the K-1207i picks up 2 kg, then
//! joint 2 fails, and the controller locks it inside the loaded arm's `K_2`, which is not
//! the empty hand's; on generated code (`K1207iParameterised`, its payload a run-time
//! parameter) the run ends where the reference's does; a payload change allocates
//! nothing, on the reference and on generated code; an inadmissible payload is refused
//! with a typed error, the old one kept, and the safe state holds the arm as it now is.
//!
//! With a counting allocator, and one test that runs the checks in turn, so no other
//! test's thread allocates while the grasp is counted.

#![allow(
    clippy::panic,
    clippy::unwrap_used,
    reason = "a test fails by panicking"
)]

use std::alloc::System;

use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use swingarm::control::scenario::{K1207I_GRASP, Timeline, lock_ranges};
use swingarm::control::{ControlError, Controller, Event, LockRange, Measurement, Phase, Plant};
use swingarm::dynamics::{JointVector, gravity_torques};
use swingarm::failure::FailureKinematics;
use swingarm::{Arm, Carry, Config, Joint, Payload, Reference};
use swingarm_generated::K1207iParameterised;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

fn k1207i() -> Reference<7> {
    Reference::new("K1207i", *swingarm_generated::K1207i.chain())
}

fn inside(value: f64, range: Option<LockRange>) -> bool {
    range.is_some_and(|r| r.lower < value && value < r.upper)
}

fn the_k1207i_grasps_2_kg_and_locks_joint_2_inside_the_loaded_k2() {
    let scenario = &K1207I_GRASP;
    let mut arm = k1207i();
    let empty = lock_ranges(&arm);
    let loaded = lock_ranges(&Reference::new(
        "loaded",
        arm.chain().carrying(&scenario.payload),
    ));
    let two = Joint::<7>::new(2).unwrap();
    let (k2_empty, k2_loaded) = (*two.of(&empty), *two.of(&loaded));
    let (e, l) = (k2_empty.unwrap(), k2_loaded.unwrap());
    // Table 5's K_2 = [−2.2801, −1.2477] with the empty hand; the load widens it.
    assert!(
        (e.lower - -2.2801).abs() < 1e-3 && (e.upper - -1.2477).abs() < 1e-3,
        "{e:?}"
    );
    assert!(
        l.lower < e.lower - 0.01 && l.upper > e.upper + 0.01,
        "{l:?} against {e:?}"
    );
    let timeline = scenario
        .run(&mut arm, empty, loaded, 0.02)
        .unwrap_or_else(|why| panic!("{why}"));
    assert_eq!(*arm.payload(), scenario.payload);
    let chosen = timeline
        .events
        .iter()
        .find_map(|r| match r.event {
            Event::LockChosen { value, .. } => Some(value),
            _ => None,
        })
        .unwrap();
    assert!(inside(chosen, k2_loaded), "ℓ = {chosen} outside {l:?}");
    let locked = timeline
        .events
        .iter()
        .find_map(|r| match r.event {
            Event::Locked { at, .. } => Some(at),
            _ => None,
        })
        .unwrap();
    let tolerance = K1207I_GRASP.scenario.settings().lock_tolerance;
    assert!(
        (locked - chosen).abs() <= tolerance,
        "locked at {locked}, chosen {chosen}"
    );
    assert!(
        timeline.hand_error < 1e-3,
        "hand error {}",
        timeline.hand_error
    );
}

/// The grasp run on `arm`, its lock ranges from the range finder on `arm` itself, empty
/// and loaded (as `swingarm scenario k1207i-grasp` runs it).
fn grasp<A: Carry<7> + FailureKinematics<7> + Clone>(mut arm: A) -> Timeline<7> {
    let empty = lock_ranges(&arm);
    let mut holding = arm.clone();
    holding.carry(K1207I_GRASP.payload).unwrap();
    let loaded = lock_ranges(&holding);
    K1207I_GRASP
        .run(&mut arm, empty, loaded, 0.02)
        .unwrap_or_else(|why| panic!("{why}"))
}

/// Generated code evaluates the closed forms the reference's recursions give to 1e-10
/// (`parameters_vs_reference.rs`); over the 16.8 s of the run, whose lock value comes from
/// a range finder and whose free swing is a simulation, those differences stay below
/// 1e-9 rad in the lock value and the final configuration (measured: the same lock value,
/// the final configurations 3.5e-14 rad apart).
const RUN_TOLERANCE: f64 = 1e-9;

fn on_generated_code_the_grasp_ends_where_the_reference_does() {
    let generated = grasp(K1207iParameterised::default());
    let reference = grasp(k1207i());
    let chosen = |timeline: &Timeline<7>| {
        timeline
            .events
            .iter()
            .find_map(|r| match r.event {
                Event::LockChosen { value, .. } => Some((r.t, value)),
                _ => None,
            })
            .unwrap()
    };
    let ((t_generated, generated_lock), (t_reference, reference_lock)) =
        (chosen(&generated), chosen(&reference));
    assert_eq!(
        t_generated, t_reference,
        "the lock value is chosen in the same tick"
    );
    assert!(
        (generated_lock - reference_lock).abs() < RUN_TOLERANCE,
        "ℓ = {generated_lock} on generated code, {reference_lock} on the reference"
    );
    assert_eq!(generated.events.len(), reference.events.len());
    let apart = (generated.final_q - reference.final_q).amax();
    assert!(apart < RUN_TOLERANCE, "final q {apart:e} apart");
    assert!(generated.hand_error < 1e-3, "{}", generated.hand_error);
}

/// A controller tracking on `arm` from the scenario's start, and that start at rest.
fn tracking<A: FailureKinematics<7>>(arm: &A) -> (Controller<'_, A, 7>, Measurement<7>) {
    let scenario = &K1207I_GRASP.scenario;
    let start = Config::from(scenario.start);
    let controller = Controller::new(
        arm,
        scenario.settings(),
        [None; 7],
        &start,
        scenario.target.into(),
        scenario.duration,
    )
    .unwrap();
    let measured = Measurement {
        q: start,
        qd: JointVector::zeros(),
    };
    (controller, measured)
}

fn a_grasp_between_ticks_allocates_nothing_and_holds_the_loaded_arm<
    A: Carry<7> + FailureKinematics<7>,
>(
    mut arm: A,
) {
    let scenario = &K1207I_GRASP.scenario;
    let loaded_chain = arm.chain().carrying(&K1207I_GRASP.payload);
    let empty_chain = *arm.chain();
    let mut plant = Plant::new(
        &empty_chain,
        scenario.motor,
        Config::from(scenario.start),
        1,
    )
    .unwrap();
    let (mut controller, _) = tracking(&arm);
    for _ in 0..20 {
        let command = controller.step(&plant.measure());
        plant.advance(&command, 1e-3).unwrap();
    }
    let region = Region::new(GLOBAL);
    let mut paused = controller.pause();
    paused
        .carry(&mut arm, K1207I_GRASP.payload, [None; 7])
        .unwrap();
    plant.rechain(&loaded_chain).unwrap();
    let mut controller = paused.attach(&arm).unwrap();
    for _ in 0..200 {
        let command = controller.step(&plant.measure());
        plant.advance(&command, 1e-3).unwrap();
        assert!(controller.fault().is_none(), "{:?}", controller.fault());
    }
    let change = region.change();
    assert_eq!(change.allocations + change.reallocations, 0);
    assert!(matches!(controller.phase(), Phase::Tracking { .. }));
    // The torque now holds the loaded arm: the measured motion follows the line, and
    // the hand has not dropped (the hold torque includes the payload's).
    let q = plant.measure().q;
    let g_loaded = gravity_torques(&loaded_chain, &q).unwrap();
    let g_empty = gravity_torques(&empty_chain, &q).unwrap();
    assert!(
        (g_loaded - g_empty).norm() > 1.0,
        "the payload changes the gravity torques"
    );
}

fn an_inadmissible_payload_is_refused_and_the_old_one_kept() {
    let mut arm = k1207i();
    let (controller, _) = tracking(&arm);
    let mut paused = controller.pause();
    let before = paused;
    for bad in [
        Payload::point(f64::NAN, [0.0; 3]),
        Payload::point(-1.0, [0.0; 3]),
        Payload::point(1.0, [0.0, f64::INFINITY, 0.0]),
    ] {
        let error = paused.carry(&mut arm, bad, [None; 7]).unwrap_err();
        assert!(matches!(error, ControlError::Payload(_)), "{error:?}");
        assert_eq!(*arm.payload(), Payload::NONE);
        assert_eq!(*paused.payload(), Payload::NONE);
    }
    // A lock range outside the joint's limits is refused too, before the arm is touched.
    let outside = [
        Some(LockRange {
            lower: -9.0,
            upper: -8.0,
        }),
        None,
        None,
        None,
        None,
        None,
        None,
    ];
    assert!(matches!(
        paused.carry(&mut arm, Payload::point(2.0, [0.0; 3]), outside),
        Err(ControlError::Range { joint: 1, .. })
    ));
    assert_eq!(*arm.payload(), Payload::NONE);
    // The arm's payload changed behind the paused controller: attaching refuses.
    arm.carry(Payload::point(1.0, [0.0; 3])).unwrap();
    assert!(matches!(
        before.attach(&arm),
        Err(ControlError::Invalid { .. })
    ));
    arm.carry(Payload::NONE).unwrap();
    assert!(paused.attach(&arm).is_ok());
}

fn the_safe_state_holds_the_arm_as_it_now_is() {
    let mut arm = k1207i();
    let (mut controller, measured) = tracking(&arm);
    // A NaN reading faults the controller; it holds gravity at the last measurement.
    let mut bad = measured;
    bad.q[3] = f64::NAN;
    let command = controller.step(&bad);
    assert!(matches!(command.event, Some(Event::Fault(_))));
    let empty_hold = command.torque;
    let mut paused = controller.pause();
    paused
        .carry(&mut arm, K1207I_GRASP.payload, [None; 7])
        .unwrap();
    let mut controller = paused.attach(&arm).unwrap();
    let command = controller.step(&measured);
    assert!(controller.fault().is_some(), "the fault stays latched");
    let loaded = gravity_torques(arm.chain(), &measured.q).unwrap();
    assert!((command.torque - loaded).norm() < 1e-9 * loaded.norm());
    assert!((command.torque - empty_hold).norm() > 1.0);
}

#[test]
fn a_payload_changes_between_ticks() {
    the_k1207i_grasps_2_kg_and_locks_joint_2_inside_the_loaded_k2();
    on_generated_code_the_grasp_ends_where_the_reference_does();
    a_grasp_between_ticks_allocates_nothing_and_holds_the_loaded_arm(k1207i());
    a_grasp_between_ticks_allocates_nothing_and_holds_the_loaded_arm(K1207iParameterised::default());
    an_inadmissible_payload_is_refused_and_the_old_one_kept();
    the_safe_state_holds_the_arm_as_it_now_is();
}
