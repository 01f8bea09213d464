//! The K-1207i of Sec. 6.2 picks up a 2 kg tool on its way (issue 19): the controller is
//! paused between two ticks, the generated arm `K1207iParameterised` carries the payload
//! (a run-time parameter of the generated code, no rebuild, no allocation), and when
//! joint 2 then fails free-swinging it is locked inside the loaded arm's K_2, which is
//! not Table 5's K_2 = [−2.2801, −1.2477] of the empty hand.
//!
//! Run it with `cargo run --release --example k1207i_grasp`.

use swingarm::Carry;
use swingarm::control::Event;
use swingarm::control::scenario::{K1207I_GRASP, lock_ranges};
use swingarm_generated::K1207iParameterised;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut arm = K1207iParameterised::default();
    let empty = lock_ranges(&arm);
    let mut holding = arm;
    holding.carry(K1207I_GRASP.payload)?;
    let loaded = lock_ranges(&holding);
    for (what, ranges) in [("empty hand", &empty), ("holding 2 kg", &loaded)] {
        if let Some(k2) = ranges[1] {
            println!("K_2 = [{:.4}, {:.4}] ({what})", k2.lower, k2.upper);
        }
    }
    let timeline = K1207I_GRASP.run(&mut arm, empty, loaded, 0.1)?;
    println!(
        "{:8.3} s  grasped {} kg",
        K1207I_GRASP.grasp_time,
        arm.payload().mass
    );
    for record in &timeline.events {
        let t = record.t;
        match record.event {
            Event::Locked { at, .. } => {
                println!("{t:8.3} s  brake applied: q2 = {at:.4}, inside the loaded K_2")
            }
            other => println!("{t:8.3} s  {other:?}"),
        }
    }
    println!("final q = {:.4?}", timeline.final_q.as_slice());
    println!("hand error {:.1e} m", timeline.hand_error);
    Ok(())
}
