//! From the chosen chain to the [`Model`]: joint origins and axes composed into the
//! model's frames (see the module above for the mapping), and every link carried by a
//! moving link folded into it — masses added, centres of mass averaged, inertias moved to
//! the common centre (parallel-axis theorem).

use super::tree::{Chain, Tree};
use super::xml::{Document, Kind, Pose, UrdfJoint};
use super::{Place, Problem, UrdfOptions, UrdfProblems};
use crate::angle::Angle;
use crate::model::{Convention, Geometry, Limits, Link, Model, Transform, mat_mul, transpose};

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
        rotation: rpy(&pose.rpy),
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
    let name = &joint.name;
    match joint.kind {
        _ if joint.mimic.is_some() && joint.kind != Kind::Fixed => Some(format!(
            "joint {name:?} mimics another joint (<mimic>): it is driven by that joint, so it \
             can neither fail nor swing on its own; swingarm's chains have independent joints \
             only — choose `base` and `tip` so that it lies off the chain"
        )),
        Kind::Prismatic => Some(format!(
            "joint {name:?} is prismatic: swingarm's chains have revolute joints, which swing \
             under gravity when their brake is released; choose `base` and `tip` so that it \
             lies off the chain (it is then held at its zero position)"
        )),
        Kind::Other => Some(format!(
            "joint {name:?} is {:?}: a joint with several degrees of freedom cannot be on \
             swingarm's chain; choose `base` and `tip` so that it lies off the chain",
            joint.type_name
        )),
        Kind::Revolute if joint.limit.is_none() => Some(format!(
            "joint {name:?} is revolute but has no <limit lower=\"…\" upper=\"…\">; write its \
             limits, or make it \"continuous\""
        )),
        _ => None,
    }
}

/// The model of `chain`.
pub(super) fn model(
    document: &Document,
    tree: &Tree,
    chain: &Chain,
    options: &UrdfOptions,
    problems: &mut UrdfProblems,
) -> Option<Model> {
    let mut moving = Vec::new();
    for &j in &chain.path {
        let joint = &document.joints[j];
        if let Some(why) = unusable(joint) {
            problems.error_at(joint.at, why);
        } else if joint.kind != Kind::Fixed {
            moving.push(j);
        }
    }
    if problems.has_errors() {
        return None;
    }
    let n = moving.len();
    if n == 0 {
        let message = format!(
            "no revolute or continuous joint between the base link {:?} and the tip link {:?}",
            document.links[chain.base].name, document.links[chain.tip].name
        );
        problems.push(Problem::error(Place::Whole, message));
        return None;
    }
    // Walk the tree from the base: each link's segment (how many moving joints above it)
    // and its place in that segment's frame (the child link of the segment's joint).
    let mut origins = vec![Transform::IDENTITY; n + 1];
    let mut tip = Transform::IDENTITY;
    let mut bodies: Vec<Vec<Body>> = vec![Vec::new(); n + 1];
    let mut stack = vec![(chain.base, 0, Transform::IDENTITY)];
    while let Some((l, segment, at)) = stack.pop() {
        bodies[segment].extend(body(document, l, &at));
        if l == chain.tip {
            tip = at;
        }
        for &j in tree.children[l].iter().rev() {
            let joint = &document.joints[j];
            let child = tree.ends[j].1;
            let placed = at.then(&pose(&joint.origin));
            if let Some(k) = moving.iter().position(|&m| m == j) {
                origins[k] = placed;
                if document.links[child].inertial.is_none() {
                    let message = format!(
                        "link {:?} (moved by joint {:?}, joint {}) has no <inertial>: the swing \
                         angles need the mass and centre of mass of every moving link; add \
                         <inertial> with <mass value=\"…\"/> and <origin xyz=\"…\"/>",
                        document.links[child].name,
                        joint.name,
                        k + 1
                    );
                    problems.error_at(document.links[child].at, message);
                }
                stack.push((child, k + 1, Transform::IDENTITY));
            } else {
                if joint.kind != Kind::Fixed {
                    problems.warn_at(
                        joint.at,
                        format!(
                            "joint {:?} ({}) is not on the chain from {:?} to {:?}; its links \
                             are carried at its zero position",
                            joint.name,
                            joint.type_name,
                            document.links[chain.base].name,
                            document.links[chain.tip].name
                        ),
                    );
                }
                stack.push((child, segment, placed));
            }
        }
    }
    let axes: Vec<Transform> = moving
        .iter()
        .map(|&j| Transform::rotation(onto_axis(document.joints[j].axis)))
        .collect();
    // Frame k in the segment-k link: the next joint's frame turned onto its axis, or the tip.
    let frame_in_segment = |k: usize| {
        if k < n {
            origins[k].then(&axes[k])
        } else {
            tip
        }
    };
    let links = (1..=n)
        .map(|k| {
            let joint = &document.joints[moving[k - 1]];
            let unturn = axes[k - 1].inverse();
            let frame = frame_in_segment(k);
            let into_frame = frame.inverse();
            let combined = combine(&bodies[k]);
            Link {
                name: Some(joint.name.clone()),
                geometry: Geometry::Transform(unturn.then(&frame)),
                mass: combined.mass,
                com: into_frame.apply(&combined.com),
                inertia: combined
                    .inertia
                    .map(|i| rotate_tensor(&into_frame.rotation, &i)),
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
        .collect();
    Some(Model {
        name: options
            .name
            .clone()
            .unwrap_or_else(|| type_name(&document.name)),
        summary: options.summary.clone(),
        convention: Convention::Urdf,
        gravity_up: options.gravity_up,
        base: frame_in_segment(0),
        links,
    })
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
