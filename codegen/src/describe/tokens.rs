//! The `robot!` front end: the macro's tokens, read with syn into a [`RawArm`] of
//! `proc_macro2::Span`s, which [`validated`] checks with the shared
//! [`super::validate::validate`].
//!
//! # Grammar
//!
//! ```text
//! input  := attr* vis "struct" IDENT body
//! body   := "{" fields "}"                    the inline form
//!         | "=" STRING ";"?                   the file form: a TOML description
//! fields := (field ("," field)* ","?)?
//! field  := IDENT ":" value
//! value  := number | STRING | word | "[" (value ("," value)* ","?)? "]" | "{" fields "}"
//! number := "-"? (INTEGER | FLOAT)            unsuffixed; or nan, inf, f64::NAN,
//!                                             f64::INFINITY, f64::NEG_INFINITY
//! word   := IDENT ("::" IDENT)*               e.g. free
//! ```
//!
//! The inline form takes the fields of a TOML description (see [`describe`](super)) with
//! `:` for `=`, `{ … }` for a table and `links: [{ … }, …]` for the `[[link]]` tables:
//!
//! ```text
//! summary     optional string; without it, the first paragraph of the doc comment
//!             (its lines trimmed and joined by spaces), if any
//! convention  string, "dh-paul"
//! gravity_up  [x, y, z]
//! links       [{ a, d, alpha, offset, mass, com, inertia: { ixx, … }, limits, friction }, …]
//! ```
//!
//! The struct's name is the arm's `name`, so there is no `name` field. Angles (`alpha`,
//! `offset`, the limits) are numbers of radians or strings in the exact syntax (`"-pi/2"`,
//! `"90deg"`), as in TOML; `limits` is `free` (or `"free"`) or `[lower, upper]`. Integers
//! are accepted wherever a number is; `nan` and the infinities are read, and then
//! rejected by validation with the TOML's message.
//!
//! Like the TOML reader, this front end reports every key and type error together (a
//! malformed field does not hide the next one), and validation runs only when it found
//! none. Because the list of links is called `links` here, not `link`, this front end
//! reports a missing or empty `links` itself, in its own words.

mod value;

use proc_macro2::{Delimiter, Punct, Spacing, Span, TokenStream, TokenTree};
use syn::ext::IdentExt;
use syn::parse::{ParseStream, Parser};
use syn::{Attribute, Ident, Lit, LitStr, Token, Visibility};

pub use super::read::INLINE_KEYS;

use self::value::entries;
use super::declaration::Declaration;
use super::raw::{Located, RawArm};
use super::tree::Syntax;
use super::validate::{Validated, validate};

/// Where a value of `robot!`'s tokens is: the span of its first token and of its last.
/// An error there covers both, as `syn::Error::new_spanned` marks tokens — so the error of
/// a negative number covers its `-` and its digits; on stable, a proc macro cannot join
/// two spans into one.
#[derive(Clone, Copy, Debug)]
pub struct Place {
    /// The first token's span.
    pub first: Span,
    /// The last token's span.
    pub last: Span,
}

impl Place {
    /// The place of one token.
    pub fn at(span: Span) -> Place {
        Place {
            first: span,
            last: span,
        }
    }

    /// An error from the first token through the last.
    pub fn error(self, message: impl std::fmt::Display) -> syn::Error {
        let token = |span| {
            let mut punct = Punct::new('-', Spacing::Alone);
            punct.set_span(span);
            TokenTree::Punct(punct)
        };
        let tokens: TokenStream = [token(self.first), token(self.last)].into_iter().collect();
        syn::Error::new_spanned(tokens, message)
    }
}

/// A `robot!` input whose declaration could be read.
pub struct Declared {
    /// The attributes, visibility and name of the struct to emit (also for a stub).
    pub declaration: Declaration,
    /// Where the description is, or every syntax, key and type error in it.
    pub source: syn::Result<Source>,
}

/// Where a `robot!` input's description is.
pub enum Source {
    /// The inline form, read but not yet validated.
    Inline(Box<RawArm<Place>>),
    /// The file form: the path literal as written.
    File(LitStr),
}

/// The deepest nesting of brackets, braces and parentheses `robot!` reads. A description
/// nests four levels (the body, `links`, a link, its `inertia`); syn reads groups
/// recursively, so far deeper input would overflow the stack rather than be answered.
pub const MAX_NESTING: usize = 32;

/// The first group nested deeper than [`MAX_NESTING`], found without recursion.
fn too_deep(input: &TokenStream) -> Option<Span> {
    let mut open = vec![input.clone().into_iter()];
    while let Some(tokens) = open.last_mut() {
        match tokens.next() {
            Some(TokenTree::Group(group)) if open.len() > MAX_NESTING => return Some(group.span()),
            Some(TokenTree::Group(group)) => open.push(group.stream().into_iter()),
            Some(_) => {}
            None => {
                open.pop();
            }
        }
    }
    None
}

