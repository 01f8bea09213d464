use swingarm::robot;

robot! {
    /// Gravity of 5e-324 m/s² (a subnormal float): not zero, but no gravity to swing under.
    pub struct Arm {
        convention: "dh-paul",
        gravity_up: [0.0, 5e-324, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

fn main() {
    let _ = Arm;
}
