//! Descriptions read from files: a TOML D-H table, a TOML file that points to a URDF or an
//! MJCF model, or a URDF (`.urdf`, or `.xml` whose top element is `<robot>`) or an MJCF
//! model (`.xml` whose top element is `<mujoco>`) itself; with every file read, so that the macro can rebuild when one changes.
//! Only regular files are read, each no further than [`MAX_DESCRIPTION_BYTES`].

use std::io::Read;
use std::path::{Path, PathBuf};

use super::mjcf;
use super::snap::Snap;
use super::toml::Span;
use super::urdf::{self, Place, UrdfOptions};
use super::validate::{Pointer, validate_pointer};
use super::{Described, MAX_DESCRIPTION_BYTES, internal, located, oversized, too_large};
use crate::diagnostic::{Diagnostic, Errors, Severity};
use crate::model::Link;

/// A description read from files.
#[derive(Debug)]
pub struct Loaded {
    /// The validated description, or every error.
    pub described: Result<Described, Errors>,
    /// The files read (the description, and the URDF it points to), as opened.
    pub sources: Vec<PathBuf>,
}

/// How the caller (the command line's `--base`, `--tip`, `--snap`) chooses and reads the
/// chain of a URDF, over what a description says: each given field overrides the
/// description's.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Choice {
    /// The base link.
    pub base: Option<String>,
    /// The tip link.
    pub tip: Option<String>,
    /// The snapping tolerance.
    pub snap: Option<Snap>,
}

impl Choice {
    /// Whether the choice chooses links (which a D-H table has no names for).
    fn names_links(&self) -> bool {
        self.base.is_some() || self.tip.is_some()
    }

    /// `options` with this choice applied over them.
    fn over(&self, options: &UrdfOptions) -> UrdfOptions {
        UrdfOptions {
            base: self.base.clone().or_else(|| options.base.clone()),
            tip: self.tip.clone().or_else(|| options.tip.clone()),
            snap: self.snap.or(options.snap),
            ..options.clone()
        }
    }
}

/// Reads the description at `path`; messages name it `shown` (and a URDF it points to by
/// `shown`'s folder joined with the path written). A `.urdf` file is read with the
/// default [`UrdfOptions`]: the tree's root and single leaf, gravity up along z.
pub fn load(path: &Path, shown: &str) -> Loaded {
    load_chosen(path, shown, &Choice::default())
}

/// [`load`], with the chain's ends and the snapping chosen by the caller over what the
/// description says. A D-H table names no links, so `base` and `tip` are an error there;
/// snapping applies to URDFs (a D-H table writes its quarter turns exactly: `"pi/2"`).
pub fn load_chosen(path: &Path, shown: &str, choice: &Choice) -> Loaded {
    let mut sources = vec![path.to_path_buf()];
    let described = read(path, shown).and_then(|text| {
        let extension = |x: &str| path.extension().is_some_and(|e| e.eq_ignore_ascii_case(x));
        if extension("urdf") || (extension("xml") && !mjcf::is_mjcf(&text)) {
            return urdf::parse(&text, shown, &choice.over(&UrdfOptions::default()));
        }
        if extension("xml") {
            return mjcf::parse(&text, shown, &choice.over(&UrdfOptions::default()));
        }
        described_chosen(&text, shown, choice, &mut |written: &str| {
            let (opened, named) = pointed(path, shown, written);
            sources.push(opened.clone());
            let text = read_file(&opened, &named).map_err(|error| match error {
                Ok(refused) => Unread::Refused(refused),
                Err(error) => Unread::Failed(error),
            })?;
            Ok((text, named))
        })
    });
    Loaded { described, sources }
}

/// Why the URDF a description points to was not read.
pub enum Unread {
    /// Refused unread (too large, not a regular file), with the error naming it.
    Refused(Errors),
    /// Reading it failed.
    Failed(std::io::Error),
}

/// What finds the URDF a description points to: given the path as written, its text and
/// the name messages give it.
pub type Resolve<'a> = dyn FnMut(&str) -> Result<(String, String), Unread> + 'a;

