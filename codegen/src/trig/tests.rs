//! Unit tests of the canonical form: normalisation, product to sum, derivatives, the
//! tolerance, and agreement with plain floating-point evaluation of the recursions.

use super::*;
use crate::kinematics::swing_terms;
use crate::ring::Ring;

/// The recursions evaluated in `f64` at one configuration, to check the canonical form.
struct AtQ<'a>(&'a [f64]);

impl Ring for AtQ<'_> {
    type Expr = f64;
    fn num(&mut self, value: f64) -> f64 {
        value
    }
    fn cos(&mut self, joint: usize) -> f64 {
        self.0[joint].cos()
    }
    fn sin(&mut self, joint: usize) -> f64 {
        self.0[joint].sin()
    }
    fn add(&mut self, a: &f64, b: &f64) -> f64 {
        a + b
    }
    fn mul(&mut self, a: &f64, b: &f64) -> f64 {
        a * b
    }
    fn diff(&mut self, _: &f64, _: usize) -> f64 {
        f64::NAN
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-10 * (1.0 + a.abs().max(b.abs()))
}

#[test]
fn frequencies_are_normalised() {
    // cos(−q1 + q2) = cos(q1 − q2); sin(−q1 + q2) = −sin(q1 − q2); trailing zeros dropped.
    let p = TrigPoly::from_term(&[-1, 1, 0], 2.0, 3.0);
    let terms: Vec<Term<'_>> = p.terms().collect();
    assert_eq!(
        terms,
        [Term {
            frequency: &[1, -1],
            cos: 2.0,
            sin: -3.0
        }]
    );
    // sin(0) = 0, so only the constant survives.
    assert_eq!(
        TrigPoly::from_term(&[0, 0], 4.0, 5.0),
        TrigPoly::constant(4.0)
    );
    assert_eq!(TrigPoly::from_term(&[0], 0.0, 5.0), TrigPoly::zero());
}

#[test]
fn pythagoras_cancels_exactly() {
    let (c, s) = (TrigPoly::cos(0), TrigPoly::sin(0));
    let one = &(&c * &c) + &(&s * &s);
    assert_eq!(one.is_constant(), Some(1.0));
    // cos² − sin² = cos(2q1); 2 sin cos = sin(2q1).
    assert_eq!(&(&c * &c) - &(&s * &s), TrigPoly::from_term(&[2], 1.0, 0.0));
    assert_eq!((&s * &c).scale(2.0), TrigPoly::from_term(&[2], 0.0, 1.0));
}

#[test]
fn products_are_sums_of_angles() {
    // cos q1 cos q2 − sin q1 sin q2 = cos(q1 + q2).
    let (c1, s1, c2, s2) = (
        TrigPoly::cos(0),
        TrigPoly::sin(0),
        TrigPoly::cos(1),
        TrigPoly::sin(1),
    );
    assert_eq!(
        &(&c1 * &c2) - &(&s1 * &s2),
        TrigPoly::from_term(&[1, 1], 1.0, 0.0)
    );
    // sin q1 cos q2 − cos q1 sin q2 = sin(q1 − q2).
    assert_eq!(
        &(&s1 * &c2) - &(&c1 * &s2),
        TrigPoly::from_term(&[1, -1], 0.0, 1.0)
    );
}

#[test]
fn residues_are_dropped() {
    let a = TrigPoly::from_term(&[1], 0.1 + 0.2, 0.0);
    let b = TrigPoly::from_term(&[1], 0.3, 0.0);
    assert!(
        (&a - &b).is_zero(),
        "0.1 + 0.2 − 0.3 is a residue, not a term"
    );
    // A genuinely small coefficient next to a large one survives.
    let c = &TrigPoly::constant(1.0) + &TrigPoly::from_term(&[1], 1e-9, 0.0);
    assert_eq!(c.len(), 2);
}

#[test]
fn derivatives_are_exact() {
    // d/dq2 [3 cos(q1 + 2q2) + 5 sin(q1 − q2)] = −6 sin(q1 + 2q2) − 5 cos(q1 − q2).
    let p = &TrigPoly::from_term(&[1, 2], 3.0, 0.0) + &TrigPoly::from_term(&[1, -1], 0.0, 5.0);
    let expected =
        &TrigPoly::from_term(&[1, 2], 0.0, -6.0) + &TrigPoly::from_term(&[1, -1], -5.0, 0.0);
    assert_eq!(p.diff(1), expected);
    assert!(p.diff(2).is_zero());
    assert!(p.depends_on(0) && p.depends_on(1) && !p.depends_on(2));
    assert_eq!(p.joints(), [0, 1]);
}

