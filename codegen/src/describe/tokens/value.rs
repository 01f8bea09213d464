//! The token level of the `robot!` front end: a table's tokens split into `key: value`
//! entries, and each value lowered to the located value [`tree`](super::super::tree) as a
//! number, string, word, list or table.
//!
//! What a field's value must be is decided by the shared reader; here a malformed entry
//! is reported and skipped, so that one mistake does not hide the next. The nesting was
//! bounded before (`MAX_NESTING`), so the recursion is bounded too.

use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};
use syn::Lit;
use syn::ext::IdentExt;

use super::super::tree::{Entry, Kind, Value};
use super::Place;

/// The `key: value` entries of a table's tokens, in order; a malformed entry is
/// reported to `errors` and skipped.
pub(super) fn entries(tokens: TokenStream, errors: &mut Vec<syn::Error>) -> Vec<Entry<Place>> {
    let mut entries = Vec::new();
    for (tokens, comma) in split(tokens) {
        let mut tokens = tokens.into_iter();
        let key = match tokens.next() {
            Some(TokenTree::Ident(key)) => key,
            Some(other) => {
                let message = format!("expected a field `name: value`, found `{other}`");
                errors.push(syn::Error::new(other.span(), message));
                continue;
            }
            None => {
                if let Some(comma) = comma {
                    let message = "expected a field `name: value` before this `,`";
                    errors.push(syn::Error::new(comma, message));
                }
                continue;
            }
        };
        let colon = match tokens.next() {
            Some(TokenTree::Punct(colon)) if colon.as_char() == ':' => colon.span(),
            other => {
                let at = other.as_ref().map_or(key.span(), TokenTree::span);
                let message = format!("expected `:` after `{key}`; write `{key}: value`");
                errors.push(syn::Error::new(at, message));
                continue;
            }
        };
        let rest: Vec<TokenTree> = tokens.collect();
        if rest.is_empty() {
            let message = format!("expected a value after `{key}:`");
            errors.push(syn::Error::new(colon, message));
            continue;
        }
        let value = value(rest, errors);
        entries.push(Entry {
            key: key.unraw().to_string(),
            key_at: Place::at(key.span()),
            value,
        });
    }
    entries
}

/// The value written as `tokens` (not empty).
fn value(tokens: Vec<TokenTree>, errors: &mut Vec<syn::Error>) -> Value<Place> {
    let tokens = transparent(tokens);
    match tokens.as_slice() {
        [TokenTree::Group(group)] if group.delimiter() == Delimiter::Bracket => {
            let mut items = Vec::new();
            for (item, comma) in split(group.stream()) {
                match (item.is_empty(), comma) {
                    (false, _) => items.push(value(item, errors)),
                    (true, Some(comma)) => {
                        let message = "expected a value before this `,`";
                        errors.push(syn::Error::new(comma, message));
                    }
                    (true, None) => {}
                }
            }
            Value {
                kind: Kind::List(items),
                at: Place::at(group.span()),
            }
        }
        [TokenTree::Group(group)] if group.delimiter() == Delimiter::Brace => Value {
            kind: Kind::Table(entries(group.stream(), errors)),
            at: Place::at(group.span()),
        },
        _ => scalar(&tokens),
    }
}

