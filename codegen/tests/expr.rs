//! The expression arena: simplification on construction, exact derivatives, sharing,
//! evaluation, and agreement with the canonical trig form on the bundled robots.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use swingarm_codegen::expr::{Arena, Node};
use swingarm_codegen::kinematics::swing_terms;
use swingarm_codegen::ring::Ring;
use swingarm_codegen::trig::TrigRing;

fn load(file: &str) -> swingarm_codegen::Model {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../robots")
        .join(file);
    match swingarm_codegen::load(&path) {
        Ok(described) => described.model,
        Err(errors) => panic!("{errors}"),
    }
}

#[test]
fn construction_simplifies() {
    let mut a = Arena::new();
    let (c1, s2) = (a.cos(0), a.sin(1));
    let (zero, one, two) = (a.num(0.0), a.num(1.0), a.num(2.0));
    let x = a.mul(&c1, &s2);
    // x + x = 2x, and 2x is one product node with its coefficient first.
    let doubled = a.add(&x, &x);
    let expected = a.mul(&two, &x);
    assert_eq!(doubled, expected);
    assert!(matches!(a.node(doubled), Node::Mul(children) if a.constant(children[0]) == Some(2.0)));
    // Exact zeros and ones vanish; x − x is exactly 0; constants fold.
    assert_eq!(a.mul(&zero, &x), zero);
    assert_eq!(a.mul(&one, &x), x);
    assert_eq!(a.add(&zero, &x), x);
    assert_eq!(a.sub(&x, &x), zero);
    let three = a.add(&one, &two);
    assert_eq!(a.constant(three), Some(3.0));
    // Sums flatten and order their terms, so construction order does not matter.
    let (p, q) = (a.add(&c1, &s2), a.add(&s2, &c1));
    assert_eq!(p, q);
    let nested = a.add(&p, &x);
    let flat = a.sum(&[x, s2, c1]);
    assert_eq!(nested, flat);
    // Hash-consing: the same product built twice is one node.
    let before = a.len();
    let again = a.mul(&s2, &c1);
    assert_eq!((again, a.len()), (x, before));
}

#[test]
fn derivatives_are_exact() {
    let mut a = Arena::new();
    let (c1, s1, c2) = (a.cos(0), a.sin(0), a.cos(1));
    let f = a.mul(&c1, &c2); // cos q1 cos q2
    let df = a.diff(&f, 0);
    let minus_s1_c2 = {
        let p = a.mul(&s1, &c2);
        a.neg(&p)
    };
    assert_eq!(df, minus_s1_c2);
    // ∂/∂q3 of something without q3 is the zero node, without building anything.
    let zero = a.num(0.0);
    assert_eq!(a.diff(&f, 2), zero);
    // sin² + cos² has derivative 2 s c − 2 c s, which collects to exactly 0.
    let (ss, cc) = (a.mul(&s1, &s1), a.mul(&c1, &c1));
    let pythagoras = a.add(&ss, &cc);
    assert_eq!(a.diff(&pythagoras, 0), zero);
}

#[test]
fn arena_and_trig_forms_agree_on_the_bundled_robots() {
    for (file, n) in [("planar3r.toml", 3), ("k1207i.toml", 7)] {
        let model = load(file);
        let mut arena = Arena::new();
        let dag = swing_terms(&model, &mut arena);
        let canonical = swing_terms(&model, &mut TrigRing::new(n));
        let mut seed = 0x5eed_u64;
        for _ in 0..50 {
            let q: Vec<f64> = (0..n)
                .map(|_| {
                    seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 6.0
                })
                .collect();
            let values = arena.evaluate(&q);
            for (i, (d, t)) in dag.iter().zip(&canonical).enumerate() {
                for (x, y) in [
                    (values[d.u1.index()], t.u1.eval(&q)),
                    (values[d.u2.index()], t.u2.eval(&q)),
                ] {
                    assert!(
                        (x - y).abs() <= 1e-12 * (1.0 + x.abs()),
                        "{file} joint {}: {x} vs {y}",
                        i + 1
                    );
                }
            }
        }
    }
}

#[test]
fn emission_is_deterministic() {
    let model = load("k1207i.toml");
    let declaration = swingarm_codegen::describe::declaration_of(&model);
    let emit = || match swingarm_codegen::derive(&model) {
        Ok(derivation) => swingarm_codegen::emit::arm(&derivation, &declaration).to_string(),
        Err(e) => panic!("{e}"),
    };
    let (first, second) = (emit(), emit());
    assert_eq!(first, second);
}

/// The lines of the function `name` (from its signature to its closing brace) in a
/// formatted source file.
fn function<'a>(lines: &[&'a str], name: &str) -> Vec<&'a str> {
    let signature = format!("    pub fn {name}(");
    let start = lines
        .iter()
        .position(|l| l.starts_with(&signature))
        .unwrap_or_else(|| panic!("no function {name}"));
    let end = (start..lines.len())
        .find(|&k| lines[k] == "    }")
        .unwrap_or(lines.len());
    lines[start..=end.min(lines.len() - 1)].to_vec()
}

/// The identifiers and numbers of a line.
fn words(line: &str) -> impl Iterator<Item = &str> {
    line.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '.'))
        .filter(|w| !w.is_empty())
}

