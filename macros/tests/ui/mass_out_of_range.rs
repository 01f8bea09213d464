use swingarm::robot;

robot! {
    /// A mass of 1e308 kg: finite, but beyond the admissible 1e6 kg.
    pub struct Arm {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 1e308, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

fn main() {
    let _ = Arm;
}
