//! `<compiler>` settings and MJCF poses: `pos` and the orientations MuJoCo defines
//! (`quat`, `axisangle`, `euler`, `xyaxes`, `zaxis`) as exact a rotation as the numbers
//! allow, snapped when asked, their rounding counted for the description's precision.

use roxmltree::Node;

use super::{attribute_at, counted, numbers};
use crate::angle::Angle;
use crate::describe::precision;
use crate::describe::urdf::UrdfProblems;
use crate::describe::urdf::xml::Pose;
use crate::model::{Precision, mat_mul};

/// What `<compiler>` says of angles, Euler sequences, limits and inertia.
pub(super) struct Compiler {
    /// Angles in degrees (MuJoCo's default) rather than radians.
    degrees: bool,
    /// The Euler sequence, e.g. `xyz` (lowercase: axes that turn with the frame).
    sequence: [u8; 3],
    /// Whether a `range` limits a joint by itself (`autolimits`, default true).
    pub(super) autolimits: bool,
}

type Matrix = [[f64; 3]; 3];

const IDENTITY: Matrix = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

impl Compiler {
    /// The settings of every `<compiler>` in `<mujoco>`, later ones over earlier ones.
    pub(super) fn read(root: Node<'_, '_>, problems: &mut UrdfProblems) -> Option<Compiler> {
        let mut compiler = Compiler {
            degrees: true,
            sequence: *b"xyz",
            autolimits: true,
        };
        let mut ok = true;
        for node in root.children().filter(|n| n.has_tag_name("compiler")) {
            let mut refuse = |key: &str, message: String| {
                problems.error_at(attribute_at(node, key), message);
                ok = false;
            };
            match node.attribute("angle") {
                None => {}
                Some("degree") => compiler.degrees = true,
                Some("radian") => compiler.degrees = false,
                Some(_) => refuse(
                    "angle",
                    "<compiler angle>: write \"degree\" or \"radian\"".into(),
                ),
            }
            if let Some(sequence) = node.attribute("eulerseq") {
                let valid = sequence.len() == 3 && sequence.bytes().all(|b| b"xyzXYZ".contains(&b));
                match <[u8; 3]>::try_from(sequence.as_bytes()) {
                    Ok(bytes) if valid => compiler.sequence = bytes,
                    _ => refuse(
                        "eulerseq",
                        "<compiler eulerseq>: write three of x, y, z (turning with the frame) \
                         or X, Y, Z (fixed), e.g. \"xyz\""
                            .into(),
                    ),
                }
            }
            match node.attribute("autolimits") {
                None => {}
                Some("true") => compiler.autolimits = true,
                Some("false") => compiler.autolimits = false,
                Some(_) => refuse(
                    "autolimits",
                    "<compiler autolimits>: write \"true\" or \"false\"".into(),
                ),
            }
            if node.attribute("inertiafromgeom") == Some("true") {
                refuse(
                    "inertiafromgeom",
                    "<compiler inertiafromgeom=\"true\">: MuJoCo would derive every body's mass \
                     and inertia from its geoms, which swingarm does not; write explicit \
                     <inertial> elements and leave inertiafromgeom at \"auto\""
                        .into(),
                );
            }
        }
        ok.then_some(compiler)
    }

    /// An angle written as `x` (in the compiler's unit) in radians.
    pub(super) fn radians(&self, x: f64) -> f64 {
        if self.degrees { x.to_radians() } else { x }
    }

    /// An angle written as `word` (value `x`), exact for quarter turns in degrees and for
    /// the double nearest one in radians; with its rounding when it is a rounded quarter
    /// turn in radians.
    fn angle(&self, word: &str, x: f64) -> (Angle, Option<f64>) {
        if self.degrees {
            let exact = Angle::parse(&format!("{word}deg")).ok();
            return (exact.unwrap_or(Angle::from_radians(x.to_radians())), None);
        }
        let k = (x / core::f64::consts::FRAC_PI_2).round();
        if k.abs() <= 8.0
            && (x - k * core::f64::consts::FRAC_PI_2).abs() <= 4.0 * f64::EPSILON * x.abs()
        {
            // |k| <= 8, so the cast is exact.
            if let Some(exact) = Angle::pi_rational(k as i64, 2) {
                return (exact, None);
            }
        }
        (
            Angle::from_radians(x),
            precision::rounded_quarter_turn(word, x),
        )
    }

