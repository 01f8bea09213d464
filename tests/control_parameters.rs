//! Offline parameters of the control module are checked when they are given, and answered
//! with an error naming them, never a panic, a NaN or an unbounded loop: the controller's
//! settings, start, target, duration and lock ranges; the plant's sub-steps, start, motor,
//! period and torques; a scenario's times.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use swingarm::control::scenario::{K1207I_JOINT2, PLANAR_FIG5, Scenario, ScenarioError};
use swingarm::control::{
    Brakes, Command, ControlError, Controller, LockRange, MAX_SUBSTEPS, Plant, SensorBounds,
    Settings,
};
use swingarm::dynamics::{DynamicsError, JointVector, Motor};
use swingarm::failure::Weight;
use swingarm::{Arm, Config};
use swingarm_generated::{K1207i, Planar3R};

fn full() -> [Option<LockRange>; 3] {
    let pi = std::f64::consts::PI;
    [Some(LockRange {
        lower: -pi,
        upper: pi,
    }); 3]
}

/// The error `Controller::new` gives for the planar arm with `settings`.
fn built(settings: Settings<3>) -> Result<(), ControlError> {
    let start = Config::from(PLANAR_FIG5.start);
    Controller::new(
        &Planar3R,
        settings,
        full(),
        &start,
        PLANAR_FIG5.target.into(),
        5.0,
    )
    .map(|_| ())
}

#[test]
fn settings_out_of_bounds_are_errors_naming_the_setting() {
    let base = Settings::<3>::default();
    let sensors = base.sensors;
    let cases: [(&str, Settings<3>); 22] = [
        (
            "period",
            Settings {
                period: 0.0,
                ..base
            },
        ),
        (
            "period",
            Settings {
                period: -1e-3,
                ..base
            },
        ),
        (
            "period",
            Settings {
                period: f64::NAN,
                ..base
            },
        ),
        (
            "period",
            Settings {
                period: 1e-300,
                ..base
            },
        ),
        (
            "period",
            Settings {
                period: 2.0,
                ..base
            },
        ),
        (
            "stiffness",
            Settings {
                gains: swingarm::control::Gains {
                    stiffness: 1e7,
                    ..base.gains
                },
                ..base
            },
        ),
        (
            "stiffness",
            Settings {
                gains: swingarm::control::Gains {
                    stiffness: -1.0,
                    ..base.gains
                },
                ..base
            },
        ),
        (
            "damping",
            Settings {
                gains: swingarm::control::Gains {
                    damping: f64::INFINITY,
                    ..base.gains
                },
                ..base
            },
        ),
        (
            "motor",
            Settings {
                motor: Motor {
                    inertia: -1.0,
                    friction: 0.0,
                },
                ..base
            },
        ),
        (
            "motor",
            Settings {
                motor: Motor {
                    inertia: 0.0,
                    friction: 1e300,
                },
                ..base
            },
        ),
        (
            "detection",
            Settings {
                detection: f64::NAN,
                ..base
            },
        ),
        (
            "release",
            Settings {
                release: 0.0,
                ..base
            },
        ),
        (
            "lock_tolerance",
            Settings {
                lock_tolerance: 10.0,
                ..base
            },
        ),
        (
            "joint_speed",
            Settings {
                joint_speed: 100.0,
                ..base
            },
        ),
        (
            "joint_acceleration",
            Settings {
                joint_acceleration: -0.25,
                ..base
            },
        ),
        (
            "hand_speed",
            Settings {
                hand_speed: 1e-300,
                ..base
            },
        ),
        (
            "candidates",
            Settings {
                candidates: 0,
                ..base
            },
        ),
        (
            "candidates",
            Settings {
                candidates: usize::MAX,
                ..base
            },
        ),
        (
            "sensors",
            Settings {
                sensors: SensorBounds {
                    max_rate: f64::NAN,
                    ..sensors
                },
                ..base
            },
        ),
        (
            "sensors",
            Settings {
                sensors: SensorBounds {
                    resolution: 0.0,
                    ..sensors
                },
                ..base
            },
        ),
        (
            "brake_time",
            Settings {
                brake_time: f64::INFINITY,
                ..base
            },
        ),
        (
            "weight",
            Settings {
                weight: Weight::from_diagonal(&[1.0, -1.0, 1.0].into()),
                ..base
            },
        ),
    ];
    for (setting, settings) in cases {
        match built(settings) {
            Err(ControlError::Invalid { what }) => {
                assert!(what.contains(setting), "{setting}: {what}");
                assert!(what.starts_with("Settings::"), "{what}");
            }
            other => panic!("{setting}: {other:?}"),
        }
    }
    assert_eq!(built(base), Ok(()));
}

