//! The one reader: a located value [`tree`](super::tree) from either text front end into
//! a [`RawArm`], checking which keys exist and what type each value has, and reporting
//! every such problem in the words of the user's [`Syntax`].
//!
//! What the values mean is left to [`validate`](super::validate), which runs only when
//! this found nothing wrong.

use super::raw::{
    ARM_KEYS, INERTIA_KEYS, LINK_KEYS, LimitOverride, Located, PAYLOAD_KEYS, RawAngle, RawArm,
    RawInertia, RawLimits, RawLink, RawPayload, RawUrdf, URDF_KEYS,
};
use super::tree::{Entry, Kind, Syntax, Value, shortened};
use super::validate::Problem;
use crate::diagnostic::Severity;

/// The fields `robot!`'s inline form allows at its top level, in documentation order.
pub const INLINE_KEYS: &[&str] = &[
    "summary",
    "convention",
    "gravity_up",
    "links",
    "payload",
    "parameters",
    "warnings",
];

/// How `robot!` asks for its links.
const LINKS_EXAMPLE: &str = "`links: [{ a: …, d: …, alpha: …, mass: …, com: […], limits: … }, …]`";

/// Reads the top-level table `root` of a description written in `syntax`, which starts
/// at `at`; on any key or type error, all of them.
pub fn arm<L: Clone>(
    root: &[Entry<L>],
    at: L,
    syntax: Syntax,
) -> Result<RawArm<L>, Vec<Problem<L>>> {
    let mut reader = Reader {
        syntax,
        problems: Vec::new(),
    };
    let arm = reader.arm(root, at);
    if reader.problems.is_empty() {
        Ok(arm)
    } else {
        Err(reader.problems)
    }
}

/// Collects key and type errors while reading.
struct Reader<L> {
    syntax: Syntax,
    problems: Vec<Problem<L>>,
}

/// The allowed entries of one table, each once, in order.
struct Fields<'a, L>(Vec<&'a Entry<L>>);

impl<'a, L> Fields<'a, L> {
    fn get(&self, key: &str) -> Option<&'a Value<L>> {
        self.0.iter().find(|e| e.key == key).map(|e| &e.value)
    }
}

impl<L: Clone> Reader<L> {
    fn error(&mut self, at: &L, message: String) {
        self.problems.push(Problem {
            at: at.clone(),
            severity: Severity::Error,
            message,
        });
    }

