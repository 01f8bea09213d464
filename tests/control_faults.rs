//! The controller stays safe under faults: NaN, infinities and spikes in `q` and `q̇`, a
//! frozen sensor, numerical failures inside and plans that cannot go on, injected in every
//! phase of the switching plan (tracking, balancing, swinging, approaching, holding) of
//! the three bundled scenarios. Every command is finite; on the tick of the fault every
//! brake is applied, the fault is reported once and latched, and the torque is the
//! documented one (gravity at the last valid measurement while the brakes engage, then
//! zero); only `Controller::resume`, at rest, leaves it. (The fault path's allocations:
//! `tests/control_alloc.rs`.)

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod injection;

use std::collections::BTreeMap;

use injection::{Broken, HOSTILE, Hostile, Injection, Paused, paused, start};
use swingarm::control::scenario::{K1207I_JOINT2, PLANAR_FIG5, PLANAR_LINE, Run, Scenario};
use swingarm::control::{Brake, Command, ControlError, Event, Measurement, Phase};
use swingarm::dynamics::{JointVector, motion_terms};
use swingarm::failure::FailureKinematics;
use swingarm::{Joint, Kinematics};
use swingarm_generated::{K1207i, Planar3R};

/// Ticks a run goes on after a fault: past the brakes' 0.1 s.
const AFTER: usize = 150;

/// Per class of hostile input: how many were tried, and how many the controller handled
/// as a fault (the rest: sensors frozen too slow to tell, handled by going on finite).
type Tally = BTreeMap<&'static str, Count>;

/// Injections of one class.
#[derive(Clone, Copy, Debug, Default)]
struct Count {
    tried: usize,
    faults: usize,
}

/// What the safe state commands `elapsed` seconds into a fault: `g(q)` at the last valid
/// measurement, the failed joint's entry zero, for the brakes' time; then zero.
fn safe_torque<A: FailureKinematics<N>, const N: usize>(
    run: &Run<'_, A, N>,
    valid: &Measurement<N>,
    arm: &A,
    elapsed: f64,
) -> JointVector<N> {
    if elapsed >= run.controller().settings().brake_time {
        return JointVector::zeros();
    }
    let mut hold = motion_terms(arm.chain(), &valid.q, &valid.qd)
        .unwrap_or_else(|why| panic!("{why}"))
        .gravity;
    if let Some(joint) = run.controller().phase().failed() {
        *joint.entry_mut(&mut hold) = 0.0;
    }
    hold
}

/// Checks the command of the tick of a fault, then runs `AFTER` more ticks feeding
/// `feed(true measurement)`: every command finite, every brake applied, no event, the
/// safe torque, the arm held still. `valid` is the last measurement the controller
/// accepted.
fn check_safe_state<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    mut run: Run<'_, A, N>,
    command: &Command<N>,
    valid: &Measurement<N>,
    mut feed: impl FnMut(&Measurement<N>) -> Measurement<N>,
) -> Result<(), String> {
    let fault = match command.event {
        Some(Event::Fault(error)) => error,
        other => return Err(format!("no fault reported: {other:?}")),
    };
    if run.controller().fault() != Some(fault) {
        return Err(format!("not latched: {:?}", run.controller().phase()));
    }
    let since = run.time();
    let mut command = *command;
    let mut held = None;
    for tick in 0..=AFTER {
        if !command.torque.iter().all(|x| x.is_finite()) {
            return Err(format!("tick {tick}: torque {:?}", command.torque));
        }
        if !command.brakes.applies_all() {
            return Err(format!("tick {tick}: brakes {:?}", command.brakes));
        }
        if tick > 0 && command.event.is_some() {
            return Err(format!("tick {tick}: a second event {:?}", command.event));
        }
        let expected = safe_torque(&run, valid, arm, run.time() - since);
        if (command.torque - expected).abs().max() > 1e-9 * (1.0 + expected.abs().max()) {
            return Err(format!(
                "tick {tick}: torque {:?}, not {expected:?}",
                command.torque
            ));
        }
        run.actuate(&command).map_err(|why| why.to_string())?;
        let now = run.measure();
        if !Joint::<N>::all().all(|joint| run.plant().braked(joint)) {
            return Err(format!("tick {tick}: a brake of the plant is off"));
        }
        if held.is_some_and(|q| q != now.q) {
            return Err(format!("tick {tick}: the arm moved under its brakes"));
        }
        held = Some(now.q);
        command = run.step(&feed(&now));
    }
    Ok(())
}

