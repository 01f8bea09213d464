//! The URDF elements swingarm reads — `<link>` with its `<inertial>`, `<joint>` with its
//! origin, axis, limits, damping and mimic — from the XML tree, each with its byte offset.
//!
//! Only what the kinematics and the swing angles need is read; visuals, collisions,
//! transmissions and plugins are skipped. Every problem is a [`Problem`] at the offset of
//! the element or attribute it is about, naming the link or joint.

use roxmltree::Node;

use super::attr::{bounded, child, number, offset_of, origin, triple};
use super::{Group, Owner, Place, Problem, UrdfProblems, quoted};
use crate::angle::Angle;
use crate::describe::bounds::{self, Quantity};
use crate::describe::inertia::Plausible;
use crate::describe::tree::shortened;
use crate::model::Precision;

/// A pose as URDF writes it: `xyz` (m) then `rpy` (roll, pitch, yaw about fixed x, y, z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Pose {
    pub xyz: [f64; 3],
    pub rpy: [Angle; 3],
    /// The rounded quarter turns among `rpy` (`describe::precision`).
    pub rounding: Precision,
    /// The rotation, when a front end gives it as a matrix (MJCF's `quat`, `euler`, …)
    /// instead of `rpy`; it then stands for `rpy`.
    pub rotation: Option<[[f64; 3]; 3]>,
}

impl Pose {
    pub(crate) const ZERO: Pose = Pose {
        xyz: [0.0; 3],
        rpy: [Angle::ZERO; 3],
        rounding: Precision::EXACT,
        rotation: None,
    };
}

/// A link's `<inertial>`: mass, centre of mass and inertia in the link frame.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Inertial {
    pub origin: Pose,
    pub mass: f64,
    /// About the centre of mass, in the `<origin>`'s rotated frame.
    pub inertia: Option<[[f64; 3]; 3]>,
}

/// A `<link>`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct UrdfLink {
    pub name: String,
    pub at: usize,
    pub inertial: Option<Inertial>,
    /// Its `<inertial>` was refused (the errors say why, if the chain carries it).
    pub refused: bool,
}

/// A joint's `type`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    /// `floating` or `planar`: several degrees of freedom.
    Other,
}

/// A `<joint>`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct UrdfJoint {
    pub name: String,
    pub at: usize,
    pub kind: Kind,
    pub type_name: String,
    pub origin: Pose,
    pub parent: (String, usize),
    pub child: (String, usize),
    /// The unit axis (default `1 0 0`, as URDF says).
    pub axis: [f64; 3],
    /// `(lower, upper)` of `<limit>`, if written.
    pub limit: Option<(f64, f64)>,
    pub limit_at: usize,
    /// `<dynamics damping>`, default 0.
    pub damping: f64,
    /// Where `<mimic>` was written, if it was.
    pub mimic: Option<usize>,
}

/// The links and joints of a URDF, in file order.
#[derive(Debug, Default)]
pub(crate) struct Document {
    pub name: String,
    /// Where `<robot name>` was written (its value, or the element).
    pub name_at: usize,
    pub links: Vec<UrdfLink>,
    pub joints: Vec<UrdfJoint>,
}

/// How far (relative) an axis may be from unit length and still be read as unit.
pub(crate) const AXIS_TOLERANCE: f64 = 1e-6;

/// Reads the `<robot>` element of `text`; `None` after any error.
pub(crate) fn read(text: &str, problems: &mut UrdfProblems) -> Option<Document> {
    if text.trim().is_empty() {
        let message = "the URDF is empty; a URDF is a <robot name=\"…\"> element".to_owned();
        problems.push(Problem::error(Place::Whole, message));
        return None;
    }
    let tree = match roxmltree::Document::parse(text) {
        Ok(tree) => tree,
        Err(error) => {
            let pos = error.pos();
            problems.push(Problem::error(
                Place::LineColumn(pos.row as usize, pos.col as usize),
                format!("malformed XML: {error}"),
            ));
            return None;
        }
    };
    let robot = tree.root_element();
    if robot.tag_name().name() != "robot" {
        let found = robot.tag_name().name();
        problems.error_at(
            robot.range().start,
            format!("the top element is <{found}>; a URDF's is <robot name=\"…\">"),
        );
        return None;
    }
    let mut document = Document {
        name: robot.attribute("name").unwrap_or_default().to_owned(),
        name_at: offset_of(robot, "name"),
        ..Document::default()
    };
    for node in robot.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "link" => {
                let owner = Owner::Link(document.links.len());
                document.links.extend(link(node, owner, problems));
            }
            "joint" => {
                let owner = Owner::Joint(document.joints.len());
                let joint = problems.owned(owner, false, |problems| joint(node, problems));
                document.joints.extend(joint);
            }
            _ => {}
        }
    }
    // The tree is built only from elements that all read well: a dropped joint would
    // show up again as a second root.
    (!problems.has_errors()).then_some(document)
}

