//! The MJCF front end: a MuJoCo model (`<mujoco>`, as MuJoCo Menagerie publishes arms)
//! to the same located links and joints as a URDF, so that the chain is chosen, folded and
//! validated by the URDF front end's stages (`urdf::from_document`).
//!
//! # How MJCF bodies become the links and joints
//!
//! `<worldbody>` is the link `world`, the tree's root. Each `<body>` is a link named after
//! it, attached to its parent body by a joint: its one `<joint type="hinge">` (revolute
//! when limited, continuous otherwise), or a fixed joint named `BODY (welded)` when it
//! has none. The joint's origin is the body's pose in its parent (`pos`, then one of
//! `quat`, `axisangle`, `euler`, `xyaxes`, `zaxis`, as MuJoCo defines them, angles in
//! `<compiler angle>` units — degrees unless `radian` — and Euler angles in
//! `<compiler eulerseq>` order) followed by the joint's `pos`; the body's inertial and
//! its children are placed from there, so that a hinge off the body's origin turns the
//! body about that point, as in MuJoCo. Frames are then composed exactly like URDF origins.
//!
//! - Joint attributes (`type`, `axis`, `pos`, `range`, `limited`, `damping`, `ref`) come
//!   from the joint, else its `class`, else the nearest enclosing body's `childclass`, else
//!   the top `<default>`, each class inheriting from the class it is nested in.
//! - `range` limits a hinge when `limited="true"`, or `limited="auto"` (the default) under
//!   `<compiler autolimits="true">` (the default). `damping` is the viscous friction.
//! - Every moving body the chain carries needs an explicit `<inertial>` (`pos`, `mass`,
//!   `diaginertia` or `fullinertia`, optionally oriented). Inertia derived from geometry —
//!   `<compiler inertiafromgeom="true">`, or a body with geoms and no `<inertial>`, whose
//!   mass MuJoCo would compute from them — is refused, naming the place.
//! - A `slide` joint is prismatic and a `ball` or `free` joint (or `<freejoint>`) has
//!   several degrees of freedom: each is an error on the chain and held at zero off it, as
//!   in a URDF; so is a body with more than one joint. A hinge with a non-zero `ref` is
//!   refused.
//! - `<include>`, `<frame>`, `<replicate>` and `<attach>` are refused: their contents are
//!   in other files or need MuJoCo's compiler. Meshes, geoms, sites, actuators and sensors
//!   are not read (kinematics and gravity need none of them).

mod defaults;
mod orient;

use roxmltree::Node;

use self::defaults::Defaults;
use self::orient::Compiler;
use super::precision;
use super::urdf::xml::{Document, Inertial, Kind, Pose, UrdfJoint, UrdfLink};
use super::urdf::{self, Owner, Place, Problem, UrdfModel, UrdfOptions, UrdfProblems, quoted};
use crate::angle::Angle;
use crate::diagnostic::Errors;
use crate::model::Precision;

/// Reads the MJCF `text` and builds the model of the chain `options` chooses; on failure
/// every error found.
pub fn read(text: &str, options: &UrdfOptions) -> Result<UrdfModel, Vec<Problem>> {
    let mut problems = UrdfProblems::new(options.snap);
    let document = document(text, &mut problems);
    urdf::from_document(document, problems, options)
}

/// [`read`] with diagnostics located in `file`.
pub fn parse(text: &str, file: &str, options: &UrdfOptions) -> Result<super::Described, Errors> {
    if let Some(errors) = super::oversized(file, text.len() as u64) {
        return Err(errors);
    }
    match read(text, options) {
        Ok(read) => Ok(super::Described {
            model: read.model,
            warnings: urdf::diagnostics(&read.warnings, file, text),
            snapped: read.snapped,
        }),
        Err(problems) => Err(Errors::new(urdf::diagnostics(&problems, file, text))
            .unwrap_or_else(|| super::internal(file))),
    }
}

/// Whether `text` looks like MJCF (its top element is `<mujoco>`), for a loader choosing
/// between the two XML front ends.
pub fn is_mjcf(text: &str) -> bool {
    roxmltree::Document::parse(text).is_ok_and(|d| d.root_element().has_tag_name("mujoco"))
}

/// The elements that are refused wherever they are, with why.
const REFUSED: [(&str, &str); 4] = [
    ("include", "its contents are in another file"),
    ("frame", "a frame's pose would move the bodies in it"),
    ("replicate", "it repeats bodies by MuJoCo's compiler"),
    ("attach", "it attaches another model"),
];

