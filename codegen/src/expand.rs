//! The `robot!` macro's expansion: its input, inline or a file, to the emitted arm, or to
//! spanned `compile_error!`s and a stub of the arm ([`crate::emit::stub`]).
//!
//! This is the function the proc macro calls; it speaks `proc_macro2`, so tests call it
//! directly.

use std::path::Path;

use proc_macro2::{Delimiter, TokenStream, TokenTree};
use quote::{quote, quote_spanned};
use syn::LitStr;

use crate::derive::derive;
use crate::describe::tokens::{self, Place, Source, combine};
use crate::describe::validate::{Problem, Validated};
use crate::diagnostic::{Diagnostic, Severity};
use crate::emit;

/// Expands `robot!`: reads the inline description or the TOML file it names, validates
/// it, and emits the arm.
///
/// The arm is named as declared: its `name()` and its formulas say the struct's name, in
/// the file form too (whatever name the file gives).
///
/// On failure it emits every error as a `compile_error!` at the token (or, for a file,
/// at the path literal, with the file's own `FILE:LINE:COLUMN: …` text), followed by a
/// stub of the arm ([`emit::stub`]): the struct as declared and, when the number of
/// joints is known, its items with bodies that never run, so that code using the arm
/// reports nothing more. Warnings become `#[deprecated]` notes, the one warning a stable
/// proc macro can raise. The file form also emits an `include_str!` of the file, so that
/// editing it rebuilds the crate.
pub fn robot_macro(input: TokenStream) -> TokenStream {
    let inline = inline_joints(&input);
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
    let joints = described.as_ref().ok().map(|v| v.model.dof()).or(inline);
    let described = described.and_then(|mut validated| {
        validated.model.name = declaration.name.to_string();
        let derived = derive(&validated.model).map_err(|e| {
            let message = format!("{}: {e}", validated.model.name);
            syn::Error::new(declaration.name.span(), message)
        });
        derived.map(|d| (d, validated.warnings))
    });
    match described {
        Ok((derivation, warnings)) => {
            let arm = emit::arm(&derivation, declaration);
            let warnings = warnings.iter().map(warning);
            quote! { #arm #(#warnings)* #rebuild }
        }
        Err(errors) => {
            let errors = errors.to_compile_error();
            let stub = emit::stub(declaration, joints);
            quote! { #errors #stub #rebuild }
        }
    }
}

/// The number of links an inline description lists (the entries of `links: [ … ]` in
/// the body), read from the tokens whatever their mistakes; `None` for the file form or
/// without such a list.
fn inline_joints(input: &TokenStream) -> Option<usize> {
    let body = input.clone().into_iter().find_map(|tree| match tree {
        TokenTree::Group(g) if g.delimiter() == Delimiter::Brace => Some(g.stream()),
        _ => None,
    })?;
    let trees: Vec<TokenTree> = body.into_iter().collect();
    trees.windows(3).find_map(|w| match w {
        [
            TokenTree::Ident(key),
            TokenTree::Punct(colon),
            TokenTree::Group(list),
        ] if key == "links" && colon.as_char() == ':' && list.delimiter() == Delimiter::Bracket => {
            let links = list.stream().into_iter();
            Some(
                links
                    .filter(
                        |t| matches!(t, TokenTree::Group(g) if g.delimiter() == Delimiter::Brace),
                    )
                    .count(),
            )
        }
        _ => None,
    })
}

/// `FILE:LINE:COLUMN: MESSAGE` (or `FILE: MESSAGE` for the whole file): a diagnostic as
/// the text of a compile error or a warning, which say their severity themselves.
fn located(d: &Diagnostic) -> String {
    if d.line == 0 {
        format!("{}: {}", d.file, d.message)
    } else {
        format!("{}:{}:{}: {}", d.file, d.line, d.column, d.message)
    }
}

/// Reads and validates the description `path` names (TOML, a TOML pointing to a URDF, or
/// a `.urdf`), relative to `CARGO_MANIFEST_DIR`; with the `include_str!`s that make the
/// files read dependencies of the build. Messages name the file as written.
fn from_file(path: &LitStr) -> (syn::Result<Validated<Place>>, TokenStream) {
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
        at: Place::at(path.span()),
        severity,
        message,
    };
    let described = match loaded.described {
        Ok(described) => Ok(Validated {
            model: described.model,
            warnings: (described.warnings.iter())
                .map(|w| at(located(w), Severity::Warning))
                .collect(),
        }),
        Err(errors) => {
            let errors = errors.into_diagnostics().into_iter();
            let errors = errors.map(|e| syn::Error::new(path.span(), located(&e)));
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
fn warning(problem: &Problem<Place>) -> TokenStream {
    let note = &problem.message;
    quote_spanned! {problem.at.first=>
        const _: () = {
            #[deprecated(note = #note)]
            #[allow(non_camel_case_types)]
            struct swingarm_robot_warning;
            let _ = swingarm_robot_warning;
        };
    }
}
