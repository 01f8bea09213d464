use swingarm::robot;

robot! {
    /// An arm without links.
    pub struct Arm {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [],
    }
}

fn main() {
    let _ = Arm;
}