/// The links and joints of the MJCF `text`, `None` after an error (in `problems`).
pub(crate) fn document(text: &str, problems: &mut UrdfProblems) -> Option<Document> {
    if text.trim().is_empty() {
        let message = "the MJCF file is empty; an MJCF model is a <mujoco> element".to_owned();
        problems.push(Problem::error(Place::Whole, message));
        return None;
    }
    let xml = match roxmltree::Document::parse(text) {
        Ok(xml) => xml,
        Err(error) => {
            let pos = error.pos();
            let at = Place::LineColumn(pos.row as usize, pos.col as usize);
            problems.push(Problem::error(at, format!("malformed XML: {error}")));
            return None;
        }
    };
    let root = xml.root_element();
    if !root.has_tag_name("mujoco") {
        let found = root.tag_name().name();
        let message = format!("the top element is <{found}>; an MJCF model's is <mujoco>");
        problems.error_at(root.range().start, message);
        return None;
    }
    for node in root.descendants().filter(Node::is_element) {
        if let Some((tag, why)) = REFUSED.iter().find(|(tag, _)| node.has_tag_name(*tag)) {
            let message = format!(
                "<{tag}> is not read ({why}); write the model out in one file, bodies nested \
                 in bodies"
            );
            problems.error_at(node.range().start, message);
        }
    }
    let compiler = Compiler::read(root, problems);
    let defaults = Defaults::read(root, problems);
    if problems.has_errors() {
        return None;
    }
    let (compiler, defaults) = (compiler?, defaults?);
    let mut reader = Reader {
        compiler: &compiler,
        defaults: &defaults,
        document: Document {
            name: root.attribute("model").unwrap_or_default().to_owned(),
            name_at: attribute_at(root, "model"),
            ..Document::default()
        },
    };
    let worlds: Vec<Node<'_, '_>> = (root.children())
        .filter(|n| n.has_tag_name("worldbody"))
        .collect();
    let Some(world) = worlds.first() else {
        let message = "no <worldbody>: the bodies of an MJCF model are in it".to_owned();
        problems.error_at(root.range().start, message);
        return None;
    };
    reader.document.links.push(UrdfLink {
        name: "world".to_owned(),
        at: world.range().start,
        inertial: None,
        refused: false,
    });
    for world in &worlds {
        reader.bodies(*world, problems);
    }
    (!problems.has_errors()).then_some(reader.document)
}

/// The offset of attribute `key`'s value, or of the element.
fn attribute_at(node: Node<'_, '_>, key: &str) -> usize {
    node.attribute_node(key)
        .map_or(node.range().start, |a| a.range_value().start)
}

/// Attribute `key` of `node` as `N` finite numbers with the words written; `None` when
/// absent; an error (and `Some(None)`) when malformed.
pub(super) fn numbers<'a, const N: usize>(
    node: Node<'a, '_>,
    key: &str,
    ctx: &str,
    problems: &mut UrdfProblems,
) -> Option<Option<([f64; N], Vec<&'a str>)>> {
    let text = node.attribute(key)?;
    let words: Vec<&str> = text.split_whitespace().collect();
    let values: Vec<f64> = (words.iter())
        .filter_map(|w| w.parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    if let (true, Ok(values)) = (words.len() == N, <[f64; N]>::try_from(values)) {
        return Some(Some((values, words)));
    }
    let tag = node.tag_name().name();
    let text = super::tree::shortened(text);
    problems.error_at(
        attribute_at(node, key),
        format!("{ctx}<{tag} {key}=\"{text}\">: write {N} finite numbers separated by spaces"),
    );
    Some(None)
}

/// What the body walk builds.
struct Reader<'c, 'a, 'i> {
    compiler: &'c Compiler,
    defaults: &'c Defaults<'a, 'i>,
    document: Document,
}

/// A body waiting to be read: its node, its parent link, the childclass in force there,
/// and the offset of its parent's joint (bodies and inertials inside a body are placed
/// from its joint, `−pos` of the joint from the body's origin).
struct Pending<'a, 'i> {
    node: Node<'a, 'i>,
    parent: (String, usize),
    class: Option<usize>,
    shift: [f64; 3],
}

