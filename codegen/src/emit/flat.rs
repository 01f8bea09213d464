//! The flat entry points as Rust: `values_into`, `gradients_into` and `hessians_into`,
//! and per joint `value_joint_i_into` and its kin, print their table's [`Step`]s (see
//! [`crate::derive`] for the quotient rule they write).

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::print::{binding, expr, segment, trig};
use crate::derive::{Angle, Array, EntryPoint, Order, Step};
use crate::doc::doc;
use crate::expr::Code;

/// What a parameterised entry point adds to a fixed one's form: its name, the
/// arguments before `q`, the statements that bind the parameters its code reads, and a
/// first paragraph of its documentation.
#[derive(Default)]
pub(super) struct Inputs {
    /// The name, when not the table's.
    pub name: Option<proc_macro2::Ident>,
    /// Arguments before `q` (with their trailing comma).
    pub leading: TokenStream,
    /// Statements after the check of `q`.
    pub bindings: TokenStream,
    /// Documentation before the table's.
    pub doc: TokenStream,
}

/// The flat entry point `entry` (of `order`) of an arm of `n` joints, from its steps.
pub(super) fn function(entry: &EntryPoint, steps: &[Step], order: Order, n: usize) -> TokenStream {
    function_with(entry, steps, order, n, &Inputs::default())
}

