//! The `robot!` proc macro of swingarm: an arm declared inline or in a TOML file,
//! compiled into a unit struct implementing the runtime's traits.
//!
//! This crate is a thin shell: all the work, errors included, is
//! `swingarm_codegen::robot_macro`, which speaks `proc_macro2` so that tests and the
//! command line call the same function. Use the macro through its re-export,
//! `swingarm::robot!`.

/// Declares a robot arm and compiles its kinematics.
///
/// The inline form takes the fields of a TOML description (see `swingarm_codegen::describe`)
/// in Rust-like syntax: `key: value`, lists `[…]`, tables `{ … }`, and `links: [{ … }, …]`
/// for the `[[link]]` tables, base to hand. The struct's name is the arm's name.
/// `summary` is optional; without it, the first paragraph of the doc comment is the
/// summary. Angles are numbers of radians or exact strings (`"pi/2"`, `"-pi/2"`,
/// `"90deg"`); `limits` is `free` or `[lower, upper]`; integers are accepted wherever a
/// number is.
///
/// ```
/// swingarm::robot! {
///     /// The planar arm of Sec. 6.1, two of its three links.
///     pub struct Planar2R {
///         convention: "dh-paul",
///         gravity_up: [0.0, 9.8, 0.0],
///         links: [
///             { a: 1.0, d: 0.0, alpha: 0.0, mass: 10.0, com: [-0.5, 0.0, 0.0],
///               inertia: { ixx: 0.0, iyy: 0.8333333333333334, izz: 0.8333333333333334 },
///               limits: free, friction: 15.0 },
///             { a: 1.0, d: 0, alpha: "pi/2", mass: 10, com: [-0.5, 0, 0], limits: ["-pi", "pi"] },
///         ],
///     }
/// }
/// ```
///
/// The file form reads a TOML description, with a path relative to the directory of the
/// crate's `Cargo.toml` (`CARGO_MANIFEST_DIR`); editing the file rebuilds the crate. The
/// type is named by the identifier written here; the arm's name in the model stays the
/// file's `name`. (This crate's doc tests run in `macros/`, so the bundled robots are
/// one directory up.)
///
/// ```
/// swingarm::robot!(pub struct K1207i = "../robots/k1207i.toml");
/// ```
///
/// Every mistake is a compile error at the token that is wrong (for a file, at the path,
/// carrying the file's `FILE:LINE:COLUMN: error: …`), all of them at once; the struct is
/// still declared, so code naming it reports nothing more.
#[proc_macro]
pub fn robot(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    swingarm_codegen::robot_macro(input.into()).into()
}
