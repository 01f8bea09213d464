//! Bounded fuzzing of every description format: arbitrary text, and mutations of the
//! checked-in corpus (`tests/corpus/`), through each parser end to end — the TOML front
//! end and validation (`parse_toml`), the `robot!` expansion from token text
//! (`robot_macro`, as the proc macro calls it), the URDF front end, a TOML pointing to a
//! URDF (both texts in one corpus file, split at [`SEPARATOR`]), and the angle syntax
//! (`Angle::parse`, whose answers must print and parse back to themselves). No input may
//! panic, hang or overflow the stack: each gives a model or located errors, and a model
//! accepted is inside the admissible ranges. Deep nesting and oversized input are tried
//! explicitly; structurally valid but hostile descriptions (extreme numbers, deep and
//! wide trees, many links) are generated in `hostile.rs`.
//!
//! To fuzz another parser (table files, command lines), add an entry to [`PARSERS`] and
//! its corpus files (with its extension) to `tests/corpus/`; the coverage-guided targets
//! in `fuzz/` read the same corpus.

#![allow(clippy::panic, reason = "a test fails by panicking")]

#[path = "fuzz_parsers/hostile.rs"]
mod hostile;

use std::path::Path;
use std::str::FromStr;

use proc_macro2::TokenStream;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use swingarm_codegen::describe::tokens::{self, Source};
use swingarm_codegen::describe::urdf::{self, UrdfOptions};
use swingarm_codegen::describe::{Unread, bounds, described};
use swingarm_codegen::{Angle, Model};

/// Where a pointer corpus file's TOML ends and the URDF it points to begins.
const SEPARATOR: &str = "\n---- urdf ----\n";

/// A parser under test: its name, the extension of its corpus files, and a run of it on
/// text that must return (whatever it returns).
struct Parser {
    name: &'static str,
    extension: &'static str,
    run: fn(&str),
}

const PARSERS: &[Parser] = &[
    Parser {
        name: "TOML description",
        extension: "toml",
        run: toml,
    },
    Parser {
        name: "robot! tokens",
        extension: "tokens",
        run: tokens,
    },
    Parser {
        name: "URDF",
        extension: "urdf",
        run: urdf,
    },
    Parser {
        name: "MJCF",
        extension: "xml",
        run: mjcf,
    },
    Parser {
        name: "TOML pointing to a URDF",
        extension: "pointer",
        run: pointer,
    },
    Parser {
        name: "angle syntax",
        extension: "angle",
        run: angles,
    },
];

/// A model accepted from any front end is inside every admissible range.
pub(crate) fn admissible(model: &Model) {
    let outside = bounds::model(model);
    assert!(
        outside.is_empty(),
        "accepted outside the ranges: {outside:?}"
    );
}

pub(crate) fn toml(text: &str) {
    if let Ok(described) = swingarm_codegen::parse_toml(text, "fuzz.toml") {
        admissible(&described.model);
    }
}

/// Text that does not lex as Rust tokens never reaches the macro (rustc rejects it
/// first); text that does is expanded, and an inline model accepted is admissible.
pub(crate) fn tokens(text: &str) {
    if let Ok(input) = TokenStream::from_str(text) {
        inline_model(input.clone());
        let _ = swingarm_codegen::robot_macro(input);
    }
}

/// The inline form read and validated, its model checked.
pub(crate) fn inline_model(input: TokenStream) {
    if let Ok(Source::Inline(raw)) = tokens::parse(input).and_then(|d| d.source)
        && let Ok(validated) = tokens::validated(&raw)
    {
        admissible(&validated.model);
    }
}

pub(crate) fn urdf(text: &str) {
    if let Ok(read) = urdf::parse(text, "fuzz.urdf", &UrdfOptions::default()) {
        admissible(&read.model);
    }
}

pub(crate) fn mjcf(text: &str) {
    if let Ok(read) =
        swingarm_codegen::describe::mjcf::parse(text, "fuzz.xml", &UrdfOptions::default())
    {
        admissible(&read.model);
    }
}

/// A pointer TOML and the URDF it points to, in one text.
pub(crate) fn pointer(text: &str) {
    let (toml, urdf) = text.split_once(SEPARATOR).unwrap_or((text, ""));
    let mut resolve = |_: &str| -> Result<(String, String), Unread> {
        Ok((urdf.to_owned(), "fuzz.urdf".to_owned()))
    };
    if let Ok(described) = described(toml, "fuzz.toml", &mut resolve) {
        admissible(&described.model);
    }
}

/// Each line and the whole text as an angle: an angle read prints as text that reads
/// back as the same angle, with finite radians.
fn angles(text: &str) {
    for written in text.lines().chain([text]) {
        if let Ok(angle) = Angle::parse(written) {
            assert!(angle.radians().is_finite(), "{written:?}: {angle:?}");
            let printed = angle.to_string();
            assert_eq!(
                Angle::parse(&printed),
                Ok(angle),
                "{written:?} printed {printed:?}"
            );
        }
    }
}

/// The corpus files of `parser`, read once.
fn corpus(parser: &Parser) -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(Result::ok)
        .map(|entry| entry.path())
        .filter(|path| path.extension().is_some_and(|e| e == parser.extension))
        .collect();
    files.sort();
    let texts: Vec<String> = files
        .iter()
        .map(|path| {
            std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        })
        .collect();
    assert!(
        !texts.is_empty(),
        "{}: no corpus files *.{}",
        parser.name,
        parser.extension
    );
    texts
}

