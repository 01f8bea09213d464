use swingarm::robot;

robot! {
    /// Four mistakes, all reported at once.
    pub struct Arm {
        convention: "dh-craig",
        gravity_up: [0.0, 0.0, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: "pi/", mass: -10.0, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

fn main() {
    let _ = Arm;
}
