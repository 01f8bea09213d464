//! The kinematic tree of a URDF as a person reads it to choose a chain (`swingarm
//! inspect`): every link with its mass, every joint with its type, axis and limits,
//! the roots and the leaves, each leaf with the moving joints between it and the root.

use super::tree::Tree;
use super::xml::{self, Kind};
use super::{Problem, UrdfProblems};

/// One link of the tree.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkView {
    /// Its name.
    pub name: String,
    /// Its `<inertial>` mass (kg); `None` without one (a frame) or when it was refused.
    pub mass: Option<f64>,
    /// The joints below it, by index into [`Inspection::joints`], in file order.
    pub children: Vec<usize>,
}

/// One joint of the tree.
#[derive(Clone, Debug, PartialEq)]
pub struct JointView {
    /// Its name.
    pub name: String,
    /// Its `type` as written (`revolute`, `continuous`, `fixed`, …).
    pub kind: String,
    /// Whether it can be one of an arm's joints (revolute or continuous, not mimic).
    pub moving: bool,
    /// Its unit axis.
    pub axis: [f64; 3],
    /// `<limit lower upper>` (rad or m), when written.
    pub limit: Option<(f64, f64)>,
    /// Parent and child links, by index into [`Inspection::links`].
    pub parent: usize,
    /// The child link.
    pub child: usize,
}

/// A URDF's tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Inspection {
    /// `<robot name>`.
    pub robot: String,
    /// The links, in file order.
    pub links: Vec<LinkView>,
    /// The joints, in file order.
    pub joints: Vec<JointView>,
    /// The links without a parent.
    pub roots: Vec<usize>,
    /// The links without children, each with the number of moving joints between it and
    /// its root (the joints a chain from the root to it would have).
    pub leaves: Vec<(usize, usize)>,
}

/// The tree of the URDF (or MJCF) `text`, or every error that keeps it from being one.
pub fn inspect(text: &str) -> Result<Inspection, Vec<Problem>> {
    let mut problems = UrdfProblems::new(None);
    let document = if crate::describe::mjcf::is_mjcf(text) {
        crate::describe::mjcf::document(text, &mut problems)
    } else {
        xml::read(text, &mut problems)
    };
    let found =
        document.and_then(|document| Some((Tree::new(&document, &mut problems)?, document)));
    let Some((tree, document)) = found else {
        return Err(problems.into_problems());
    };
    let links: Vec<LinkView> = (document.links.iter().enumerate())
        .map(|(l, link)| LinkView {
            name: link.name.clone(),
            mass: link.inertial.as_ref().map(|i| i.mass),
            children: tree.children[l].clone(),
        })
        .collect();
    let joints: Vec<JointView> = (document.joints.iter().enumerate())
        .map(|(j, joint)| JointView {
            name: joint.name.clone(),
            kind: joint.type_name.clone(),
            moving: matches!(joint.kind, Kind::Revolute | Kind::Continuous)
                && joint.mimic.is_none(),
            axis: joint.axis,
            limit: joint.limit,
            parent: tree.ends[j].0,
            child: tree.ends[j].1,
        })
        .collect();
    let roots: Vec<usize> = (0..links.len())
        .filter(|&l| tree.parent[l].is_none())
        .collect();
    let leaves = (0..links.len())
        .filter(|&l| links[l].children.is_empty())
        .map(|leaf| {
            let mut moving = 0;
            let mut link = leaf;
            while let Some(j) = tree.parent[link] {
                moving += usize::from(joints[j].moving);
                link = tree.ends[j].0;
            }
            (leaf, moving)
        })
        .collect();
    Ok(Inspection {
        robot: document.name.clone(),
        links,
        joints,
        roots,
        leaves,
    })
}
