//! One mistake in the description is one error: the arm's struct, constants, entry
//! points and trait implementations still exist (as stubs), so the code below that uses
//! them reports nothing more.

use swingarm::{Arm, Config, Joint, Kinematics, SwingAngles};

swingarm::robot! {
    /// A negative mass, and code that uses the arm.
    pub struct Arm2 {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: -1.0, com: [-0.5, 0.0, 0.0], limits: free },
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 1.0, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

fn main() {
    let q = Config::<2>::from([0.1, 0.2]);
    let joint = Joint::<2>::new(1);
    if let Some(joint) = joint {
        let _ = Arm2.swing_hessian(joint, &q).angle();
        let _ = Arm2::gradient_joint_2(&q);
    }
    let _ = (Arm2.name(), Arm2.chain().links[0].mass, Arm2.hand_pose(&q).position);
    let _ = (Arm2::SWING_DEFINED[0], Arm2::KNOWN_GRADIENT[1][0], Arm2::formulas());
    let (mut theta, mut gradient, mut hessian) = ([0.0; 2], [0.0; 4], [0.0; 8]);
    let _ = Arm2::hessians_into(&[0.1, 0.2], &mut theta, &mut gradient, &mut hessian);
    let _ = Arm2.swing_angles(&q);
}