/// Injects `injection` into `joint`'s reading at the paused tick and checks what follows;
/// `Ok(false)` for a sensor frozen too slow to tell from one at rest.
fn inject<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    paused: &Paused<'_, A, N>,
    joint: Joint<N>,
    injection: Injection,
) -> Result<bool, String> {
    let mut run = paused.run;
    let given = paused.given;
    let measured = run.measure();
    let fed = injection.apply(joint, &measured, &given);
    let command = run.step(&fed);
    let settings = *run.controller().settings();
    let (a, r, period) = (
        settings.sensors.max_acceleration,
        settings.sensors.resolution,
        settings.period,
    );
    let frozen_bound = a * period / 4.0 + r / period;
    let detectable = injection != Injection::Frozen || joint.entry(&given.qd).abs() > frozen_bound;
    if !detectable {
        // A sensor frozen while its joint is slower than the bound reads like one at rest:
        // the controller goes on, finite, for as long as it stays frozen.
        let mut command = command;
        for tick in 0..AFTER {
            if !command.torque.iter().all(|x| x.is_finite()) {
                return Err(format!("frozen, tick {tick}: torque {:?}", command.torque));
            }
            if let Some(Event::Fault(error)) = command.event {
                return Err(format!("frozen, tick {tick}: a fault {error}"));
            }
            run.actuate(&command).map_err(|why| why.to_string())?;
            let now = run.measure();
            command = run.step(&injection.apply(joint, &now, &fed));
        }
        return Ok(false);
    }
    match command.event {
        Some(Event::Fault(ControlError::Sensor { joint: number, .. }))
            if number == joint.number() => {}
        other => {
            return Err(format!(
                "the fault names joint {}: {other:?}",
                joint.number()
            ));
        }
    }
    let mut last_fed = fed;
    check_safe_state(arm, run, &command, &given, |now| {
        if injection.persists() {
            last_fed = injection.apply(joint, now, &last_fed);
            last_fed
        } else {
            *now
        }
    })
    .map(|()| true)
}

/// Every hostile input at every paused tick of `scenario`, into every joint.
fn hostile_measurements<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    scenario: &Scenario<N>,
    tally: &mut Tally,
) {
    let points = paused(arm, scenario);
    for point in &points {
        for joint in Joint::<N>::all() {
            for injection in HOSTILE {
                let faulted = inject(arm, point, joint, injection).unwrap_or_else(|why| {
                    panic!(
                        "{} in {} (tick {}), {injection:?} into joint {}: {why}",
                        scenario.name,
                        point.phase,
                        point.run.tick(),
                        joint.number()
                    )
                });
                let count = tally.entry(injection.class()).or_default();
                count.tried += 1;
                count.faults += usize::from(faulted);
            }
        }
    }
}

#[test]
fn hostile_measurements_in_every_phase_reach_the_safe_state() {
    let mut tally = Tally::new();
    hostile_measurements(&Planar3R, &PLANAR_FIG5, &mut tally);
    hostile_measurements(&Planar3R, &PLANAR_LINE, &mut tally);
    hostile_measurements(&K1207i, &K1207I_JOINT2, &mut tally);
    for (class, count) in &tally {
        println!(
            "{class}: {} tried, all handled; {} as a fault",
            count.tried, count.faults
        );
    }
    assert_eq!(tally.len(), 5);
    let frozen = tally.get("frozen sensor").copied().unwrap_or_default();
    assert!(frozen.faults > 0, "some frozen sensors are caught");
}

#[test]
fn a_whole_frozen_frame_is_a_fault_when_the_arm_moves() {
    // Fig. 5's tracking: the hand moves; every reading repeats the last one.
    let points = paused(&Planar3R, &PLANAR_FIG5);
    let point = points
        .iter()
        .find(|p| p.phase == "tracking" && p.given.qd.abs().max() > 0.05)
        .unwrap_or_else(|| panic!("a tick where the arm moves"));
    let mut run = point.run;
    let _ = run.measure();
    let command = run.step(&point.given);
    let frame = point.given;
    assert!(
        matches!(
            command.event,
            Some(Event::Fault(ControlError::Sensor { .. }))
        ),
        "{:?}",
        command.event
    );
    check_safe_state(&Planar3R, run, &command, &point.given, |_| frame)
        .unwrap_or_else(|why| panic!("{why}"));
}