#[test]
fn a_start_target_or_duration_out_of_range_is_an_error() {
    let ranges = full();
    let start = Config::from(PLANAR_FIG5.start);
    let target = PLANAR_FIG5.target.into();
    let settings = Settings::default();
    let made = |start: &Config<3>, target, duration| {
        Controller::new(&Planar3R, settings, ranges, start, target, duration).map(|_| ())
    };
    let nan_start = Config::from([f64::NAN, 0.0, 0.0]);
    for (case, result) in [
        ("start", made(&nan_start, target, 5.0)),
        (
            "target",
            made(&start, [f64::INFINITY, 0.0, 0.0].into(), 5.0),
        ),
        ("duration", made(&start, target, f64::NAN)),
        ("duration", made(&start, target, -1.0)),
        ("duration", made(&start, target, 5e-324)),
        ("duration", made(&start, target, f64::INFINITY)),
    ] {
        match result {
            Err(ControlError::Invalid { what }) => assert!(what.contains(case), "{what}"),
            other => panic!("{case}: {other:?}"),
        }
    }
    // The K-1207i's joint 2 is limited to [-3.051, -0.0543]: a start outside is refused.
    let mut outside = Config::from(K1207I_JOINT2.start);
    outside[1] = 1.0;
    let made = Controller::new(
        &K1207i,
        Settings::default(),
        [None; 7],
        &outside,
        K1207I_JOINT2.target.into(),
        5.0,
    );
    assert!(
        matches!(made, Err(ControlError::JointLimit { joint: 2, value }) if value == 1.0),
        "{made:?}"
    );
}

#[test]
fn lock_ranges_are_checked_when_the_controller_is_built() {
    let start = Config::from(K1207I_JOINT2.start);
    let target = K1207I_JOINT2.target.into();
    let range = |lower, upper| Some(LockRange { lower, upper });
    for (lower, upper, problem) in [
        (f64::NAN, -1.2, "not finite"),
        (-2.2, f64::INFINITY, "not finite"),
        (-1.2, -2.2, "not ordered"),
        (-3.5, -1.2, "limits"),
        (-2.2, 0.5, "limits"),
    ] {
        let mut ranges = [None; 7];
        ranges[1] = range(lower, upper);
        let made = Controller::new(&K1207i, Settings::default(), ranges, &start, target, 5.0);
        let Err(error) = made else {
            panic!("[{lower}, {upper}] accepted")
        };
        assert!(
            matches!(error, ControlError::Range { joint: 2, problem: p, .. } if p.contains(problem)),
            "{error:?}"
        );
        let message = error.to_string();
        assert!(
            message.contains("joint 2") && message.contains("ranges[1]"),
            "{message}"
        );
    }
    let mut ranges = [None; 7];
    ranges[1] = range(-2.2801, -1.2477);
    assert!(Controller::new(&K1207i, Settings::default(), ranges, &start, target, 5.0).is_ok());
}

#[test]
fn plant_parameters_out_of_range_are_errors() {
    let chain = Planar3R.chain();
    let q = Config::from(PLANAR_FIG5.start);
    let invalid = |made: Result<Plant<'_, 3>, DynamicsError>, what: &str| match made {
        Err(DynamicsError::Parameter(error)) => {
            assert!(error.name.contains(what), "{error}");
        }
        other => panic!("{what}: {other:?}"),
    };
    invalid(Plant::new(chain, Motor::NONE, q, 1_000_000_000), "steps");
    invalid(Plant::new(chain, Motor::NONE, q, 0), "steps");
    invalid(Plant::new(chain, Motor::NONE, q, MAX_SUBSTEPS + 1), "steps");
    invalid(
        Plant::new(chain, Motor::NONE, Config::from([0.0, f64::NAN, 0.0]), 1),
        "q",
    );
    let negative = Motor {
        inertia: -0.1,
        friction: 0.0,
    };
    invalid(Plant::new(chain, negative, q, 1), "motor");
    let mut plant =
        Plant::new(chain, Motor::NONE, q, MAX_SUBSTEPS).unwrap_or_else(|why| panic!("{why}"));
    let still = Command {
        torque: JointVector::zeros(),
        brakes: Brakes::NONE,
        event: None,
    };
    let before = plant;
    for period in [0.0, -1e-3, f64::NAN, f64::INFINITY, 2.0] {
        let advanced = plant.advance(&still, period);
        assert!(
            matches!(advanced, Err(DynamicsError::Parameter(error)) if error.name.contains("period")),
            "{period}: {advanced:?}"
        );
    }
    let nan = Command {
        torque: JointVector::from([f64::NAN, 0.0, 0.0]),
        brakes: Brakes::APPLY_ALL,
        ..still
    };
    assert!(matches!(
        plant.advance(&nan, 1e-3),
        Err(DynamicsError::NonFinite { .. })
    ));
    assert_eq!(plant, before, "an error leaves the plant as it was");
    assert!(plant.advance(&still, 1e-3).is_ok());
}

#[test]
fn scenario_times_out_of_range_are_errors() {
    for (scenario, what) in [
        (
            Scenario {
                time_limit: f64::INFINITY,
                ..PLANAR_FIG5
            },
            "time limit",
        ),
        (
            Scenario {
                time_limit: 1e9,
                ..PLANAR_FIG5
            },
            "time limit",
        ),
        (
            Scenario {
                failure_time: f64::NAN,
                ..PLANAR_FIG5
            },
            "failure time",
        ),
    ] {
        let ran = scenario.run(&Planar3R, full(), 0.05);
        assert!(
            matches!(ran, Err(ScenarioError::Invalid { what: m }) if m.contains(what)),
            "{ran:?}"
        );
    }
    let ran = PLANAR_FIG5.run(&Planar3R, full(), f64::NAN);
    assert!(matches!(ran, Err(ScenarioError::Invalid { .. })), "{ran:?}");
}
