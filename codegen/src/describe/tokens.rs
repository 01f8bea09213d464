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

use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};
use syn::ext::IdentExt;
use syn::parse::{ParseStream, Parser};
use syn::{Attribute, Ident, Lit, LitStr, Token, Visibility};

use self::value::{Entry, Value, entries};
use super::declaration::Declaration;
use super::raw::{
    INERTIA_KEYS, LINK_KEYS, Located, RawAngle, RawArm, RawInertia, RawLimits, RawLink,
};
use super::validate::{Validated, validate};

/// The fields the inline form allows at its top level, in documentation order.
pub const INLINE_KEYS: &[&str] = &["summary", "convention", "gravity_up", "links"];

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
    Inline(Box<RawArm<Span>>),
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
pub fn validated(raw: &RawArm<Span>) -> syn::Result<Validated<Span>> {
    validate(raw).map_err(|problems| {
        let errors = (problems.into_iter()).map(|p| syn::Error::new(p.at, p.message));
        combine(errors).unwrap_or_else(|| {
            let message =
                "the description was rejected without a message (a bug in swingarm-codegen)";
            syn::Error::new(raw.at, message)
        })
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
    let mut reader = Reader { errors };
    let arm = reader.arm(attrs, name, entries);
    let trailing = trailing(stream, "the closing `}`");
    match combine(reader.errors.into_iter().chain(trailing.err())) {
        Some(errors) => Err(errors),
        None => Ok(Source::Inline(Box::new(arm))),
    }
}

/// An error at anything left after `what`.
fn trailing(stream: ParseStream<'_>, what: &str) -> syn::Result<()> {
    if stream.is_empty() {
        return Ok(());
    }
    let message = format!("unexpected tokens after {what}; one `robot!` declares one arm");
    Err(syn::Error::new(stream.span(), message))
}

/// Maps values onto the fields of a [`RawArm`], collecting key and type errors.
struct Reader {
    errors: Vec<syn::Error>,
}

impl Reader {
    fn error(&mut self, at: Span, message: String) {
        self.errors.push(syn::Error::new(at, message));
    }

    fn arm(&mut self, attrs: &[Attribute], name: &Ident, entries: Vec<Entry>) -> RawArm<Span> {
        let fields = self.fields(&entries, INLINE_KEYS, "", " at the top level");
        let string =
            |reader: &mut Reader, key: &str| (fields.get(key)).and_then(|v| reader.string(v, key));
        let summary = string(self, "summary").or_else(|| doc_summary(attrs));
        let gravity_up = fields.get("gravity_up");
        RawArm {
            at: name.span(),
            name: Some(Located::new(name.unraw().to_string(), name.span())),
            summary,
            convention: string(self, "convention"),
            gravity_up: gravity_up.and_then(|v| self.numbers(v, "", "gravity_up")),
            links: self.links(fields.get("links"), name.span()),
            urdf: None,
        }
    }

    fn links(
        &mut self,
        value: Option<&Value>,
        arm: Span,
    ) -> Option<Located<Vec<RawLink<Span>>, Span>> {
        let example = "`links: [{ a: …, d: …, alpha: …, mass: …, com: […], limits: … }, …]`";
        let Some(value) = value else {
            let message =
                format!("missing required field `links` (the links, base to hand: {example})");
            self.error(arm, message);
            return None;
        };
        let Value::List { items, at } = value else {
            let found = value.found();
            let message = format!("`links` must be a list of links, {example}, found {found}");
            self.error(value.at(), message);
            return None;
        };
        if items.is_empty() {
            let message = format!("`links` is empty; write at least one link: {example}");
            self.error(*at, message);
            return None;
        }
        let mut links = Vec::new();
        for (i, item) in items.iter().enumerate() {
            let ctx = format!("link {}: ", i + 1);
            match item {
                Value::Table { entries, at } => links.push(self.link(entries, *at, &ctx)),
                other => {
                    let found = other.found();
                    let message =
                        format!("{ctx}a link must be a table {{ a: …, d: …, … }}, found {found}");
                    self.error(other.at(), message);
                }
            }
        }
        Some(Located::new(links, *at))
    }

    fn link(&mut self, entries: &[Entry], at: Span, ctx: &str) -> RawLink<Span> {
        let fields = self.fields(entries, LINK_KEYS, ctx, "");
        let number = |reader: &mut Reader, key: &str, hint: &str| {
            let label = format!("`{key}`");
            (fields.get(key)).and_then(|v| reader.number(v, ctx, &label, hint))
        };
        let angle = |reader: &mut Reader, key: &str| {
            (fields.get(key)).and_then(|v| reader.angle(v, ctx, &format!("`{key}`")))
        };
        RawLink {
            a: number(self, "a", "link length a_i in m"),
            d: number(self, "d", "link offset d_i in m"),
            alpha: angle(self, "alpha"),
            offset: angle(self, "offset"),
            mass: number(self, "mass", "kg, >= 0"),
            com: fields.get("com").and_then(|v| self.numbers(v, ctx, "com")),
            inertia: fields.get("inertia").and_then(|v| self.inertia(v, ctx)),
            limits: fields.get("limits").and_then(|v| self.limits(v, ctx)),
            friction: number(self, "friction", "viscous friction V_ii, N·m·s/rad, >= 0"),
            at,
        }
    }

    fn inertia(&mut self, value: &Value, ctx: &str) -> Option<RawInertia<Span>> {
        let Value::Table { entries, at } = value else {
            let found = value.found();
            let message = format!(
                "{ctx}`inertia` must be a table such as {{ ixx: 0.0, iyy: 0.8, izz: 0.8 }}, \
                 found {found}"
            );
            self.error(value.at(), message);
            return None;
        };
        let fields = self.fields(entries, INERTIA_KEYS, ctx, " in `inertia`");
        let mut component = |key: &str| {
            let label = format!("`{key}` of `inertia`");
            (fields.get(key)).and_then(|v| self.number(v, ctx, &label, "kg·m²"))
        };
        Some(RawInertia {
            ixx: component("ixx"),
            iyy: component("iyy"),
            izz: component("izz"),
            ixy: component("ixy"),
            ixz: component("ixz"),
            iyz: component("iyz"),
            at: *at,
        })
    }

    fn limits(&mut self, value: &Value, ctx: &str) -> Option<Located<RawLimits<Span>, Span>> {
        let limits = match value {
            Value::Word { text, .. } => RawLimits::Word(text.clone()),
            Value::Str(text) => RawLimits::Word(text.value()),
            Value::List { items, .. } => {
                let list = items.iter().enumerate().map(|(i, item)| {
                    let label = format!("element {} of `limits`", i + 1);
                    self.angle(item, ctx, &label)
                });
                // Collect first, so that every element is checked.
                let list = list.collect::<Vec<_>>();
                RawLimits::List(list.into_iter().collect::<Option<Vec<_>>>()?)
            }
            other => {
                let found = other.found();
                let message = format!(
                    "{ctx}`limits` must be `free` or [lower, upper], e.g. [\"-pi\", \"pi\"], \
                     found {found}"
                );
                self.error(other.at(), message);
                return None;
            }
        };
        Some(Located::new(limits, value.at()))
    }

    fn string(&mut self, value: &Value, key: &str) -> Option<Located<String, Span>> {
        if let Value::Str(text) = value {
            return Some(Located::new(text.value(), text.span()));
        }
        let found = value.found();
        let message = format!("`{key}` must be a string, found {found}");
        self.error(value.at(), message);
        None
    }

    /// A list of numbers (its length is checked by validation).
    fn numbers(
        &mut self,
        value: &Value,
        ctx: &str,
        key: &str,
    ) -> Option<Located<Vec<Located<f64, Span>>, Span>> {
        let Value::List { items, at } = value else {
            let found = value.found();
            let message =
                format!("{ctx}`{key}` must be a list [x, y, z] of numbers, found {found}");
            self.error(value.at(), message);
            return None;
        };
        let components = items.iter().enumerate().map(|(i, item)| {
            let label = format!("component {} of `{key}`", i + 1);
            self.number(item, ctx, &label, "a number")
        });
        let components = components.collect::<Vec<_>>();
        let components = components.into_iter().collect::<Option<Vec<_>>>()?;
        Some(Located::new(components, *at))
    }

    fn number(
        &mut self,
        value: &Value,
        ctx: &str,
        label: &str,
        hint: &str,
    ) -> Option<Located<f64, Span>> {
        if let Value::Number { value, at, .. } = value {
            return Some(Located::new(*value, *at));
        }
        let found = value.found();
        let hint = if hint == "a number" {
            String::new()
        } else {
            format!(" ({hint})")
        };
        let message = format!("{ctx}{label} must be a number{hint}, found {found}");
        self.error(value.at(), message);
        None
    }

    fn angle(&mut self, value: &Value, ctx: &str, label: &str) -> Option<Located<RawAngle, Span>> {
        let angle = match value {
            Value::Number { value, .. } => RawAngle::Number(*value),
            Value::Str(text) => RawAngle::Text(text.value()),
            other => {
                let found = other.found();
                let message = format!(
                    "{ctx}{label} must be an angle: a number of radians or a string such as \
                     \"pi/2\", \"-3pi/4\" or \"90deg\", found {found}"
                );
                self.error(other.at(), message);
                return None;
            }
        };
        Some(Located::new(angle, value.at()))
    }

    /// The allowed entries of a table, each once; reports unknown and repeated keys.
    /// `place` is e.g. " in `inertia`".
    fn fields<'a>(
        &mut self,
        entries: &'a [Entry],
        allowed: &[&str],
        ctx: &str,
        place: &str,
    ) -> Fields<'a> {
        let mut fields = Fields(Vec::new());
        for entry in entries {
            let key = entry.key.unraw().to_string();
            let message = if fields.get(&key).is_some() {
                format!("{ctx}duplicate field `{key}`{place}; give each field once")
            } else if allowed.contains(&key.as_str()) {
                fields.0.push((key, &entry.value));
                continue;
            } else {
                unknown_field(&key, allowed, ctx, place)
            };
            self.error(entry.key.span(), message);
        }
        fields
    }
}

/// The fields of one table that are allowed, each once, in order.
struct Fields<'a>(Vec<(String, &'a Value)>);

impl<'a> Fields<'a> {
    fn get(&self, key: &str) -> Option<&'a Value> {
        self.0
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, value)| *value)
    }
}

/// The message for `key`, not in `allowed`; as the TOML reader words it.
fn unknown_field(key: &str, allowed: &[&str], ctx: &str, place: &str) -> String {
    if key == "name" && allowed == INLINE_KEYS {
        return "`name` is not a field of `robot!`: the struct's name is the arm's name; \
                remove this field"
            .to_owned();
    }
    super::raw::unknown_field(key, allowed, ctx, place)
}

/// The first paragraph of the doc comment, its lines trimmed and joined by spaces.
fn doc_summary(attrs: &[Attribute]) -> Option<Located<String, Span>> {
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
    (!lines.is_empty()).then(|| Located::new(lines.join(" "), at))
}
