//! The line of Sec. 6.1.3: the planar arm raises its hand from (−0.75, −2) to (−0.75, 0);
//! two seconds in, joint 1 loses its torque and swings freely until the controller brakes
//! it, then the switching plan of Sec. 4 finishes the line's end.
//!
//! `examples/planar_fig5.rs` writes the control loop out; here `Scenario::run` runs the
//! same loop and records a timeline. Run it with `cargo run --release --example planar_line`.

use swingarm::control::scenario::{PLANAR_LINE, lock_ranges};
use swingarm_generated::Planar3R;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ranges = lock_ranges(&Planar3R); // K_1 = [atan(3/4) − π, −atan(3/4)] (Sec. 6.1.1)
    let timeline = PLANAR_LINE.run(&Planar3R, ranges, 0.5)?;
    println!(
        "joint {} fails free-swinging at {} s",
        timeline.failed.number(),
        timeline.failure_time
    );
    for event in &timeline.events {
        println!("{:8.3} s  {:?}", event.t, event.event);
    }
    // Every half second: time, the failed joint's swing angle and brake, the phase.
    for record in &timeline.records {
        let brake = if record.braked { "on " } else { "off" };
        println!(
            "{:6.2} s  θ̂1 = {:+.4}  brake {brake}  {}",
            record.t, record.swing_angle, record.phase
        );
    }
    println!(
        "hand error {:.1e} m, slowest step {:.1} µs",
        timeline.hand_error,
        timeline.worst_step * 1e6
    );
    Ok(())
}