/// Reads the TOML description `text` (messages name it `shown`); a URDF it points to is
/// read through `resolve`. [`load`] resolves paths against the description's folder; a
/// caller with both texts in memory (a test, a fuzzer) hands the URDF's text back.
pub fn described(text: &str, shown: &str, resolve: &mut Resolve<'_>) -> Result<Described, Errors> {
    described_chosen(text, shown, &Choice::default(), resolve)
}

/// [`described`], with the caller's [`Choice`] over the description's.
pub fn described_chosen(
    text: &str,
    shown: &str,
    choice: &Choice,
    resolve: &mut Resolve<'_>,
) -> Result<Described, Errors> {
    if let Some(errors) = oversized(shown, text.len() as u64) {
        return Err(errors);
    }
    let raw = super::toml::read(text).map_err(|p| failed(shown, text, p))?;
    let Some(pointer) = &raw.urdf else {
        if choice.names_links() {
            return Err(Errors::from(Diagnostic::whole_file(
                shown,
                "this is a D-H table: its links have no names, so `--base` and `--tip` \
                 cannot choose among them; they choose the chain of a URDF",
            )));
        }
        return super::validated(&raw, text, shown);
    };
    let (mut pointer, warnings) =
        validate_pointer(&raw, pointer).map_err(|p| failed(shown, text, p))?;
    pointer.options = choice.over(&pointer.options);
    if choice.base.is_some() {
        pointer.base_at = None;
    }
    if choice.tip.is_some() {
        pointer.tip_at = None;
    }
    let mut warnings = located(shown, text, warnings);
    let mut described = from_pointer(&pointer, resolve, shown, text)?;
    warnings.append(&mut described.warnings);
    if pointer.quiet {
        warnings.clear();
    }
    Ok(Described {
        model: described.model,
        warnings,
        snapped: described.snapped,
    })
}

/// The text of `path` (refused unless a regular file of at most
/// [`MAX_DESCRIPTION_BYTES`]), or one error naming it.
fn read(path: &Path, shown: &str) -> Result<String, Errors> {
    read_file(path, shown).map_err(|error| match error {
        Ok(refused) => refused,
        Err(error) => Errors::from(Diagnostic::whole_file(
            shown,
            format!("cannot read the description: {error}"),
        )),
    })
}

/// Reads the description file at `path` (messages name it `file`). Its type is checked
/// before it is opened (a FIFO would block the reader for ever, a device could be
/// endless) and again once opened; it is refused unread when its size is above
/// [`MAX_DESCRIPTION_BYTES`], and never read beyond that. `Err(Ok(errors))` for a file
/// refused, `Err(Err(error))` when it cannot be read.
pub fn read_file(path: &Path, file: &str) -> Result<String, Result<Errors, std::io::Error>> {
    let metadata = std::fs::metadata(path).map_err(Err)?;
    if let Some(kind) = not_regular(&metadata) {
        return Err(Ok(not_a_file(file, kind)));
    }
    if let Some(errors) = oversized(file, metadata.len()) {
        return Err(Ok(errors));
    }
    let opened = std::fs::File::open(path).map_err(Err)?;
    // The path may have been replaced between the two looks: check what was opened.
    if let Some(kind) = not_regular(&opened.metadata().map_err(Err)?) {
        return Err(Ok(not_a_file(file, kind)));
    }
    let mut bytes = Vec::new();
    (opened.take(MAX_DESCRIPTION_BYTES + 1))
        .read_to_end(&mut bytes)
        .map_err(Err)?;
    if bytes.len() as u64 > MAX_DESCRIPTION_BYTES {
        return Err(Ok(too_large(file, "more")));
    }
    String::from_utf8(bytes)
        .map_err(|e| Err(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))
}

/// What a file that is not a regular file is, for the message; `None` for a regular one.
fn not_regular(metadata: &std::fs::Metadata) -> Option<&'static str> {
    let kind = metadata.file_type();
    if kind.is_file() {
        return None;
    }
    if kind.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return Some("a FIFO (named pipe)");
        }
        if kind.is_char_device() || kind.is_block_device() {
            return Some("a device");
        }
        if kind.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

fn not_a_file(file: &str, kind: &str) -> Errors {
    Errors::from(Diagnostic::whole_file(
        file,
        format!("this is {kind}, not a regular file; a description is read from a regular file"),
    ))
}

