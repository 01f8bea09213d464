//! The semantic checks: a [`RawArm<L>`] from any front end becomes a [`Model`], or every
//! problem found, each at the location `L` of the value (or table) it is about.
//!
//! Nothing here knows about TOML: the front end only read keys and value types.
//! Checks are independent, so one pass reports all of them; joints and links are
//! numbered from 1 in messages, as in the paper.

mod parameters;

use super::bounds::{self, Quantity, number};
use super::ident;
use super::inertia::{Plausible, check};
use super::raw::{Located, RawAngle, RawArm, RawInertia, RawLimits, RawLink, RawUrdf};
use super::snap::Snap;
use super::tree::shortened;
use super::urdf::UrdfOptions;
use crate::angle::Angle;
use crate::diagnostic::Severity;
use crate::model::{
    Convention, DhRow, Geometry, Limits, Link, Model, Parameters, Precision, Transform,
};

/// One error or warning, at a front end's location.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem<L> {
    /// Where the offending value (or, for a missing field, its table) was written.
    pub at: L,
    /// Error or warning.
    pub severity: Severity,
    /// What is wrong and what would be right.
    pub message: String,
}

/// A model that passed every check, with the warnings it earned.
#[derive(Clone, Debug, PartialEq)]
pub struct Validated<L> {
    /// The model.
    pub model: Model,
    /// Warnings, in the order the checks found them.
    pub warnings: Vec<Problem<L>>,
}

/// Checks `raw` and builds its [`Model`]; on failure, every error found (at least one),
/// in the order the checks found them (warnings are dropped then).
pub fn validate<L: Clone>(raw: &RawArm<L>) -> Result<Validated<L>, Vec<Problem<L>>> {
    let mut checker = Checker {
        problems: Vec::new(),
    };
    let model = checker.arm(raw);
    let quiet = checker.quiet(raw);
    checker.finish(model).map(|(model, warnings)| Validated {
        model,
        warnings: if quiet { Vec::new() } else { warnings },
    })
}

/// A value with its warnings, or every error found.
pub type Checked<T, L> = Result<(T, Vec<Problem<L>>), Vec<Problem<L>>>;

/// A description that points to a URDF, checked: what the URDF front end needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Pointer<L> {
    /// The name, summary, ends and gravity (standard gravity along z when not given).
    pub options: UrdfOptions,
    /// The URDF file as written.
    pub urdf: Located<String, L>,
    /// Where `base` and `tip` were written.
    pub base_at: Option<L>,
    /// Where `tip` was written.
    pub tip_at: Option<L>,
    /// Limits overriding the URDF's, by joint name.
    pub limits: Vec<(Located<String, L>, Limits)>,
    /// The joints of `held`, where they were written.
    pub held: Vec<Located<String, L>>,
    /// `warnings = "allow"`: the description's warnings, and its URDF's, are silenced.
    pub quiet: bool,
    /// The payload, checked; the link parameters are checked by [`pointer_parameters`]
    /// once the URDF's chain is known.
    pub parameters: Parameters,
    /// `parameters` as written.
    pub parameter_names: Option<Located<Vec<Located<String, L>>, L>>,
}

/// `pointer`'s parameters for a chain of `n` links: the payload checked before, and the
/// names of `parameters` checked now; every error at its place in the pointer.
pub fn pointer_parameters<L: Clone>(
    pointer: &Pointer<L>,
    n: usize,
) -> Result<Parameters, Vec<Problem<L>>> {
    let mut checker = Checker {
        problems: Vec::new(),
    };
    let links = match &pointer.parameter_names {
        None => Some(Vec::new()),
        Some(names) => checker.parameter_names(names, n),
    };
    let parameters = links.map(|links| Parameters {
        links,
        ..pointer.parameters.clone()
    });
    checker.finish(parameters).map(|(parameters, _)| parameters)
}

