//! The TOML front end: toml's spanned document tree lowered to the located value
//! [`tree`](super::tree) of byte spans, which [`read`](super::read) maps onto a
//! [`RawArm`].
//!
//! Only TOML syntax is checked here (the parser stops at its first error); keys and
//! value types are the reader's. The tree is `toml::de::DeTable` rather than serde
//! structs so that all type errors are reported together, each naming its field.

use std::ops::Range;

use ::toml::Spanned;
use ::toml::de::{DeTable, DeValue};

use super::raw::RawArm;
use super::tree::{Entry, Kind, Syntax, Value};
use super::validate::Problem;
use crate::diagnostic::Severity;

/// A byte range of the file.
pub type Span = Range<usize>;

/// Reads `text`; on any syntax, key or type error, all of them (syntax stops at the first).
pub(super) fn read(text: &str) -> Result<RawArm<Span>, Vec<Problem<Span>>> {
    let document = DeTable::parse(text).map_err(|error| {
        let at = error.span().unwrap_or(0..0);
        let message = format!("TOML syntax error: {}", error.message());
        vec![Problem {
            at,
            severity: Severity::Error,
            message,
        }]
    })?;
    super::read::arm(&table(document.get_ref()), 0..0, Syntax::Toml)
}

/// A TOML table's entries, in file order.
fn table(table: &DeTable<'_>) -> Vec<Entry<Span>> {
    (table.iter())
        .map(|(key, value)| Entry {
            key: key.get_ref().to_string(),
            key_at: key.span(),
            value: lowered(value),
        })
        .collect()
}

/// One TOML value as a located value. TOML's parser bounds the nesting, so the
/// recursion is bounded too.
fn lowered(value: &Spanned<DeValue<'_>>) -> Value<Span> {
    let kind = match value.get_ref() {
        DeValue::String(text) => Kind::Text(text.to_string()),
        DeValue::Integer(n) => match integer(n.as_str(), n.radix()) {
            Some(value) => Kind::Integer {
                value,
                written: n.to_string(),
            },
            None => Kind::Other(format!("the integer {n}")),
        },
        DeValue::Float(x) => match x.as_str().parse() {
            Ok(value) => Kind::Number {
                value,
                written: x.to_string(),
            },
            Err(_) => Kind::Other(format!("the number {x}")),
        },
        DeValue::Boolean(b) => Kind::Other(format!("`{b}`")),
        DeValue::Datetime(when) => Kind::Other(format!("the date-time {when}")),
        DeValue::Array(array) => Kind::List(array.iter().map(lowered).collect()),
        DeValue::Table(inner) => Kind::Table(table(inner)),
    };
    Value {
        kind,
        at: value.span(),
    }
}

/// A TOML integer as `f64` (integers are accepted wherever a float is): exact up to
/// 2⁵³, rounded above; a decimal too large for `i64` is still a number.
fn integer(digits: &str, radix: u32) -> Option<f64> {
    match i64::from_str_radix(digits, radix) {
        Ok(n) => Some(n as f64),
        Err(_) => (radix == 10).then(|| digits.parse().ok()).flatten(),
    }
}