    /// The entries of `entries` whose keys are in `allowed`, each once; reports unknown
    /// and repeated keys. `place` follows the key in messages, e.g. " in `inertia`".
    fn fields<'a>(
        &mut self,
        entries: &'a [Entry<L>],
        allowed: &[&str],
        ctx: &str,
        place: &str,
    ) -> Fields<'a, L> {
        let mut fields = Fields(Vec::new());
        for entry in entries {
            let key = entry.key.as_str();
            let message = if fields.get(key).is_some() {
                format!(
                    "{ctx}duplicate field `{}`{place}; give each field once",
                    shortened(key)
                )
            } else if allowed.contains(&key) {
                fields.0.push(entry);
                continue;
            } else if self.syntax == Syntax::Tokens && key == "name" && allowed == INLINE_KEYS {
                "`name` is not a field of `robot!`: the struct's name is the arm's name; \
                 remove this field"
                    .to_owned()
            } else {
                super::raw::unknown_field(key, allowed, ctx, place)
            };
            self.error(&entry.key_at, message);
        }
        fields
    }

    fn arm(&mut self, root: &[Entry<L>], at: L) -> RawArm<L> {
        let points = self.syntax == Syntax::Toml && root.iter().any(|e| e.key == "urdf");
        let (allowed, place) = match (self.syntax, points) {
            (Syntax::Toml, true) => (URDF_KEYS, " in a description that points to a URDF"),
            (Syntax::Toml, false) => (ARM_KEYS, " at the top level"),
            (Syntax::Tokens, _) => (INLINE_KEYS, " at the top level"),
        };
        let fields = self.fields(root, allowed, "", place);
        let string =
            |reader: &mut Self, key: &str| (fields.get(key)).and_then(|v| reader.string(v, key));
        RawArm {
            syntax: self.syntax,
            name: string(self, "name"),
            summary: string(self, "summary"),
            convention: string(self, "convention"),
            warnings: string(self, "warnings"),
            payload: fields.get("payload").and_then(|v| self.payload(v)),
            parameters: fields.get("parameters").and_then(|v| self.parameters(v)),
            gravity_up: (fields.get("gravity_up")).and_then(|v| self.numbers(v, "", "gravity_up")),
            links: match self.syntax {
                Syntax::Toml => fields.get("link").and_then(|v| self.links(v)),
                Syntax::Tokens => self.inline_links(fields.get("links"), &at),
            },
            urdf: fields.get("urdf").and_then(|path| {
                Some(RawUrdf {
                    path: self.string(path, "urdf")?,
                    base: string(self, "base"),
                    tip: string(self, "tip"),
                    limits: (fields.get("limits")).map_or_else(Vec::new, |v| self.overrides(v)),
                    snap: (fields.get("snap"))
                        .and_then(|v| self.number(v, "", "`snap`", "a tolerance in radians")),
                    held: (fields.get("held")).map_or_else(Vec::new, |v| self.strings(v, "held")),
                })
            }),
            at,
        }
    }

    /// `limits = { joint = [lower, upper] or "free", … }` beside `urdf`.
    fn overrides(&mut self, value: &Value<L>) -> Vec<LimitOverride<L>> {
        let Kind::Table(entries) = &value.kind else {
            let found = value.found(self.syntax);
            let message = format!(
                "`limits` must be a table of URDF joint names, e.g. {{ joint1 = [\"-pi/2\", \
                 \"pi/2\"], joint7 = \"free\" }}, found {found}"
            );
            self.error(&value.at, message);
            return Vec::new();
        };
        let mut overrides = Vec::new();
        for entry in entries {
            let ctx = format!("joint {:?}: ", shortened(&entry.key));
            if let Some(limits) = self.limits(&entry.value, &ctx) {
                overrides.push((
                    Located::new(entry.key.clone(), entry.key_at.clone()),
                    limits,
                ));
            }
        }
        overrides
    }

    /// TOML's `[[link]]` tables.
    fn links(&mut self, value: &Value<L>) -> Option<Located<Vec<RawLink<L>>, L>> {
        let Kind::List(items) = &value.kind else {
            let found = value.found(self.syntax);
            let message = format!(
                "`link` must be an array of tables, found {found}; write each link as a \
                 [[link]] table (double brackets), base to hand"
            );
            self.error(&value.at, message);
            return None;
        };
        Some(Located::new(self.each_link(items, ""), value.at.clone()))
    }

    /// `robot!`'s `links: [{ … }, …]`, which the reader also requires to be there and
    /// non-empty (its words name `links`, not TOML's `[[link]]`).
    fn inline_links(
        &mut self,
        value: Option<&Value<L>>,
        arm: &L,
    ) -> Option<Located<Vec<RawLink<L>>, L>> {
        let Some(value) = value else {
            let message = format!(
                "missing required field `links` (the links, base to hand: {LINKS_EXAMPLE})"
            );
            self.error(arm, message);
            return None;
        };
        let Kind::List(items) = &value.kind else {
            let found = value.found(self.syntax);
            let message =
                format!("`links` must be a list of links, {LINKS_EXAMPLE}, found {found}");
            self.error(&value.at, message);
            return None;
        };
        if items.is_empty() {
            let message = format!("`links` is empty; write at least one link: {LINKS_EXAMPLE}");
            self.error(&value.at, message);
            return None;
        }
        Some(Located::new(
            self.each_link(items, " { a: …, d: …, … }"),
            value.at.clone(),
        ))
    }

    /// The tables of a list of links; `example` follows "a link must be a table".
    fn each_link(&mut self, items: &[Value<L>], example: &str) -> Vec<RawLink<L>> {
        let mut links = Vec::new();
        for (i, item) in items.iter().enumerate() {
            let ctx = format!("link {}: ", i + 1);
            match &item.kind {
                Kind::Table(entries) => links.push(self.link(entries, &item.at, &ctx)),
                _ => {
                    let found = item.found(self.syntax);
                    let message = format!("{ctx}a link must be a table{example}, found {found}");
                    self.error(&item.at, message);
                }
            }
        }
        links
    }

    fn link(&mut self, entries: &[Entry<L>], at: &L, ctx: &str) -> RawLink<L> {
        let fields = self.fields(entries, LINK_KEYS, ctx, "");
        let number = |reader: &mut Self, key: &str, hint: &str| {
            let label = format!("`{key}`");
            (fields.get(key)).and_then(|v| reader.number(v, ctx, &label, hint))
        };
        let angle = |reader: &mut Self, key: &str| {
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
            at: at.clone(),
        }
    }

    /// `payload = { mass = …, com = […], inertia = { … } }`.
    fn payload(&mut self, value: &Value<L>) -> Option<RawPayload<L>> {
        let Kind::Table(entries) = &value.kind else {
            let found = value.found(self.syntax);
            let [mass, com] = [("mass", "2.0"), ("com", "[0.0, 0.0, 0.1]")]
                .map(|(key, value)| self.syntax.entry(key, value));
            let message = format!(
                "`payload` must be a table such as {{ {mass}, {com} }} (kg; m, in the hand \
                 frame), found {found}"
            );
            self.error(&value.at, message);
            return None;
        };
        let ctx = "payload: ";
        let fields = self.fields(entries, PAYLOAD_KEYS, ctx, " in `payload`");
        Some(RawPayload {
            mass: (fields.get("mass")).and_then(|v| self.number(v, ctx, "`mass`", "kg, >= 0")),
            com: (fields.get("com")).and_then(|v| self.numbers(v, ctx, "com")),
            inertia: (fields.get("inertia")).and_then(|v| self.inertia(v, ctx)),
            at: value.at.clone(),
        })
    }

    /// `parameters = ["link7_mass", "link7_com"]`.
    fn parameters(&mut self, value: &Value<L>) -> Option<Located<Vec<Located<String, L>>, L>> {
        let Kind::List(items) = &value.kind else {
            let found = value.found(self.syntax);
            let list = self.syntax.list();
            let message = format!(
                "`parameters` must be {list} of names such as [\"link7_mass\", \"link7_com\"], \
                 found {found}"
            );
            self.error(&value.at, message);
            return None;
        };
        let names = (items.iter())
            .map(|item| self.string(item, "parameters"))
            .collect::<Vec<_>>();
        let names = names.into_iter().collect::<Option<Vec<_>>>()?;
        Some(Located::new(names, value.at.clone()))
    }

    fn inertia(&mut self, value: &Value<L>, ctx: &str) -> Option<RawInertia<L>> {
        let Kind::Table(entries) = &value.kind else {
            let found = value.found(self.syntax);
            let [ixx, iyy, izz] = [("ixx", "0.0"), ("iyy", "0.8"), ("izz", "0.8")]
                .map(|(key, value)| self.syntax.entry(key, value));
            let message = format!(
                "{ctx}`inertia` must be a table such as {{ {ixx}, {iyy}, {izz} }}, found {found}"
            );
            self.error(&value.at, message);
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
            at: value.at.clone(),
        })
    }

    fn limits(&mut self, value: &Value<L>, ctx: &str) -> Option<Located<RawLimits<L>, L>> {
        let limits = match &value.kind {
            Kind::Text(word) | Kind::Word(word) => RawLimits::Word(word.clone()),
            Kind::List(items) => {
                let list = items.iter().enumerate().map(|(i, item)| {
                    let label = format!("element {} of `limits`", i + 1);
                    self.angle(item, ctx, &label)
                });
                // Collect first, so that every element is checked.
                let list = list.collect::<Vec<_>>();
                RawLimits::List(list.into_iter().collect::<Option<Vec<_>>>()?)
            }
            _ => {
                let found = value.found(self.syntax);
                let free = self.syntax.free();
                let message = format!(
                    "{ctx}`limits` must be {free} or [lower, upper], e.g. [\"-pi\", \"pi\"], \
                     found {found}"
                );
                self.error(&value.at, message);
                return None;
            }
        };
        Some(Located::new(limits, value.at.clone()))
    }

    /// A list of strings (joint names).
    fn strings(&mut self, value: &Value<L>, key: &str) -> Vec<Located<String, L>> {
        let Kind::List(items) = &value.kind else {
            let found = value.found(self.syntax);
            let message = format!(
                "`{key}` must be a list of joint names, e.g. [\"finger_joint1\"], found {found}"
            );
            self.error(&value.at, message);
            return Vec::new();
        };
        (items.iter())
            .filter_map(|item| self.string(item, key))
            .collect()
    }

    fn string(&mut self, value: &Value<L>, key: &str) -> Option<Located<String, L>> {
        if let Kind::Text(text) = &value.kind {
            return Some(Located::new(text.clone(), value.at.clone()));
        }
        let found = value.found(self.syntax);
        self.error(
            &value.at,
            format!("`{key}` must be a string, found {found}"),
        );
        None
    }

    /// A list of numbers (its length is checked by validation).
    fn numbers(
        &mut self,
        value: &Value<L>,
        ctx: &str,
        key: &str,
    ) -> Option<Located<Vec<Located<f64, L>>, L>> {
        let Kind::List(items) = &value.kind else {
            let found = value.found(self.syntax);
            let list = self.syntax.list();
            let message =
                format!("{ctx}`{key}` must be {list} [x, y, z] of numbers, found {found}");
            self.error(&value.at, message);
            return None;
        };
        let components = items.iter().enumerate().map(|(i, item)| {
            let label = format!("component {} of `{key}`", i + 1);
            self.number(item, ctx, &label, "a number")
        });
        let components = components.collect::<Vec<_>>();
        let components = components.into_iter().collect::<Option<Vec<_>>>()?;
        Some(Located::new(components, value.at.clone()))
    }

    fn number(
        &mut self,
        value: &Value<L>,
        ctx: &str,
        label: &str,
        hint: &str,
    ) -> Option<Located<f64, L>> {
        if let Some(x) = value.number() {
            if let Some(problem) = unrepresentable(value) {
                self.error(&value.at, format!("{ctx}{label} = {problem}"));
                return None;
            }
            return Some(Located::new(x, value.at.clone()));
        }
        let found = value.found(self.syntax);
        let hint = if hint == "a number" {
            String::new()
        } else {
            format!(" ({hint})")
        };
        let message = format!("{ctx}{label} must be a number{hint}, found {found}");
        self.error(&value.at, message);
        None
    }

    fn angle(&mut self, value: &Value<L>, ctx: &str, label: &str) -> Option<Located<RawAngle, L>> {
        if let Some(problem) = unrepresentable(value) {
            self.error(&value.at, format!("{ctx}{label} = {problem}"));
            return None;
        }
        let angle = match (&value.kind, value.number()) {
            (_, Some(x)) => RawAngle::Number(x),
            (Kind::Text(text), None) => RawAngle::Text(text.clone()),
            _ => {
                let found = value.found(self.syntax);
                let message = format!(
                    "{ctx}{label} must be an angle: a number of radians or a string such as \
                     \"pi/2\", \"-3pi/4\" or \"90deg\", found {found}"
                );
                self.error(&value.at, message);
                return None;
            }
        };
        Some(Located::new(angle, value.at.clone()))
    }
}

/// What is wrong with a number literal that a 64-bit float cannot hold: one too large
/// (read as infinite) or too small (read as zero) for its digits. `None` for any other
/// value, `nan` and `inf` written as such among them (validation refuses those).
fn unrepresentable<L>(value: &Value<L>) -> Option<String> {
    let (Kind::Number { value, written } | Kind::Integer { value, written }) = &value.kind else {
        return None;
    };
    let digits = written.trim_start_matches(['-', '+']);
    let mantissa = digits.split(['e', 'E']).next().unwrap_or_default();
    let shown = shortened(written);
    if value.is_infinite() && mantissa.bytes().any(|b| b.is_ascii_digit()) {
        return Some(format!(
            "{shown} is beyond the largest 64-bit float (about 1.8e308)"
        ));
    }
    let nonzero = mantissa.bytes().any(|b| (b'1'..=b'9').contains(&b));
    if *value == 0.0
        && nonzero
        && !digits.starts_with("0x")
        && !digits.starts_with("0b")
        && !digits.starts_with("0o")
    {
        return Some(format!(
            "{shown} is below the smallest 64-bit float (about 4.9e-324); write 0 for zero"
        ));
    }
    None
}
