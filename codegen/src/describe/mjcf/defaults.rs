//! MJCF's `<default>` classes as far as joints use them: each class's `<joint>` defaults
//! and the class it is nested in, whose defaults it inherits.

use roxmltree::Node;

use super::attribute_at;
use crate::describe::urdf::{UrdfProblems, quoted};

/// One `<default>` class.
struct Class<'a, 'i> {
    name: String,
    parent: Option<usize>,
    /// Its `<joint>` element, if it has one.
    joint: Option<Node<'a, 'i>>,
}

/// Every default class of a model.
pub(super) struct Defaults<'a, 'i> {
    classes: Vec<Class<'a, 'i>>,
}

/// The deepest nesting of classes read; deeper is refused (a model nests a few).
const MAX_DEPTH: usize = 64;

impl<'a, 'i> Defaults<'a, 'i> {
    /// The classes of the `<default>` elements directly in `<mujoco>` (the top one is
    /// `main`, whatever it is called), or `None` after an error.
    pub(super) fn read(root: Node<'a, 'i>, problems: &mut UrdfProblems) -> Option<Self> {
        let mut defaults = Defaults {
            classes: Vec::new(),
        };
        let mut pending: Vec<(Node<'a, 'i>, Option<usize>, usize)> = (root.children())
            .filter(|n| n.has_tag_name("default"))
            .map(|n| (n, None, 0))
            .collect();
        pending.reverse();
        let mut ok = true;
        while let Some((node, parent, depth)) = pending.pop() {
            if depth > MAX_DEPTH {
                let message = format!("<default> classes nested deeper than {MAX_DEPTH}");
                problems.error_at(node.range().start, message);
                return None;
            }
            let name = match (node.attribute("class"), parent) {
                (Some(name), _) => name.to_owned(),
                (None, None) => "main".to_owned(),
                (None, Some(_)) => {
                    let message = "a nested <default> needs a class=\"…\"".to_owned();
                    problems.error_at(node.range().start, message);
                    ok = false;
                    continue;
                }
            };
            if defaults.find(&name).is_some() {
                let message = format!("the default class {} is defined twice", quoted(&name));
                problems.error_at(attribute_at(node, "class"), message);
                ok = false;
                continue;
            }
            let index = defaults.classes.len();
            defaults.classes.push(Class {
                name,
                parent,
                joint: node.children().find(|n| n.has_tag_name("joint")),
            });
            let children: Vec<_> = (node.children())
                .filter(|n| n.has_tag_name("default"))
                .map(|n| (n, Some(index), depth + 1))
                .collect();
            pending.extend(children.into_iter().rev());
        }
        ok.then_some(defaults)
    }

    fn find(&self, name: &str) -> Option<usize> {
        self.classes.iter().position(|c| c.name == name)
    }

    /// The top class, `main`, when the model has defaults.
    pub(super) fn main(&self) -> Option<usize> {
        self.find("main")
    }

    /// The class named `name` (written at `at`), or an error.
    pub(super) fn class(
        &self,
        name: &str,
        at: usize,
        problems: &mut UrdfProblems,
    ) -> Option<usize> {
        let found = self.find(name);
        if found.is_none() {
            let message = format!("there is no <default class={}>", quoted(name));
            problems.error_at(at, message);
        }
        found
    }

    /// Attribute `key` of the joint `node`: its own, else the nearest class from `class`
    /// up whose `<joint>` writes it; with the element it was written on.
    pub(super) fn joint_attribute(
        &self,
        node: Node<'a, 'i>,
        class: Option<usize>,
        key: &str,
    ) -> Option<(&'a str, Node<'a, 'i>)> {
        if let Some(value) = node.attribute(key) {
            return Some((value, node));
        }
        let mut at = class;
        // Classes are nested, so following parents ends; the bound is belt and braces.
        for _ in 0..=self.classes.len() {
            let class = self.classes.get(at?)?;
            if let Some(joint) = class.joint
                && let Some(value) = joint.attribute(key)
            {
                return Some((value, joint));
            }
            at = class.parent;
        }
        None
    }
}
