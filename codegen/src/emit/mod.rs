//! Emission: a [`Derivation`]'s table of entry points printed as Rust tokens implementing
//! the runtime's traits (`::swingarm::Arm`, `Kinematics`, `SwingAngles`) for a unit
//! struct. A printer and nothing else: every node, name and count comes from the table.
//!
//! The macro, the CLI that writes `generated/`, and the tests all call [`arm`]; it speaks
//! `proc_macro2::TokenStream`, never `proc_macro`. Emitted code is straight-line,
//! allocation-free and panic-free: one `sin_cos` per joint, shared nodes bound once,
//! structural zeros never computed, and the paper's classification and quotient rule
//! left to the runtime's `Swing::from_*` constructors (the flat entry points write the
//! quotient rule the table gives).

mod chain;
mod consts;
mod flat;
mod parametric;
mod print;
mod regressor;
mod single;
mod source;
mod stub;

pub use source::{EmitError, source_file};
pub use stub::stub;

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::derive::{Derivation, Order};
use crate::describe::Declaration;
use single::{function, swing_type};

/// The lints generated items allow, each for a reason: literals are the description's
/// numbers as written (`approx_constant` would flag a limit of 3.141 as π), and the
/// functions are long straight-line code by design.
pub(super) fn allowed_lints() -> TokenStream {
    quote!(#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, clippy::too_many_lines, clippy::many_single_char_names, clippy::similar_names)])
}

/// The lints generated code is held to, denied on every emitted `impl`: a real-time loop
/// runs it, so no `unwrap`, `expect`, `panic!` or indexing that can go out of bounds.
pub(super) fn denied_lints() -> TokenStream {
    quote!(#[deny(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing, clippy::panic)])
}

/// The unit struct of `declaration` and its trait implementations, printed from
/// `derivation`.
pub fn arm(derivation: &Derivation, declaration: &Declaration) -> TokenStream {
    let name = &declaration.name;
    let n = derivation.model().dof();
    let lit_n = Literal::usize_unsuffixed(n);
    let name_text = name.to_string();
    let (lints, denied) = (allowed_lints(), denied_lints());
    let constants = consts::constants(derivation);
    let functions: TokenStream = (derivation.entry_points.iter())
        .map(|e| function(e, n))
        .collect();
    let all = all_functions(n);
    let dispatch = dispatch(name, n);
    let structure = unit_struct(declaration);
    let parameterised = parametric::parametric(derivation, declaration);
    quote! {
        #structure

        #lints
        #denied
        impl #name {
            #constants
            #functions
            #all
        }

        #denied
        impl ::swingarm::Arm<#lit_n> for #name {
            fn name(&self) -> &str {
                #name_text
            }

            fn chain(&self) -> &::swingarm::Chain<#lit_n> {
                &Self::CHAIN
            }
        }

        #denied
        impl ::swingarm::Kinematics<#lit_n> for #name {
            fn hand_pose(&self, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Pose {
                Self::hand_pose_of(q)
            }

            fn jacobian(&self, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Jacobian<#lit_n> {
                Self::jacobian_of(q)
            }
        }

        #dispatch

        #parameterised
    }
}

/// The unit struct as declared, with the derives every arm has.
pub fn unit_struct(declaration: &Declaration) -> TokenStream {
    let Declaration { attrs, vis, name } = declaration;
    quote! {
        #(#attrs)*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #name;
    }
}

