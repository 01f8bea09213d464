//! The TOML front end: walks toml's spanned document tree into a [`RawArm`] of byte spans.
//!
//! It checks what the file's syntax decides (TOML syntax, known keys, value types) and
//! reports every such problem in the file; what the values mean is left to
//! [`validate`](super::validate). The tree is `toml::de::DeTable` rather than serde
//! structs so that all type errors are reported together, each naming its field.

use std::ops::Range;

use ::toml::Spanned;
use ::toml::de::{DeTable, DeValue};

use super::raw::{
    ARM_KEYS, INERTIA_KEYS, LINK_KEYS, LimitOverride, Located, RawAngle, RawArm, RawInertia,
    RawLimits, RawLink, RawUrdf, URDF_KEYS,
};
use super::validate::Problem;
use crate::diagnostic::Severity;

/// A byte range of the file.
pub type Span = Range<usize>;

type Value<'i> = Spanned<DeValue<'i>>;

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
    let mut reader = Reader {
        problems: Vec::new(),
    };
    let arm = reader.arm(document.get_ref());
    if reader.problems.is_empty() {
        Ok(arm)
    } else {
        Err(reader.problems)
    }
}

/// Collects key and type errors while reading.
struct Reader {
    problems: Vec<Problem<Span>>,
}

impl Reader {
    fn error(&mut self, at: Span, message: String) {
        self.problems.push(Problem {
            at,
            severity: Severity::Error,
            message,
        });
    }

    /// Reports every key of `table` not in `allowed`; `place` is e.g. " in `inertia`".
    fn known_keys(&mut self, table: &DeTable<'_>, allowed: &[&str], ctx: &str, place: &str) {
        for key in table.keys() {
            let name = key.get_ref().as_ref();
            if allowed.contains(&name) {
                continue;
            }
            self.error(
                key.span(),
                super::raw::unknown_field(name, allowed, ctx, place),
            );
        }
    }

    fn arm(&mut self, table: &DeTable<'_>) -> RawArm<Span> {
        let string =
            |reader: &mut Reader, key: &str| get(table, key).and_then(|v| reader.string(v, key));
        let urdf = get(table, "urdf").and_then(|path| {
            self.known_keys(
                table,
                URDF_KEYS,
                "",
                " in a description that points to a URDF",
            );
            Some(RawUrdf {
                path: self.string(path, "urdf")?,
                base: string(self, "base"),
                tip: string(self, "tip"),
                limits: get(table, "limits").map_or_else(Vec::new, |v| self.limit_overrides(v)),
            })
        });
        if !table.contains_key("urdf") {
            self.known_keys(table, ARM_KEYS, "", " at the top level");
        }
        RawArm {
            at: 0..0,
            name: string(self, "name"),
            summary: string(self, "summary"),
            convention: string(self, "convention"),
            gravity_up: get(table, "gravity_up").and_then(|v| self.numbers(v, "", "gravity_up")),
            links: get(table, "link").and_then(|v| self.links(v)),
            urdf,
        }
    }

    /// `limits = { joint = [lower, upper] or "free", … }` beside `urdf`.
    fn limit_overrides(&mut self, value: &Value<'_>) -> Vec<LimitOverride<Span>> {
        let DeValue::Table(table) = value.get_ref() else {
            let found = describe(value.get_ref());
            let message = format!(
                "`limits` must be a table of URDF joint names, e.g. {{ joint1 = [\"-pi/2\", \
                 \"pi/2\"], joint7 = \"free\" }}, found {found}"
            );
            self.error(value.span(), message);
            return Vec::new();
        };
        let mut overrides = Vec::new();
        for (key, limits) in table.iter() {
            let name = key.get_ref().to_string();
            let ctx = format!("joint {name:?}: ");
            if let Some(limits) = self.limits(limits, &ctx) {
                overrides.push((Located::new(name, key.span()), limits));
            }
        }
        overrides
    }

    fn links(&mut self, value: &Value<'_>) -> Option<Located<Vec<RawLink<Span>>, Span>> {
        let DeValue::Array(array) = value.get_ref() else {
            let found = describe(value.get_ref());
            let message = format!(
                "`link` must be an array of tables, found {found}; write each link as a \
                 [[link]] table (double brackets), base to hand"
            );
            self.error(value.span(), message);
            return None;
        };
        let mut links = Vec::new();
        for (i, element) in array.iter().enumerate() {
            let ctx = format!("link {}: ", i + 1);
            match element.get_ref() {
                DeValue::Table(table) => links.push(self.link(table, element.span(), &ctx)),
                other => {
                    let found = describe(other);
                    self.error(
                        element.span(),
                        format!("{ctx}a link must be a table, found {found}"),
                    );
                }
            }
        }
        Some(Located::new(links, value.span()))
    }

    fn link(&mut self, table: &DeTable<'_>, at: Span, ctx: &str) -> RawLink<Span> {
        self.known_keys(table, LINK_KEYS, ctx, "");
        let number = |reader: &mut Reader, key: &str, hint: &str| {
            get(table, key).and_then(|v| reader.number(v, ctx, &format!("`{key}`"), hint))
        };
        let angle = |reader: &mut Reader, key: &str| {
            get(table, key).and_then(|v| reader.angle(v, ctx, &format!("`{key}`")))
        };
        RawLink {
            a: number(self, "a", "link length a_i in m"),
            d: number(self, "d", "link offset d_i in m"),
            alpha: angle(self, "alpha"),
            offset: angle(self, "offset"),
            mass: number(self, "mass", "kg, >= 0"),
            com: get(table, "com").and_then(|v| self.numbers(v, ctx, "com")),
            inertia: get(table, "inertia").and_then(|v| self.inertia(v, ctx)),
            limits: get(table, "limits").and_then(|v| self.limits(v, ctx)),
            friction: number(self, "friction", "viscous friction V_ii, N·m·s/rad, >= 0"),
            at,
        }
    }

