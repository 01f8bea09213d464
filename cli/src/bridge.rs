//! From a validated [`Model`] (compiler side) to the runtime's [`Chain`], and from a
//! joint count known only at run time to the const generic `N` the runtime wants.

use swingarm::{Chain, Frame, JointLimits, Link, Reference};
use swingarm_codegen::model::{Limits, Model, Transform};

/// The most joints the command line evaluates (each count is its own instantiation).
pub const MAX_DOF: usize = 12;

/// The runtime's numbers for `model`, or `None` when it does not have `N` joints.
/// Exact angles keep exact cosines and sines, so structural zeros stay zero.
pub fn chain<const N: usize>(model: &Model) -> Option<Chain<N>> {
    let links: [Link; N] = model
        .links
        .iter()
        .map(|link| Link {
            fixed: frame(&link.fixed()),
            mass: link.mass,
            com: link.com,
            inertia: link.inertia.unwrap_or([[0.0; 3]; 3]),
            limits: match link.limits {
                Limits::Free => JointLimits::Free,
                Limits::Range { lower, upper } => JointLimits::Range {
                    lower: lower.radians(),
                    upper: upper.radians(),
                },
            },
            friction: link.friction,
        })
        .collect::<Vec<_>>()
        .try_into()
        .ok()?;
    Some(Chain {
        base: frame(&model.base),
        links,
        gravity_up: model.gravity_up,
    })
}

/// The runtime's frame for the compiler's transform (the same numbers).
fn frame(transform: &Transform) -> Frame {
    Frame {
        rotation: transform.rotation,
        translation: transform.translation,
    }
}

/// The numeric reference for `model`, or `None` when it does not have `N` joints.
pub fn reference<const N: usize>(model: &Model) -> Option<Reference<N>> {
    Some(Reference::new(model.name.clone(), chain::<N>(model)?))
}

/// Something to run with the joint count as a const generic.
pub trait WithDof {
    /// What the run gives back.
    type Output;

    /// Runs with `N` joints.
    fn run<const N: usize>(self) -> Self::Output;
}

/// Runs `job` with `N = dof`, or returns `None` when `dof` is 0 or above [`MAX_DOF`].
pub fn with_dof<J: WithDof>(dof: usize, job: J) -> Option<J::Output> {
    Some(match dof {
        1 => job.run::<1>(),
        2 => job.run::<2>(),
        3 => job.run::<3>(),
        4 => job.run::<4>(),
        5 => job.run::<5>(),
        6 => job.run::<6>(),
        7 => job.run::<7>(),
        8 => job.run::<8>(),
        9 => job.run::<9>(),
        10 => job.run::<10>(),
        11 => job.run::<11>(),
        12 => job.run::<12>(),
        _ => return None,
    })
}
