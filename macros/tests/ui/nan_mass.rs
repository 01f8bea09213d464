use swingarm::robot;

robot! {
    /// A mass that is not a number.
    pub struct Arm {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: f64::NAN, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

fn main() {
    let _ = Arm;
}
