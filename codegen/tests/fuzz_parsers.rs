//! Bounded fuzzing of the description parsers: arbitrary text, and mutations of the
//! checked-in corpus (`tests/corpus/`), through each parser end to end — the TOML front
//! end and validation (`parse_toml`), and the `robot!` expansion from token text
//! (`robot_macro`, as the proc macro calls it). No input may panic, hang or overflow the
//! stack: each gives a model or located errors. Deep nesting and oversized input are
//! tried explicitly.
//!
//! To fuzz another parser, add an entry to [`PARSERS`] and its corpus files (with its
//! extension) to `tests/corpus/`.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::path::Path;
use std::str::FromStr;

use proc_macro2::TokenStream;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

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
];

fn toml(text: &str) {
    let _ = swingarm_codegen::parse_toml(text, "fuzz.toml");
}

/// Text that does not lex as Rust tokens never reaches the macro (rustc rejects it
/// first); text that does is expanded.
fn tokens(text: &str) {
    if let Ok(input) = TokenStream::from_str(text) {
        let _ = swingarm_codegen::robot_macro(input);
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
