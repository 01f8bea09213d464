//! Structurally valid but hostile descriptions, generated: every number drawn from the
//! extremes (the admissible bounds and just beyond them, subnormals, the largest floats,
//! negative zero, infinities), D-H tables of up to 16 links in TOML and as `robot!`
//! tokens, URDF trees of any shape (deep chains, wide fans, every joint type) and long
//! chains of fixed joints. Each must be answered, and a model accepted must be inside
//! every admissible range.

use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// The float next to `x`, one unit in the last place up (`up`) or down (both positive).
const fn next(x: f64, up: bool) -> f64 {
    let bits = x.to_bits();
    f64::from_bits(if up { bits + 1 } else { bits - 1 })
}

/// Numbers at and around every bound, and the float extremes.
const EXTREMES: &[f64] = &[
    0.0,
    -0.0,
    5e-324,
    -5e-324,
    f64::MIN_POSITIVE,
    1e-170,
    next(1e-6, false),
    1e-6,
    next(1e-6, true),
    0.5,
    -1.0,
    9.8,
    next(1e3, false),
    1e3,
    next(1e3, true),
    -1e3,
    4.0 * std::f64::consts::PI,
    next(4.0 * std::f64::consts::PI, true),
    next(1e6, false),
    1e6,
    next(1e6, true),
    1e155,
    1e308,
    f64::MAX,
    -f64::MAX,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
];

/// An extreme number, or (more often, so that whole descriptions are sometimes
/// accepted and the property has models to check) an ordinary one.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => proptest::sample::select(EXTREMES),
        12 => 0.0..10.0f64,
    ]
}

/// `x` as TOML and Rust write it (both spell the non-finite values `nan`, `inf`).
fn written(x: f64) -> String {
    match x {
        x if x.is_nan() => "nan".to_owned(),
        x if x == f64::INFINITY => "inf".to_owned(),
        x if x == f64::NEG_INFINITY => "-inf".to_owned(),
        x => format!("{x:?}"),
    }
}

/// An angle as a description writes it: a number, or text in the exact syntax.
fn angle() -> impl Strategy<Value = String> {
    prop_oneof![
        number().prop_map(written),
        proptest::sample::select(
            &[
                "\"pi/2\"",
                "\"-4pi\"",
                "\"4pi\"",
                "\"5pi\"",
                "\"-720deg\"",
                "\"721deg\"",
                "\"99999999999pi/7\"",
                "\"1e308\"",
                "\"-0\"",
            ][..]
        )
        .prop_map(str::to_owned),
    ]
}

/// One D-H link's fields, in order: a, d, alpha, mass, com (3), inertia (3), limits,
/// friction.
#[derive(Clone, Debug)]
struct Link {
    numbers: [f64; 9],
    alpha: String,
    limits: Option<(String, String)>,
}

/// Joint limits: mostly ordered numbers, sometimes any two angles.
fn limits() -> impl Strategy<Value = (String, String)> {
    prop_oneof![
        4 => (number(), number()).prop_map(|(a, b)| (written(a.min(b)), written(a.max(b)))),
        1 => (angle(), angle()),
    ]
}

fn link() -> impl Strategy<Value = Link> {
    (
        proptest::array::uniform9(number()),
        prop_oneof![3 => number().prop_map(written), 1 => angle()],
        proptest::option::of(limits()),
    )
        .prop_map(|(numbers, alpha, limits)| Link {
            numbers,
            alpha,
            limits,
        })
}

fn arm() -> impl Strategy<Value = ([f64; 3], Vec<Link>)> {
    (
        proptest::array::uniform3(number()),
        prop::collection::vec(link(), 1..15),
    )
}

/// The arm as a TOML description.
fn toml((gravity, links): &([f64; 3], Vec<Link>)) -> String {
    let [gx, gy, gz] = gravity.map(written);
    let mut text =
        format!("name = \"Hostile\"\nconvention = \"dh-paul\"\ngravity_up = [{gx}, {gy}, {gz}]\n");
    for link in links {
        let [a, d, mass, cx, cy, cz, ixx, iyy, izz] = link.numbers.map(written);
        let limits = match &link.limits {
            Some((lower, upper)) => format!("[{lower}, {upper}]"),
            None => "\"free\"".to_owned(),
        };
        text.push_str(&format!(
            "\n[[link]]\na = {a}\nd = {d}\nalpha = {}\nmass = {mass}\ncom = [{cx}, {cy}, {cz}]\n\
             inertia = {{ ixx = {ixx}, iyy = {iyy}, izz = {izz} }}\nlimits = {limits}\n\
             friction = {}\n",
            link.alpha,
            written(link.numbers[1].abs())
        ));
    }
    text
}