/// Generated code reads as a diff: editing one mass of the K-1207i (link 3's, 11.113 kg
/// to 12.0 kg) changes only the lines that depend on it. The bound: the file keeps every
/// line in place; a changed line holds a value the edit changed (a new number, or the
/// name of a node whose value changed: anonymous nodes are named by what they compute);
/// and everything that cannot depend on link 3's mass — the terms, swing angles and
/// partials of joints 4 to 7 (`s*_3` … `s*_6` carry links 4 to 7 only), the hand pose
/// and the Jacobian — is unchanged to the byte. (The normalisation divides the masses by
/// a power of two near their total, 32 kg here before and after; an edit that crosses a
/// power of two rescales every moment and so every swing term.)
#[test]
fn a_mass_changes_only_the_lines_that_depend_on_it() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/k1207i.toml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(text.matches("mass = 11.113\n").count(), 1);
    let edited = text.replace("mass = 11.113\n", "mass = 12.0\n");
    let emit = |text: &str| {
        let model = match swingarm_codegen::parse_toml(text, "k1207i.toml") {
            Ok(described) => described.model,
            Err(errors) => panic!("{errors}"),
        };
        swingarm_codegen::source_file(&model, "k1207i.toml", "-").unwrap_or_else(|e| panic!("{e}"))
    };
    let (before, after) = (emit(&text), emit(&edited));
    let (old, new): (Vec<&str>, Vec<&str>) = (before.lines().collect(), after.lines().collect());
    assert_eq!(old.len(), new.len(), "the edit moves no line");
    let known: std::collections::HashSet<&str> = old.iter().flat_map(|l| words(l)).collect();
    let mut changed = 0;
    for (k, (a, b)) in old.iter().zip(&new).enumerate() {
        if a != b {
            changed += 1;
            assert!(
                words(b).any(|w| !known.contains(w)),
                "line {} changed without a changed value:\n- {a}\n+ {b}",
                k + 1
            );
        }
    }
    assert!(changed > 0 && new.iter().any(|l| l.trim() == "mass: 12.0,"));
    let mut untouched = vec!["hand_pose_of".to_string(), "jacobian_of".to_string()];
    for joint in 4..=7 {
        for prefix in ["terms", "value", "gradient", "hessian"] {
            untouched.push(format!("{prefix}_joint_{joint}"));
        }
    }
    for name in &untouched {
        assert_eq!(function(&old, name), function(&new, name), "{name} changed");
    }
}

/// Issue class "numbers that validate but break the arithmetic": models past the
/// admissible ranges, built directly (as an API user may), with masses, lengths and
/// gravity from 5e-324 to 1e308. The compiler never panics and never prints NaN or an
/// infinity: it derives (the swing terms are normalised, so masses and gravity of any
/// finite magnitude derive) or it answers an error naming the problem.
#[test]
fn numbers_that_break_the_arithmetic_are_derived_or_refused() {
    let planar = load("planar3r.toml");
    let mut cases: Vec<(String, swingarm_codegen::Model)> = Vec::new();
    for mass in [1e308, 1e155, 1e-160, 5e-324, f64::MAX] {
        let mut m = planar.clone();
        m.links.iter_mut().for_each(|l| l.mass = mass);
        cases.push((format!("masses {mass:e}"), m.clone()));
        m.links[1].mass = 1.0;
        cases.push((format!("masses {mass:e} and 1"), m));
    }
    for length in [1e308, 1e200, 1e-300] {
        let mut m = planar.clone();
        for link in &mut m.links {
            link.geometry = swingarm_codegen::Geometry::Transform(swingarm_codegen::Transform {
                translation: [length, 0.0, 0.0],
                ..swingarm_codegen::Transform::IDENTITY
            });
            link.com = [-length / 2.0, 0.0, 0.0];
        }
        cases.push((format!("lengths {length:e}"), m));
    }
    for gravity in [1e-170, 5e-324, 1e300, f64::MAX] {
        let mut m = planar.clone();
        m.gravity_up = [0.0, gravity, gravity];
        cases.push((format!("gravity {gravity:e}"), m));
    }
    let mut m = planar.clone();
    m.links[2].mass = f64::NAN;
    cases.push(("a NaN mass".to_string(), m));
    let mut m = planar.clone();
    m.gravity_up = [0.0; 3];
    cases.push(("no gravity".to_string(), m));
    let finite = |text: &str| !text.contains("NaN") && !text.contains("inf");
    for (what, model) in &cases {
        let formulas = swingarm_codegen::formulas::formulas(
            model,
            None,
            swingarm_codegen::formulas::Style::Text,
        );
        let source = swingarm_codegen::source_file(model, "hostile.toml", "-");
        match (&formulas, &source) {
            (Ok(f), Ok(s)) => {
                // Doc comments speak of NaN; code and formulas never hold one.
                let code = s.lines().filter(|l| !l.trim_start().starts_with("//"));
                let bad: Vec<&str> = code.chain(f.lines()).filter(|l| !finite(l)).collect();
                assert!(bad.is_empty(), "{what}: {bad:?}");
            }
            (Err(a), Err(b)) => assert!(!a.to_string().is_empty() && !b.to_string().is_empty()),
            _ => panic!(
                "{what}: formulas {formulas:?} but code {:?}",
                source.map(|_| ())
            ),
        }
    }
}
