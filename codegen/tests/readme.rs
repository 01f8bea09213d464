//! The README's description example is the bundled planar arm, so the format it
//! documents is the one that parses.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use swingarm_codegen::{load, parse_toml};

#[test]
fn readme_example_is_the_bundled_planar_arm() {
    let readme = include_str!("../../README.md");
    let start = readme.find("```toml\n").map(|at| at + "```toml\n".len());
    let block = start.and_then(|start| {
        readme[start..]
            .find("```")
            .map(|len| &readme[start..start + len])
    });
    let Some(block) = block else {
        panic!("README.md has no ```toml block");
    };
    let from_readme = parse_toml(block, "README.md").map_err(|e| e.to_string());
    let bundled = load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robots/planar3r.toml"
    )))
    .map_err(|e| e.to_string());
    assert_eq!(from_readme.map(|d| d.model), bundled.map(|d| d.model));
}
