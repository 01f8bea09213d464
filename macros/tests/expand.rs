//! The `robot!` front end and expansion, called directly on `quote!`d tokens (no proc
//! macro): the inline form gives the TOML's model, and its errors are the TOML's.

use std::path::Path;

use proc_macro2::{Delimiter, Group, TokenStream, TokenTree};
use quote::quote;
use swingarm_codegen::describe::tokens::{self, Source};
use swingarm_codegen::{Errors, Model, load, robot_macro};

/// The bundled `robots/planar3r.toml` (Sec. 6.1).
fn planar3r_toml() -> Result<Model, Errors> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/planar3r.toml");
    Ok(load(&path)?.model)
}

/// The model of an inline declaration, or its error messages, one per line.
fn inline(input: TokenStream) -> Result<Model, String> {
    let messages = |error: syn::Error| {
        let all = error.into_iter().map(|e| e.to_string());
        all.collect::<Vec<_>>().join("\n")
    };
    let declared = tokens::parse(input).map_err(messages)?;
    match declared.source.map_err(messages)? {
        Source::Inline(raw) => Ok(tokens::validated(&raw).map_err(messages)?.model),
        Source::File(path) => Err(format!("the file form {:?}", path.value())),
    }
}

/// `robots/planar3r.toml` written inline, its summary in the doc comment: the tokens of
/// the `robot!` invocation in the fixture the tests share.
fn planar3r_inline() -> Result<TokenStream, String> {
    let fixture = include_str!("../../tests/fixtures/planar3r_inline.rs");
    let file = syn::parse_file(fixture).map_err(|e| format!("the fixture parses: {e}"))?;
    let robot = |path: &syn::Path| path.segments.last().is_some_and(|s| s.ident == "robot");
    file.items
        .into_iter()
        .find_map(|item| match item {
            syn::Item::Macro(item) if robot(&item.mac.path) => Some(item.mac.tokens),
            _ => None,
        })
        .ok_or_else(|| "the fixture invokes robot!".to_owned())
}

#[test]
fn inline_planar3r_is_the_toml_planar3r() -> Result<(), String> {
    let toml = planar3r_toml().map_err(|e| e.to_string())?;
    assert_eq!(inline(planar3r_inline()?)?, toml);
    Ok(())
}

