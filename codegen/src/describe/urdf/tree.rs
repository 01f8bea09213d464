//! The kinematic tree of a URDF — every joint joins a declared parent link to a declared
//! child, each link has at most one parent, and there is no cycle — and the chain from a
//! base link to a tip link.

use std::collections::BTreeMap;

use super::xml::Document;
use super::{Place, Problem, UrdfProblems, listed, quoted};

/// Links and joints by index, with each link's parent joint and child joints.
pub(super) struct Tree {
    index: BTreeMap<String, usize>,
    /// `parent[l]`: the joint whose child is link `l`.
    pub parent: Vec<Option<usize>>,
    /// `children[l]`: the joints whose parent is link `l`, in file order.
    pub children: Vec<Vec<usize>>,
    /// `ends[j]`: joint `j`'s parent and child links.
    pub ends: Vec<(usize, usize)>,
    names: Vec<String>,
}

/// The chain from `base` to `tip`: the joints on the way, base first.
pub(super) struct Chain {
    pub base: usize,
    pub tip: usize,
    pub path: Vec<usize>,
}

impl Tree {
    /// The tree of `document`, or `None` after reporting why it is not one.
    pub(super) fn new(document: &Document, problems: &mut UrdfProblems) -> Option<Tree> {
        if document.links.is_empty() {
            let message = "the URDF declares no <link>; an arm is links joined by revolute or \
                           continuous joints"
                .to_owned();
            problems.push(Problem::error(Place::Whole, message));
            return None;
        }
        let mut index = BTreeMap::new();
        for (l, link) in document.links.iter().enumerate() {
            if index.insert(link.name.clone(), l).is_some() {
                let message = format!(
                    "link {} is declared twice; link names are unique",
                    quoted(&link.name)
                );
                problems.error_at(link.at, message);
            }
        }
        let mut joint_names = BTreeMap::new();
        let n = document.links.len();
        let mut parent: Vec<Option<usize>> = vec![None; n];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
        let mut ends = Vec::with_capacity(document.joints.len());
        let mut known = true;
        for (j, joint) in document.joints.iter().enumerate() {
            if joint_names.insert(joint.name.clone(), j).is_some() {
                let message = format!(
                    "joint {} is declared twice; joint names are unique",
                    quoted(&joint.name)
                );
                problems.error_at(joint.at, message);
            }
            let mut find = |(link, at): &(String, usize), role: &str| {
                let found = index.get(link).copied();
                if found.is_none() {
                    problems.error_at(
                        *at,
                        format!(
                            "joint {}: its {role} link {} is not declared; the links are {}",
                            quoted(&joint.name),
                            quoted(link),
                            listed(document.links.iter().map(|l| &l.name))
                        ),
                    );
                }
                found
            };
            let (Some(p), Some(c)) = (find(&joint.parent, "parent"), find(&joint.child, "child"))
            else {
                known = false;
                ends.push((0, 0));
                continue;
            };
            if let Some(other) = parent[c] {
                let other: &String = &document.joints[other].name;
                problems.error_at(
                    joint.child.1,
                    format!(
                        "link {} is the child of joints {} and {}; a URDF is a tree, each link \
                         has one parent joint",
                        quoted(&joint.child.0),
                        quoted(other),
                        quoted(&joint.name)
                    ),
                );
                known = false;
            }
            parent[c] = Some(j);
            children[p].push(j);
            ends.push((p, c));
        }
        if !known {
            return None;
        }
        let tree = Tree {
            index,
            parent,
            children,
            ends,
            names: document.links.iter().map(|l| l.name.clone()).collect(),
        };
        tree.acyclic(document, problems).then_some(tree)
    }

