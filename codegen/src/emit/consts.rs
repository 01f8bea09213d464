//! The constants of a generated type: its `CHAIN`, the structural facts
//! (`SWING_DEFINED`, `UNIT_SELF_SLOPE`, `KNOWN_GRADIENT`) and its `FORMULAS`.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::chain;
use super::print::float;
use crate::derive::{Derivation, JointFacts};
use crate::formulas::{Style, render};

/// The constants and `formulas()`.
pub(super) fn constants(derivation: &Derivation) -> TokenStream {
    let facts = derivation.facts();
    let n = Literal::usize_unsuffixed(facts.len());
    let chain = chain::chain(derivation.model());
    let defined = facts.iter().map(|f| !f.is_degenerate());
    let unit = facts.iter().map(|f| f.self_slope_is_minus_one);
    let known = known_gradient(facts);
    let formulas = raw_string(&render(&derivation.canonical, None, Style::Text));
    quote! {
        /// The arm's numbers, as its description gives them.
        pub const CHAIN: ::swingarm::Chain<#n> = #chain;
        /// Joints whose swing angle is not identically zero; `false` where Eq. 7 holds
        /// at every configuration.
        pub const SWING_DEFINED: [bool; #n] = [#(#defined),*];
        /// Joints `i` where entry `i` of `∇θ̂_i` is identically −1 (Sec. 3.2), so row
        /// and column `i` of the Hessian vanish and are never computed.
        pub const UNIT_SELF_SLOPE: [bool; #n] = [#(#unit),*];
        /// The swing angles and gradients in closed form, as `swingarm formulas` prints
        /// them: snapshot-test them with `insta::assert_snapshot!(Self::formulas())`.
        pub const FORMULAS: &str = #formulas;
        /// [`Self::FORMULAS`].
        pub fn formulas() -> &'static str {
            Self::FORMULAS
        }
        /// `KNOWN_GRADIENT[i][j] = Some(c)` where the compiler proved
        /// `∂θ̂_{i+1}/∂q_{j+1} ≡ c`; those partials are never computed.
        pub const KNOWN_GRADIENT: [[::core::option::Option<f64>; #n]; #n] = #known;
    }
}

/// The proven-constant gradient entries, one row per joint, `None` and `Some` brought
/// into scope (those the rows use) so that a row reads `[Some(-1.0), None, None]`.
fn known_gradient(facts: &[JointFacts]) -> TokenStream {
    let entries = || facts.iter().flat_map(|f| f.gradient_constant.iter());
    let mut used = Vec::new();
    if entries().any(Option::is_none) {
        used.push(quote!(None));
    }
    if entries().any(Option::is_some) {
        used.push(quote!(Some));
    }
    let rows = facts.iter().map(|f| {
        let entries = f.gradient_constant.iter().map(|known| match known {
            Some(c) => {
                let c = float(*c);
                quote!(Some(#c))
            }
            None => quote!(None),
        });
        quote!([#(#entries),*])
    });
    quote!({
        use ::core::option::Option::{#(#used),*};
        [#(#rows),*]
    })
}

/// `text` as a raw string literal, so that it reads as it prints (no `\u{302}` escapes):
/// `r"…"`, with as many `#` as its quotes need.
fn raw_string(text: &str) -> Literal {
    let mut fence = String::new();
    if text.contains('"') {
        fence.push('#');
        while text.contains(&format!("\"{fence}")) {
            fence.push('#');
        }
    }
    // A raw string with a fence its text does not contain always lexes; were it not to,
    // the escaped literal holds the same text.
    (format!("r{fence}\"{text}\"{fence}").parse::<Literal>())
        .unwrap_or_else(|_| Literal::string(text))
}