    /// The pose of `node` (a body or an inertial): `pos` and at most one orientation.
    pub(super) fn pose(
        &self,
        node: Node<'_, '_>,
        ctx: &str,
        problems: &mut UrdfProblems,
    ) -> Option<Pose> {
        let pos = match numbers::<3>(node, "pos", ctx, problems) {
            None => Some([0.0; 3]),
            Some(pos) => pos.map(|(v, _)| v),
        };
        let keys = ["quat", "axisangle", "euler", "xyaxes", "zaxis"];
        let written: Vec<&str> = keys
            .into_iter()
            .filter(|k| node.attribute(*k).is_some())
            .collect();
        if written.len() > 1 {
            let tag = node.tag_name().name();
            let message = format!(
                "{ctx}<{tag}> writes both {} and {}; an orientation is written once",
                written[0], written[1]
            );
            problems.error_at(attribute_at(node, written[1]), message);
            return None;
        }
        let (rotation, rounding) = match written.first() {
            None => (None, Precision::EXACT),
            Some(&key) => {
                let (matrix, rounding) = self.orientation(node, key, ctx, problems)?;
                (Some(self.exact(matrix, problems)), rounding)
            }
        };
        Some(Pose {
            xyz: pos?,
            rpy: [Angle::ZERO; 3],
            // A rotation snapped or exact carries no rounding.
            rounding: if rotation.as_ref().is_some_and(is_signed_permutation) {
                Precision::EXACT
            } else {
                rounding
            },
            rotation,
        })
    }

    /// The rotation attribute `key` writes, with the rounding its numbers carry.
    fn orientation(
        &self,
        node: Node<'_, '_>,
        key: &str,
        ctx: &str,
        problems: &mut UrdfProblems,
    ) -> Option<(Matrix, Precision)> {
        let at = attribute_at(node, key);
        let zero = |problems: &mut UrdfProblems, what: &str| {
            problems.error_at(
                at,
                format!("{ctx}{key}: {what} is zero; it has no direction"),
            );
        };
        match key {
            "quat" => {
                let (q, words) = numbers::<4>(node, key, ctx, problems)??;
                let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
                if norm == 0.0 {
                    zero(problems, "the quaternion");
                    return None;
                }
                Some((quaternion(q.map(|x| x / norm)), counted(&words, &q)))
            }
            "axisangle" => {
                let (v, words) = numbers::<4>(node, key, ctx, problems)??;
                let axis = unit([v[0], v[1], v[2]]).or_else(|| {
                    zero(problems, "the axis");
                    None
                })?;
                let (angle, rounded) = self.angle(words[3], v[3]);
                let mut rounding = counted(&words[..3], &v[..3]);
                precision::count(&mut rounding, rounded);
                Some((about(axis, angle), rounding))
            }
            "euler" => {
                let (v, words) = numbers::<3>(node, key, ctx, problems)??;
                let mut rotation = IDENTITY;
                let mut rounding = Precision::EXACT;
                for (k, &axis) in self.sequence.iter().enumerate() {
                    let (angle, rounded) = self.angle(words[k], v[k]);
                    precision::count(&mut rounding, rounded);
                    let mut direction = [0.0; 3];
                    direction[usize::from(axis.to_ascii_lowercase() - b'x')] = 1.0;
                    let turn = about(direction, angle);
                    rotation = if axis.is_ascii_lowercase() {
                        mat_mul(&rotation, &turn)
                    } else {
                        mat_mul(&turn, &rotation)
                    };
                }
                Some((rotation, rounding))
            }
            "xyaxes" => {
                let (v, words) = numbers::<6>(node, key, ctx, problems)??;
                let x = unit([v[0], v[1], v[2]]);
                let y = x.and_then(|x| {
                    let y = [v[3], v[4], v[5]];
                    let along = dot(x, y);
                    unit([
                        y[0] - along * x[0],
                        y[1] - along * x[1],
                        y[2] - along * x[2],
                    ])
                });
                let (Some(x), Some(y)) = (x, y) else {
                    zero(problems, "an axis (or y along x)");
                    return None;
                };
                let z = cross(x, y);
                let columns = [x, y, z];
                let matrix = core::array::from_fn(|r| core::array::from_fn(|c| columns[c][r]));
                Some((matrix, counted(&words, &v)))
            }
            _ => {
                let (v, words) = numbers::<3>(node, key, ctx, problems)??;
                let Some(a) = unit(v) else {
                    zero(problems, "the z axis");
                    return None;
                };
                Some((z_onto(a), counted(&words, &v)))
            }
        }
    }

