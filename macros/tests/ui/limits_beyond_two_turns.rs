use swingarm::robot;

robot! {
    /// Limits of ±1e9 rad: a span no range search can cover.
    pub struct Arm {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0], limits: [-1e9, 1e9] },
        ],
    }
}

fn main() {
    let _ = Arm;
}