/// The element's `name`, or an error naming `what` (`"<link>"`).
fn name(node: Node<'_, '_>, what: &str, problems: &mut UrdfProblems) -> Option<String> {
    match node.attribute("name") {
        Some(name) if !name.is_empty() => Some(name.to_owned()),
        Some(_) => {
            let message = format!("{what} with an empty `name`; every {what} needs one");
            problems.error_at(offset_of(node, "name"), message);
            None
        }
        None => {
            let message = format!("{what} without a `name`; every {what} needs one");
            problems.error_at(node.range().start, message);
            None
        }
    }
}

/// A `<link>`: its name now, its `<inertial>` checked for the chain (a link the chain
/// does not carry is not validated, so a problem there waits for the chain).
fn link(node: Node<'_, '_>, owner: Owner, problems: &mut UrdfProblems) -> Option<UrdfLink> {
    let name = name(node, "<link>", problems)?;
    let ctx = format!("link {}: ", quoted(&name));
    let (inertial, refused) = match child(node, "inertial") {
        None => (None, false),
        Some(inertial) => {
            let read = problems.owned(owner, true, |p| self::inertial(inertial, &ctx, p));
            let refused = read.is_none();
            (read, refused)
        }
    };
    Some(UrdfLink {
        name,
        at: node.range().start,
        inertial,
        refused,
    })
}

fn inertial(node: Node<'_, '_>, ctx: &str, problems: &mut UrdfProblems) -> Option<Inertial> {
    let origin = origin(node, ctx, problems);
    let mass = match child(node, "mass") {
        Some(mass) => match number(mass, "value", ctx, problems)? {
            Some(m) if m < 0.0 => {
                let message = format!("{ctx}<mass value=\"{m}\">: a mass is >= 0 kg");
                problems.error_at(offset_of(mass, "value"), message);
                None
            }
            Some(m) => match Quantity::Mass.check(m, &format!("{ctx}<mass value>")) {
                Ok(m) => Some(m),
                Err(message) => {
                    problems.error_at(offset_of(mass, "value"), message);
                    None
                }
            },
            None => {
                let message = format!("{ctx}<mass> without `value` (kg)");
                problems.error_at(mass.range().start, message);
                None
            }
        },
        None => {
            let message = format!("{ctx}<inertial> without <mass value=\"…\"/> (kg)");
            problems.error_at(node.range().start, message);
            None
        }
    };
    let inertia = match child(node, "inertia") {
        None => Some(None),
        Some(tensor) => {
            let keys = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];
            let values: Vec<Option<f64>> = keys
                .iter()
                .map(|key| {
                    bounded(tensor, key, Quantity::Inertia, ctx, problems)
                        .map(Option::unwrap_or_default)
                })
                .collect();
            match values[..] {
                [Some(xx), Some(xy), Some(xz), Some(yy), Some(yz), Some(zz)] => {
                    let tensor_value = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]];
                    match super::super::inertia::check(&tensor_value) {
                        Ok(Plausible::AsWritten) => Some(Some(tensor_value)),
                        Ok(Plausible::Clamped(clamped, what)) => {
                            problems.warn_at(
                                tensor.range().start,
                                Group::Clamped,
                                format!("{ctx}{what}"),
                            );
                            Some(Some(clamped))
                        }
                        Err(why) => {
                            problems.error_at(tensor.range().start, format!("{ctx}{why}"));
                            None
                        }
                    }
                }
                _ => None,
            }
        }
    };
    Some(Inertial {
        origin: origin?,
        mass: mass?,
        inertia: inertia?,
    })
}

