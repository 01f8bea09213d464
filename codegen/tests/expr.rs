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
    let declaration = swingarm_codegen::emit::declaration_of(&model);
    let first = swingarm_codegen::emit::arm(&model, &declaration).to_string();
    let second = swingarm_codegen::emit::arm(&model, &declaration).to_string();
    assert_eq!(first, second);
}
