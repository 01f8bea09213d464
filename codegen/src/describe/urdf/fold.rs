//! From the chosen chain to the [`Model`]: joint origins and axes composed into the
//! model's frames (see the module above for the mapping), and every link carried by a
//! moving link folded into it — masses added, centres of mass averaged, inertias moved to
//! the common centre (parallel-axis theorem).

use super::tree::{Chain, Tree};
use super::xml::{Document, Kind, Pose, UrdfJoint};
use super::{Group, Owner, Place, Problem, UrdfOptions, UrdfProblems, quoted};
use crate::angle::Angle;
use crate::describe::bounds::{self, Site};
use crate::describe::ident;
use crate::describe::validate::MAX_JOINTS;
use crate::model::{
    Convention, Geometry, Limits, Link, Model, Precision, Transform, mat_mul, transpose,
};

/// A body's mass properties in some frame.
#[derive(Clone, Copy, Debug, Default)]
struct Body {
    mass: f64,
    com: [f64; 3],
    inertia: Option<[[f64; 3]; 3]>,
}

/// The rotation of a URDF `rpy`: `RotZ(yaw) · RotY(pitch) · RotX(roll)`, with exact
/// cosines and sines for exact angles.
fn rpy(rpy: &[Angle; 3]) -> [[f64; 3]; 3] {
    let (cr, sr) = rpy[0].cos_sin();
    let (cp, sp) = rpy[1].cos_sin();
    let (cy, sy) = rpy[2].cos_sin();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

/// A URDF `<origin>` as a transform.
fn pose(pose: &Pose) -> Transform {
    Transform {
        rotation: pose.rotation.unwrap_or_else(|| rpy(&pose.rpy)),
        translation: pose.xyz,
    }
}

/// The rotation taking z onto the unit `axis`: the shortest one, `I + [v]× + [v]×²/(1+c)`
/// with `v = z × axis`, `c = z · axis`; for an axis below the x–y plane, a half turn about
/// x first. Coordinate axes give entries of exactly 0 and ±1.
fn onto_axis(axis: [f64; 3]) -> [[f64; 3]; 3] {
    let flip = axis[2] < 0.0;
    let [x, y, z] = if flip {
        [axis[0], -axis[1], -axis[2]]
    } else {
        axis
    };
    let (vx, vy) = (-y, x);
    let k = 1.0 / (1.0 + z);
    let shortest = [
        [1.0 - k * vy * vy, k * vx * vy, vy],
        [k * vx * vy, 1.0 - k * vx * vx, -vx],
        [-vy, vx, z],
    ];
    if flip {
        let half_turn = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
        mat_mul(&half_turn, &shortest)
    } else {
        shortest
    }
}

/// `r · m · rᵀ`.
fn rotate_tensor(r: &[[f64; 3]; 3], m: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    mat_mul(&mat_mul(r, m), &transpose(r))
}

/// The bodies combined: total mass, common centre, inertia about it.
fn combine(bodies: &[Body]) -> Body {
    let mass: f64 = bodies.iter().map(|b| b.mass).sum();
    let com = if mass > 0.0 {
        core::array::from_fn(|r| bodies.iter().map(|b| b.mass * b.com[r]).sum::<f64>() / mass)
    } else {
        [0.0; 3]
    };
    let given = bodies.iter().any(|b| b.inertia.is_some());
    let mut inertia = [[0.0; 3]; 3];
    for body in bodies {
        let d: [f64; 3] = core::array::from_fn(|r| body.com[r] - com[r]);
        let d2: f64 = d.iter().map(|x| x * x).sum();
        let own = body.inertia.unwrap_or([[0.0; 3]; 3]);
        for r in 0..3 {
            for c in 0..3 {
                let steiner = if r == c { d2 } else { 0.0 } - d[r] * d[c];
                inertia[r][c] += own[r][c] + body.mass * steiner;
            }
        }
    }
    Body {
        mass,
        com,
        inertia: given.then_some(inertia),
    }
}

/// The body of `document`'s link `l` (its `<inertial>`), placed by `at` (link in segment).
fn body(document: &Document, l: usize, at: &Transform) -> Option<Body> {
    let inertial = document.links[l].inertial.as_ref()?;
    let origin = at.then(&pose(&inertial.origin));
    Some(Body {
        mass: inertial.mass,
        com: origin.translation,
        inertia: inertial
            .inertia
            .map(|i| rotate_tensor(&origin.rotation, &i)),
    })
}

/// Why a chain joint cannot be one of the arm's joints, if it cannot.
fn unusable(joint: &UrdfJoint) -> Option<String> {
    let name = quoted(&joint.name);
    match joint.kind {
        _ if joint.mimic.is_some() && joint.kind != Kind::Fixed => Some(format!(
            "joint {name} mimics another joint (<mimic>): it is driven by that joint, so it \
             can neither fail nor swing on its own; swingarm's chains have independent joints \
             only — choose `base` and `tip` so that it lies off the chain"
        )),
        Kind::Prismatic => Some(format!(
            "joint {name} is prismatic: swingarm's chains have revolute joints, which swing \
             under gravity when their brake is released; choose `base` and `tip` so that it \
             lies off the chain (it is then held at its zero position)"
        )),
        Kind::Other => Some(format!(
            "joint {name} is {:?}: a joint with several degrees of freedom cannot be on \
             swingarm's chain; choose `base` and `tip` so that it lies off the chain",
            joint.type_name
        )),
        Kind::Revolute if joint.limit.is_none() => Some(format!(
            "joint {name} is revolute but has no <limit lower=\"…\" upper=\"…\">; write its \
             limits, or make it \"continuous\""
        )),
        _ => None,
    }
}

/// The model of `chain`: its moving joints, the links each carries, the frames.
pub(super) fn model(
    document: &Document,
    tree: &Tree,
    chain: &Chain,
    options: &UrdfOptions,
    problems: &mut UrdfProblems,
) -> Option<Model> {
    let moving = moving_joints(document, chain, problems)?;
    let segments = Segments::walk(document, tree, chain, &moving, options, problems);
    let on_chain: Vec<bool> = {
        let mut on = vec![false; document.joints.len()];
        chain.path.iter().for_each(|&j| on[j] = true);
        on
    };
    // What the chain carries: the links its joints move, the joints on it or among them.
    let moved = |l: usize| segments.segment_of[l].is_some_and(|s| s > 0);
    problems.settle(|owner| match owner {
        Owner::Link(l) => moved(l),
        Owner::Joint(j) => on_chain[j] || moved(tree.ends[j].0),
    });
    if problems.has_errors() {
        return None;
    }
    let name = name(document, options, problems);
    let model = Model {
        name: name?,
        summary: options.summary.clone(),
        convention: Convention::Urdf,
        gravity_up: options.gravity_up,
        base: segments.frame(0),
        links: links(document, &moving, &segments),
        precision: precision(document, chain),
        parameters: crate::model::Parameters::default(),
    };
    admissible(&model, document, &moving, problems);
    Some(model)
}

/// The rounded quarter turns of the origins of the chain's joints (moving and fixed):
/// what the frames of the chain are composed of.
fn precision(document: &Document, chain: &Chain) -> Precision {
    let mut precision = Precision::EXACT;
    for &j in &chain.path {
        precision.join(document.joints[j].origin.rounding);
    }
    precision
}

/// Reports every folded number of `model` outside its admissible range, at the moving
/// joint whose link it belongs to.
fn admissible(model: &Model, document: &Document, moving: &Moving, problems: &mut UrdfProblems) {
    for (site, message) in bounds::model(model) {
        let joint = match site {
            Site::Arm => {
                problems.push(Problem::error(Place::Whole, message));
                continue;
            }
            Site::Base => 0,
            Site::Link(k) => k,
        };
        let joint_at = &document.joints[moving.order[joint]];
        let message = format!(
            "joint {} (joint {}): {message}",
            quoted(&joint_at.name),
            joint + 1
        );
        problems.error_at(joint_at.at, message);
    }
}

/// The chain's revolute and continuous joints, base first, and each joint's place
/// among them.
struct Moving {
    /// Joint indices of the arm's joints 1, 2, …
    order: Vec<usize>,
    /// `number[j]`: `Some(k)` when URDF joint `j` is the arm's joint `k + 1`.
    number: Vec<Option<usize>>,
}

/// The moving joints of `chain`; `None` after an error: a joint that cannot be an arm's
/// joint, none at all, or more than [`MAX_JOINTS`].
fn moving_joints(
    document: &Document,
    chain: &Chain,
    problems: &mut UrdfProblems,
) -> Option<Moving> {
    let mut order = Vec::new();
    for &j in &chain.path {
        let joint = &document.joints[j];
        if let Some(why) = unusable(joint) {
            problems.error_at(joint.at, why);
        } else if joint.kind != Kind::Fixed {
            order.push(j);
        }
    }
    if problems.has_errors() {
        return None;
    }
    let (base, tip) = (
        &document.links[chain.base].name,
        &document.links[chain.tip].name,
    );
    if order.is_empty() {
        let message = format!(
            "no revolute or continuous joint between the base link {} and the tip link {}",
            quoted(base),
            quoted(tip)
        );
        problems.push(Problem::error(Place::Whole, message));
        return None;
    }
    if let Some(&first_beyond) = order.get(MAX_JOINTS) {
        let message = format!(
            "the chain from {} to {} has {} revolute and continuous joints, more than \
             swingarm compiles: a description has at most {MAX_JOINTS} joints; this is joint {}",
            quoted(base),
            quoted(tip),
            order.len(),
            MAX_JOINTS + 1
        );
        problems.error_at(document.joints[first_beyond].at, message);
        return None;
    }
    let mut number = vec![None; document.joints.len()];
    for (k, &j) in order.iter().enumerate() {
        number[j] = Some(k);
    }
    Some(Moving { order, number })
}

/// The tree walked from the base, cut at each moving joint into segments: segment `k`
/// holds the links moved by joint `k` (segment 0, the base's), each placed in the frame
/// of the child link of that joint.
struct Segments {
    /// `origins[k]`: joint `k + 1`'s origin in its segment's frame.
    origins: Vec<Transform>,
    /// Joint `k + 1`'s axis turn `A_{k+1}`.
    axes: Vec<Transform>,
    /// The tip link in its segment's frame.
    tip: Transform,
    /// The bodies of each segment.
    bodies: Vec<Vec<Body>>,
    /// `segment_of[l]`: the segment of link `l`; `None` for a link not below the base.
    segment_of: Vec<Option<usize>>,
}

impl Segments {
    fn walk(
        document: &Document,
        tree: &Tree,
        chain: &Chain,
        moving: &Moving,
        options: &UrdfOptions,
        problems: &mut UrdfProblems,
    ) -> Segments {
        let n = moving.order.len();
        let mut segments = Segments {
            origins: vec![Transform::IDENTITY; n],
            axes: (moving.order.iter())
                .map(|&j| Transform::rotation(onto_axis(document.joints[j].axis)))
                .collect(),
            tip: Transform::IDENTITY,
            bodies: vec![Vec::new(); n + 1],
            segment_of: vec![None; document.links.len()],
        };
        let mut stack = vec![(chain.base, 0, Transform::IDENTITY)];
        while let Some((l, segment, at)) = stack.pop() {
            segments.segment_of[l] = Some(segment);
            segments.bodies[segment].extend(body(document, l, &at));
            if l == chain.tip {
                segments.tip = at;
            }
            for &j in tree.children[l].iter().rev() {
                let child = tree.ends[j].1;
                let placed = at.then(&pose(&document.joints[j].origin));
                match moving.number[j] {
                    Some(k) => {
                        segments.origins[k] = placed;
                        needs_inertial(document, j, child, k, problems);
                        stack.push((child, k + 1, Transform::IDENTITY));
                    }
                    None => {
                        if segment > 0 && !options.held.contains(&document.joints[j].name) {
                            held(document, chain, j, problems);
                        }
                        stack.push((child, segment, placed));
                    }
                }
            }
        }
        segments
    }

    /// Frame `k` in the segment-`k` link: the next joint's frame turned onto its axis,
    /// or, for the last, the tip link's.
    fn frame(&self, k: usize) -> Transform {
        match self.origins.get(k) {
            Some(origin) => origin.then(&self.axes[k]),
            None => self.tip,
        }
    }
}

/// Reports a moving link without `<inertial>`: its joint (`k`, 0-based) moves it.
fn needs_inertial(
    document: &Document,
    j: usize,
    child: usize,
    k: usize,
    problems: &mut UrdfProblems,
) {
    let link = &document.links[child];
    if link.inertial.is_some() || link.refused {
        return;
    }
    let message = format!(
        "link {} (moved by joint {}, joint {}) has no <inertial>: the swing angles need the \
         mass and centre of mass of every moving link; add <inertial> with <mass \
         value=\"…\"/> and <origin xyz=\"…\"/>",
        quoted(&link.name),
        quoted(&document.joints[j].name),
        k + 1
    );
    problems.error_at(link.at, message);
}

/// Warns of a moving joint off the chain, held at its zero position.
fn held(document: &Document, chain: &Chain, j: usize, problems: &mut UrdfProblems) {
    let joint = &document.joints[j];
    if joint.kind == Kind::Fixed {
        return;
    }
    let message = format!(
        "joint {} ({}) is not on the chain from {} to {}; its links are carried at its zero \
         position (say so with `held = [\"…\"]` in a TOML description that points to this URDF)",
        quoted(&joint.name),
        joint.type_name,
        quoted(&document.links[chain.base].name),
        quoted(&document.links[chain.tip].name)
    );
    problems.warn_at(joint.at, Group::Held, message);
}

/// The arm's links: each segment's bodies combined and seen from its frame.
fn links(document: &Document, moving: &Moving, segments: &Segments) -> Vec<Link> {
    (1..=moving.order.len())
        .map(|k| {
            let joint = &document.joints[moving.order[k - 1]];
            let frame = segments.frame(k);
            let into_frame = frame.inverse();
            let combined = combine(&segments.bodies[k]);
            Link {
                name: Some(joint.name.clone()),
                geometry: Geometry::Transform(segments.axes[k - 1].inverse().then(&frame)),
                mass: combined.mass,
                com: into_frame.apply(&combined.com),
                inertia: (combined.inertia).map(|i| rotate_tensor(&into_frame.rotation, &i)),
                limits: match (joint.kind, joint.limit) {
                    (Kind::Revolute, Some((lower, upper))) => Limits::Range {
                        lower: Angle::from_radians(lower),
                        upper: Angle::from_radians(upper),
                    },
                    _ => Limits::Free,
                },
                friction: joint.damping,
            }
        })
        .collect()
}

/// The arm's name: the option, or the `<robot name>` as a type name; checked by the rule
/// of every front end, at the place it comes from.
fn name(document: &Document, options: &UrdfOptions, problems: &mut UrdfProblems) -> Option<String> {
    let (name, place) = match &options.name {
        Some(name) => (name.clone(), Place::Whole),
        None => (type_name(&document.name), Place::Offset(document.name_at)),
    };
    let Some(problem) = ident::problem(&name) else {
        return Some(name);
    };
    let message = match &options.name {
        Some(_) => format!("the name {} {problem}", quoted(&name)),
        None => format!(
            "<robot name={}> gives the type name {}, which {problem} (or name the arm in a TOML \
             description that points to this URDF: `name = \"…\"`)",
            quoted(&document.name),
            quoted(&name)
        ),
    };
    problems.push(Problem::error(place, message));
    None
}

/// A `<robot name>` as a Rust type name: UpperCamelCase, `Urdf` before a leading digit.
fn type_name(robot: &str) -> String {
    let mut name: String = robot
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|part| !part.is_empty())
        .map(|part| {
            let mut chars = part.chars();
            chars.next().map_or_else(String::new, |first| {
                first.to_ascii_uppercase().to_string() + chars.as_str()
            })
        })
        .collect();
    if name.is_empty() || name.starts_with(|c: char| c.is_ascii_digit()) {
        name.insert_str(0, "Urdf");
    }
    name
}
