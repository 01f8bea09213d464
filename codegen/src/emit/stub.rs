//! What a failed `robot!` expansion defines beside its errors, as thiserror's fallback
//! does: the struct as declared and, when the number of joints is known, every item of a
//! generated arm — its constants, its entry points and the runtime's traits — with
//! bodies that never run (the crate does not build). Code that uses the arm then
//! type-checks, and the user sees the description's errors and nothing more.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::{swing_type, unit_struct};
use crate::derive::Order;
use crate::describe::Declaration;

/// The struct of `declaration`, and for an arm of `joints` joints (when known) the
/// items of a generated arm with bodies that never run.
pub fn stub(declaration: &Declaration, joints: Option<usize>) -> TokenStream {
    let structure = unit_struct(declaration);
    let Some(n) = joints.filter(|&n| n > 0) else {
        return structure;
    };
    let name = &declaration.name;
    let lit = Literal::usize_unsuffixed;
    let (n1, n2, n3) = (lit(n), lit(n * n), lit(n * n * n));
    let never = quote!(::core::unreachable!());
    let config = quote!(q: &::swingarm::Config<#n1>);
    let per_joint = (1..=n).map(|j| {
        let terms = format_ident!("terms_joint_{j}");
        let orders = Order::ALL.map(|order| {
            let f = format_ident!("{}_joint_{j}", order.name());
            let ty = swing_type(order, &n1);
            let into = format_ident!("{}_joint_{j}_into", order.name());
            let (params, names) = match order {
                Order::Value => (quote!(), quote!()),
                Order::Gradient => (quote!(gradient: &mut [f64; #n1]), quote!(gradient)),
                Order::Hessian => (
                    quote!(gradient: &mut [f64; #n1], hessian: &mut [f64; #n2]),
                    quote!(gradient, hessian),
                ),
            };
            quote! {
                pub fn #f(#config) -> #ty { let _ = q; #never }
                pub fn #into(q: &[f64; #n1], theta: &mut [f64; 1], #params) -> ::swingarm::SwingState {
                    let _ = (q, theta, #names);
                    #never
                }
            }
        });
        quote! {
            pub fn #terms(#config) -> ::swingarm::Terms { let _ = q; #never }
            #(#orders)*
        }
    });
    let [value, gradient, hessian] = Order::ALL.map(|o| swing_type(o, &n1));
    let states = quote!([::swingarm::SwingState; #n1]);
    let flat = quote! {
        pub fn values_into(q: &[f64; #n1], theta: &mut [f64; #n1]) -> #states { let _ = (q, theta); #never }
        pub fn gradients_into(q: &[f64; #n1], theta: &mut [f64; #n1], gradient: &mut [f64; #n2]) -> #states { let _ = (q, theta, gradient); #never }
        pub fn hessians_into(q: &[f64; #n1], theta: &mut [f64; #n1], gradient: &mut [f64; #n2], hessian: &mut [f64; #n3]) -> #states { let _ = (q, theta, gradient, hessian); #never }
        pub fn values_all(#config) -> [#value; #n1] { let _ = q; #never }
        pub fn gradients_all(#config) -> [#gradient; #n1] { let _ = q; #never }
        pub fn hessians_all(#config) -> [#hessian; #n1] { let _ = q; #never }
        pub fn hand_pose_of(#config) -> ::swingarm::Pose { let _ = q; #never }
        pub fn jacobian_of(#config) -> ::swingarm::Jacobian<#n1> { let _ = q; #never }
    };
    let link = quote! {
        ::swingarm::Link {
            fixed: ::swingarm::Frame::IDENTITY,
            mass: 0.0,
            com: [0.0; 3],
            inertia: [[0.0; 3]; 3],
            limits: ::swingarm::JointLimits::Free,
            friction: 0.0,
        }
    };
    let joint = quote!(joint: ::swingarm::Joint<#n1>);
    quote! {
        #structure

        #[allow(dead_code, unused_variables, missing_docs, clippy::all)]
        impl #name {
            pub const CHAIN: ::swingarm::Chain<#n1> = ::swingarm::Chain {
                base: ::swingarm::Frame::IDENTITY,
                links: [#link; #n1],
                gravity_up: [0.0; 3],
            };
            pub const SWING_DEFINED: [bool; #n1] = [false; #n1];
            pub const UNIT_SELF_SLOPE: [bool; #n1] = [false; #n1];
            pub const FORMULAS: &str = "";
            pub const KNOWN_GRADIENT: [[::core::option::Option<f64>; #n1]; #n1] = [[::core::option::Option::None; #n1]; #n1];
            pub fn formulas() -> &'static str { #never }
            #(#per_joint)*
            #flat
        }

        impl ::swingarm::Arm<#n1> for #name {
            fn name(&self) -> &str { #never }
            fn chain(&self) -> &::swingarm::Chain<#n1> { #never }
        }

        impl ::swingarm::Kinematics<#n1> for #name {
            fn hand_pose(&self, #config) -> ::swingarm::Pose { let _ = q; #never }
            fn jacobian(&self, #config) -> ::swingarm::Jacobian<#n1> { let _ = q; #never }
        }

        #[allow(unused_variables)]
        impl ::swingarm::SwingAngles<#n1> for #name {
            fn swing_terms(&self, #joint, #config) -> ::swingarm::Terms { #never }
            fn swing_angle(&self, #joint, #config) -> #value { #never }
            fn swing_gradient(&self, #joint, #config) -> #gradient { #never }
            fn swing_hessian(&self, #joint, #config) -> #hessian { #never }
        }
    }
}