/// A number, string, word, or anything else, from tokens other than one `[…]` or `{…}`.
fn scalar(tokens: &[TokenTree]) -> Value<Place> {
    let first = tokens.first().map_or_else(Span::call_site, TokenTree::span);
    let last = tokens.last().map_or(first, TokenTree::span);
    let at = Place { first, last };
    let written = tokens.iter().cloned().collect::<TokenStream>().to_string();
    let other = |found: String| Value {
        kind: Kind::Other(found),
        at,
    };
    let (sign, unsigned) = match tokens {
        [TokenTree::Punct(minus), rest @ ..] if minus.as_char() == '-' => (-1.0, rest),
        _ => (1.0, tokens),
    };
    if let [TokenTree::Literal(literal)] = unsigned {
        let number = match Lit::new(literal.clone()) {
            Lit::Str(text) if sign > 0.0 => {
                return Value {
                    kind: Kind::Text(text.value()),
                    at: Place::at(text.span()),
                };
            }
            Lit::Int(n) if n.suffix().is_empty() => n.base10_parse::<f64>().ok(),
            Lit::Float(x) if x.suffix().is_empty() => x.base10_parse::<f64>().ok(),
            Lit::Int(_) | Lit::Float(_) => {
                return other(format!(
                    "`{written}` (write the number without a type suffix)"
                ));
            }
            _ => None,
        };
        return match number {
            // A negative number's place runs from its `-` through its digits.
            Some(value) => Value {
                kind: Kind::Number {
                    value: sign * value,
                    written: if sign < 0.0 {
                        format!("-{literal}")
                    } else {
                        literal.to_string()
                    },
                },
                at,
            },
            None => other(format!("`{written}`")),
        };
    }
    let Some((text, last)) = path(unsigned) else {
        return other(format!("`{written}`"));
    };
    let constant = (text.trim_start_matches("::"))
        .trim_start_matches("core::")
        .trim_start_matches("std::");
    let value = match constant {
        "nan" | "f64::NAN" => f64::NAN,
        "inf" | "f64::INFINITY" => f64::INFINITY,
        "f64::NEG_INFINITY" => f64::NEG_INFINITY,
        _ if sign > 0.0 => {
            return Value {
                kind: Kind::Word(text),
                at: Place::at(last),
            };
        }
        _ => return other(format!("`{written}`")),
    };
    let value = sign * value;
    let written = match value {
        x if x.is_nan() => "nan",
        x if x > 0.0 => "inf",
        _ => "-inf",
    };
    Value {
        kind: Kind::Number {
            value,
            written: written.to_owned(),
        },
        at: Place { first, last },
    }
}

/// `a::b::c` (or `::a::b`) as text, with the span of its last identifier, when `tokens`
/// are exactly such a path.
fn path(tokens: &[TokenTree]) -> Option<(String, Span)> {
    let mut text = String::new();
    let mut rest = tokens;
    if let Some(tail) = double_colon(rest) {
        text.push_str("::");
        rest = tail;
    }
    loop {
        let [TokenTree::Ident(ident), tail @ ..] = rest else {
            return None;
        };
        text.push_str(&ident.to_string());
        if tail.is_empty() {
            return Some((text, ident.span()));
        }
        rest = double_colon(tail)?;
        text.push_str("::");
    }
}

/// What follows a leading `::` in `tokens`.
fn double_colon(tokens: &[TokenTree]) -> Option<&[TokenTree]> {
    match tokens {
        [TokenTree::Punct(a), TokenTree::Punct(b), tail @ ..]
            if a.as_char() == ':' && b.as_char() == ':' =>
        {
            Some(tail)
        }
        _ => None,
    }
}

/// `tokens` with a lone invisible group (a `macro_rules!` fragment) opened up.
fn transparent(tokens: Vec<TokenTree>) -> Vec<TokenTree> {
    match tokens.as_slice() {
        [TokenTree::Group(group)] if group.delimiter() == Delimiter::None => {
            transparent(group.stream().into_iter().collect())
        }
        _ => tokens,
    }
}

/// `tokens` split at top-level commas: each piece with the span of the comma after it.
fn split(tokens: TokenStream) -> Vec<(Vec<TokenTree>, Option<Span>)> {
    let mut pieces = Vec::new();
    let mut piece = Vec::new();
    for token in tokens {
        match token {
            TokenTree::Punct(comma) if comma.as_char() == ',' => {
                pieces.push((std::mem::take(&mut piece), Some(comma.span())));
            }
            other => piece.push(other),
        }
    }
    if !piece.is_empty() {
        pieces.push((piece, None));
    }
    pieces
}