#[test]
fn hostile_input_after_a_fault_keeps_every_command_finite() {
    let garbage = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        -1e300,
        0.0,
    ];
    for point in paused(&K1207i, &K1207I_JOINT2) {
        let mut run = point.run;
        let measured = run.measure();
        let mut k = 0;
        let command = run.step(
            &Injection::Value(f64::NAN).apply(
                Joint::<7>::all()
                    .next()
                    .unwrap_or_else(|| panic!("a joint")),
                &measured,
                &point.given,
            ),
        );
        check_safe_state(&K1207i, run, &command, &point.given, |now| {
            k += 1;
            let mut fed = *now;
            fed.q.fill(garbage[k % garbage.len()]);
            fed.qd.fill(garbage[(k + 1) % garbage.len()]);
            fed
        })
        .unwrap_or_else(|why| panic!("{}: {why}", point.phase));
    }
}

/// Whether breaking `broken` must fault the controller at once in `phase`: whether every
/// tick of that phase evaluates it (tracking: Newton on the healthy arm; balancing and
/// swinging: the swing angle; approaching: Newton with the joint locked).
fn must_fault(phase: &str, broken: Broken) -> bool {
    matches!(
        (phase, broken),
        ("tracking" | "approaching", Broken::HandPose)
            | ("tracking", Broken::Jacobian)
            | ("balancing" | "swinging", Broken::SwingAngle)
    )
}

fn numerical_failures<A: FailureKinematics<N>, const N: usize>(
    arm: &Hostile<A>,
    scenario: &Scenario<N>,
) {
    for point in paused(arm, scenario) {
        for broken in [
            Broken::HandPose,
            Broken::Jacobian,
            Broken::SwingAngle,
            Broken::SwingGradient,
        ] {
            let mut run = point.run;
            let measured = run.measure();
            arm.breaks(broken);
            let command = run.step(&measured);
            let context = format!("{} in {}, {broken:?}", scenario.name, point.phase);
            let outcome = match command.event {
                Some(Event::Fault(_)) => {
                    check_safe_state(arm, run, &command, &measured, |now| *now)
                }
                _ if must_fault(point.phase, broken) => Err("no fault".into()),
                _ => (0..AFTER).try_for_each(|tick| {
                    // Not evaluated on this tick: whatever comes, commands stay finite.
                    let measured = run.measure();
                    let command = run.step(&measured);
                    if !command.torque.iter().all(|x| x.is_finite()) {
                        return Err(format!("tick {tick}: {:?}", command.torque));
                    }
                    if matches!(command.event, Some(Event::Fault(_)))
                        && !command.brakes.applies_all()
                    {
                        return Err(format!("tick {tick}: a fault without every brake"));
                    }
                    run.actuate(&command).map_err(|why| why.to_string())
                }),
            };
            arm.breaks(Broken::Nothing);
            outcome.unwrap_or_else(|why| panic!("{context}: {why}"));
        }
    }
}

#[test]
fn numerical_failures_inside_reach_the_safe_state() {
    numerical_failures(&Hostile::new(Planar3R), &PLANAR_FIG5);
    numerical_failures(&Hostile::new(Planar3R), &PLANAR_LINE);
    numerical_failures(&Hostile::new(K1207i), &K1207I_JOINT2);
}

/// Runs `run` until the controller faults, checks the safe state, and returns the fault.
fn run_to_fault<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    mut run: Run<'_, A, N>,
) -> ControlError {
    let mut accepted = run.measure();
    for _ in 0..100_000 {
        let measured = run.measure();
        let command = run.step(&measured);
        if let Some(Event::Fault(error)) = command.event {
            // A measurement that faults is not accepted: the last one before it holds.
            let valid = match error {
                ControlError::Sensor { .. } => accepted,
                _ => measured,
            };
            check_safe_state(arm, run, &command, &valid, |now| *now)
                .unwrap_or_else(|why| panic!("{error}: {why}"));
            return error;
        }
        accepted = measured;
        run.actuate(&command).unwrap_or_else(|why| panic!("{why}"));
    }
    panic!("no fault")
}