impl<'a, 'i> Reader<'_, 'a, 'i> {
    /// Every body below `world`, breadth first (no recursion, whatever the nesting).
    fn bodies(&mut self, world: Node<'a, 'i>, problems: &mut UrdfProblems) {
        let top = self.defaults.main();
        let mut pending: std::collections::VecDeque<Pending<'a, 'i>> = (world.children())
            .filter(|n| n.has_tag_name("body"))
            .map(|node| Pending {
                node,
                parent: ("world".to_owned(), world.range().start),
                class: top,
                shift: [0.0; 3],
            })
            .collect();
        while let Some(body) = pending.pop_front() {
            let Some((name, class, shift)) = self.body(&body, problems) else {
                continue;
            };
            let at = body.node.range().start;
            pending.extend(
                (body.node.children())
                    .filter(|n| n.has_tag_name("body"))
                    .map(|node| Pending {
                        node,
                        parent: (name.clone(), at),
                        class,
                        shift,
                    }),
            );
        }
    }

    /// Reads one body: its link and the joint to its parent; returns its name, the class
    /// its children inherit and their shift.
    fn body(
        &mut self,
        body: &Pending<'a, 'i>,
        problems: &mut UrdfProblems,
    ) -> Option<(String, Option<usize>, [f64; 3])> {
        let node = body.node;
        let link_index = self.document.links.len();
        let name = match node.attribute("name") {
            Some(name) if !name.is_empty() => name.to_owned(),
            _ => format!("body {link_index}"),
        };
        let ctx = format!("body {}: ", quoted(&name));
        let class = match node.attribute("childclass") {
            Some(class) => Some(self.defaults.class(
                class,
                attribute_at(node, "childclass"),
                problems,
            )?),
            None => body.class,
        };
        let pose = self.compiler.pose(node, &ctx, problems)?;
        let joints: Vec<Node<'a, 'i>> = (node.children())
            .filter(|n| n.has_tag_name("joint") || n.has_tag_name("freejoint"))
            .collect();
        let joint_index = self.document.joints.len();
        let mut joint = problems.owned(Owner::Joint(joint_index), false, |problems| {
            self.joint(&name, &joints, class, &ctx, problems)
        })?;
        let shift = joint.pos.map(|x| -x);
        joint.joint.origin = Pose {
            xyz: add(add(body.shift, pose.xyz), rotate(&pose, joint.pos)),
            ..pose
        };
        joint.joint.parent = body.parent.clone();
        joint.joint.child = (name.clone(), node.range().start);
        self.document.joints.push(joint.joint);
        let inertial = problems.owned(Owner::Link(link_index), true, |problems| {
            self.inertial(node, &ctx, shift, problems)
        });
        self.document.links.push(UrdfLink {
            name: name.clone(),
            at: node.range().start,
            refused: inertial.is_none(),
            inertial: inertial.flatten(),
        });
        Some((name, class, shift))
    }

    /// The joint of a body: its one hinge (or slide, ball, free), or a weld.
    fn joint(
        &self,
        body: &str,
        joints: &[Node<'a, 'i>],
        class: Option<usize>,
        ctx: &str,
        problems: &mut UrdfProblems,
    ) -> Option<BodyJoint> {
        let welded = UrdfJoint {
            name: format!("{body} (welded)"),
            at: 0,
            kind: Kind::Fixed,
            type_name: "fixed".to_owned(),
            origin: Pose::ZERO,
            parent: (String::new(), 0),
            child: (String::new(), 0),
            axis: [0.0, 0.0, 1.0],
            limit: None,
            limit_at: 0,
            damping: 0.0,
            mimic: None,
        };
        let Some(&node) = joints.first() else {
            return Some(BodyJoint {
                joint: welded,
                pos: [0.0; 3],
            });
        };
        let at = node.range().start;
        let name = match node.attribute("name") {
            Some(name) if !name.is_empty() => name.to_owned(),
            _ => format!("{body} joint"),
        };
        if joints.len() > 1 {
            let type_name = format!("{} joints in one body", joints.len());
            return Some(BodyJoint {
                joint: UrdfJoint {
                    name,
                    at,
                    kind: Kind::Other,
                    type_name,
                    ..welded
                },
                pos: [0.0; 3],
            });
        }
        let class = match node.attribute("class") {
            Some(written) => Some(self.defaults.class(
                written,
                attribute_at(node, "class"),
                problems,
            )?),
            None => class,
        };
        let look = |key: &str| self.defaults.joint_attribute(node, class, key);
        let type_name = if node.has_tag_name("freejoint") {
            "free".to_owned()
        } else {
            look("type").map_or("hinge", |(t, _)| t).to_owned()
        };
        let kind = match type_name.as_str() {
            "hinge" => Kind::Revolute,
            "slide" => Kind::Prismatic,
            "ball" | "free" => Kind::Other,
            other => {
                let other = super::tree::shortened(other);
                let message = format!(
                    "{ctx}joint type {other:?} is not an MJCF joint type; write \"hinge\", \
                     \"slide\", \"ball\" or \"free\""
                );
                problems.error_at(
                    look("type").map_or(at, |(_, n)| attribute_at(n, "type")),
                    message,
                );
                return None;
            }
        };
        let ctx = format!("joint {}: ", quoted(&name));
        let vector = |key: &str, default: [f64; 3], problems: &mut UrdfProblems| match look(key) {
            None => Some(default),
            Some((_, owner)) => numbers::<3>(owner, key, &ctx, problems)
                .flatten()
                .map(|(v, _)| v),
        };
        let pos = vector("pos", [0.0; 3], problems);
        let axis = vector("axis", [0.0, 0.0, 1.0], problems).and_then(|axis| {
            let norm = axis.iter().map(|x| x * x).sum::<f64>().sqrt();
            if norm > 0.0 && norm.is_finite() {
                Some(problems.snap_axis(axis.map(|x| x / norm)))
            } else {
                let owner = look("axis").map_or(node, |(_, n)| n);
                problems.error_at(
                    attribute_at(owner, "axis"),
                    format!("{ctx}the axis is zero; a joint turns about an axis"),
                );
                None
            }
        });
        let damping = match look("damping") {
            None => Some(0.0),
            Some((_, owner)) => match numbers::<1>(owner, "damping", &ctx, problems).flatten() {
                Some(([d], _)) if d >= 0.0 => Some(d),
                Some(([d], _)) => {
                    let message = format!("{ctx}damping=\"{d}\": damping is >= 0");
                    problems.error_at(attribute_at(owner, "damping"), message);
                    None
                }
                None => None,
            },
        };
        if kind == Kind::Revolute
            && let Some((_, owner)) = look("ref")
            && let Some(([r], _)) = numbers::<1>(owner, "ref", &ctx, problems).flatten()
            && r != 0.0
        {
            let message = format!(
                "{ctx}ref=\"{r}\": a hinge whose reference position is not 0 measures its angle \
                 from there; swingarm reads the pose as written at q = 0 (write ref=\"0\")"
            );
            problems.error_at(attribute_at(owner, "ref"), message);
        }
        let (limit, limit_at) = self.limits(node, kind, &look, &ctx, problems)?;
        let kind = match (kind, limit) {
            (Kind::Revolute, None) => Kind::Continuous,
            (kind, _) => kind,
        };
        Some(BodyJoint {
            joint: UrdfJoint {
                name,
                at,
                kind,
                type_name,
                axis: axis?,
                limit,
                limit_at,
                damping: damping?,
                ..welded
            },
            pos: pos?,
        })
    }

    /// A hinge's limits in radians, when it is limited.
    fn limits(
        &self,
        node: Node<'a, 'i>,
        kind: Kind,
        look: &dyn Fn(&str) -> Option<(&'a str, Node<'a, 'i>)>,
        ctx: &str,
        problems: &mut UrdfProblems,
    ) -> Option<(Option<(f64, f64)>, usize)> {
        let at = node.range().start;
        if kind != Kind::Revolute {
            return Some((None, at));
        }
        let limited = look("limited").map(|(l, n)| (l.to_owned(), n));
        let range = look("range");
        let limited = match limited.as_ref().map(|(l, n)| (l.as_str(), *n)) {
            None | Some(("auto", _)) => range.is_some() && self.compiler.autolimits,
            Some(("true", _)) => true,
            Some(("false", _)) => false,
            Some((other, owner)) => {
                let other = super::tree::shortened(other);
                let message =
                    format!("{ctx}limited=\"{other}\": write \"true\", \"false\" or \"auto\"");
                problems.error_at(attribute_at(owner, "limited"), message);
                return None;
            }
        };
        if !limited {
            return Some((None, at));
        }
        let Some((_, owner)) = range else {
            let message = format!("{ctx}limited=\"true\" without a range=\"lower upper\"");
            problems.error_at(at, message);
            return None;
        };
        let range_at = attribute_at(owner, "range");
        let ([lower, upper], _) = numbers::<2>(owner, "range", ctx, problems).flatten()?;
        let (lower, upper) = (self.compiler.radians(lower), self.compiler.radians(upper));
        if lower > upper {
            let message = format!("{ctx}range: the lower limit is above the upper");
            problems.error_at(range_at, message);
            return None;
        }
        for end in [lower, upper] {
            let angle = Angle::from_radians(end);
            if !super::bounds::limit_admits(angle) {
                let label = format!("{ctx}range");
                problems.error_at(range_at, super::bounds::limit_message(angle, &label));
                return None;
            }
        }
        Some((Some((lower, upper)), range_at))
    }

    /// The body's explicit `<inertial>` placed from its joint, `Some(None)` when it has
    /// none and no geoms (a massless frame), `None` when refused.
    fn inertial(
        &self,
        body: Node<'a, 'i>,
        ctx: &str,
        shift: [f64; 3],
        problems: &mut UrdfProblems,
    ) -> Option<Option<Inertial>> {
        let Some(node) = body.children().find(|n| n.has_tag_name("inertial")) else {
            if let Some(geom) = body.children().find(|n| n.has_tag_name("geom")) {
                let message = format!(
                    "{ctx}no <inertial>: MuJoCo would derive its mass and inertia from its \
                     geoms (inertiafromgeom), which swingarm does not; write <inertial pos=\"…\" \
                     mass=\"…\" diaginertia=\"…\"/>"
                );
                problems.error_at(geom.range().start, message);
                return None;
            }
            return Some(None);
        };
        let at = node.range().start;
        let pose = self.compiler.pose(node, ctx, problems);
        let pos = numbers::<3>(node, "pos", ctx, problems);
        let mass = numbers::<1>(node, "mass", ctx, problems);
        let diagonal = numbers::<3>(node, "diaginertia", ctx, problems);
        let full = numbers::<6>(node, "fullinertia", ctx, problems);
        let (Some(pos), Some(([mass], _))) = (pos.flatten(), mass.flatten()) else {
            let message = format!("{ctx}<inertial> needs pos=\"x y z\" and mass=\"…\"");
            problems.error_at(at, message);
            return None;
        };
        if mass < 0.0 {
            problems.error_at(
                attribute_at(node, "mass"),
                format!("{ctx}a mass is >= 0 kg"),
            );
            return None;
        }
        let tensor = match (diagonal.flatten(), full.flatten()) {
            (Some(([x, y, z], _)), None) => [[x, 0.0, 0.0], [0.0, y, 0.0], [0.0, 0.0, z]],
            (None, Some(([xx, yy, zz, xy, xz, yz], _))) => {
                [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]
            }
            _ => {
                let message =
                    format!("{ctx}<inertial> needs one of diaginertia=\"…\" and fullinertia=\"…\"");
                problems.error_at(at, message);
                return None;
            }
        };
        let inertia = match super::inertia::check(&tensor) {
            Ok(super::inertia::Plausible::AsWritten) => tensor,
            Ok(super::inertia::Plausible::Clamped(clamped, what)) => {
                problems.warn_at(at, urdf::Group::Clamped, format!("{ctx}{what}"));
                clamped
            }
            Err(why) => {
                problems.error_at(at, format!("{ctx}{why}"));
                return None;
            }
        };
        let pose = pose?;
        Some(Some(Inertial {
            origin: Pose {
                xyz: add(shift, pos.0),
                ..pose
            },
            mass,
            inertia: Some(inertia),
        }))
    }
}

/// A body's joint and its position in the body.
struct BodyJoint {
    joint: UrdfJoint,
    pos: [f64; 3],
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `v` turned by the pose's rotation.
fn rotate(pose: &Pose, v: [f64; 3]) -> [f64; 3] {
    match &pose.rotation {
        Some(r) => crate::model::mat_vec(r, &v),
        None => v,
    }
}

/// The rounding a pose's rotation carries, for [`Precision`].
pub(super) fn counted(words: &[&str], values: &[f64]) -> Precision {
    let mut rounding = Precision::EXACT;
    for (word, x) in words.iter().zip(values) {
        precision::count(&mut rounding, precision::rounded_entry(word, *x));
    }
    rounding
}
