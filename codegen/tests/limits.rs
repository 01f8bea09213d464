//! Oversized descriptions are refused with the limit named: more than
//! [`MAX_JOINTS`] joints (a 200-joint chain, in TOML and as `robot!` tokens), and more
//! than [`MAX_DESCRIPTION_BYTES`] of text (a 50 MB file, refused unread).

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::str::FromStr;

use swingarm_codegen::describe::{MAX_DESCRIPTION_BYTES, MAX_JOINTS};
use swingarm_codegen::{load, parse_toml, robot_macro};

const LINK: &str = "\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\nlimits = \"free\"\n";

/// A chain of `joints` one-metre links.
fn chain(joints: usize) -> String {
    format!(
        "name = \"Long\"\nconvention = \"dh-paul\"\ngravity_up = [0.0, 9.8, 0.0]\n{}",
        LINK.repeat(joints)
    )
}

#[test]
fn a_200_joint_chain_is_refused_with_the_limit() {
    let errors = match parse_toml(&chain(200), "long.toml") {
        Ok(_) => panic!("200 joints must be refused"),
        Err(errors) => errors.to_string(),
    };
    assert!(
        errors.contains(&format!("200 links is more than swingarm compiles: a description has at most {MAX_JOINTS} joints")),
        "{errors}"
    );
    assert!(errors.starts_with("long.toml:"), "{errors}");
    let limit = parse_toml(&chain(MAX_JOINTS), "twelve.toml");
    assert!(limit.is_ok(), "{MAX_JOINTS} joints are accepted");
}

#[test]
fn a_200_joint_robot_macro_is_a_compile_error_naming_the_limit() {
    let link = "{ a: 1.0, d: 0.0, alpha: 0.0, mass: 1.0, com: [-0.5, 0.0, 0.0], limits: free },";
    let input = format!(
        "pub struct Long {{ convention: \"dh-paul\", gravity_up: [0.0, 9.8, 0.0], links: [{}] }}",
        link.repeat(200)
    );
    let tokens = proc_macro2::TokenStream::from_str(&input).unwrap_or_else(|e| panic!("{e}"));
    let expanded = robot_macro(tokens).to_string();
    assert!(expanded.contains("compile_error"), "{expanded}");
    assert!(
        expanded.contains(&format!("at most {MAX_JOINTS} joints")),
        "{expanded}"
    );
}

#[test]
fn a_50_megabyte_file_is_refused_unread() {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fifty_megabytes.toml");
    let mut text = chain(2);
    text.push_str(&"# padding\n".repeat(5_000_000));
    std::fs::write(&path, &text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let refused = load(&path);
    let _ = std::fs::remove_file(&path);
    let errors = match refused {
        Ok(_) => panic!("a 50 MB description must be refused"),
        Err(errors) => errors.to_string(),
    };
    assert!(
        errors.contains(&format!(
            "is {} bytes, more than the {MAX_DESCRIPTION_BYTES} bytes (1 MiB)",
            text.len()
        )),
        "{errors}"
    );
    let direct = parse_toml(&text, "big.toml").err().map(|e| e.to_string());
    assert!(
        direct.is_some_and(|e| e.contains("1 MiB")),
        "parse_toml refuses it too"
    );
}

/// A device is not a description: `/dev/zero` (which reads zeros without end) is refused
/// before it is opened, as every file that is not a regular file is.
#[test]
fn a_device_is_refused_unread() {
    let endless = std::path::Path::new("/dev/zero");
    if !endless.exists() {
        return;
    }
    let errors = load(endless)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert_eq!(
        errors,
        "/dev/zero: error: this is a device, not a regular file; a description is read from a \
         regular file"
    );
}