/// [`function`] with `inputs`.
pub(super) fn function_with(
    entry: &EntryPoint,
    steps: &[Step],
    order: Order,
    n: usize,
    inputs: &Inputs,
) -> TokenStream {
    let n1 = Literal::usize_unsuffixed(n);
    let (params, invalid) = derivative_arrays(order, n * n, n * n * n);
    let (name, code, read) = preamble(entry);
    let name = inputs.name.clone().unwrap_or(name);
    let (leading, bindings, first_doc) = (&inputs.leading, &inputs.bindings, &inputs.doc);
    let classifies = steps.iter().any(Step::classifies);
    // Joints whose swing angle is identically zero keep the initial state.
    let states = if classifies {
        quote!(let mut states = [::swingarm::SwingState::AxisAligned; #n1];)
    } else {
        quote!(let states = [::swingarm::SwingState::AxisAligned; #n1];)
    };
    let body: TokenStream = steps.iter().map(|s| step(code, s, false)).collect();
    let nn = n * n;
    let doc = doc(&format!(
        "Every joint's swing angle ({}) written into flat arrays: `theta[i]` is \
         `θ̂_{{i+1}}`, `gradient[{n} i + j]` is `∂θ̂_{{i+1}}/∂q_{{j+1}}`, \
         `hessian[{nn} i + {n} j + k]` is `∂²θ̂_{{i+1}}/∂q_{{j+1}}∂q_{{k+1}}` (both \
         triangles); every entry is written once. The states say which joints are \
         regular; the derivatives of the others are 0 (undefined there), their angles 0 \
         (Eq. 7) or π. A configuration that is not finite writes 0 everywhere and \
         answers `Invalid` for every joint.",
        order.describe()
    ));
    quote! {
        #first_doc
        #doc
        pub fn #name(#leading q: &[f64; #n1], theta: &mut [f64; #n1], #params) -> [::swingarm::SwingState; #n1] {
            if !::swingarm::math::finite(q) {
                *theta = [0.0; #n1];
                #invalid
                return [::swingarm::SwingState::Invalid; #n1];
            }
            #bindings
            #read
            #states
            #body
            states
        }
    }
}

/// The flat entry point `entry` of joint `joint` (zero-based, of `order`) of an arm of
/// `n` joints, from its steps: `theta[0]`, `gradient[j]`, `hessian[n j + k]`.
pub(super) fn joint_function(
    entry: &EntryPoint,
    steps: &[Step],
    joint: usize,
    order: Order,
    n: usize,
) -> TokenStream {
    joint_function_with(entry, steps, joint, order, n, &Inputs::default())
}

/// [`joint_function`] with `inputs`.
pub(super) fn joint_function_with(
    entry: &EntryPoint,
    steps: &[Step],
    joint: usize,
    order: Order,
    n: usize,
    inputs: &Inputs,
) -> TokenStream {
    let n1 = Literal::usize_unsuffixed(n);
    let (params, invalid) = derivative_arrays(order, n, n * n);
    let (name, code, read) = preamble(entry);
    let name = inputs.name.clone().unwrap_or(name);
    let (leading, bindings, first_doc) = (&inputs.leading, &inputs.bindings, &inputs.doc);
    // A joint whose swing angle is identically zero keeps the initial state.
    let states = if steps.iter().any(Step::classifies) {
        quote!(let mut states = [::swingarm::SwingState::AxisAligned];)
    } else {
        quote!(let states = [::swingarm::SwingState::AxisAligned];)
    };
    let body: TokenStream = steps.iter().map(|s| step(code, s, true)).collect();
    let doc = doc(&format!(
        "Joint {}'s swing angle ({}) written into flat arrays: `theta[0]` is `θ̂_{}`, \
         `gradient[j]` is `∂θ̂_{}/∂q_{{j+1}}`, `hessian[{n} j + k]` is \
         `∂²θ̂_{}/∂q_{{j+1}}∂q_{{k+1}}` (both triangles); every entry is written once. The \
         state says whether it is regular; if not, the derivatives are 0 (undefined there) \
         and the angle 0 (Eq. 7) or π. A configuration that is not finite writes 0 \
         everywhere and answers `Invalid`.",
        joint + 1,
        order.describe(),
        joint + 1,
        joint + 1,
        joint + 1,
    ));
    quote! {
        #first_doc
        #doc
        pub fn #name(#leading q: &[f64; #n1], theta: &mut [f64; 1], #params) -> ::swingarm::SwingState {
            if !::swingarm::math::finite(q) {
                *theta = [0.0];
                #invalid
                return ::swingarm::SwingState::Invalid;
            }
            #bindings
            #read
            #states
            #body
            let [state] = states;
            state
        }
    }
}

/// The derivative parameters of an entry point of `order` (a gradient of `gradient`
/// entries, a Hessian of `hessian`), and what clears them for an invalid configuration.
fn derivative_arrays(order: Order, gradient: usize, hessian: usize) -> (TokenStream, TokenStream) {
    let (g, h) = (
        Literal::usize_unsuffixed(gradient),
        Literal::usize_unsuffixed(hessian),
    );
    match order {
        Order::Value => (quote!(), quote!()),
        Order::Gradient => (
            quote!(gradient: &mut [f64; #g]),
            quote!(*gradient = [0.0; #g];),
        ),
        Order::Hessian => (
            quote!(gradient: &mut [f64; #g], hessian: &mut [f64; #h]),
            quote!(*gradient = [0.0; #g]; *hessian = [0.0; #h];),
        ),
    }
}

/// The entry point's name, its code, and `let _ = q;` where the code does not read `q`.
fn preamble(entry: &EntryPoint) -> (proc_macro2::Ident, &Code, TokenStream) {
    let read = if entry.code.reads_q() {
        TokenStream::new()
    } else {
        quote!(let _ = q;)
    };
    (format_ident!("{}", entry.kind.name()), &entry.code, read)
}

/// The angles of the classified joints: one `atan2`, or every arctangent in one
/// `atan2_all`.
fn angles_step(angles: &[Angle], single: bool) -> TokenStream {
    let index = |a: &Angle| Literal::usize_unsuffixed(if single { 0 } else { a.joint });
    if let [a] = angles {
        let (i, u1, u2) = (index(a), expr(&a.u1), expr(&a.u2));
        return quote!(theta[#i] = states[#i].angle(::swingarm::math::atan2(#u1, #u2)););
    }
    let (u1, u2): (Vec<_>, Vec<_>) = angles.iter().map(|a| (expr(&a.u1), expr(&a.u2))).unzip();
    let stores = angles.iter().enumerate().map(|(k, a)| {
        let (i, k) = (index(a), Literal::usize_unsuffixed(k));
        quote!(theta[#i] = states[#i].angle(angles[#k]);)
    });
    quote! {
        let angles = ::swingarm::math::atan2_all(&[#(#u1),*], &[#(#u2),*]);
        #(#stores)*
    }
}

/// The name of an output array.
fn array(a: Array) -> proc_macro2::Ident {
    match a {
        Array::Theta => format_ident!("theta"),
        Array::Gradient => format_ident!("gradient"),
        Array::Hessian => format_ident!("hessian"),
    }
}

/// One step as Rust; `single` for a single-joint entry point, whose `theta` and states
/// have one entry.
pub(super) fn step(code: &Code, s: &Step, single: bool) -> TokenStream {
    match s {
        Step::Code(0) => {
            let mut out = trig(code);
            out.extend(segment(code, 0));
            out
        }
        Step::Code(k) => segment(code, *k),
        Step::Let(l) => binding(l),
        Step::Store {
            array: a,
            slot,
            value,
        } => {
            let (a, slot, value) = (array(*a), Literal::usize_unsuffixed(*slot), expr(value));
            quote!(#a[#slot] = #value;)
        }
        Step::Clear {
            array: a,
            start,
            len,
        } => {
            let (a, start, len) = (
                array(*a),
                Literal::usize_unsuffixed(*start),
                Literal::usize_unsuffixed(*len),
            );
            quote!(::swingarm::math::clear(#a, #start, #len);)
        }
        Step::Classify {
            joint,
            u1,
            u2,
            scale_squared,
        } => {
            let index = Literal::usize_unsuffixed(if single { 0 } else { *joint });
            let (u1, u2, s) = (expr(u1), expr(u2), expr(scale_squared));
            quote! {
                let state = ::swingarm::SwingState::of(#u1, #u2, #s);
                states[#index] = state;
            }
        }
        Step::Angles(angles) => angles_step(angles, single),
        Step::Regular { then, otherwise } => {
            let then: TokenStream = then.iter().map(|s| step(code, s, single)).collect();
            let otherwise: TokenStream =
                (otherwise.iter()).map(|s| step(code, s, single)).collect();
            quote! {
                if state == ::swingarm::SwingState::Regular {
                    #then
                } else {
                    #otherwise
                }
            }
        }
        Step::Scope(steps) => {
            let steps: TokenStream = steps.iter().map(|s| step(code, s, single)).collect();
            quote!({ #steps })
        }
    }
}