/// The three all-joint entry points: the flat ones, their arrays turned into `Swing`s.
fn all_functions(n: usize) -> TokenStream {
    let lit = Literal::usize_unsuffixed;
    let (n1, n2, n3) = (lit(n), lit(n * n), lit(n * n * n));
    let [value, gradient, hessian] = Order::ALL.map(|o| swing_type(o, &n1));
    quote! {
        /// Every joint's swing angle (value only), sharing all work ([`Self::values_into`]).
        pub fn values_all(q: &::swingarm::Config<#n1>) -> [#value; #n1] {
            let mut theta = [0.0; #n1];
            let states = Self::values_into(&(*q).into(), &mut theta);
            ::swingarm::Swing::<()>::all_from_flat(&states, &theta)
        }
        /// Every joint's swing angle with its gradient, sharing all work
        /// ([`Self::gradients_into`]).
        pub fn gradients_all(q: &::swingarm::Config<#n1>) -> [#gradient; #n1] {
            let (mut theta, mut gradient) = ([0.0; #n1], [0.0; #n2]);
            let states = Self::gradients_into(&(*q).into(), &mut theta, &mut gradient);
            ::swingarm::Swing::<::swingarm::Gradient<#n1>>::all_from_flat(&states, &theta, &gradient)
        }
        /// Every joint's swing angle with its gradient and Hessian, sharing all work
        /// ([`Self::hessians_into`]).
        pub fn hessians_all(q: &::swingarm::Config<#n1>) -> [#hessian; #n1] {
            let (mut theta, mut gradient, mut hessian) = ([0.0; #n1], [0.0; #n2], [0.0; #n3]);
            let states = Self::hessians_into(&(*q).into(), &mut theta, &mut gradient, &mut hessian);
            ::swingarm::Swing::<::swingarm::Derivatives<#n1>>::all_from_flat(&states, &theta, &gradient, &hessian)
        }
    }
}

/// `Self::PREFIX_joint_1(q)` … by `joint.index()`: a `match` with the last joint as the
/// catch-all (indices are below `N` by construction), or the call itself for a one-joint
/// arm (a lone catch-all arm is what clippy's `match_single_binding` rejects).
fn dispatch_on_joint(prefix: &str, n: usize) -> TokenStream {
    let call = |i: usize| {
        let f = format_ident!("{prefix}_joint_{}", i + 1);
        quote!(Self::#f(q))
    };
    if n == 1 {
        let only = call(0);
        return quote!({ let _ = joint; #only });
    }
    let arms = (0..n).map(|i| {
        let body = call(i);
        if i + 1 == n {
            quote!(_ => #body)
        } else {
            let index = Literal::usize_unsuffixed(i);
            quote!(#index => #body)
        }
    });
    quote!(match joint.index() { #(#arms),* })
}

/// `impl SwingAngles`: single-joint methods dispatch on the joint, all-joint methods call
/// the shared entry points.
fn dispatch(name: &syn::Ident, n: usize) -> TokenStream {
    let lit_n = Literal::usize_unsuffixed(n);
    let denied = denied_lints();
    let terms = dispatch_on_joint("terms", n);
    let [value, gradient, hessian] = Order::ALL.map(|o| dispatch_on_joint(o.name(), n));
    quote! {
        #denied
        impl ::swingarm::SwingAngles<#lit_n> for #name {
            fn swing_terms(&self, joint: ::swingarm::Joint<#lit_n>, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Terms {
                #terms
            }

            fn swing_angle(&self, joint: ::swingarm::Joint<#lit_n>, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Swing<()> {
                #value
            }

            fn swing_gradient(&self, joint: ::swingarm::Joint<#lit_n>, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Swing<::swingarm::Gradient<#lit_n>> {
                #gradient
            }

            fn swing_hessian(&self, joint: ::swingarm::Joint<#lit_n>, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Swing<::swingarm::Derivatives<#lit_n>> {
                #hessian
            }

            fn swing_angles(&self, q: &::swingarm::Config<#lit_n>) -> [::swingarm::Swing<()>; #lit_n] {
                Self::values_all(q)
            }

            fn swing_gradients(&self, q: &::swingarm::Config<#lit_n>) -> [::swingarm::Swing<::swingarm::Gradient<#lit_n>>; #lit_n] {
                Self::gradients_all(q)
            }

            fn swing_hessians(&self, q: &::swingarm::Config<#lit_n>) -> [::swingarm::Swing<::swingarm::Derivatives<#lit_n>>; #lit_n] {
                Self::hessians_all(q)
            }
        }
    }
}
