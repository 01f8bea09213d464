//! The functions of one joint (`terms_joint_i`, `value_joint_i` …, finished by the
//! runtime's `Swing::from_*`) and of the kinematics (`hand_pose_of`, `jacobian_of`) as
//! Rust; the flat ones are [`super::flat`]'s.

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
        (Kind::Swing { joint, order }, body) => swing_function(entry, *joint, *order, body, n),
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

/// `value_joint_i` and its kin: `Invalid` for a configuration that is not finite.
fn swing_function(
    entry: &EntryPoint,
    joint: usize,
    order: Order,
    body: &Body,
    n: usize,
) -> TokenStream {
    let (lit_n, name) = (
        Literal::usize_unsuffixed(n),
        format_ident!("{}", entry.kind.name()),
    );
    let doc = doc(&format!(
        "Joint {}'s swing angle ({}).",
        joint + 1,
        order.describe()
    ));
    let ty = swing_type(order, &lit_n);
    let statements = statements(&entry.code);
    let result = finish(body, order);
    quote! {
        #doc
        pub fn #name(q: &::swingarm::Config<#lit_n>) -> #ty {
            let q: [f64; #lit_n] = (*q).into();
            if !::swingarm::math::finite(&q) {
                return ::swingarm::Swing::Invalid;
            }
            #statements
            #result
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
        quote!(let q: [f64; #n] = (*q).into();)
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

/// The runtime call finishing a single-joint swing angle from the code's values.
fn finish(body: &Body, order: Order) -> TokenStream {
    let Body::Swing {
        joint,
        terms,
        first,
        second,
    } = body
    else {
        return quote!(::swingarm::Swing::AxisAligned);
    };
    let terms = terms_literal(terms);
    let known = Literal::usize_unsuffixed(*joint);
    let known = quote!(&Self::KNOWN_GRADIENT[#known]);
    let vector = |v: &Vec<_>| {
        let entries = v.iter().map(expr);
        quote!([#(#entries),*])
    };
    let matrix = |m: &Vec<Vec<_>>| {
        let rows = m.iter().map(vector);
        quote!([#(#rows),*])
    };
    match (order, first, second) {
        (Order::Gradient, Some([a, b]), _) => {
            let (a, b) = (vector(a), vector(b));
            quote!(::swingarm::Swing::from_partials(#terms, &::swingarm::FirstPartials { u1: #a, u2: #b }, #known))
        }
        (Order::Hessian, Some([a, b]), Some([c, e])) => {
            let (a, b, c, e) = (vector(a), vector(b), matrix(c), matrix(e));
            quote!(::swingarm::Swing::from_second_partials(
                #terms,
                &::swingarm::FirstPartials { u1: #a, u2: #b },
                &::swingarm::SecondPartials { u1: #c, u2: #e },
                #known,
            ))
        }
        (Order::Value, None, None) => quote!(::swingarm::Swing::from_terms(#terms)),
        _ => quote!(::core::compile_error!(
            "the table's partials do not match the order"
        )),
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
