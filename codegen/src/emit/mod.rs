//! Emission: the derived expressions of one arm as Rust tokens implementing the runtime's
//! traits (`::swingarm::Arm`, `Kinematics`, `SwingAngles`) for a unit struct.
//!
//! The macro, the CLI that writes `generated/`, and the tests all call [`arm`]; it speaks
//! `proc_macro2::TokenStream`, never `proc_macro`. Emitted code is straight-line,
//! allocation-free and panic-free: one `sin_cos` per joint, shared nodes bound once,
//! structural zeros never computed, and the paper's classification and quotient rule
//! left to the runtime's `Swing::from_*` constructors.

mod chain;
mod flat;

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::derive::{Derivation, JointFacts, SwingForms, derive};
use crate::expr::{Arena, Id, emit_block};
use crate::model::Model;

/// How the user declared the type the code is emitted for.
#[derive(Clone)]
pub struct Declaration {
    /// Attributes to put on the struct (doc comments among them).
    pub attrs: Vec<syn::Attribute>,
    /// Its visibility.
    pub vis: syn::Visibility,
    /// Its name.
    pub name: syn::Ident,
}

/// The lints generated items allow, each for a reason: literals are the description's
/// numbers as written (`approx_constant` would flag a limit of 3.141 as π), and the
/// functions are long straight-line code by design.
fn allowed_lints() -> TokenStream {
    quote!(#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, clippy::too_many_lines, clippy::many_single_char_names, clippy::similar_names)])
}

/// The lints generated code is held to, denied on every emitted `impl`: a real-time loop
/// runs it, so no `unwrap`, `expect`, `panic!` or indexing that can go out of bounds.
fn denied_lints() -> TokenStream {
    quote!(#[deny(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing, clippy::panic)])
}

/// The unit struct of `declaration` and its trait implementations for `model`.
pub fn arm(model: &Model, declaration: &Declaration) -> TokenStream {
    let derivation = derive(model);
    let facts: Vec<&JointFacts> = derivation.joints.iter().map(|j| &j.facts).collect();
    let name = &declaration.name;
    let n = Literal::usize_unsuffixed(model.dof());
    let name_text = name.to_string();
    let lints = allowed_lints();
    let denied = denied_lints();
    let chain = chain::chain(model);
    let defined = facts.iter().map(|f| !f.swing_identically_zero);
    let unit = facts.iter().map(|f| f.self_slope_is_minus_one);
    let known = facts.iter().map(|f| known_entries(f));
    let joint_fns = (0..model.dof()).map(|i| joint_functions(&derivation, i, model.dof()));
    let all_fns = all_functions(model.dof());
    let flat_fns = flat::flat_functions(&derivation, model.dof());
    let kinematics = kinematics_functions(&derivation, model.dof());
    let dispatch = dispatch(name, model.dof());
    let structure = unit_struct(declaration);
    let formulas = crate::formulas::formulas(model, None, crate::formulas::Style::Text);
    // One literal per printed line, so a review of generated code reads the formulas.
    let formula_lines = formulas.split_inclusive('\n');
    quote! {
        #structure

        #lints
        #denied
        impl #name {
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
            pub const FORMULAS: &str = ::core::concat!(#(#formula_lines),*);
            /// [`Self::FORMULAS`].
            pub fn formulas() -> &'static str {
                Self::FORMULAS
            }
            /// `KNOWN_GRADIENT[i][j] = Some(c)` where the compiler proved
            /// `∂θ̂_{i+1}/∂q_{j+1} ≡ c`; those partials are never computed.
            pub const KNOWN_GRADIENT: [[::core::option::Option<f64>; #n]; #n] = [#(#known),*];
            #(#joint_fns)*
            #all_fns
            #flat_fns
            #kinematics
        }

        #denied
        impl ::swingarm::Arm<#n> for #name {
            fn name(&self) -> &str {
                #name_text
            }

            fn chain(&self) -> &::swingarm::Chain<#n> {
                &Self::CHAIN
            }
        }

        #denied
        impl ::swingarm::Kinematics<#n> for #name {
            fn hand_pose(&self, q: &::swingarm::Config<#n>) -> ::swingarm::Pose {
                Self::hand_pose_of(q)
            }

            fn jacobian(&self, q: &::swingarm::Config<#n>) -> ::swingarm::Jacobian<#n> {
                Self::jacobian_of(q)
            }
        }

        #dispatch
    }
}