    fn inertia(&mut self, value: &Value<'_>, ctx: &str) -> Option<RawInertia<Span>> {
        let DeValue::Table(table) = value.get_ref() else {
            let found = describe(value.get_ref());
            let message = format!(
                "{ctx}`inertia` must be a table such as {{ ixx = 0.0, iyy = 0.8, izz = 0.8 }}, \
                 found {found}"
            );
            self.error(value.span(), message);
            return None;
        };
        self.known_keys(table, INERTIA_KEYS, ctx, " in `inertia`");
        let mut component = |key: &str| {
            let label = format!("`{key}` of `inertia`");
            get(table, key).and_then(|v| self.number(v, ctx, &label, "kg·m²"))
        };
        Some(RawInertia {
            ixx: component("ixx"),
            iyy: component("iyy"),
            izz: component("izz"),
            ixy: component("ixy"),
            ixz: component("ixz"),
            iyz: component("iyz"),
            at: value.span(),
        })
    }

    fn limits(&mut self, value: &Value<'_>, ctx: &str) -> Option<Located<RawLimits<Span>, Span>> {
        let limits = match value.get_ref() {
            DeValue::String(word) => RawLimits::Word(word.to_string()),
            DeValue::Array(array) => {
                let list = array.iter().enumerate().map(|(i, element)| {
                    let label = format!("element {} of `limits`", i + 1);
                    self.angle(element, ctx, &label)
                });
                // Collect first, so that every element is checked.
                let list = list.collect::<Vec<_>>();
                RawLimits::List(list.into_iter().collect::<Option<Vec<_>>>()?)
            }
            other => {
                let found = describe(other);
                let message = format!(
                    "{ctx}`limits` must be \"free\" or [lower, upper], e.g. [\"-pi\", \"pi\"], \
                     found {found}"
                );
                self.error(value.span(), message);
                return None;
            }
        };
        Some(Located::new(limits, value.span()))
    }

    fn string(&mut self, value: &Value<'_>, key: &str) -> Option<Located<String, Span>> {
        if let DeValue::String(text) = value.get_ref() {
            return Some(Located::new(text.to_string(), value.span()));
        }
        let found = describe(value.get_ref());
        self.error(
            value.span(),
            format!("`{key}` must be a string, found {found}"),
        );
        None
    }

    /// An array of numbers (its length is checked by validation).
    fn numbers(
        &mut self,
        value: &Value<'_>,
        ctx: &str,
        key: &str,
    ) -> Option<Located<Vec<Located<f64, Span>>, Span>> {
        let DeValue::Array(array) = value.get_ref() else {
            let found = describe(value.get_ref());
            let message =
                format!("{ctx}`{key}` must be an array [x, y, z] of numbers, found {found}");
            self.error(value.span(), message);
            return None;
        };
        let components = array.iter().enumerate().map(|(i, element)| {
            let label = format!("component {} of `{key}`", i + 1);
            self.number(element, ctx, &label, "a number")
        });
        let components = components
            .collect::<Vec<_>>()
            .into_iter()
            .collect::<Option<Vec<_>>>()?;
        Some(Located::new(components, value.span()))
    }

    fn number(
        &mut self,
        value: &Value<'_>,
        ctx: &str,
        label: &str,
        hint: &str,
    ) -> Option<Located<f64, Span>> {
        if let Some(x) = as_number(value.get_ref()) {
            return Some(Located::new(x, value.span()));
        }
        let found = describe(value.get_ref());
        let hint = if hint == "a number" {
            String::new()
        } else {
            format!(" ({hint})")
        };
        self.error(
            value.span(),
            format!("{ctx}{label} must be a number{hint}, found {found}"),
        );
        None
    }

    fn angle(
        &mut self,
        value: &Value<'_>,
        ctx: &str,
        label: &str,
    ) -> Option<Located<RawAngle, Span>> {
        let angle = match value.get_ref() {
            DeValue::String(text) => RawAngle::Text(text.to_string()),
            other => match as_number(other) {
                Some(x) => RawAngle::Number(x),
                None => {
                    let found = describe(other);
                    let message = format!(
                        "{ctx}{label} must be an angle: a number of radians or a string such as \
                         \"pi/2\", \"-3pi/4\" or \"90deg\", found {found}"
                    );
                    self.error(value.span(), message);
                    return None;
                }
            },
        };
        Some(Located::new(angle, value.span()))
    }
}

fn get<'a, 'i>(table: &'a DeTable<'i>, key: &str) -> Option<&'a Value<'i>> {
    table.get(key)
}

/// A TOML integer or float as `f64` (integers are accepted wherever a float is).
fn as_number(value: &DeValue<'_>) -> Option<f64> {
    match value {
        DeValue::Float(x) => x.as_str().parse().ok(),
        DeValue::Integer(n) => match i64::from_str_radix(n.as_str(), n.radix()) {
            Ok(n) => Some(n as f64),
            // Too large for i64: still a number, if a decimal one.
            Err(_) => (n.radix() == 10).then(|| n.as_str().parse().ok()).flatten(),
        },
        _ => None,
    }
}

/// How a message names a value the user wrote.
fn describe(value: &DeValue<'_>) -> String {
    match value {
        DeValue::String(text) => format!("the string {:?}", text.as_ref()),
        DeValue::Integer(n) => format!("the integer {n}"),
        DeValue::Float(x) => format!("the number {x}"),
        DeValue::Boolean(b) => format!("`{b}`"),
        DeValue::Datetime(when) => format!("the date-time {when}"),
        DeValue::Array(_) => "an array".to_owned(),
        DeValue::Table(_) => "a table".to_owned(),
    }
}