/// Checks a description with `urdf = "…"`: the same checks of `name`, `gravity_up` and
/// limits as a D-H table's, with the warnings they earn.
pub fn validate_pointer<L: Clone>(raw: &RawArm<L>, urdf: &RawUrdf<L>) -> Checked<Pointer<L>, L> {
    let mut checker = Checker {
        problems: Vec::new(),
    };
    let name = raw.name.as_ref().map(|_| checker.name(raw));
    let gravity = raw.gravity_up.as_ref().map(|_| checker.gravity(raw));
    let limits: Vec<Option<(Located<String, L>, Limits)>> = (urdf.limits.iter())
        .map(|(joint, limits)| {
            let ctx = format!("joint {:?}: ", joint.value);
            Some((joint.clone(), checker.limits(limits, &ctx)?))
        })
        .collect();
    let quiet = checker.quiet(raw);
    let parameters = checker.parameters(raw.payload.as_ref(), None, None);
    let snap = urdf.snap.as_ref().map(|tolerance| {
        Snap::new(tolerance.value)
            .map_err(|why| checker.error(&tolerance.at, format!("`snap`: {why}")))
            .ok()
    });
    let pointer = (|| {
        let defaults = UrdfOptions::default();
        Some(Pointer {
            options: UrdfOptions {
                name: name.map_or(Some(None), |n| n.map(Some))?,
                summary: raw.summary.as_ref().map(|s| s.value.clone()),
                base: urdf.base.as_ref().map(|b| b.value.clone()),
                tip: urdf.tip.as_ref().map(|t| t.value.clone()),
                gravity_up: gravity.unwrap_or(Some(defaults.gravity_up))?,
                snap: snap.unwrap_or(None),
                held: urdf.held.iter().map(|h| h.value.clone()).collect(),
            },
            urdf: urdf.path.clone(),
            base_at: urdf.base.as_ref().map(|b| b.at.clone()),
            tip_at: urdf.tip.as_ref().map(|t| t.at.clone()),
            limits: limits.into_iter().collect::<Option<Vec<_>>>()?,
            held: urdf.held.clone(),
            quiet,
            parameters: parameters?,
            parameter_names: raw.parameters.clone(),
        })
    })();
    checker.finish(pointer)
}

const NAME_HINT: &str = "a Rust identifier naming the generated type, e.g. \"Planar3R\"";
const CONVENTION_HINT: &str = "the only convention for now is \"dh-paul\"";
const GRAVITY_HINT: &str =
    "the upward-pointing gravity vector in the base frame in m/s², e.g. [0.0, 9.8, 0.0]";
const LINK_HINT: &str = "add at least one [[link]] table, base to hand";

/// The most joints a description may have. Every derived quantity grows with the joint
/// count (the Hessians as its square, the symbolic forms faster), the command line
/// instantiates the runtime for each count up to this one, and the expression arena
/// tracks dependencies in one bit per joint; twelve covers every serial arm in use.
pub const MAX_JOINTS: usize = 12;
const LIMITS_HINT: &str =
    "write \"free\" or [lower, upper], e.g. [\"-pi\", \"pi\"] or [-3.141, 3.141]";

/// Collects problems while the checks run.
struct Checker<L> {
    problems: Vec<Problem<L>>,
}

impl<L: Clone> Checker<L> {
    /// `value` with the warnings, or every error found (warnings dropped then).
    fn finish<T>(self, value: Option<T>) -> Checked<T, L> {
        let has_errors = self.problems.iter().any(|p| p.severity == Severity::Error);
        match value {
            Some(value) if !has_errors => Ok((value, self.problems)),
            _ => Err(self
                .problems
                .into_iter()
                .filter(|p| p.severity == Severity::Error)
                .collect()),
        }
    }

    fn error(&mut self, at: &L, message: String) {
        self.problems.push(Problem {
            at: at.clone(),
            severity: Severity::Error,
            message,
        });
    }

    fn warn(&mut self, at: &L, message: String) {
        self.problems.push(Problem {
            at: at.clone(),
            severity: Severity::Warning,
            message,
        });
    }

    /// Whether `warnings = "allow"` silences the description's warnings; an error for a
    /// value other than `"warn"` or `"allow"`.
    fn quiet(&mut self, raw: &RawArm<L>) -> bool {
        let Some(warnings) = &raw.warnings else {
            return false;
        };
        match warnings.value.as_str() {
            "allow" => true,
            "warn" => false,
            other => {
                let message = format!(
                    "`warnings` = {:?}: write \"warn\" (the default) or \"allow\" (silences this \
                     description's warnings)",
                    shortened(other)
                );
                self.error(&warnings.at, message);
                false
            }
        }
    }