#[test]
fn plans_that_cannot_go_on_reach_the_safe_state() {
    // No K_1 handed in: the failure is detected and nothing can be done.
    let run = Run::new(&PLANAR_FIG5, &Planar3R, [None; 3]).unwrap_or_else(|why| panic!("{why}"));
    assert_eq!(
        run_to_fault(&Planar3R, run),
        ControlError::NoRange { joint: 1 }
    );
    // (2.9, 0) is within the healthy arm's 3 m, but joint 2 stays more than 2 m from it
    // with joint 1 locked anywhere in K_1: no lock value works.
    let far = Scenario {
        target: [2.9, 0.0, 0.0],
        ..PLANAR_FIG5
    };
    let error = run_to_fault(&Planar3R, start(&Planar3R, &far));
    assert_eq!(error, ControlError::Unreachable { joint: 1 }, "{error}");
    // The healthy arm's own line leaves its reach: a numerical or kinematic fault.
    let beyond = Scenario {
        target: [-3.5, 0.0, 0.0],
        duration: 2.0,
        ..PLANAR_FIG5
    };
    run_to_fault(&Planar3R, start(&Planar3R, &beyond));
}

/// Runs `run` to the end of its plan, returning it and the events on the way.
fn run_to_holding<A: FailureKinematics<N>, const N: usize>(
    mut run: Run<'_, A, N>,
) -> (Run<'_, A, N>, Vec<&'static str>) {
    let mut events = Vec::new();
    while !matches!(run.controller().phase(), Phase::Holding { .. }) {
        assert!(run.time() < 200.0, "arrives");
        let measured = run.measure();
        let command = run.step(&measured);
        if let Some(event) = command.event {
            events.push(match event {
                Event::FailureDetected { .. } => "detected",
                Event::LockChosen { .. } => "lock chosen",
                Event::Released { .. } => "released",
                Event::Locked { .. } => "locked",
                Event::Arrived { .. } => "arrived",
                Event::Fault(error) => panic!("{error}"),
            });
        }
        run.actuate(&command).unwrap_or_else(|why| panic!("{why}"));
    }
    (run, events)
}

#[test]
fn resume_leaves_the_safe_state_only_at_rest() {
    let scenario = PLANAR_FIG5;
    for point in paused(&Planar3R, &scenario)
        .into_iter()
        .filter(|p| matches!(p.phase, "tracking" | "swinging"))
    {
        let mut run = point.run;
        let measured = run.measure();
        let joint = Joint::<3>::new(2).unwrap_or_else(|| panic!("joint 2"));
        let command = run.step(&Injection::Value(f64::NAN).apply(joint, &measured, &point.given));
        assert!(run.controller().fault().is_some());
        run.actuate(&command).unwrap_or_else(|why| panic!("{why}"));
        for _ in 0..AFTER {
            let measured = run.measure();
            let command = run.step(&measured);
            run.actuate(&command).unwrap_or_else(|why| panic!("{why}"));
        }
        let at_rest = run.measure();
        let target = scenario.target.into();
        let mut moving = at_rest;
        moving.qd[2] = 0.1;
        let refused = run
            .controller_mut()
            .resume(&moving, target, scenario.duration);
        assert_eq!(
            refused,
            Err(ControlError::NotAtRest {
                joint: 3,
                rate: 0.1
            })
        );
        let nan = Injection::Value(f64::NAN).apply(joint, &at_rest, &at_rest);
        let refused = run.controller_mut().resume(&nan, target, scenario.duration);
        assert!(
            matches!(refused, Err(ControlError::Sensor { joint: 2, .. })),
            "{refused:?}"
        );
        assert!(run.controller().fault().is_some(), "still latched");
        run.controller_mut()
            .resume(&at_rest, target, scenario.duration)
            .unwrap_or_else(|why| panic!("{why}"));
        assert_eq!(run.controller().fault(), None);
        // The next command releases every brake the new phase does not hold.
        let failed = run.controller().phase().failed();
        let measured = run.measure();
        let command = run.step(&measured);
        for joint in Joint::<3>::all() {
            let expected = (Some(joint) != failed).then_some(Brake::Release);
            assert_eq!(command.brakes.get(joint), expected, "{}", point.phase);
        }
        run.actuate(&command).unwrap_or_else(|why| panic!("{why}"));
        let (run, events) = run_to_holding(run);
        let expected: &[&str] = match point.phase {
            "tracking" => &["detected", "lock chosen", "released", "locked", "arrived"],
            _ => &["lock chosen", "released", "locked", "arrived"],
        };
        assert_eq!(events, expected, "resumed in {}", point.phase);
        let hand = Planar3R.hand_pose(&run.plant().measure().q).position;
        assert!((hand - target).norm() < 1e-3, "{hand:?}");
    }
}