    /// `matrix` with entries within a few units in the last place of 0 and ±1 made exact
    /// when all are, and snapped to the nearest signed permutation within the snapping
    /// tolerance when asked (counted as a snapped angle).
    fn exact(&self, matrix: Matrix, problems: &mut UrdfProblems) -> Matrix {
        let nearest = matrix.map(|row| row.map(f64::round));
        let off = (0..9)
            .map(|k| (matrix[k / 3][k % 3] - nearest[k / 3][k % 3]).abs())
            .fold(0.0, f64::max);
        if !is_signed_permutation(&nearest) {
            return matrix;
        }
        if off <= 8.0 * f64::EPSILON {
            return nearest;
        }
        match problems.snap {
            Some(snap) if off <= snap.tolerance() => {
                if let Some(summary) = &mut problems.snapped {
                    summary.angle(off);
                }
                nearest
            }
            _ => matrix,
        }
    }
}

/// Whether every row and column has one entry ±1 and the rest 0.
fn is_signed_permutation(m: &Matrix) -> bool {
    let unit_entry = |x: f64| x == 0.0 || x.abs() == 1.0;
    let ones = |v: [f64; 3]| v.iter().filter(|x| x.abs() == 1.0).count() == 1;
    m.iter().flatten().all(|x| unit_entry(*x))
        && m.iter().all(|row| ones(*row))
        && (0..3).all(|c| ones([m[0][c], m[1][c], m[2][c]]))
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `v` of unit length, `None` when it is zero (or not finite).
fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let norm = dot(v, v).sqrt();
    (norm > 0.0 && norm.is_finite()).then(|| v.map(|x| x / norm))
}

/// The rotation of the unit quaternion `w x y z`.
fn quaternion([w, x, y, z]: [f64; 4]) -> Matrix {
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// The turn by `angle` about the unit `axis` (Rodrigues), exact for a quarter turn about a
/// coordinate axis.
fn about(k: [f64; 3], angle: Angle) -> Matrix {
    let (c, s) = angle.cos_sin();
    let v = 1.0 - c;
    [
        [
            c + k[0] * k[0] * v,
            k[0] * k[1] * v - k[2] * s,
            k[0] * k[2] * v + k[1] * s,
        ],
        [
            k[1] * k[0] * v + k[2] * s,
            c + k[1] * k[1] * v,
            k[1] * k[2] * v - k[0] * s,
        ],
        [
            k[2] * k[0] * v - k[1] * s,
            k[2] * k[1] * v + k[0] * s,
            c + k[2] * k[2] * v,
        ],
    ]
}

/// The shortest rotation taking z onto the unit `a` (MuJoCo's `zaxis`); a half turn about
/// x for `a = −z`.
fn z_onto(a: [f64; 3]) -> Matrix {
    let c = a[2];
    if c <= -1.0 + 1e-14 {
        return [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
    }
    let (vx, vy) = (-a[1], a[0]);
    let k = 1.0 / (1.0 + c);
    [
        [1.0 - k * vy * vy, k * vx * vy, vy],
        [k * vx * vy, 1.0 - k * vx * vx, -vx],
        [-vy, vx, c],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Matrix, b: &Matrix) -> bool {
        (0..9).all(|k| (a[k / 3][k % 3] - b[k / 3][k % 3]).abs() < 1e-12)
    }

    #[test]
    fn the_orientations_agree_on_one_rotation() {
        // A quarter turn about z, written five ways.
        let s = core::f64::consts::FRAC_1_SQRT_2;
        let expected = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(close(&quaternion([s, 0.0, 0.0, s]), &expected));
        assert!(close(
            &about(
                [0.0, 0.0, 1.0],
                Angle::from_radians(core::f64::consts::FRAC_PI_2)
            ),
            &expected
        ));
        let xy = {
            let columns = [
                [0.0, 1.0, 0.0],
                [-1.0, 0.0, 0.0],
                cross([0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]),
            ];
            core::array::from_fn(|r| core::array::from_fn(|c| columns[c][r]))
        };
        assert!(close(&xy, &expected));
        // zaxis: the shortest turn taking z onto x is a quarter turn about y.
        let onto_x = z_onto([1.0, 0.0, 0.0]);
        assert!(close(
            &onto_x,
            &[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]
        ));
    }
}
