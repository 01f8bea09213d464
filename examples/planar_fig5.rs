//! Embedding generated code in a controller: the planar arm of Sec. 6.1 reaches for
//! (−2.5, 0) (Fig. 5's target); half a second in, joint 1 fails and its brake locks it.
//! The controller notices, balances the swing angle, releases the brake, lets gravity
//! carry the joint to a lock value inside K_1, brakes again and finishes the task.
//!
//! Run it with `cargo run --release --example planar_fig5`.

use swingarm::control::scenario::{PLANAR_FIG5, lock_ranges};
use swingarm::control::{Controller, Phase, Plant};
use swingarm::{Arm, Config, Joint, Kinematics};
// The arm's kinematics and swing angles, compiled from robots/planar3r.toml: plain,
// allocation-free `no_std` Rust, depending on the runtime only.
use swingarm_generated::Planar3R;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario = PLANAR_FIG5;
    let arm = Planar3R;

    // Before the loop (off-line, allocating is fine here): the post-failure ranges K_i of
    // every joint (Sec. 5.1). The controller does not know which joint will fail.
    let ranges = lock_ranges(&arm);

    // The controller: 1 kHz, W = diag(9, 4, 1) (Eq. 48), a hand line from the start to the
    // target in 20 s. Everything it needs is inside it; `step` never allocates.
    let start = Config::from(scenario.start);
    let target = scenario.target.into();
    let settings = scenario.settings();
    let mut controller =
        Controller::new(&arm, settings, ranges, &start, target, scenario.duration)?;

    // The plant stands in for the real arm: Eq. 9 on the same chain, integrated over each
    // control period with the commanded torques held.
    let mut plant = Plant::new(arm.chain(), scenario.motor, start, 1)?;
    let joint_1 = Joint::new(1).ok_or("the arm has a joint 1")?;

    loop {
        let t = controller.time();
        if t >= scenario.failure_time && plant.failed().is_none() {
            plant.fail(joint_1, scenario.failure); // the actuator dies; the brake engages
        }
        // One control tick: measure, step, actuate.
        let command = controller.step(&plant.measure());
        plant.advance(&command, settings.period)?;
        // What a controller would log: failures, brake switches, arrival.
        if let Some(event) = command.event {
            println!("{t:8.3} s  {event:?}");
        }
        match controller.phase() {
            Phase::Holding { .. } => break,
            Phase::Faulted { error, .. } => return Err(error.into()),
            _ => {}
        }
    }
    let hand = arm.hand_pose(&plant.measure().q).position;
    println!(
        "hand at ({:.6}, {:.6}), {:.1e} m from the target",
        hand.x,
        hand.y,
        (hand - target).norm()
    );
    Ok(())
}
