//! The planar arm of Sec. 6.1, inline, as the README writes it: it must expand to code
//! that compiles.

swingarm::robot! {
    /// Three-link planar arm of Sec. 6.1 (English & Maciejewski, Failure Tolerance through
    /// Active Braking).
    pub struct Planar3R {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0],
              inertia: { ixx: 0.0, iyy: 0.8333333333333334, izz: 0.8333333333333334 },
              limits: free, friction: 15.0 },
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0],
              inertia: { ixx: 0.0, iyy: 0.8333333333333334, izz: 0.8333333333333334 },
              limits: free },
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0],
              inertia: { ixx: 0.0, iyy: 0.8333333333333334, izz: 0.8333333333333334 },
              limits: ["-pi", "pi"] },
        ],
    }
}

fn main() {
    let _ = Planar3R;
}
