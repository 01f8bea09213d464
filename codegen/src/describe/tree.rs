//! The located value tree both text front ends lower to: numbers, strings, words, lists
//! and tables as written, each with its location (a byte span of a TOML file, or a
//! `proc_macro2::Span` of `robot!`'s tokens).
//!
//! The TOML front end (`toml.rs`) and the `robot!` front end (`tokens/value.rs`) check
//! only their own syntax and build this tree; [`read`](super::read) then maps it onto the
//! fields of a [`RawArm`](super::raw::RawArm), once for both, in the words of the
//! [`Syntax`] the user wrote.

/// Which syntax a description was written in; messages quote the user's syntax.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Syntax {
    /// A TOML file: `key = value`, arrays, `[[link]]` tables.
    Toml,
    /// `robot!`'s inline form: `key: value`, lists, `links: [{ … }, …]`.
    Tokens,
}

impl Syntax {
    /// How a message names a list: TOML calls it an array.
    pub fn list(self) -> &'static str {
        match self {
            Syntax::Toml => "an array",
            Syntax::Tokens => "a list",
        }
    }

    /// `key = value` or `key: value`.
    pub fn entry(self, key: &str, value: &str) -> String {
        match self {
            Syntax::Toml => format!("{key} = {value}"),
            Syntax::Tokens => format!("{key}: {value}"),
        }
    }

    /// The word for a joint without limits, as this syntax writes it.
    pub fn free(self) -> &'static str {
        match self {
            Syntax::Toml => "\"free\"",
            Syntax::Tokens => "`free`",
        }
    }
}

/// A value as written, with where it was written.
#[derive(Clone, Debug, PartialEq)]
pub struct Value<L> {
    /// What was written.
    pub kind: Kind<L>,
    /// Where.
    pub at: L,
}

/// The kinds of value a description can write.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind<L> {
    /// An integer literal (TOML), read as `f64`; `written` as the user wrote it.
    Integer {
        /// The value.
        value: f64,
        /// The literal as written, e.g. `0x1F`.
        written: String,
    },
    /// A number literal, maybe negated, or a non-finite constant of `robot!`.
    Number {
        /// The value.
        value: f64,
        /// The literal as written, e.g. `-2.5` or `nan`.
        written: String,
    },
    /// A string literal.
    Text(String),
    /// A bare identifier or path (`free`; `robot!` only).
    Word(String),
    /// `[…]`.
    List(Vec<Value<L>>),
    /// `{ … }` or a TOML table: its entries in order.
    Table(Vec<Entry<L>>),
    /// Anything else (a boolean, a date, a malformed token run), as a message names it.
    Other(String),
}

/// One `key = value` (or `key: value`) of a table.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry<L> {
    /// The key, as the reader compares it (`r#` removed).
    pub key: String,
    /// Where the key was written.
    pub key_at: L,
    /// Its value.
    pub value: Value<L>,
}

/// The longest text a message quotes whole; longer text is cut with `…`.
const QUOTED_CHARS: usize = 80;

/// `text` for a message: whole when short, otherwise its start and `…`, so that a
/// hostile megabyte-long value does not make a megabyte-long message.
pub fn shortened(text: &str) -> std::borrow::Cow<'_, str> {
    match text.char_indices().nth(QUOTED_CHARS) {
        None => std::borrow::Cow::Borrowed(text),
        Some((end, _)) => std::borrow::Cow::Owned(format!("{}…", &text[..end])),
    }
}

impl<L> Value<L> {
    /// How a message names the value the user wrote.
    pub fn found(&self, syntax: Syntax) -> String {
        match &self.kind {
            Kind::Integer { written, .. } => format!("the integer {}", shortened(written)),
            Kind::Number { written, .. } => format!("the number {}", shortened(written)),
            Kind::Text(text) => format!("the string {:?}", shortened(text)),
            Kind::Word(word) => format!("`{}`", shortened(word)),
            Kind::List(_) => syntax.list().to_owned(),
            Kind::Table(_) => "a table".to_owned(),
            Kind::Other(found) => found.clone(),
        }
    }

    /// The value as a number, when it is one.
    pub fn number(&self) -> Option<f64> {
        match self.kind {
            Kind::Integer { value, .. } | Kind::Number { value, .. } => Some(value),
            _ => None,
        }
    }
}
