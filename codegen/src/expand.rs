//! The `robot!` macro's expansion: its input, inline or a file, to the emitted arm, or to
//! spanned `compile_error!`s and a stub of the type.
//!
//! This is the function the proc macro calls; it speaks `proc_macro2`, so tests call it
//! directly.

use std::path::Path;

use proc_macro2::{Span, TokenStream};
use quote::{quote, quote_spanned};
use syn::LitStr;

use crate::describe::tokens::{self, Source, combine};
use crate::describe::validate::{Problem, Validated};
use crate::diagnostic::Severity;
use crate::emit::{self, Declaration};

/// Expands `robot!`: reads the inline description or the TOML file it names, validates
/// it, and emits the arm.
///
/// On failure it emits every error as a `compile_error!` at the token (or, for a file,
/// at the path literal, with the file's own `FILE:LINE:COLUMN: error: …` text), followed
/// by a stub: the unit struct as declared, so that code naming the type reports nothing
/// more. Warnings become `#[deprecated]` notes, the one warning a stable proc macro can
/// raise. The file form also emits an `include_str!` of the file, so that editing it
/// rebuilds the crate.
pub fn robot_macro(input: TokenStream) -> TokenStream {
    let declared = match tokens::parse(input) {
        Ok(declared) => declared,
        Err(error) => return error.to_compile_error(),
    };
    let (described, rebuild) = match declared.source {
        Ok(Source::Inline(raw)) => (tokens::validated(&raw), TokenStream::new()),
        Ok(Source::File(path)) => from_file(&path),
        Err(errors) => (Err(errors), TokenStream::new()),
    };
    let declaration = &declared.declaration;
    match described {
        Ok(Validated { model, warnings }) => {
            let arm = emit::arm(&model, declaration);
            let warnings = warnings.iter().map(warning);
            quote! { #arm #(#warnings)* #rebuild }
        }
        Err(errors) => {
            let errors = errors.to_compile_error();
            let stub = stub(declaration);
            quote! { #errors #stub #rebuild }
        }
    }
}

/// The unit struct as declared, with its derives but no implementations: what an
/// expansion that failed still defines.
pub fn stub(declaration: &Declaration) -> TokenStream {
    emit::unit_struct(declaration)
}

/// Reads and validates the description `path` names (TOML, a TOML pointing to a URDF, or
/// a `.urdf`), relative to `CARGO_MANIFEST_DIR`; with the `include_str!`s that make the
/// files read dependencies of the build. Messages name the file as written.
fn from_file(path: &LitStr) -> (syn::Result<Validated<Span>>, TokenStream) {
    let written = path.value();
    let Some(manifest_dir) = std::env::var_os("CARGO_MANIFEST_DIR") else {
        let message = format!(
            "cannot find {written:?}: CARGO_MANIFEST_DIR is not set (the path is relative \
             to the crate's Cargo.toml, so `robot!` must be compiled by cargo)"
        );
        return (
            Err(syn::Error::new(path.span(), message)),
            TokenStream::new(),
        );
    };
    let full = Path::new(&manifest_dir).join(&written);
    if let Err(error) = std::fs::metadata(&full) {
        let message = format!(
            "cannot read the description {written:?} (relative to the directory of the \
             crate's Cargo.toml): {error}"
        );
        return (
            Err(syn::Error::new(path.span(), message)),
            TokenStream::new(),
        );
    }
    let loaded = crate::describe::load(&full, &written);
    // Every file read (the description and a URDF it points to) is a dependency of the
    // build; a path that is not UTF-8 cannot be written in `include_str!`, so such a file
    // is still read, only not tracked.
    let tracked = (loaded.sources.iter())
        .filter(|source| source.is_file())
        .filter_map(|source| source.to_str());
    let rebuild = quote! { #(const _: &str = ::core::include_str!(#tracked);)* };
    let at = |message: String, severity| Problem {
        at: path.span(),
        severity,
        message,
    };
    let described = match loaded.described {
        Ok(described) => Ok(Validated {
            model: described.model,
            warnings: (described.warnings.iter())
                .map(|w| at(w.to_string(), Severity::Warning))
                .collect(),
        }),
        Err(errors) => {
            let errors = errors.into_diagnostics().into_iter();
            let errors = errors.map(|e| syn::Error::new(path.span(), e.to_string()));
            Err(combine(errors).unwrap_or_else(|| {
                let message =
                    format!("{written}: rejected without a message (a bug in swingarm-codegen)");
                syn::Error::new(path.span(), message)
            }))
        }
    };
    (described, rebuild)
}

/// A warning at `problem.at`: the use of a `#[deprecated]` item whose note is the message
/// (stable proc macros have no other way to warn).
fn warning(problem: &Problem<Span>) -> TokenStream {
    let note = &problem.message;
    quote_spanned! {problem.at=>
        const _: () = {
            #[deprecated(note = #note)]
            #[allow(non_camel_case_types)]
            struct swingarm_robot_warning;
            let _ = swingarm_robot_warning;
        };
    }
}