/// Reads a `robot!` input. `Err` only when not even `attr* vis struct IDENT` could be
/// read (or the input nests deeper than [`MAX_NESTING`]); errors after the name are in
/// [`Declared::source`].
pub fn parse(input: TokenStream) -> syn::Result<Declared> {
    if let Some(span) = too_deep(&input) {
        let message = format!(
            "the description nests deeper than {MAX_NESTING} levels of brackets; a robot \
             description needs four"
        );
        return Err(syn::Error::new(span, message));
    }
    let parser = |stream: ParseStream<'_>| -> syn::Result<Declared> {
        let attrs = stream.call(Attribute::parse_outer)?;
        let vis: Visibility = stream.parse()?;
        stream.parse::<Token![struct]>()?;
        let name: Ident = stream.parse()?;
        let source = body(stream, &attrs, &name);
        // Whatever `body` left after an error, so that the declaration survives.
        let _rest: TokenStream = stream.parse()?;
        let declaration = Declaration { attrs, vis, name };
        Ok(Declared {
            declaration,
            source,
        })
    };
    parser.parse2(input)
}

/// Validates an inline description; each problem becomes a [`syn::Error`] at its token,
/// all of them combined.
pub fn validated(raw: &RawArm<Place>) -> syn::Result<Validated<Place>> {
    validate(raw).map_err(|problems| {
        let errors = (problems.into_iter()).map(|p| p.at.error(p.message));
        combine(errors).unwrap_or_else(|| internal(raw.at.first))
    })
}

/// All of `errors` as one (`None` when there are none).
pub fn combine(errors: impl IntoIterator<Item = syn::Error>) -> Option<syn::Error> {
    errors.into_iter().reduce(|mut all, error| {
        all.combine(error);
        all
    })
}

const EXPECTED_BODY: &str = "expected the arm's fields `{ convention: …, gravity_up: …, \
     links: […] }`, or `= \"path/to/arm.toml\"` naming a TOML description";

const EXPECTED_PATH: &str = "expected the path of a TOML description, relative to the \
     crate's Cargo.toml, e.g. \"robots/arm.toml\"";

/// The part after the struct's name.
fn body(stream: ParseStream<'_>, attrs: &[Attribute], name: &Ident) -> syn::Result<Source> {
    if stream.peek(Token![=]) {
        stream.parse::<Token![=]>()?;
        let path = (stream.parse::<LitStr>())
            .map_err(|error| syn::Error::new(error.span(), EXPECTED_PATH))?;
        stream.parse::<Option<Token![;]>>()?;
        return trailing(stream, "the path").map(|()| Source::File(path));
    }
    let group = match stream.parse::<TokenTree>() {
        Ok(TokenTree::Group(group)) if group.delimiter() == Delimiter::Brace => group,
        Ok(other) => return Err(syn::Error::new(other.span(), EXPECTED_BODY)),
        Err(_) => return Err(syn::Error::new(name.span(), EXPECTED_BODY)),
    };
    let mut errors = Vec::new();
    let entries = entries(group.stream(), &mut errors);
    let read = super::read::arm(&entries, Place::at(name.span()), Syntax::Tokens);
    let trailing = trailing(stream, "the closing `}`").err();
    match read {
        Ok(mut arm) if errors.is_empty() && trailing.is_none() => {
            arm.name = Some(Located::new(
                name.unraw().to_string(),
                Place::at(name.span()),
            ));
            arm.summary = arm.summary.or_else(|| doc_summary(attrs));
            Ok(Source::Inline(Box::new(arm)))
        }
        read => {
            let problems = read.err().unwrap_or_default().into_iter();
            let problems = problems.map(|p| p.at.error(p.message));
            let all = errors.into_iter().chain(problems).chain(trailing);
            Err(combine(all).unwrap_or_else(|| internal(name.span())))
        }
    }
}

/// The error for a rejection that came with no message (a bug; never expected).
fn internal(at: Span) -> syn::Error {
    let message = "the description was rejected without a message (a bug in swingarm-codegen)";
    syn::Error::new(at, message)
}

/// An error at anything left after `what`.
fn trailing(stream: ParseStream<'_>, what: &str) -> syn::Result<()> {
    if stream.is_empty() {
        return Ok(());
    }
    let message = format!("unexpected tokens after {what}; one `robot!` declares one arm");
    Err(syn::Error::new(stream.span(), message))
}

/// The first paragraph of the doc comment, its lines trimmed and joined by spaces.
fn doc_summary(attrs: &[Attribute]) -> Option<Located<String, Place>> {
    let mut lines: Vec<String> = Vec::new();
    let mut at = None;
    let docs = attrs.iter().filter_map(|attr| match &attr.meta {
        syn::Meta::NameValue(meta) if meta.path.is_ident("doc") => match &meta.value {
            syn::Expr::Lit(syn::ExprLit {
                lit: Lit::Str(text),
                ..
            }) => Some(text),
            _ => None,
        },
        _ => None,
    });
    'paragraph: for text in docs {
        at.get_or_insert(text.span());
        for line in text.value().split('\n').map(str::trim) {
            match (line.is_empty(), lines.is_empty()) {
                (true, true) => {}
                (true, false) => break 'paragraph,
                (false, _) => lines.push(line.to_owned()),
            }
        }
    }
    let at = at?;
    (!lines.is_empty()).then(|| Located::new(lines.join(" "), Place::at(at)))
}