/// Pieces the mutations insert: the syntax of both front ends, hostile numbers, angles.
const PIECES: &[&str] = &[
    "[",
    "]",
    "{",
    "}",
    "(",
    ")",
    ",",
    ":",
    "=",
    "\"",
    "'",
    "#",
    "\n",
    "[[link]]",
    "links",
    "link",
    "alpha",
    "limits",
    "free",
    "pi/2",
    "\"-pi/2\"",
    "3pi/4",
    "90deg",
    "1e308",
    "1e400",
    "-0.0",
    "nan",
    "inf",
    "-",
    "0x1F",
    "é",
    "\u{0}",
    "\\",
    "struct",
    "pub",
    "= \"x.toml\"",
    "mass",
    "com",
    "inertia",
    "ixx",
    "//",
    "/*",
    "*/",
    "r#\"",
    "9999999999999999999999",
    "<link name=\"x\"/>",
    "<joint name=\"j\" type=\"fixed\">",
    "</joint>",
    "type=\"continuous\"",
    "<parent link=\"base\"/>",
    "<child link=\"x\"/>",
    "<inertial><mass value=\"1e6\"/></inertial>",
    "<origin xyz=\"1e3 0 -1e3\" rpy=\"0 1.5707963267948966 0\"/>",
    "<limit lower=\"-12.566370614359172\" upper=\"1\"/>",
    "<mimic joint=\"j\"/>",
    "<!--",
    "-->",
    "&amp;",
    "<![CDATA[",
    "urdf = \"arm.urdf\"",
    "tip = \"base\"",
    "\n---- urdf ----\n",
    "*pi/",
    "deg",
    "5e-324",
    "-4pi",
];

/// One edit of a text, on characters so that the result stays UTF-8.
#[derive(Clone, Debug)]
enum Mutation {
    /// Remove `len` characters at `at` (a fraction of the length).
    Delete { at: f64, len: usize },
    /// Insert piece `piece` at `at`.
    Insert { at: f64, piece: usize },
    /// Repeat `len` characters at `at`, `times` times.
    Repeat { at: f64, len: usize, times: usize },
    /// Replace the character at `at` with `c`.
    Replace { at: f64, c: char },
}

impl Mutation {
    fn apply(&self, chars: &mut Vec<char>) {
        let index =
            |at: f64, chars: &Vec<char>| ((at * chars.len() as f64) as usize).min(chars.len());
        match *self {
            Mutation::Delete { at, len } => {
                let from = index(at, chars);
                let to = (from + len).min(chars.len());
                chars.drain(from..to);
            }
            Mutation::Insert { at, piece } => {
                let from = index(at, chars);
                let piece = PIECES[piece % PIECES.len()];
                chars.splice(from..from, piece.chars());
            }
            Mutation::Repeat { at, len, times } => {
                let from = index(at, chars);
                let to = (from + len).min(chars.len());
                let copy: Vec<char> = chars[from..to].to_vec();
                for _ in 0..times {
                    chars.splice(to..to, copy.iter().copied());
                }
            }
            Mutation::Replace { at, c } => {
                let i = index(at, chars);
                if i < chars.len() {
                    chars[i] = c;
                }
            }
        }
    }
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0.0..1.0f64, 1..40usize).prop_map(|(at, len)| Mutation::Delete { at, len }),
        (0.0..1.0f64, any::<usize>()).prop_map(|(at, piece)| Mutation::Insert { at, piece }),
        (0.0..1.0f64, 1..60usize, 1..8usize).prop_map(|(at, len, times)| Mutation::Repeat {
            at,
            len,
            times
        }),
        (0.0..1.0f64, any::<char>()).prop_map(|(at, c)| Mutation::Replace { at, c }),
    ]
}

/// Corpus entry `pick` (modulo the corpus) with `mutations` applied.
fn mutated(corpus: &[String], pick: usize, mutations: &[Mutation]) -> String {
    let mut chars: Vec<char> = corpus[pick % corpus.len()].chars().collect();
    for m in mutations {
        m.apply(&mut chars);
    }
    chars.into_iter().collect()
}

fn config(cases: u32, file: &'static str) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(file))),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config(1000, "proptest-regressions/fuzz_parsers_mutated.txt"))]

    #[test]
    fn mutated_corpus_inputs_are_answered(pick in any::<usize>(), mutations in prop::collection::vec(mutation(), 1..6)) {
        for parser in PARSERS {
            (parser.run)(&mutated(&corpus(parser), pick, &mutations));
        }
    }
}

proptest! {
    #![proptest_config(config(1000, "proptest-regressions/fuzz_parsers_arbitrary.txt"))]

    #[test]
    fn arbitrary_inputs_are_answered(text in "(?s).{0,300}", pieces in prop::collection::vec(any::<usize>(), 0..40)) {
        let assembled: String = pieces.iter().map(|&p| PIECES[p % PIECES.len()]).collect();
        for parser in PARSERS {
            (parser.run)(&text);
            (parser.run)(&assembled);
        }
    }
}

/// Nesting far deeper than any description: each parser answers without overflowing the
/// stack (a recursion limit, or an error at the first wrong value).
#[test]
fn deep_nesting_is_answered() {
    let depth = 100_000;
    let nested = |open: &str, close: &str| format!("{}{}", open.repeat(depth), close.repeat(depth));
    let inputs = [
        format!("name = {}", "[".repeat(depth)),
        format!("name = {}", nested("[", "]")),
        format!("name = {}", nested("{ a = ", "}")),
        format!("[[link]]\ncom = {}", nested("[", "]")),
        format!("pub struct Deep {{ links: {} }}", nested("[", "]")),
        format!("pub struct Deep {{ links: [{}] }}", nested("{ a: ", "}")),
        format!("pub struct Deep {{ gravity_up: {} }}", nested("(", ")")),
        nested("(", ")"),
    ];
    for parser in PARSERS {
        for input in &inputs {
            (parser.run)(input);
        }
    }
}
