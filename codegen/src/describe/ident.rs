//! The rule for an arm's name, the same for every front end: it names the generated type,
//! so it must be an ASCII Rust identifier that is neither a keyword nor the name of a
//! primitive type (which the generated code itself uses).

/// Words Rust reserves (strict and reserved keywords of the 2024 edition, `Self` and
/// `self` among them); none can name a type.
const KEYWORDS: &[&str] = &[
    "Self", "abstract", "as", "async", "await", "become", "box", "break", "const", "continue",
    "crate", "do", "dyn", "else", "enum", "extern", "false", "final", "fn", "for", "gen", "if",
    "impl", "in", "let", "loop", "macro", "match", "mod", "move", "mut", "override", "priv", "pub",
    "ref", "return", "self", "static", "struct", "super", "trait", "true", "try", "type", "typeof",
    "unsafe", "unsized", "use", "virtual", "where", "while", "yield",
];

/// Rust's primitive types: a struct of that name would shadow the type in the generated
/// code, which would then not compile.
const PRIMITIVES: &[&str] = &[
    "bool", "char", "str", "i8", "i16", "i32", "i64", "i128", "isize", "u8", "u16", "u32", "u64",
    "u128", "usize", "f16", "f32", "f64", "f128",
];

/// Why `name` cannot name the generated type, if it cannot: the end of a message whose
/// start names the field (`` `name` = "f64" `` …).
pub(crate) fn problem(name: &str) -> Option<String> {
    let example = "e.g. \"Planar3R\"";
    let mut chars = name.chars();
    let ascii_word = |c: char| c.is_ascii_alphanumeric() || c == '_';
    if !name.is_ascii() && name.chars().all(|c| c.is_alphanumeric() || c == '_') {
        return Some(format!(
            "is not an ASCII identifier; swingarm names the generated type with ASCII \
             letters, digits and `_`, {example}"
        ));
    }
    let well_formed = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(ascii_word)
        && name != "_";
    if !well_formed {
        return Some(format!(
            "is not a Rust identifier; write ASCII letters, digits and `_`, not starting with \
             a digit, {example}"
        ));
    }
    if KEYWORDS.contains(&name) {
        return Some(format!("is a Rust keyword; choose another, {example}"));
    }
    if PRIMITIVES.contains(&name) {
        return Some(format!(
            "is a Rust primitive type, which the generated code uses; choose another, {example}"
        ));
    }
    None
}