#[test]
fn queries() {
    assert!(TrigPoly::zero().is_zero());
    assert_eq!(TrigPoly::zero().is_constant(), Some(0.0));
    assert_eq!(TrigPoly::cos(2).is_constant(), None);
    let p = &TrigPoly::cos(0).scale(2.0) + &TrigPoly::constant(1.0);
    assert_eq!(p.len(), 2);
    assert!(close(p.eval(&[0.3]), 1.0 + 2.0 * 0.3_f64.cos()));
    assert_eq!(p.scale(-3.0).constant_ratio(&p), Some(-3.0));
    assert_eq!(p.constant_ratio(&TrigPoly::cos(0)), None);
}

fn robot(file: &str) -> Option<crate::model::Model> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../robots")
        .join(file);
    crate::load(&path).ok().map(|d| d.model)
}

#[test]
fn canonical_form_agrees_with_plain_evaluation() {
    for file in ["planar3r.toml", "k1207i.toml"] {
        let Some(model) = robot(file) else {
            unreachable!("{file} loads")
        };
        let polys = swing_polynomials(&model);
        for step in 0..5 {
            let q: Vec<f64> = (0..model.dof())
                .map(|j| 0.7 * (step as f64 + 1.0) - 1.3 * j as f64)
                .collect();
            let plain = swing_terms(&model, &mut AtQ(&q));
            for (p, f) in polys.iter().zip(&plain) {
                assert!(close(p.u1.eval(&q), f.u1), "{file}: u1 at {q:?}");
                assert!(close(p.u2.eval(&q), f.u2), "{file}: u2 at {q:?}");
            }
        }
    }
}

#[test]
fn dense_and_sparse_products_agree() {
    let Some(model) = robot("k1207i.toml") else {
        unreachable!("k1207i.toml loads")
    };
    let polys = swing_polynomials(&model);
    let (a, b) = (&polys[2].u1, &polys[2].u2.diff(3));
    let Some(layout) = a.dense_layout(b) else {
        unreachable!("the K-1207i's products fit the dense box")
    };
    let (dense, sparse) = (a.product_dense(b, &layout), a.product_sparse(b));
    assert_eq!(dense.len(), sparse.len());
    let difference = &dense - &sparse;
    assert!(difference.is_zero(), "{difference:?}");
}

#[test]
fn trains_agree_with_the_canonical_form() {
    for file in [
        "planar3r.toml",
        "k1207i.toml",
        "k1207i_urdf.toml",
        "panda.toml",
        "ur5.toml",
        "xarm7.toml",
    ] {
        let Some(model) = robot(file) else {
            unreachable!("{file} loads")
        };
        let n = model.dof();
        let polys = swing_polynomials(&model);
        let trains = super::swing_trains(&model);
        for step in 0..3 {
            let q: Vec<f64> = (0..n)
                .map(|j| 0.9 * (step as f64 + 1.0) - 0.7 * j as f64)
                .collect();
            for (p, t) in polys.iter().zip(&trains) {
                assert!(close(p.u1.eval(&q), t.u1.eval(&q)), "{file}: u1 at {q:?}");
                assert!(close(p.u2.eval(&q), t.u2.eval(&q)), "{file}: u2 at {q:?}");
                for k in 0..3 {
                    assert!(
                        close(p.s_star[k].eval(&q), t.s_star[k].eval(&q)),
                        "{file}: s*"
                    );
                    assert!(
                        close(p.gravity[k].eval(&q), t.gravity[k].eval(&q)),
                        "{file}: g"
                    );
                }
            }
        }
        for (joint, (p, t)) in polys.iter().zip(&trains).enumerate() {
            let (on_polys, mut on_trains) = (
                super::joint_facts(joint, n, p),
                super::joint_facts(joint, n, t),
            );
            // The conditioning is a number evaluated two ways: equal to rounding.
            let (a, b) = (on_polys.conditioning, on_trains.conditioning);
            assert!((a - b).abs() <= 1e-12 * a.max(1e-300), "{file}: {a} vs {b}");
            on_trains.conditioning = a;
            assert_eq!(on_polys, on_trains, "{file}: joint {}", joint + 1);
        }
    }
}
