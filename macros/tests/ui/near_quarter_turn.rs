#![deny(deprecated)]

use swingarm::robot;

robot! {
    /// A twist of 1.5708 rad, surely pi/2 (the warning, denied here, shows as an error).
    pub struct Arm {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 1.5708, mass: 10.0, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

fn main() {
    let _ = Arm;
}