    /// Reports a cycle of joints, if any. Each link is walked up from once: a walk stops
    /// at a link an earlier walk finished, so the work is linear in the links.
    fn acyclic(&self, document: &Document, problems: &mut UrdfProblems) -> bool {
        // Which walk last visited each link (`usize::MAX`: none), and whether it finished.
        let n = self.names.len();
        let mut walk = vec![usize::MAX; n];
        let mut finished = vec![false; n];
        for start in 0..n {
            let mut path = Vec::new();
            let mut link = start;
            while !finished[link] {
                if walk[link] == start {
                    let cycle = path.iter().skip_while(|&&l| l != link);
                    let joints: Vec<usize> = cycle.filter_map(|&l| self.parent[l]).collect();
                    let names = joints.iter().map(|&j| &document.joints[j].name);
                    let at = joints.first().map_or(0, |&j| document.joints[j].at);
                    problems.error_at(
                        at,
                        format!(
                            "the joints {} form a cycle; a URDF's joints form a tree",
                            listed(names)
                        ),
                    );
                    return false;
                }
                walk[link] = start;
                path.push(link);
                match self.parent[link] {
                    Some(j) => link = self.ends[j].0,
                    None => break,
                }
            }
            for l in path {
                finished[l] = true;
            }
        }
        true
    }

    fn link(
        &self,
        name: &str,
        place: Place,
        role: &str,
        problems: &mut UrdfProblems,
    ) -> Option<usize> {
        let found = self.index.get(name).copied();
        if found.is_none() {
            problems.push(Problem::error(
                place,
                format!(
                    "the {role} link {} is not a link of the URDF; its links are {}",
                    quoted(name),
                    listed(&self.names)
                ),
            ));
        }
        found
    }

    /// The links without children below `link`, in file order.
    fn leaves(&self, link: usize) -> Vec<usize> {
        let mut leaves = Vec::new();
        let mut stack = vec![link];
        while let Some(l) = stack.pop() {
            if self.children[l].is_empty() {
                leaves.push(l);
            }
            stack.extend(self.children[l].iter().rev().map(|&j| self.ends[j].1));
        }
        leaves
    }

    /// The chain from `base` (default: the root) to `tip` (default: the single leaf).
    pub(super) fn chain(
        &self,
        base: Option<&str>,
        tip: Option<&str>,
        problems: &mut UrdfProblems,
    ) -> Option<Chain> {
        let base = match base {
            Some(name) => self.link(name, Place::Base, "base", problems)?,
            None => {
                let roots: Vec<usize> = (0..self.names.len())
                    .filter(|&l| self.parent[l].is_none())
                    .collect();
                let [root] = roots[..] else {
                    let names = listed(roots.iter().map(|&l| &self.names[l]));
                    let message = format!(
                        "the URDF has several root links ({names}); choose the base with \
                         `base = \"…\"` in a TOML description that points to this URDF"
                    );
                    problems.push(Problem::error(Place::Whole, message));
                    return None;
                };
                root
            }
        };
        let tip = match tip {
            Some(name) => self.link(name, Place::Tip, "tip", problems)?,
            None => {
                let leaves = self.leaves(base);
                let [leaf] = leaves[..] else {
                    let names = listed(leaves.iter().map(|&l| &self.names[l]));
                    let message = format!(
                        "the tree below the base link {} has several leaves ({names}); choose \
                         the tip with `tip = \"…\"` in a TOML description that points to this \
                         URDF",
                        quoted(&self.names[base])
                    );
                    problems.push(Problem::error(Place::Tip, message));
                    return None;
                };
                leaf
            }
        };
        if tip == base {
            let name = quoted(&self.names[base]);
            let message = match self.children[base].is_empty() {
                true => format!(
                    "no joint below the link {name}; an arm needs at least one revolute or \
                     continuous joint between its base and its tip"
                ),
                false => format!(
                    "the tip link {name} is the base link; choose a tip below it, so that the \
                     chain between them has joints"
                ),
            };
            problems.push(Problem::error(Place::Tip, message));
            return None;
        }
        let mut path = Vec::new();
        let mut link = tip;
        while link != base {
            let Some(j) = self.parent[link] else {
                let message = format!(
                    "the tip link {} is not below the base link {}",
                    quoted(&self.names[tip]),
                    quoted(&self.names[base])
                );
                problems.push(Problem::error(Place::Tip, message));
                return None;
            };
            path.push(j);
            link = self.ends[j].0;
        }
        path.reverse();
        Some(Chain { base, tip, path })
    }
}