fn joint(node: Node<'_, '_>, problems: &mut UrdfProblems) -> Option<UrdfJoint> {
    let name = name(node, "<joint>", problems)?;
    let ctx = format!("joint {}: ", quoted(&name));
    let type_name = node.attribute("type").unwrap_or_default().to_owned();
    let kind = match type_name.as_str() {
        "revolute" => Kind::Revolute,
        "continuous" => Kind::Continuous,
        "prismatic" => Kind::Prismatic,
        "fixed" => Kind::Fixed,
        "floating" | "planar" => Kind::Other,
        "" => {
            problems.error_at(
                offset_of(node, "type"),
                format!(
                    "{ctx}no `type`; write type=\"revolute\", \"continuous\", \"prismatic\", \
                     \"fixed\", \"floating\" or \"planar\""
                ),
            );
            return None;
        }
        other => {
            let other = shortened(other);
            problems.error_at(
                offset_of(node, "type"),
                format!(
                    "{ctx}type {other:?} is not a URDF joint type; write \"revolute\", \
                     \"continuous\", \"prismatic\", \"fixed\", \"floating\" or \"planar\""
                ),
            );
            return None;
        }
    };
    let origin = origin(node, &ctx, problems);
    let parent = end(node, "parent", &ctx, problems);
    let child_link = end(node, "child", &ctx, problems);
    let axis = match child(node, "axis") {
        None => Some([1.0, 0.0, 0.0]),
        Some(axis) => triple(axis, "xyz", [1.0, 0.0, 0.0], &ctx, problems)
            .and_then(|xyz| unit(xyz, offset_of(axis, "xyz"), &ctx, kind, problems))
            .map(|unit| snapped_axis(unit, kind, problems)),
    };
    let limit_node = child(node, "limit");
    let limit = match limit_node {
        None => Some(None),
        Some(limit) => {
            let lower = self::limit(limit, "lower", &ctx, kind, problems);
            let upper = self::limit(limit, "upper", &ctx, kind, problems);
            match (lower, upper) {
                (Some(lower), Some(upper)) => {
                    let (lower, upper) = (lower.unwrap_or(0.0), upper.unwrap_or(0.0));
                    if lower > upper {
                        problems.error_at(
                            limit.range().start,
                            format!(
                                "{ctx}<limit lower=\"{lower}\" upper=\"{upper}\">: the lower \
                                 limit is above the upper"
                            ),
                        );
                        None
                    } else {
                        Some(Some((lower, upper)))
                    }
                }
                _ => None,
            }
        }
    };
    let damping = match child(node, "dynamics") {
        None => Some(0.0),
        Some(dynamics) => match number(dynamics, "damping", &ctx, problems)? {
            Some(d) if d < 0.0 => {
                let message = format!("{ctx}<dynamics damping=\"{d}\">: damping is >= 0");
                problems.error_at(offset_of(dynamics, "damping"), message);
                None
            }
            None => Some(0.0),
            Some(d) => match Quantity::Friction.check(d, &format!("{ctx}<dynamics damping>")) {
                Ok(d) => Some(d),
                Err(message) => {
                    problems.error_at(offset_of(dynamics, "damping"), message);
                    None
                }
            },
        },
    };
    Some(UrdfJoint {
        at: node.range().start,
        kind,
        type_name,
        origin: origin?,
        parent: parent?,
        child: child_link?,
        axis: axis?,
        limit: limit?,
        limit_at: limit_node.map_or(node.range().start, |n| n.range().start),
        damping: damping?,
        mimic: child(node, "mimic").map(|n| n.range().start),
        name,
    })
}

/// Attribute `key` of `<limit>`: a finite number, and for a revolute joint (the only
/// kind whose limits are read) a joint limit within `[-4π, 4π]` rad.
fn limit(
    node: Node<'_, '_>,
    key: &str,
    ctx: &str,
    kind: Kind,
    problems: &mut UrdfProblems,
) -> Option<Option<f64>> {
    let value = number(node, key, ctx, problems)?;
    match value.map(Angle::from_radians) {
        Some(angle) if kind == Kind::Revolute && !bounds::limit_admits(angle) => {
            let label = format!("{ctx}<limit {key}>");
            problems.error_at(offset_of(node, key), bounds::limit_message(angle, &label));
            None
        }
        _ => Some(value),
    }
}

/// `<parent link="…"/>` or `<child link="…"/>`.
fn end(
    node: Node<'_, '_>,
    tag: &str,
    ctx: &str,
    problems: &mut UrdfProblems,
) -> Option<(String, usize)> {
    let found = child(node, tag).and_then(|n| Some((n.attribute("link")?, offset_of(n, "link"))));
    match found {
        Some((link, at)) if !link.is_empty() => Some((link.to_owned(), at)),
        _ => {
            problems.error_at(
                node.range().start,
                format!("{ctx}no <{tag} link=\"…\"/>; a joint names its parent and child links"),
            );
            None
        }
    }
}

/// A moving joint's unit axis as a coordinate axis, when snapping asks for it and it is
/// within the tolerance (counted for the summary).
fn snapped_axis(axis: [f64; 3], kind: Kind, problems: &mut UrdfProblems) -> [f64; 3] {
    if kind == Kind::Fixed {
        return axis;
    }
    problems.snap_axis(axis)
}

/// `xyz` as a unit axis, or an error for a zero or non-unit one (fixed joints ignore it).
fn unit(
    xyz: [f64; 3],
    at: usize,
    ctx: &str,
    kind: Kind,
    problems: &mut UrdfProblems,
) -> Option<[f64; 3]> {
    if kind == Kind::Fixed {
        return Some(xyz);
    }
    let norm = xyz.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [x, y, z] = xyz;
    if norm == 0.0 {
        problems.error_at(
            at,
            format!("{ctx}<axis xyz=\"{x} {y} {z}\"> is zero; a joint turns about a unit axis"),
        );
        return None;
    }
    if (norm - 1.0).abs() > AXIS_TOLERANCE {
        let [ux, uy, uz] = xyz.map(|c| c / norm);
        problems.error_at(
            at,
            format!(
                "{ctx}<axis xyz=\"{x} {y} {z}\"> has length {norm}, not 1; write the unit \
                 vector \"{ux} {uy} {uz}\""
            ),
        );
        return None;
    }
    Some(xyz.map(|c| c / norm))
}