#[test]
fn summary_field_wins_over_the_doc_comment_and_integers_are_numbers() -> Result<(), String> {
    let toml = planar3r_toml().map_err(|e| e.to_string())?;
    let rod = quote!(inertia: { ixx: 0, iyy: 0.8333333333333334, izz: 0.8333333333333334 });
    let model = inline(quote! {
        /// Not the summary.
        struct Planar3R {
            summary: "Three-link planar arm of Sec. 6.1 (English & Maciejewski, Failure Tolerance through Active Braking)",
            convention: "dh-paul",
            gravity_up: [0, 9.8, 0],
            parameters: ["link3_mass", "link3_com"],
            payload: { mass: 0, com: [0, 0, 0] },
            links: [
                { a: 1, d: 0, alpha: 0, mass: 10, com: [-0.5, 0, 0], #rod, limits: "free", friction: 15 },
                { a: 1, d: 0, alpha: "0", mass: 10, com: [-0.5, 0, 0], #rod, limits: free },
                { a: 1, d: -0, alpha: 0.0, mass: 10, com: [-0.5, 0, 0], #rod, limits: free, },
            ]
        }
    })?;
    assert_eq!(model, toml);
    Ok(())
}

/// A one-link arm whose link is `link` (tokens inside the braces).
fn one_link(link: TokenStream) -> TokenStream {
    quote! {
        struct Arm {
            convention: "dh-paul",
            gravity_up: [0.0, 9.8, 0.0],
            links: [{ #link }],
        }
    }
}

/// `input` must be rejected with exactly `expected` (one message per line).
fn check(input: TokenStream, expected: &str) {
    assert_eq!(
        inline(input.clone()),
        Err(expected.to_owned()),
        "input: {input}"
    );
}

#[test]
fn exact_and_negative_angles() -> Result<(), String> {
    let model = inline(one_link(quote! {
        a: 1.0, d: 0.0, alpha: "-pi/2", offset: -1.25, mass: 1.0, com: [0.0, 0.0, 0.0],
        limits: ["-90deg", 3]
    }))?;
    let link = &model.links[0];
    let row = link.dh().ok_or("a D-H row")?;
    assert_eq!(row.alpha.cos_sin(), (0.0, -1.0));
    assert_eq!(row.offset.radians(), -1.25);
    let swingarm_codegen::Limits::Range { lower, upper } = link.limits else {
        return Err(format!("limits {:?}", link.limits));
    };
    assert_eq!((lower.quarter_turns(), upper.radians()), (Some(-1), 3.0));
    Ok(())
}

#[test]
fn values_from_macro_rules_fragments_are_read() -> Result<(), String> {
    // `macro_rules!` passes `$mass:expr` as an invisible group.
    let mass = TokenTree::Group(Group::new(Delimiter::None, quote!(-2.5)));
    let model = inline(one_link(quote! {
        a: 1.0, d: 0.0, alpha: 0.0, mass: #mass, com: [0.0, 0.0, 0.0], limits: free
    }));
    assert_eq!(
        model.map(|m| m.links[0].mass),
        Err("link 1: `mass` must be >= 0 (kg), found -2.5".to_owned())
    );
    Ok(())
}

#[test]
fn key_and_type_errors_are_reported_together() {
    check(
        quote! {
            struct Arm {
                convention: "dh-paul",
                gravity: [0.0, 9.8, 0.0],
                link: [],
                convention: "dh-paul",
            }
        },
        "unknown field `gravity` at the top level; did you mean `gravity_up`? allowed fields \
         are `summary`, `convention`, `gravity_up`, `links`, `payload`, `parameters`, `warnings`\n\
         unknown field `link` at the top level; did you mean `links`? allowed fields are \
         `summary`, `convention`, `gravity_up`, `links`, `payload`, `parameters`, `warnings`\n\
         duplicate field `convention` at the top level; give each field once\n\
         missing required field `links` (the links, base to hand: `links: [{ a: …, d: …, \
         alpha: …, mass: …, com: […], limits: … }, …]`)",
    );
    check(
        one_link(quote! {
            a: "1", d: 0.0 0.0, alpha: true, mass: 1u8, com: 0, inertia: [], limits: 1.0,
            friction: -f64::INFINITY, offset: f64::consts::PI
        }),
        "link 1: `a` must be a number (link length a_i in m), found the string \"1\"\n\
         link 1: `d` must be a number (link offset d_i in m), found `0.0 0.0`\n\
         link 1: `alpha` must be an angle: a number of radians or a string such as \"pi/2\", \
         \"-3pi/4\" or \"90deg\", found `true`\n\
         link 1: `offset` must be an angle: a number of radians or a string such as \"pi/2\", \
         \"-3pi/4\" or \"90deg\", found `f64::consts::PI`\n\
         link 1: `mass` must be a number (kg, >= 0), found `1u8` (write the number without a \
         type suffix)\n\
         link 1: `com` must be a list [x, y, z] of numbers, found the number 0\n\
         link 1: `inertia` must be a table such as { ixx: 0.0, iyy: 0.8, izz: 0.8 }, found a \
         list\n\
         link 1: `limits` must be `free` or [lower, upper], e.g. [\"-pi\", \"pi\"], found the \
         number 1.0",
    );
}

#[test]
fn semantic_errors_are_the_tomls() {
    check(
        one_link(quote! {
            a: 1.0, d: 0.0, alpha: "pi/0", mass: nan, com: [0.0, 0.0], limits: fixed,
            friction: -inf, inertia: { ixx: 1.0, iyy: 0.1 }
        }),
        "link 1: `alpha` = \"pi/0\" divides by zero; write a number of radians (\"1.5708\"), a \
         multiple of pi (\"pi\", \"-pi/2\", \"3pi/4\", \"3*pi/4\", \"2pi\") or degrees (\"90deg\", \
         \"-22.5deg\")\n\
         link 1: `mass` must be a finite number, found nan\n\
         link 1: `com` must have 3 components [x, y, z], found 2 (the centre of mass in frame \
         i in m, e.g. [-0.5, 0.0, 0.0])\n\
         link 1: missing required field `izz` of `inertia` (kg·m², about the centre of mass, \
         in frame i)\n\
         link 1: `limits` = \"fixed\" is not understood; write \"free\" or [lower, upper], e.g. \
         [\"-pi\", \"pi\"] or [-3.141, 3.141]\n\
         link 1: `friction` must be a finite number, found -inf",
    );
    check(
        quote! { struct r#struct { convention: "dh-paul", gravity_up: [0.0, 9.8, 0.0], links: [{ a: 1.0, d: 0.0, alpha: 0.0, mass: 1.0, com: [0.0, 0.0, 0.0], limits: free }] } },
        "`name` = \"struct\" is a Rust keyword; choose another, e.g. \"Planar3R\"",
    );
}

#[test]
fn malformed_syntax_is_reported_and_skipped() {
    check(
        one_link(quote! {
            a = 1.0, : 0.0, d:, alpha: 0.0, , mass: 1.0, com: [0.0, , 0.0], limits: free
        }),
        "expected `:` after `a`; write `a: value`\n\
         expected a field `name: value`, found `:`\n\
         expected a value after `d:`\n\
         expected a field `name: value` before this `,`\n\
         expected a value before this `,`",
    );
    check(
        quote!(
            struct Arm;
        ),
        "expected the arm's fields `{ convention: …, gravity_up: …, links: […] }`, or `= \
         \"path/to/arm.toml\"` naming a TOML description",
    );
    check(
        quote!(struct Arm = robots::arm;),
        "expected the path of a TOML description, relative to the crate's Cargo.toml, e.g. \
         \"robots/arm.toml\"",
    );
    check(
        quote!(struct Arm = "a.toml"; struct Other = "b.toml";),
        "unexpected tokens after the path; one `robot!` declares one arm",
    );
    assert_eq!(
        tokens::parse(quote!(pub Arm {}))
            .err()
            .map(|e| e.to_string()),
        Some("expected `struct`".to_owned())
    );
}

#[test]
fn a_failed_expansion_still_declares_the_struct() {
    let expanded = robot_macro(quote! {
        /// Docs stay.
        pub(crate) struct Arm { convention: "dh-paul", gravity_up: [0.0, 9.8, 0.0], links: [] }
    })
    .to_string();
    let stub = quote! {
        #[doc = r" Docs stay."]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        pub(crate) struct Arm;
    }
    .to_string();
    assert!(expanded.contains("compile_error"), "{expanded}");
    assert!(expanded.ends_with(&stub), "{expanded}");
}

#[test]
fn the_file_form_reads_the_file_and_tracks_it() {
    // `cargo test` runs this with CARGO_MANIFEST_DIR set to `macros/`.
    let expanded = robot_macro(quote!(pub struct Planar = "../robots/planar3r.toml";));
    let text = expanded.to_string();
    assert!(!text.contains("compile_error"), "{text}");
    let full = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/planar3r.toml");
    let tracked = format!("include_str ! ({:?})", full.display().to_string());
    assert!(text.contains(&tracked), "{text}");

    let missing = robot_macro(quote!(struct Arm = "../robots/none.toml")).to_string();
    let message = "cannot read the description \\\"../robots/none.toml\\\" (relative to the \
                   directory of the crate's Cargo.toml): No such file or directory";
    assert!(missing.contains(message), "{missing}");
    assert!(!missing.contains("include_str"), "{missing}");
}

#[test]
fn the_file_form_names_the_arm_as_declared() {
    let text = robot_macro(quote!(pub struct Planar = "../robots/planar3r.toml";)).to_string();
    assert!(
        text.contains("fn name (& self) -> & str { \"Planar\" }"),
        "{text}"
    );
    assert!(text.contains("Planar: swing angles (Eq. 6)"), "{text}");
    assert!(!text.contains("Planar3R"), "{text}");
}

#[test]
fn a_file_error_says_error_once() {
    let expanded =
        robot_macro(quote!(pub struct Arm = "tests/ui/fixtures/negative_mass.toml")).to_string();
    assert!(
        expanded.contains("negative_mass.toml:9:8: link 1: `mass` must be >= 0"),
        "{expanded}"
    );
    assert!(!expanded.contains(": error:"), "{expanded}");
}

#[test]
fn a_failed_expansion_stubs_every_item_of_the_arm() {
    let expanded = robot_macro(quote! {
        pub struct Arm { convention: "dh-paul", gravity_up: [0.0, 9.8, 0.0], links: [
            { a: 1.0, d: 0.0, alpha: 0.0, mass: -1.0, com: [0.0, 0.0, 0.0], limits: free },
            { a: 1.0, d: 0.0, alpha: "pi/", mass: 1.0, com: [0.0, 0.0, 0.0], limits: free },
        ] }
    })
    .to_string();
    assert_eq!(expanded.matches("compile_error").count(), 2, "{expanded}");
    for item in [
        "impl :: swingarm :: Arm < 2 > for Arm",
        "impl :: swingarm :: Kinematics < 2 > for Arm",
        "impl :: swingarm :: SwingAngles < 2 > for Arm",
        "pub const CHAIN : :: swingarm :: Chain < 2 >",
        "pub fn hessian_joint_2",
        "pub fn hessians_into",
        "pub fn jacobian_of",
    ] {
        assert!(expanded.contains(item), "{item} in {expanded}");
    }
}