    fn arm(&mut self, raw: &RawArm<L>) -> Option<Model> {
        let name = self.name(raw);
        let summary = raw.summary.as_ref().map(|s| s.value.clone());
        let convention = self.convention(raw);
        let gravity_up = self.gravity(raw);
        let links = self.links(raw);
        let n = links.as_ref().map(Vec::len);
        let parameters = self.parameters(raw.payload.as_ref(), raw.parameters.as_ref(), n);
        Some(Model {
            name: name?,
            summary,
            convention: convention?,
            gravity_up: gravity_up?,
            base: Transform::IDENTITY,
            links: links?,
            precision: Precision::EXACT,
            parameters: parameters?,
        })
    }

    /// Reports a missing required field (`ctx` prefixes the message, e.g. "link 2: ").
    fn required<'a, T>(
        &mut self,
        field: &'a Option<T>,
        table: &L,
        ctx: &str,
        key: &str,
        hint: &str,
    ) -> Option<&'a T> {
        if field.is_none() {
            self.error(
                table,
                format!("{ctx}missing required field `{key}` ({hint})"),
            );
        }
        field.as_ref()
    }

    fn name(&mut self, raw: &RawArm<L>) -> Option<String> {
        let name = self.required(&raw.name, &raw.at, "", "name", NAME_HINT)?;
        let text = &name.value;
        if let Some(problem) = ident::problem(text) {
            let message = format!("`name` = {:?} {problem}", shortened(text));
            self.error(&name.at, message);
            return None;
        }
        Some(text.clone())
    }

    fn convention(&mut self, raw: &RawArm<L>) -> Option<Convention> {
        let convention =
            self.required(&raw.convention, &raw.at, "", "convention", CONVENTION_HINT)?;
        if convention.value == Convention::DhPaul.name() {
            return Some(Convention::DhPaul);
        }
        let text = &convention.value;
        self.error(
            &convention.at,
            format!("`convention` = {text:?} is unknown; {CONVENTION_HINT}"),
        );
        None
    }

    fn gravity(&mut self, raw: &RawArm<L>) -> Option<[f64; 3]> {
        let gravity = self.required(&raw.gravity_up, &raw.at, "", "gravity_up", GRAVITY_HINT)?;
        let g = self.vector(gravity, "", "gravity_up", GRAVITY_HINT)?;
        if g.iter().all(|&x| x == 0.0) {
            let message = format!("`gravity_up` is the zero vector; give {GRAVITY_HINT}");
            self.error(&gravity.at, message);
            return None;
        }
        self.admitted(bounds::gravity(g, "`gravity_up`"), &gravity.at)
    }

    fn links(&mut self, raw: &RawArm<L>) -> Option<Vec<Link>> {
        let links = self.required(&raw.links, &raw.at, "", "link", LINK_HINT)?;
        if links.value.is_empty() {
            self.error(&links.at, format!("`link` is empty; {LINK_HINT}"));
            return None;
        }
        if links.value.len() > MAX_JOINTS {
            let message = format!(
                "{} links is more than swingarm compiles: a description has at most \
                 {MAX_JOINTS} joints",
                links.value.len()
            );
            self.error(&links.at, message);
            return None;
        }
        let checked: Vec<Option<Link>> = (links.value.iter().enumerate())
            .map(|(i, link)| self.link(link, &format!("link {}: ", i + 1)))
            .collect();
        checked.into_iter().collect()
    }

    fn link(&mut self, raw: &RawLink<L>, ctx: &str) -> Option<Link> {
        let at = &raw.at;
        let a = self.required(&raw.a, at, ctx, "a", "link length a_i in m");
        let a = a.and_then(|a| self.bounded(a, Quantity::Length, ctx, "`a`"));
        let d = self.required(&raw.d, at, ctx, "d", "link offset d_i in m");
        let d = d.and_then(|d| self.bounded(d, Quantity::Length, ctx, "`d`"));
        let alpha_hint = "twist alpha_i: a number of radians, or exact as \"pi/2\" or \"90deg\"";
        let alpha = self.required(&raw.alpha, at, ctx, "alpha", alpha_hint);
        let alpha = alpha.and_then(|alpha| self.angle(alpha, ctx, "`alpha`"));
        let offset = match &raw.offset {
            None => Some(Angle::ZERO),
            Some(offset) => self.angle(offset, ctx, "`offset`"),
        };
        let mass = self.required(&raw.mass, at, ctx, "mass", "kg, a number >= 0");
        let mass = mass.and_then(|m| self.non_negative(m, Quantity::Mass, ctx, "mass", "kg"));
        let com_hint = "the centre of mass in frame i in m, e.g. [-0.5, 0.0, 0.0]";
        let com = self.required(&raw.com, at, ctx, "com", com_hint);
        let com = com.and_then(|com| self.position(com, ctx, "com", com_hint));
        let inertia = match &raw.inertia {
            None => Some(None),
            Some(inertia) => self.inertia(inertia, ctx).map(Some),
        };
        let limits = self.required(&raw.limits, at, ctx, "limits", LIMITS_HINT);
        let limits = limits.and_then(|limits| self.limits(limits, ctx));
        let friction = match &raw.friction {
            None => Some(0.0),
            Some(f) => {
                let unit = "viscous friction V_ii, N·m·s/rad";
                self.non_negative(f, Quantity::Friction, ctx, "friction", unit)
            }
        };
        Some(Link {
            name: None,
            geometry: Geometry::Dh(DhRow {
                a: a?,
                d: d?,
                alpha: alpha?,
                offset: offset?,
            }),
            mass: mass?,
            com: com?,
            inertia: inertia?,
            limits: limits?,
            friction: friction?,
        })
    }

    /// `label` names the value in the message, e.g. "`a`" or "the x component of `com`".
    fn finite(&mut self, x: &Located<f64, L>, ctx: &str, label: &str) -> Option<f64> {
        if x.value.is_finite() {
            return Some(x.value);
        }
        let found = number(x.value);
        self.error(
            &x.at,
            format!("{ctx}{label} must be a finite number, found {found}"),
        );
        None
    }

    /// A finite `x` within the range of `quantity`.
    fn bounded(
        &mut self,
        x: &Located<f64, L>,
        quantity: Quantity,
        ctx: &str,
        label: &str,
    ) -> Option<f64> {
        let value = self.finite(x, ctx, label)?;
        let checked = quantity.check(value, &format!("{ctx}{label}"));
        self.admitted(checked, &x.at)
    }

    /// A finite, non-negative `x` within the range of `quantity`.
    fn non_negative(
        &mut self,
        x: &Located<f64, L>,
        quantity: Quantity,
        ctx: &str,
        key: &str,
        unit: &str,
    ) -> Option<f64> {
        let value = self.finite(x, ctx, &format!("`{key}`"))?;
        if value < 0.0 {
            let found = number(value);
            self.error(
                &x.at,
                format!("{ctx}`{key}` must be >= 0 ({unit}), found {found}"),
            );
            return None;
        }
        let checked = quantity.check(value, &format!("{ctx}`{key}`"));
        self.admitted(checked, &x.at)
    }

    /// The value of `checked`, or its message reported at `at`.
    fn admitted<T>(&mut self, checked: Result<T, String>, at: &L) -> Option<T> {
        checked.map_err(|message| self.error(at, message)).ok()
    }

    /// A position: three lengths.
    fn position(
        &mut self,
        v: &Located<Vec<Located<f64, L>>, L>,
        ctx: &str,
        key: &str,
        hint: &str,
    ) -> Option<[f64; 3]> {
        let [x, y, z] = self.vector(v, ctx, key, hint)?;
        let components = v.value.iter().zip([x, y, z]).zip(["x", "y", "z"]);
        let checked: Vec<Option<f64>> = components
            .map(|((at, value), axis)| {
                let label = format!("{ctx}the {axis} component of `{key}`");
                self.admitted(Quantity::Length.check(value, &label), &at.at)
            })
            .collect();
        Some([checked[0]?, checked[1]?, checked[2]?])
    }

    fn vector(
        &mut self,
        v: &Located<Vec<Located<f64, L>>, L>,
        ctx: &str,
        key: &str,
        hint: &str,
    ) -> Option<[f64; 3]> {
        let [x, y, z] = v.value.as_slice() else {
            let n = v.value.len();
            self.error(
                &v.at,
                format!("{ctx}`{key}` must have 3 components [x, y, z], found {n} ({hint})"),
            );
            return None;
        };
        let x = self.finite(x, ctx, &format!("the x component of `{key}`"));
        let y = self.finite(y, ctx, &format!("the y component of `{key}`"));
        let z = self.finite(z, ctx, &format!("the z component of `{key}`"));
        Some([x?, y?, z?])
    }

    fn angle(&mut self, angle: &Located<RawAngle, L>, ctx: &str, label: &str) -> Option<Angle> {
        let value = match &angle.value {
            RawAngle::Number(x) if x.is_finite() => Angle::from_radians(*x),
            RawAngle::Number(x) => {
                let found = number(*x);
                self.error(
                    &angle.at,
                    format!("{ctx}{label} must be a finite angle, found {found}"),
                );
                return None;
            }
            RawAngle::Text(text) => match Angle::parse(text) {
                Ok(value) => value,
                Err(message) => {
                    self.error(&angle.at, format!("{ctx}{label} = {message}"));
                    return None;
                }
            },
        };
        if let Some(exact) = value.near_quarter_turn() {
            self.warn(
                &angle.at,
                format!(
                    "{ctx}{label} = {value} is within 1e-4 of {exact}; write \"{exact}\" to \
                     make it exact"
                ),
            );
        }
        Some(value)
    }

    fn limits(&mut self, limits: &Located<RawLimits<L>, L>, ctx: &str) -> Option<Limits> {
        let [lower, upper] = match &limits.value {
            RawLimits::Word(word) if word == "free" => return Some(Limits::Free),
            RawLimits::Word(word) => {
                let message = format!("{ctx}`limits` = {word:?} is not understood; {LIMITS_HINT}");
                self.error(&limits.at, message);
                return None;
            }
            RawLimits::List(list) => match list.as_slice() {
                [lower, upper] => [lower, upper],
                _ => {
                    let n = list.len();
                    let message = format!(
                        "{ctx}`limits` must be [lower, upper], found {n} values; {LIMITS_HINT}"
                    );
                    self.error(&limits.at, message);
                    return None;
                }
            },
        };
        let lower = self.limit(lower, ctx, "the lower limit in `limits`");
        let upper = self.limit(upper, ctx, "the upper limit in `limits`");
        let (lower, upper) = (lower?, upper?);
        if lower.radians() > upper.radians() {
            self.error(
                &limits.at,
                format!(
                    "{ctx}the lower limit {lower} is above the upper limit {upper} in `limits`; \
                     write [lower, upper]"
                ),
            );
            return None;
        }
        Some(Limits::Range { lower, upper })
    }

    /// A joint limit: an angle within `[-4π, 4π]`.
    fn limit(&mut self, angle: &Located<RawAngle, L>, ctx: &str, label: &str) -> Option<Angle> {
        let value = self.angle(angle, ctx, label)?;
        if bounds::limit_admits(value) {
            return Some(value);
        }
        self.error(
            &angle.at,
            bounds::limit_message(value, &format!("{ctx}{label}")),
        );
        None
    }

    fn inertia(&mut self, raw: &RawInertia<L>, ctx: &str) -> Option<[[f64; 3]; 3]> {
        let mut component = |field: &Option<Located<f64, L>>, key: &str, required: bool| {
            let hint = "kg·m², about the centre of mass, in frame i";
            match field {
                None if !required => Some(0.0),
                None => {
                    let message =
                        format!("{ctx}missing required field `{key}` of `inertia` ({hint})");
                    self.error(&raw.at, message);
                    None
                }
                Some(x) => {
                    self.bounded(x, Quantity::Inertia, ctx, &format!("`{key}` of `inertia`"))
                }
            }
        };
        let xx = component(&raw.ixx, "ixx", true);
        let yy = component(&raw.iyy, "iyy", true);
        let zz = component(&raw.izz, "izz", true);
        let xy = component(&raw.ixy, "ixy", false);
        let xz = component(&raw.ixz, "ixz", false);
        let yz = component(&raw.iyz, "iyz", false);
        let (xx, yy, zz, xy, xz, yz) = (xx?, yy?, zz?, xy?, xz?, yz?);
        let tensor = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]];
        match check(&tensor) {
            Ok(Plausible::AsWritten) => Some(tensor),
            Ok(Plausible::Clamped(clamped, what)) => {
                self.warn(&raw.at, format!("{ctx}{what}"));
                Some(clamped)
            }
            Err(message) => {
                self.error(&raw.at, format!("{ctx}{message}"));
                None
            }
        }
    }
}