/// The arm as `robot!` tokens.
fn tokens((gravity, links): &([f64; 3], Vec<Link>)) -> String {
    let [gx, gy, gz] = gravity.map(written);
    let links: Vec<String> = (links.iter())
        .map(|link| {
            let [a, d, mass, cx, cy, cz, ixx, iyy, izz] = link.numbers.map(written);
            let limits = match &link.limits {
                Some((lower, upper)) => format!("[{lower}, {upper}]"),
                None => "free".to_owned(),
            };
            format!(
                "{{ a: {a}, d: {d}, alpha: {}, mass: {mass}, com: [{cx}, {cy}, {cz}], inertia: \
                 {{ ixx: {ixx}, iyy: {iyy}, izz: {izz} }}, limits: {limits} }}",
                link.alpha
            )
        })
        .collect();
    format!(
        "pub struct Hostile {{ convention: \"dh-paul\", gravity_up: [{gx}, {gy}, {gz}], links: \
         [{}] }}",
        links.join(", ")
    )
}

/// One URDF link below the tree: its parent (an index into the links before it), its
/// joint's type, and numbers for the origin, mass, inertia, limits and damping.
#[derive(Clone, Debug)]
struct Branch {
    parent: prop::sample::Index,
    kind: &'static str,
    axis: &'static str,
    numbers: [f64; 9],
}

fn branch() -> impl Strategy<Value = Branch> {
    let kind = prop_oneof![
        4 => Just("revolute"),
        4 => Just("continuous"),
        4 => Just("fixed"),
        1 => Just("prismatic"),
        1 => Just("floating"),
    ];
    let axis = prop_oneof![
        16 => proptest::sample::select(&["0 0 1", "0 1 0", "1 0 0", "0 0 -1"][..]),
        1 => Just("0.6 0.8 0"),
        1 => Just("0 0 0"),
    ];
    (
        any::<prop::sample::Index>(),
        kind,
        axis,
        proptest::array::uniform9(number()),
    )
        .prop_map(|(parent, kind, axis, numbers)| Branch {
            parent,
            kind,
            axis,
            numbers,
        })
}

/// A URDF tree: link 0 is the root; each branch hangs link `k + 1` off an earlier link
/// (`deep` hangs it off the one before, a chain).
fn urdf(branches: &[Branch], deep: bool) -> String {
    let mut text = String::from("<robot name=\"hostile\">\n<link name=\"l0\"/>\n");
    for (k, branch) in branches.iter().enumerate() {
        let parent = if deep { k } else { branch.parent.index(k + 1) };
        let [x, y, z, mass, ixx, a, b, damping, com] = branch.numbers;
        let (lower, upper) = (written(a.min(b)), written(a.max(b)));
        let [x, y, z, mass, ixx, damping, com] = [x, y, z, mass, ixx, damping, com].map(written);
        text.push_str(&format!(
            "<link name=\"l{c}\"><inertial><origin xyz=\"0 0 {com}\"/><mass value=\"{mass}\"/>\
             <inertia ixx=\"{ixx}\" iyy=\"{ixx}\" izz=\"{ixx}\"/></inertial></link>\n\
             <joint name=\"j{c}\" type=\"{kind}\"><origin xyz=\"{x} {y} {z}\"/><parent \
             link=\"l{parent}\"/><child link=\"l{c}\"/><axis xyz=\"{axis}\"/><limit \
             lower=\"{lower}\" upper=\"{upper}\"/><dynamics damping=\"{damping}\"/></joint>\n",
            c = k + 1,
            kind = branch.kind,
            axis = branch.axis,
        ));
    }
    text + "</robot>\n"
}

fn config(cases: u32, file: &'static str) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(file))),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config(300, "proptest-regressions/fuzz_parsers_hostile.txt"))]

    #[test]
    fn hostile_dh_tables_are_answered_and_admissible(arm in arm()) {
        super::toml(&toml(&arm));
        if let Ok(input) = tokens(&arm).parse() {
            super::inline_model(input);
        }
    }

    #[test]
    fn hostile_urdf_trees_are_answered_and_admissible(
        branches in prop::collection::vec(branch(), 1..40),
        deep in any::<bool>(),
        tip in any::<prop::sample::Index>(),
    ) {
        let text = urdf(&branches, deep);
        super::urdf(&text);
        let tip = tip.index(branches.len() + 1);
        let gravity = written(branches[0].numbers[0]);
        let pointer = format!(
            "urdf = \"arm.urdf\"\nbase = \"l0\"\ntip = \"l{tip}\"\ngravity_up = [0.0, 0.0, {gravity}]\n\
             limits = {{ j1 = [-1.0, 1.0], j2 = \"free\" }}{}{text}",
            super::SEPARATOR
        );
        super::pointer(&pointer);
    }
}

/// Long chains: thousands of fixed joints, then thousands of moving ones, are answered.
#[test]
fn huge_counts_are_answered() {
    for (count, kind) in [(5_000, "fixed"), (3_000, "continuous"), (13, "revolute")] {
        let mut text = String::from("<robot name=\"long\">\n<link name=\"l0\"/>\n");
        for k in 1..=count {
            text.push_str(&format!(
                "<link name=\"l{k}\"><inertial><mass value=\"1\"/></inertial></link><joint \
                 name=\"j{k}\" type=\"{kind}\"><parent link=\"l{}\"/><child \
                 link=\"l{k}\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\"/></joint>\n",
                k - 1
            ));
        }
        super::urdf(&(text + "</robot>\n"));
    }
}
