//! From a validated description (the compiler's [`Model`]) to the runtime's numbers: a
//! [`Chain<N>`] with exact cosines and sines, the numeric [`Reference<N>`], and
//! [`with_dof`], which turns a joint count known only at run time into the const generic
//! `N` the runtime wants. [`load`] reads a description and says which files it read.

pub mod interpret;

use std::path::{Path, PathBuf};

use swingarm::batch::BatchReference;
use swingarm::{Chain, Frame, JointLimits, Link, Reference};
use swingarm_codegen::describe::snap::Snapped;
use swingarm_codegen::describe::{Choice, MAX_JOINTS};
use swingarm_codegen::model::{Limits, Model, Transform};
use swingarm_codegen::{Diagnostic, Errors};

/// The most joints [`with_dof`] instantiates (each count is its own instantiation): the
/// most a description may have.
pub const MAX_DOF: usize = 12;

const _: () = assert!(
    MAX_DOF == MAX_JOINTS,
    "with_dof covers every valid description"
);

/// A description read from its files and validated.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// The arm.
    pub model: Model,
    /// Its warnings, in file order.
    pub warnings: Vec<Diagnostic>,
    /// Every file read, as opened: the description, and the URDF a TOML pointer names.
    pub files: Vec<PathBuf>,
    /// What snapping changed, when it was asked for.
    pub snapped: Option<Snapped>,
}

/// Reads and validates the description at `path` (a D-H TOML, a TOML pointer to a URDF,
/// or a URDF; messages name it as given), returning the files it read with it.
pub fn load(path: &Path) -> Result<Loaded, Errors> {
    load_chosen(path, &Choice::default())
}

/// [`load`] with the chain's ends and the snapping `choice` makes over the description's.
pub fn load_chosen(path: &Path, choice: &Choice) -> Result<Loaded, Errors> {
    let shown = path.display().to_string();
    let loaded = swingarm_codegen::describe::load_chosen(path, &shown, choice);
    let described = loaded.described?;
    Ok(Loaded {
        model: described.model,
        warnings: described.warnings,
        files: loaded.sources,
        snapped: described.snapped,
    })
}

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

/// The batch evaluator for `model` (the reference's answers, several times faster, and
/// [`swingarm::batch::LANES`] configurations a call), or `None` when it does not have `N`
/// joints.
pub fn batch_reference<const N: usize>(model: &Model) -> Option<BatchReference<N>> {
    reference::<N>(model).map(BatchReference::from_reference)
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

#[cfg(test)]
mod tests {
    use super::*;

    fn robot(file: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../robots")
            .join(file)
    }

    #[test]
    fn load_names_every_file_read() -> Result<(), Errors> {
        let planar = load(&robot("planar3r.toml"))?;
        assert_eq!(planar.files, [robot("planar3r.toml")]);
        let panda = load(&robot("panda.toml"))?;
        assert_eq!(panda.files, [robot("panda.toml"), robot("panda.urdf")]);
        Ok(())
    }

    #[test]
    fn exact_angles_stay_exact() -> Result<(), Errors> {
        let model = load(&robot("k1207i.toml"))?.model;
        let chain = chain::<7>(&model).ok_or_else(|| Errors::from(internal()))?;
        // Twists of ±π/2 and 0, written exactly, give rotation entries of exactly 0 and ±1.
        for link in &chain.links {
            for &entry in link.fixed.rotation.iter().flatten() {
                assert!([0.0, 1.0, -1.0].contains(&entry), "{entry}");
            }
        }
        assert!(
            super::chain::<6>(&model).is_none(),
            "the joint count must match"
        );
        Ok(())
    }

    #[test]
    fn with_dof_covers_one_to_max() {
        struct Count;
        impl WithDof for Count {
            type Output = usize;
            fn run<const N: usize>(self) -> usize {
                N
            }
        }
        for dof in 1..=MAX_DOF {
            assert_eq!(with_dof(dof, Count), Some(dof));
        }
        assert_eq!(with_dof(0, Count), None);
        assert_eq!(with_dof(MAX_DOF + 1, Count), None);
    }

    fn internal() -> Diagnostic {
        Diagnostic::whole_file("k1207i.toml", "the K-1207i has seven joints".to_owned())
    }
}
