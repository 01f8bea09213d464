use swingarm::robot;

robot! {
    /// An arm named after a primitive type, which the generated code uses.
    pub struct f64 {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

fn main() {}
