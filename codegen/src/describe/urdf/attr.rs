//! The attributes of URDF elements as swingarm reads them: numbers, each checked against
//! its admissible range (`describe::bounds`) at the attribute's offset, positions,
//! triples, origins and angles, and the lookups of child elements and offsets.

use roxmltree::Node;

use super::xml::Pose;
use super::{Group, UrdfProblems};
use crate::angle::Angle;
use crate::describe::bounds::Quantity;
use crate::describe::precision;
use crate::describe::tree::shortened;
use crate::model::Precision;

/// The first child element called `tag`.
pub(super) fn child<'a, 'i>(node: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    node.children()
        .find(|n| n.is_element() && n.tag_name().name() == tag)
}

/// The offset of attribute `key`'s value, or of the element.
pub(super) fn offset_of(node: Node<'_, '_>, key: &str) -> usize {
    node.attribute_node(key)
        .map_or(node.range().start, |a| a.range_value().start)
}

/// Attribute `key` of `node` as a finite number; `None` when absent or wrong (reported).
pub(super) fn number(
    node: Node<'_, '_>,
    key: &str,
    ctx: &str,
    problems: &mut UrdfProblems,
) -> Option<Option<f64>> {
    let Some(text) = node.attribute(key) else {
        return Some(None);
    };
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Some(Some(x)),
        _ => {
            let tag = node.tag_name().name();
            let text = shortened(text);
            problems.error_at(
                offset_of(node, key),
                format!("{ctx}<{tag} {key}=\"{text}\">: {text:?} is not a finite number"),
            );
            None
        }
    }
}

/// Attribute `key` as a finite number within the range of `quantity`.
pub(super) fn bounded(
    node: Node<'_, '_>,
    key: &str,
    quantity: Quantity,
    ctx: &str,
    problems: &mut UrdfProblems,
) -> Option<Option<f64>> {
    let value = number(node, key, ctx, problems)?;
    let Some(x) = value else {
        return Some(None);
    };
    let tag = node.tag_name().name();
    match quantity.check(x, &format!("{ctx}<{tag} {key}>")) {
        Ok(x) => Some(Some(x)),
        Err(message) => {
            problems.error_at(offset_of(node, key), message);
            None
        }
    }
}

/// Attribute `key` as a position: three lengths, zero when absent.
fn position(
    node: Node<'_, '_>,
    key: &str,
    ctx: &str,
    problems: &mut UrdfProblems,
) -> Option<[f64; 3]> {
    let xyz = triple(node, key, [0.0; 3], ctx, problems)?;
    let tag = node.tag_name().name();
    let mut admissible = true;
    for (x, axis) in xyz.iter().zip(["x", "y", "z"]) {
        let label = format!("{ctx}the {axis} component of <{tag} {key}>");
        if let Err(message) = Quantity::Length.check(*x, &label) {
            problems.error_at(offset_of(node, key), message);
            admissible = false;
        }
    }
    admissible.then_some(xyz)
}

/// Attribute `key` as three finite numbers, `default` when absent.
pub(super) fn triple(
    node: Node<'_, '_>,
    key: &str,
    default: [f64; 3],
    ctx: &str,
    problems: &mut UrdfProblems,
) -> Option<[f64; 3]> {
    let Some(text) = node.attribute(key) else {
        return Some(default);
    };
    let values: Vec<Option<f64>> = text
        .split_whitespace()
        .map(|word| word.parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    if let [Some(x), Some(y), Some(z)] = values[..] {
        return Some([x, y, z]);
    }
    let tag = node.tag_name().name();
    let text = shortened(text);
    problems.error_at(
        offset_of(node, key),
        format!("{ctx}<{tag} {key}=\"{text}\">: write three finite numbers separated by spaces"),
    );
    None
}

/// An `<origin xyz rpy>` child of `node` (zero when absent).
pub(super) fn origin(node: Node<'_, '_>, ctx: &str, problems: &mut UrdfProblems) -> Option<Pose> {
    let Some(origin) = child(node, "origin") else {
        return Some(Pose::ZERO);
    };
    let xyz = position(origin, "xyz", ctx, problems);
    let rpy = triple(origin, "rpy", [0.0; 3], ctx, problems)?;
    let at = offset_of(origin, "rpy");
    let labels = ["roll", "pitch", "yaw"];
    let words: Vec<&str> = origin
        .attribute("rpy")
        .map_or_else(Vec::new, |t| t.split_whitespace().collect());
    let mut rounding = Precision::EXACT;
    let rpy = core::array::from_fn(|k| {
        let label = format!("{ctx}rpy {}", labels[k]);
        let value = angle(rpy[k], at, &label, problems);
        if !value.is_exact()
            && let Some(word) = words.get(k)
        {
            precision::count(&mut rounding, precision::rounded_quarter_turn(word, rpy[k]));
        }
        value
    });
    Some(Pose {
        xyz: xyz?,
        rpy,
        rounding,
        rotation: None,
    })
}

/// How close (relative) a number must be to a multiple of π/2 to be read as that multiple:
/// a few units in the last place, so only the double nearest `kπ/2` qualifies.
const EXACT_QUARTER_TURN: f64 = 4.0 * f64::EPSILON;

/// A URDF angle: the double nearest a multiple of π/2 (`1.5707963267948966`, all a double
/// can say of π/2) is that multiple exactly; under snapping, so is any number within the
/// tolerance (counted for the summary); any other number is kept as written, and one
/// within 1e-4 of a multiple earns a warning giving the double to write.
fn angle(x: f64, at: usize, label: &str, problems: &mut UrdfProblems) -> Angle {
    let k = (x / core::f64::consts::FRAC_PI_2).round();
    if k.abs() <= 8.0
        && (x - k * core::f64::consts::FRAC_PI_2).abs() <= EXACT_QUARTER_TURN * x.abs()
    {
        // |k| <= 8, so the cast is exact.
        return Angle::pi_rational(k as i64, 2).unwrap_or(Angle::from_radians(x));
    }
    if let Some((exact, change)) = problems.snap.and_then(|snap| snap.angle(x)) {
        if let Some(snapped) = &mut problems.snapped {
            snapped.angle(change);
        }
        return exact;
    }
    let value = Angle::from_radians(x);
    if let Some(exact) = value.near_quarter_turn() {
        let (cos, sin) = value.cos_sin();
        let residue = if cos.abs() < sin.abs() { cos } else { sin };
        problems.warn_at(
            at,
            Group::NearQuarterTurn,
            format!(
                "{label} = {x:?} is within 1e-4 of {exact}; write {:?} ({exact} to double \
                 precision, read as exact) to drop the terms its residue of {residue:.1e} keeps, \
                 or read every such angle as exact with `snap = 1e-4` (`--snap 1e-4`)",
                exact.radians()
            ),
        );
    }
    value
}
