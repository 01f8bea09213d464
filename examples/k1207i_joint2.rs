//! The seven-joint K-1207i of Sec. 6.2: joint 2 fails free-swinging while the hand moves,
//! and the controller locks it again inside Table 5's K_2 = [−2.2801, −1.2477] before
//! finishing the move, all on the generated code at 1 kHz.
//!
//! `examples/planar_fig5.rs` writes the control loop out. Run this with
//! `cargo run --release --example k1207i_joint2`.

use swingarm::control::Event;
use swingarm::control::scenario::{K1207I_JOINT2, lock_ranges};
use swingarm_generated::K1207i;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ranges = lock_ranges(&K1207i);
    if let Some(k2) = ranges[1] {
        println!("K_2 = [{:.4}, {:.4}] (Table 5)", k2.lower, k2.upper);
    }
    let timeline = K1207I_JOINT2.run(&K1207i, ranges, 0.1)?;
    for record in &timeline.events {
        let t = record.t;
        match record.event {
            Event::Locked { at, .. } => {
                println!("{t:8.3} s  brake applied: q2 = {at:.4}, inside K_2")
            }
            other => println!("{t:8.3} s  {other:?}"),
        }
    }
    println!("final q = {:.4?}", timeline.final_q.as_slice());
    println!(
        "hand error {:.1e} m, slowest step {:.1} µs",
        timeline.hand_error,
        timeline.worst_step * 1e6
    );
    Ok(())
}