/// The unit struct as declared, with the derives every arm has. A failed `robot!`
/// expansion emits this alone, so code using the type reports nothing more.
pub fn unit_struct(declaration: &Declaration) -> TokenStream {
    let Declaration { attrs, vis, name } = declaration;
    quote! {
        #(#attrs)*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #name;
    }
}

/// The `q` conversion, when the statements read it.
fn read_q(reads: bool, n: usize) -> TokenStream {
    let n = Literal::usize_unsuffixed(n);
    if reads {
        quote!(let q: [f64; #n] = (*q).into();)
    } else {
        quote!(let _ = q;)
    }
}

/// The roots one joint's entry point of `order` (0 value, 1 gradient, 2 Hessian) needs.
fn roots(joint: &SwingForms, norm: Id, order: usize) -> Vec<Id> {
    let mut roots = vec![joint.u1, joint.u2, norm];
    if order >= 1 {
        roots.extend(joint.first.iter().flatten());
    }
    if order >= 2 {
        roots.extend(joint.second.iter().flatten().flatten());
    }
    roots
}

/// The runtime call finishing one joint's swing angle of `order` from emitted values.
fn finish(
    d: &Derivation,
    joint: &SwingForms,
    norm: Id,
    order: usize,
    value: &dyn Fn(Id) -> TokenStream,
) -> TokenStream {
    if joint.facts.swing_identically_zero {
        return quote!(::swingarm::Swing::AxisAligned);
    }
    let terms = terms_literal(d, value, joint, norm, false);
    let known = known_entries(&joint.facts);
    let first = |k: usize| {
        let entries = joint.first.iter().map(|pair| value(pair[k]));
        quote!([#(#entries),*])
    };
    let second = |k: usize| {
        let rows = joint.second.iter().map(|row| {
            let entries = row.iter().map(|pair| value(pair[k]));
            quote!([#(#entries),*])
        });
        quote!([#(#rows),*])
    };
    match order {
        0 => quote!(::swingarm::Swing::from_terms(#terms)),
        1 => {
            let (a, b) = (first(0), first(1));
            quote!(::swingarm::Swing::from_partials(#terms, &::swingarm::FirstPartials { u1: #a, u2: #b }, &#known))
        }
        _ => {
            let (a, b, c, e) = (first(0), first(1), second(0), second(1));
            quote!(::swingarm::Swing::from_second_partials(
                #terms,
                &::swingarm::FirstPartials { u1: #a, u2: #b },
                &::swingarm::SecondPartials { u1: #c, u2: #e },
                &#known,
            ))
        }
    }
}

/// The proven-constant gradient entries of a joint, as an array literal.
fn known_entries(facts: &JointFacts) -> TokenStream {
    let entries = facts.gradient_constant.iter().map(|known| match known {
        Some(c) => {
            let c = chain::float(*c);
            quote!(::core::option::Option::Some(#c))
        }
        None => quote!(::core::option::Option::None),
    });
    quote!([#(#entries),*])
}

/// `‖s*‖²` of a joint as a node, so zeros fold away.
fn norm_squared(arena: &mut Arena, joint: &SwingForms) -> Id {
    let squares: Vec<Id> = joint
        .s_star
        .iter()
        .map(|&s| arena.product(&[s, s]))
        .collect();
    arena.sum(&squares)
}

/// A copy of the derivation's arena with every joint's `‖s*‖²` added, and those nodes.
fn with_norms(d: &Derivation) -> (Arena, Vec<Id>) {
    let mut arena = d.arena.clone();
    let norms = d
        .joints
        .iter()
        .map(|j| norm_squared(&mut arena, j))
        .collect();
    (arena, norms)
}

/// Return types of the three orders.
fn swing_type(order: usize, n: &Literal) -> TokenStream {
    match order {
        0 => quote!(::swingarm::Swing<()>),
        1 => quote!(::swingarm::Swing<::swingarm::Gradient<#n>>),
        _ => quote!(::swingarm::Swing<::swingarm::Derivatives<#n>>),
    }
}

const ORDER_NAMES: [&str; 3] = ["value", "gradient", "hessian"];

/// `terms_joint_i`: the terms of Eq. 6 alone (`u` and the scale of Eq. 7).
fn terms_function(d: &Derivation, arena: &Arena, i: usize, norm: Id, n: usize) -> TokenStream {
    let joint = &d.joints[i];
    let lit_n = Literal::usize_unsuffixed(n);
    let roots = [joint.u1, joint.u2, norm];
    let block = emit_block(arena, &roots);
    let read = read_q(block.reads_q, n);
    let statements = block.statements();
    let terms = terms_literal(d, &|id| block.value(id), joint, norm, true);
    let fn_name = format_ident!("terms_joint_{}", i + 1);
    let doc = format!(
        " Joint {}'s terms of Eq. 6: `u_i1`, `u_i2` and `‖s*‖ ‖g‖`.",
        i + 1
    );
    quote! {
        #[doc = #doc]
        pub fn #fn_name(q: &::swingarm::Config<#lit_n>) -> ::swingarm::Terms {
            #read
            #statements
            #terms
        }
    }
}

/// `::swingarm::Terms { … }` from emitted values: the physical terms (times `‖g‖`) for
/// `terms_joint_i`, the unit-gravity ones where only `θ̂` and its derivatives follow.
fn terms_literal(
    d: &Derivation,
    value: &dyn Fn(Id) -> TokenStream,
    joint: &SwingForms,
    norm: Id,
    physical: bool,
) -> TokenStream {
    let (u1, u2) = (value(joint.u1), value(joint.u2));
    let norm = value(norm);
    if physical {
        let g = Literal::f64_unsuffixed(d.gravity_norm);
        quote!(::swingarm::Terms { u1: #u1 * #g, u2: #u2 * #g, scale: ::swingarm::math::sqrt(#norm) * #g })
    } else {
        quote!(::swingarm::Terms { u1: #u1, u2: #u2, scale: ::swingarm::math::sqrt(#norm) })
    }
}

/// The three single-joint entry points of joint `i`.
fn joint_functions(d: &Derivation, i: usize, n: usize) -> TokenStream {
    let mut arena = d.arena.clone();
    let joint = &d.joints[i];
    let norm = norm_squared(&mut arena, joint);
    let lit_n = Literal::usize_unsuffixed(n);
    let mut out = terms_function(d, &arena, i, norm, n);
    for (order, order_name) in ORDER_NAMES.iter().enumerate() {
        let fn_name = format_ident!("{}_joint_{}", order_name, i + 1);
        let ty = swing_type(order, &lit_n);
        let block = if joint.facts.swing_identically_zero {
            emit_block(&arena, &[])
        } else {
            emit_block(&arena, &roots(joint, norm, order))
        };
        let read = read_q(block.reads_q, n);
        let statements = block.statements();
        let result = finish(d, joint, norm, order, &|id| block.value(id));
        let doc = format!(
            " Joint {}'s swing angle ({}).",
            i + 1,
            [
                "value only",
                "with its gradient",
                "with its gradient and Hessian"
            ][order]
        );
        out.extend(quote! {
            #[doc = #doc]
            pub fn #fn_name(q: &::swingarm::Config<#lit_n>) -> #ty {
                #read
                #statements
                #result
            }
        });
    }
    out
}

/// The three all-joint entry points: the flat ones (`flat.rs`), their arrays turned
/// into `Swing`s.
fn all_functions(n: usize) -> TokenStream {
    let lit = Literal::usize_unsuffixed;
    let (n1, n2, n3) = (lit(n), lit(n * n), lit(n * n * n));
    let (value, gradient, hessian) = (swing_type(0, &n1), swing_type(1, &n1), swing_type(2, &n1));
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

/// `hand_pose_of` and `jacobian_of`.
fn kinematics_functions(d: &Derivation, n: usize) -> TokenStream {
    let lit_n = Literal::usize_unsuffixed(n);
    let pose_roots: Vec<Id> = d
        .position
        .iter()
        .chain(d.rotation.iter().flatten())
        .copied()
        .collect();
    let pose = emit_block(&d.arena, &pose_roots);
    let (read_pose, pose_statements) = (read_q(pose.reads_q, n), pose.statements());
    let position = d.position.iter().map(|&id| pose.value(id));
    let rotation = d.rotation.iter().flatten().map(|&id| pose.value(id));
    let jacobian_roots: Vec<Id> = d.jacobian.iter().flatten().copied().collect();
    let jac = emit_block(&d.arena, &jacobian_roots);
    let (read_jac, jac_statements) = (read_q(jac.reads_q, n), jac.statements());
    // Columns, as nalgebra's `From<[[T; R]; C]>` takes them.
    let columns = (0..n).map(|k| {
        let entries = d.jacobian.iter().map(|row| jac.value(row[k]));
        quote!([#(#entries),*])
    });
    quote! {
        /// The hand pose: origin and axes of the last frame in the base frame (Eq. 16).
        pub fn hand_pose_of(q: &::swingarm::Config<#lit_n>) -> ::swingarm::Pose {
            #read_pose
            #pose_statements
            ::swingarm::Pose {
                position: ::swingarm::nalgebra::Vector3::new(#(#position),*),
                rotation: ::swingarm::nalgebra::Matrix3::new(#(#rotation),*),
            }
        }

        /// The geometric Jacobian (Eq. 17).
        pub fn jacobian_of(q: &::swingarm::Config<#lit_n>) -> ::swingarm::Jacobian<#lit_n> {
            #read_jac
            #jac_statements
            ::swingarm::Jacobian::<#lit_n>::from([#(#columns),*])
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
    let (value, gradient, hessian) = (
        dispatch_on_joint(ORDER_NAMES[0], n),
        dispatch_on_joint(ORDER_NAMES[1], n),
        dispatch_on_joint(ORDER_NAMES[2], n),
    );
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

/// The size of one emitted entry point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EntryStats {
    /// The function's name.
    pub name: String,
    /// Arithmetic operations written out as trees, nothing shared (not counted for the
    /// flat entry points, whose quotient rule is emitted as written).
    pub tree_operations: Option<u64>,
    /// Arithmetic operations with every node of the arena computed once.
    pub operations: usize,
    /// Arithmetic operations emitted: the shared nodes after pairwise
    /// common-subexpression elimination (`expr::emit_block`).
    pub emitted: usize,
}

/// Operation counts of every swing-angle entry point of `model` (sines and cosines not
/// counted): for the single-joint ones as trees, shared and after pairwise elimination
/// (the runtime's quotient rule not included); for the flat ones, the operators of the
/// emitted function, quotient rule included.
pub fn statistics(model: &Model) -> Vec<EntryStats> {
    let d = derive(model);
    let (arena, norms) = with_norms(&d);
    let mut stats = Vec::new();
    let mut push = |name: String, roots: &[Id]| {
        stats.push(EntryStats {
            name,
            tree_operations: Some(arena.tree_operation_count(roots)),
            operations: arena.operation_count(roots),
            emitted: emit_block(&arena, roots).operations,
        });
    };
    for (order, order_name) in ORDER_NAMES.iter().enumerate() {
        for (i, (joint, &norm)) in d.joints.iter().zip(&norms).enumerate() {
            if !joint.facts.swing_identically_zero {
                push(
                    format!("{order_name}_joint_{}", i + 1),
                    &roots(joint, norm, order),
                );
            }
        }
    }
    // The all-joint entry points run the flat ones; their arithmetic is counted in the
    // emitted function, quotient rule included.
    for (order, operations) in flat::flat_operations(&d, model.dof())
        .into_iter()
        .enumerate()
    {
        stats.push(EntryStats {
            name: ["values_into", "gradients_into", "hessians_into"][order].to_string(),
            tree_operations: None,
            operations,
            emitted: operations,
        });
    }
    stats
}

/// The declaration a description file implies: `pub struct NAME;` documented with its
/// summary.
pub fn declaration_of(model: &Model) -> Declaration {
    let summary = model
        .summary
        .clone()
        .unwrap_or_else(|| format!("The arm `{}`.", model.name));
    let doc = format!(" {summary}");
    let extra = " Generated by swingarm from its description; see the file header.";
    Declaration {
        attrs: vec![
            syn::parse_quote!(#[doc = #doc]),
            syn::parse_quote!(#[doc = ""]),
            syn::parse_quote!(#[doc = #extra]),
        ],
        vis: syn::parse_quote!(pub),
        name: format_ident!("{}", model.name),
    }
}

/// A complete, prettyplease-formatted source file for `model`, opening with an
/// `@generated` header naming `source` (the description, as the user named it) and the
/// `command` that regenerates it.
pub fn source_file(model: &Model, source: &str, command: &str) -> String {
    let tokens = arm(model, &declaration_of(model));
    let body = match syn::parse2::<syn::File>(tokens.clone()) {
        Ok(file) => prettyplease::unparse(&file),
        // The emitter builds its tokens from syntax it controls; should it ever produce
        // something syn rejects, the raw tokens still compile-check downstream.
        Err(_) => tokens.to_string(),
    };
    format!(
        "// @generated by swingarm from `{source}`. Do not edit by hand: edit the description\n// and regenerate with `{command}`.\n//! Kinematics of `{}`, compiled from `{source}`.\n\n{body}",
        model.name
    )
}
