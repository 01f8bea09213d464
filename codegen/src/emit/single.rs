//! The functions of one joint (`terms_joint_i`; `value_joint_i` and its kin, which call
//! the flat `value_joint_i_into` and its kin) and of the kinematics (`hand_pose_of`,
//! `jacobian_of`) as Rust; the flat ones are [`super::flat`]'s.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::flat;
use super::print::{expr, float, statements};
use crate::derive::{Body, EntryPoint, Kind, Order, TermsOut};
use crate::doc::doc;
use crate::expr::Expr;

/// One entry point of the table as a function of an arm of `n` joints.
pub(super) fn function(entry: &EntryPoint, n: usize) -> TokenStream {
    match (&entry.kind, &entry.body) {
        (Kind::Flat { order }, Body::Flat(steps)) => flat::function(entry, steps, *order, n),
        (Kind::Terms { joint }, Body::Terms(terms)) => terms_function(entry, *joint, terms, n),
        (Kind::Swing { joint, order }, Body::Flat(steps)) => {
            let mut out = flat::joint_function(entry, steps, *joint, *order, n);
            out.extend(swing_function(*joint, *order, n));
            out
        }
        (Kind::HandPose, Body::Pose { position, rotation }) => {
            pose_function(entry, position, rotation, n)
        }
        (Kind::Jacobian, Body::Jacobian(columns)) => jacobian_function(entry, columns, n),
        (kind, _) => {
            let message = format!("the table gives {} a body it does not have", kind.name());
            quote!(::core::compile_error!(#message);)
        }
    }
}

/// `terms_joint_i`.
fn terms_function(entry: &EntryPoint, joint: usize, terms: &TermsOut, n: usize) -> TokenStream {
    let (lit_n, name) = (
        Literal::usize_unsuffixed(n),
        format_ident!("{}", entry.kind.name()),
    );
    let doc = doc(&format!(
        "Joint {}'s terms of Eq. 6: `u_i1`, `u_i2` and `‖s*‖ ‖g‖` (NaN for a configuration \
         that is not finite).",
        joint + 1
    ));
    let (read, statements) = (read_q(entry, n), statements(&entry.code));
    let terms = terms_literal(terms);
    quote! {
        #doc
        pub fn #name(q: &::swingarm::Config<#lit_n>) -> ::swingarm::Terms {
            #read
            #statements
            #terms
        }
    }
}

/// `value_joint_i` and its kin: the flat entry point (`value_joint_i_into`) into arrays
/// of its own, turned into a `Swing`.
fn swing_function(joint: usize, order: Order, n: usize) -> TokenStream {
    let lit = Literal::usize_unsuffixed;
    let (n1, n2) = (lit(n), lit(n * n));
    let name = format_ident!("{}_joint_{}", order.name(), joint + 1);
    let into = format_ident!("{}_joint_{}_into", order.name(), joint + 1);
    let doc = doc(&format!(
        "Joint {}'s swing angle ({}): [`Self::{into}`] as a `Swing`.",
        joint + 1,
        order.describe()
    ));
    let ty = swing_type(order, &n1);
    let body = match order {
        Order::Value => quote! {
            let mut theta = [0.0];
            let state = Self::#into(&(*q).into(), &mut theta);
            ::swingarm::Swing::<()>::from_flat(state, theta)
        },
        Order::Gradient => quote! {
            let (mut theta, mut gradient) = ([0.0], [0.0; #n1]);
            let state = Self::#into(&(*q).into(), &mut theta, &mut gradient);
            ::swingarm::Swing::<::swingarm::Gradient<#n1>>::from_flat(state, theta, &gradient)
        },
        Order::Hessian => quote! {
            let (mut theta, mut gradient, mut hessian) = ([0.0], [0.0; #n1], [0.0; #n2]);
            let state = Self::#into(&(*q).into(), &mut theta, &mut gradient, &mut hessian);
            ::swingarm::Swing::<::swingarm::Derivatives<#n1>>::from_flat(state, theta, &gradient, &hessian)
        },
    };
    quote! {
        #doc
        pub fn #name(q: &::swingarm::Config<#n1>) -> #ty {
            #body
        }
    }
}

/// `hand_pose_of`.
fn pose_function(
    entry: &EntryPoint,
    position: &[Expr; 3],
    rotation: &[Expr; 9],
    n: usize,
) -> TokenStream {
    let lit_n = Literal::usize_unsuffixed(n);
    let (read, statements) = (read_q(entry, n), statements(&entry.code));
    let (position, rotation) = (position.iter().map(expr), rotation.iter().map(expr));
    quote! {
        /// The hand pose: origin and axes of the last frame in the base frame (Eq. 16).
        pub fn hand_pose_of(q: &::swingarm::Config<#lit_n>) -> ::swingarm::Pose {
            #read
            #statements
            ::swingarm::Pose {
                position: ::swingarm::nalgebra::Vector3::new(#(#position),*),
                rotation: ::swingarm::nalgebra::Matrix3::new(#(#rotation),*),
            }
        }
    }
}

/// `jacobian_of`, its columns as nalgebra's `From<[[T; R]; C]>` takes them.
fn jacobian_function(entry: &EntryPoint, columns: &[[Expr; 6]], n: usize) -> TokenStream {
    let lit_n = Literal::usize_unsuffixed(n);
    let (read, statements) = (read_q(entry, n), statements(&entry.code));
    let columns = columns.iter().map(|c| {
        let entries = c.iter().map(expr);
        quote!([#(#entries),*])
    });
    quote! {
        /// The geometric Jacobian (Eq. 17).
        pub fn jacobian_of(q: &::swingarm::Config<#lit_n>) -> ::swingarm::Jacobian<#lit_n> {
            #read
            #statements
            ::swingarm::Jacobian::<#lit_n>::from([#(#columns),*])
        }
    }
}

/// The `q` conversion, when the code reads it.
fn read_q(entry: &EntryPoint, n: usize) -> TokenStream {
    let n = Literal::usize_unsuffixed(n);
    if entry.code.reads_q() {
        quote!(let q: &[f64; #n] = &(*q).into();)
    } else {
        quote!(let _ = q;)
    }
}

/// `::swingarm::Terms { … }`, times the terms' scale unless it is 1.
fn terms_literal(terms: &TermsOut) -> TokenStream {
    let (u1, u2, norm) = (expr(&terms.u1), expr(&terms.u2), expr(&terms.norm_squared));
    if terms.scale == 1.0 {
        quote!(::swingarm::Terms { u1: #u1, u2: #u2, scale: ::swingarm::math::sqrt(#norm) })
    } else {
        let g = float(terms.scale);
        quote!(::swingarm::Terms { u1: #u1 * #g, u2: #u2 * #g, scale: ::swingarm::math::sqrt(#norm) * #g })
    }
}

/// Return types of the three orders.
pub(super) fn swing_type(order: Order, n: &Literal) -> TokenStream {
    match order {
        Order::Value => quote!(::swingarm::Swing<()>),
        Order::Gradient => quote!(::swingarm::Swing<::swingarm::Gradient<#n>>),
        Order::Hessian => quote!(::swingarm::Swing<::swingarm::Derivatives<#n>>),
    }
}
