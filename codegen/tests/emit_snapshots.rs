//! Snapshots of formatted compiler output, one fixture per case: the code emitted for a
//! one-joint pendulum, and what a failed expansion emits (errors, then the stub).

#![allow(clippy::panic, reason = "a test fails by panicking")]

use quote::quote;

const PENDULUM: &str = r#"
name = "Pendulum"
summary = "One 1 m link of 2 kg turning about a horizontal axis, twisted a quarter turn"
convention = "dh-paul"
gravity_up = [0.0, 9.8, 0.0]

[[link]]
a = 1.0
d = 0.0
alpha = "pi/2"
mass = 2.0
com = [-0.5, 0.0, 0.0]
limits = ["-pi", "pi"]
"#;

#[test]
fn pendulum_code() {
    let model = match swingarm_codegen::parse_toml(PENDULUM, "pendulum.toml") {
        Ok(described) => described.model,
        Err(errors) => panic!("{errors}"),
    };
    let source = swingarm_codegen::emit::source_file(
        &model,
        "pendulum.toml",
        "cargo swingarm compile pendulum.toml",
    );
    insta::assert_snapshot!(source);
}

#[test]
fn failed_expansion() {
    let expanded = swingarm_codegen::robot_macro(quote! {
        /// An arm with two mistakes.
        pub struct Broken { convention: "dh-paul", gravity_up: [0.0, 0.0, 0.0], links: [
            { a: 1.0, d: 0.0, alpha: "pi/", mass: 1.0, com: [0.0, 0.0, 0.0], limits: free },
        ] }
    });
    let file = syn::parse2::<syn::File>(expanded).map(|f| prettyplease::unparse(&f));
    insta::assert_snapshot!(file.unwrap_or_else(|e| format!("not a file: {e}")));
}
