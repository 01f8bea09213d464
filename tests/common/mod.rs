//! Shared helpers of the integration tests: loading the bundled robots and drawing
//! reproducible configurations.
#![allow(
    dead_code,
    unreachable_pub,
    clippy::panic,
    reason = "shared by several test crates, each using a part; a test fails by panicking"
)]

pub mod cross;
pub mod degraded;
pub mod fixtures;
pub mod random_arm;
pub mod table_fuzz;

use swingarm::{Config, Reference};

/// Path of a bundled description.
pub fn robot_path(file: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("robots")
        .join(file)
}

/// The numeric reference of a bundled robot with `N` joints.
pub fn reference<const N: usize>(file: &str) -> Reference<N> {
    let described = match swingarm_codegen::load(&robot_path(file)) {
        Ok(described) => described,
        Err(errors) => panic!("bundled {file} must load:\n{errors}"),
    };
    match swingarm_bridge::reference::<N>(&described.model) {
        Some(arm) => arm,
        None => panic!("{file} does not have {N} joints"),
    }
}

/// The runtime's reproducible generator (SplitMix64), so failures name a seed and repeat.
pub use swingarm::sample::Sampler;

/// `|a − b| ≤ tol · max(1, |a|, |b|)`: relative, with an absolute floor near zero.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * 1f64.max(a.abs()).max(b.abs())
}

/// Joint 1 of the planar arm, which fails in Sec. 6.1.
pub fn joint_one() -> swingarm::Joint<3> {
    swingarm::Joint::new(1).unwrap_or_else(|| panic!("the planar arm has joint 1"))
}

/// The straight hand line of Sec. 6.1.3, from (−0.75, −2.0) up to (−0.75, 0.0).
pub fn sec_6_1_3_line() -> swingarm::trajectory::Segment {
    swingarm::trajectory::Segment {
        from: nalgebra::Vector3::new(-0.75, -2.0, 0.0),
        to: nalgebra::Vector3::new(-0.75, 0.0, 0.0),
    }
}

/// The planar arm's natural hanging configuration with the hand at (−0.75, −2.0) and
/// joint 1 free-swinging (θ̂_1 = 0): the start of Sec. 6.1.3, found by Newton from the
/// paper's Fig. 1 guess q ≈ (−1.445, 0.000, −1.680).
pub fn hanging_start() -> Config<3> {
    use swingarm::failure::{FailedJoint, FailureKinematics, Mode, Task, Tolerances, Weight};
    let joint = swingarm::Joint::new(1).unwrap_or_else(|| panic!("the planar arm has joint 1"));
    let free = FailedJoint {
        joint,
        mode: Mode::FreeSwinging,
    };
    let target = swingarm::Pose {
        position: nalgebra::Vector3::new(-0.75, -2.0, 0.0),
        rotation: nalgebra::Matrix3::identity(),
    };
    let guess = Config::<3>::new(-1.445, 0.0, -1.680);
    match swingarm_generated::Planar3R.reach(
        &free,
        &guess,
        &Weight::identity(),
        Task::Position,
        &target,
        &Tolerances::default(),
    ) {
        Ok(q) => q,
        Err(why) => panic!("no hanging configuration near the guess: {why}"),
    }
}

/// The planar arm of Sec. 6.1 with its link masses `mass` (kg), gravity of magnitude
/// `gravity` (m/s², downward along the base y axis) and its lengths and centres of mass
/// scaled by `length`: extremes of the admissible ranges for the analyses. The inertias
/// stay those of thin rods, capped at the admissible 1e6 kg·m².
pub fn scaled_planar(mass: [f64; 3], gravity: f64, length: [f64; 3]) -> Reference<3> {
    use swingarm::Arm;
    let mut chain = *swingarm_generated::Planar3R.chain();
    for ((link, &m), &l) in chain.links.iter_mut().zip(&mass).zip(&length) {
        link.mass = m;
        link.fixed.translation[0] *= l;
        link.com[0] *= l;
        let rod = (m * l * l / 12.0).min(swingarm::admissible::MAX_INERTIA);
        link.inertia = [[0.0, 0.0, 0.0], [0.0, rod, 0.0], [0.0, 0.0, rod]];
    }
    chain.gravity_up = [0.0, gravity, 0.0];
    Reference::new("ScaledPlanar3R", chain)
}