fn failed(file: &str, text: &str, problems: Vec<super::Problem<Span>>) -> Errors {
    Errors::new(located(file, text, problems)).unwrap_or_else(|| internal(file))
}

/// The URDF a pointer names: where to open it, and how messages name it.
fn pointed(path: &Path, shown: &str, written: &str) -> (PathBuf, String) {
    let relative = Path::new(written);
    let folder = |p: &Path| p.parent().map(Path::to_path_buf).unwrap_or_default();
    let opened = folder(path).join(relative);
    let named = folder(Path::new(shown)).join(relative);
    (opened, named.display().to_string())
}

/// Reads the URDF a pointer names and applies its options and limit overrides.
fn from_pointer(
    pointer: &Pointer<Span>,
    resolve: &mut Resolve<'_>,
    shown: &str,
    text: &str,
) -> Result<Described, Errors> {
    let at = |span: &Span, message: String| {
        Diagnostic::at_offset(shown, text, span.start, Severity::Error, message)
    };
    let (urdf, named) = resolve(&pointer.urdf.value).map_err(|error| match error {
        Unread::Refused(errors) => errors,
        Unread::Failed(error) => {
            let written = &pointer.urdf.value;
            Errors::from(at(
                &pointer.urdf.at,
                format!(
                    "cannot read the URDF {written:?} (relative to this file's folder): {error}"
                ),
            ))
        }
    })?;
    let read = if mjcf::is_mjcf(&urdf) {
        mjcf::read(&urdf, &pointer.options)
    } else {
        urdf::read(&urdf, &pointer.options)
    };
    let read = read.map_err(|problems| {
        let (options, in_urdf): (Vec<_>, Vec<_>) = (problems.into_iter()).partition(|p| {
            matches!(
                (p.place, &pointer.base_at, &pointer.tip_at),
                (Place::Base, Some(_), _) | (Place::Tip, _, Some(_))
            )
        });
        let mut diagnostics = urdf::diagnostics(&in_urdf, &named, &urdf);
        for p in options {
            let span = match p.place {
                Place::Base => pointer.base_at.as_ref(),
                _ => pointer.tip_at.as_ref(),
            };
            if let Some(span) = span {
                diagnostics.push(at(span, format!("{} (in {named})", p.message)));
            }
        }
        Errors::new(diagnostics).unwrap_or_else(|| internal(&named))
    })?;
    let mut model = read.model;
    let mut errors = Vec::new();
    for (joint, limits) in &pointer.limits {
        let link = (model.links.iter_mut()).find(|l| l.name.as_ref() == Some(&joint.value));
        match link {
            Some(link) => link.limits = *limits,
            None => {
                let other = read
                    .other_joints
                    .iter()
                    .find(|(name, _)| *name == joint.value);
                let why = match other {
                    Some((_, why)) => format!("is {why}"),
                    None => "is not a joint of the chain".to_owned(),
                };
                errors.push(at(
                    &joint.at,
                    format!(
                        "`limits`: {} {why} in {named}; its joints are {}",
                        quoted(&joint.value),
                        names(&model.links)
                    ),
                ));
            }
        }
    }
    for joint in &pointer.held {
        let off = (read.other_joints.iter())
            .any(|(name, why)| *name == joint.value && *why == "off the chain");
        if !off {
            errors.push(at(
                &joint.at,
                format!(
                    "`held`: {} is not a moving joint off the chain in {named}; `held` names \
                     the joints carried at their zero position",
                    quoted(&joint.value)
                ),
            ));
        }
    }
    match super::validate::pointer_parameters(pointer, model.dof()) {
        Ok(parameters) => model.parameters = parameters,
        Err(problems) => errors.extend((problems.into_iter()).map(|p| at(&p.at, p.message))),
    }
    if let Some(errors) = Errors::new(errors) {
        return Err(errors);
    }
    let warnings = urdf::diagnostics(&read.warnings, &named, &urdf);
    Ok(Described {
        model,
        warnings,
        snapped: read.snapped,
    })
}

fn quoted(name: &str) -> String {
    format!("{:?}", super::tree::shortened(name))
}

/// The chain's joint names, quoted.
fn names(links: &[Link]) -> String {
    let names: Vec<String> = (links.iter())
        .filter_map(|l| l.name.as_deref().map(quoted))
        .collect();
    names.join(", ")
}
