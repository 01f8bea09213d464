//! Descriptions read from files: a TOML D-H table, a TOML file that points to a URDF, or a
//! URDF itself; with every file read, so that the macro can rebuild when one changes.

use std::path::{Path, PathBuf};

use super::toml::Span;
use super::urdf::{self, Place, UrdfOptions};
use super::validate::{Pointer, validate_pointer};
use super::{Described, internal, located};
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

/// Reads the description at `path`; messages name it `shown` (and a URDF it points to by
/// `shown`'s folder joined with the path written). A `.urdf` file is read with the
/// default [`UrdfOptions`]: the tree's root and single leaf, gravity up along z.
pub fn load(path: &Path, shown: &str) -> Loaded {
    let mut sources = vec![path.to_path_buf()];
    let described = read(path, shown).and_then(|text| {
        if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
        {
            return urdf::parse(&text, shown, &UrdfOptions::default());
        }
        let raw = super::toml::read(&text).map_err(|p| failed(shown, &text, p))?;
        match &raw.urdf {
            None => super::validated(&raw, &text, shown),
            Some(pointer) => {
                let (pointer, warnings) =
                    validate_pointer(&raw, pointer).map_err(|p| failed(shown, &text, p))?;
                let mut warnings = located(shown, &text, warnings);
                let target = pointed(path, shown, &pointer);
                sources.push(target.0.clone());
                let mut described = from_pointer(&pointer, &target, shown, &text)?;
                warnings.append(&mut described.warnings);
                Ok(Described {
                    model: described.model,
                    warnings,
                })
            }
        }
    });
    Loaded { described, sources }
}

/// The text of `path` (refused above [`super::MAX_DESCRIPTION_BYTES`]), or one error
/// naming it.
fn read(path: &Path, shown: &str) -> Result<String, Errors> {
    super::read_file(path, shown).map_err(|error| match error {
        Ok(oversized) => oversized,
        Err(error) => Errors::from(Diagnostic::whole_file(
            shown,
            format!("cannot read the description: {error}"),
        )),
    })
}

fn failed(file: &str, text: &str, problems: Vec<super::Problem<Span>>) -> Errors {
    Errors::new(located(file, text, problems)).unwrap_or_else(|| internal(file))
}

/// The URDF a pointer names: where to open it, and how messages name it.
fn pointed(path: &Path, shown: &str, pointer: &Pointer<Span>) -> (PathBuf, String) {
    let relative = Path::new(&pointer.urdf.value);
    let folder = |p: &Path| p.parent().map(Path::to_path_buf).unwrap_or_default();
    let opened = folder(path).join(relative);
    let named = folder(Path::new(shown)).join(relative);
    (opened, named.display().to_string())
}

/// Reads the URDF a pointer names and applies its options and limit overrides.
fn from_pointer(
    pointer: &Pointer<Span>,
    (opened, named): &(PathBuf, String),
    shown: &str,
    text: &str,
) -> Result<Described, Errors> {
    let at = |span: &Span, message: String| {
        Diagnostic::at_offset(shown, text, span.start, Severity::Error, message)
    };
    let urdf = super::read_file(opened, named).map_err(|error| match error {
        Ok(oversized) => oversized,
        Err(error) => {
            let written = &pointer.urdf.value;
            Errors::from(at(
                &pointer.urdf.at,
                format!(
                    "cannot read the URDF {written:?} (relative to this file's folder): {error}"
                ),
            ))
        }
    })?;
    let read = urdf::read(&urdf, &pointer.options).map_err(|problems| {
        let diagnostics =
            problems
                .iter()
                .map(|p| match (p.place, &pointer.base_at, &pointer.tip_at) {
                    (Place::Base, Some(span), _) | (Place::Tip, _, Some(span)) => {
                        at(span, format!("{} (in {named})", p.message))
                    }
                    _ => p.diagnostic(named, &urdf),
                });
        Errors::new(diagnostics.collect()).unwrap_or_else(|| internal(named))
    })?;
    let mut model = read.model;
    let mut errors = Vec::new();
    for (joint, limits) in &pointer.limits {
        let link = model
            .links
            .iter_mut()
            .find(|l| l.name.as_ref() == Some(&joint.value));
        match link {
            Some(link) => link.limits = *limits,
            None => errors.push(at(
                &joint.at,
                format!(
                    "`limits`: {:?} is not a joint of the chain in {named}; its joints are {}",
                    joint.value,
                    names(&model.links)
                ),
            )),
        }
    }
    if let Some(errors) = Errors::new(errors) {
        return Err(errors);
    }
    let warnings = read
        .warnings
        .iter()
        .map(|p| p.diagnostic(named, &urdf))
        .collect();
    Ok(Described { model, warnings })
}

/// The chain's joint names, quoted.
fn names(links: &[Link]) -> String {
    let names: Vec<String> = (links.iter())
        .filter_map(|l| l.name.as_ref().map(|n| format!("{n:?}")))
        .collect();
    names.join(", ")
}
