//! What the README promises a user: an arm's formulas snapshot-tested in one line, for an
//! arm declared with `robot!`. (The bundled arms' formulas are snapshotted once, by
//! `codegen/tests/formulas.rs`; the checked-in code holds the same text, kept fresh by
//! `generated/tests/fresh.rs`.)

swingarm::robot! {
    /// A two-link planar arm, declared inline as a user would.
    pub struct Planar2R {
        convention: "dh-paul",
        gravity_up: [0.0, 9.8, 0.0],
        links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0], limits: free },
            { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0], limits: free },
        ],
    }
}

#[test]
fn formulas_of_an_inline_arm() {
    insta::assert_snapshot!(Planar2R::formulas());
}
