//! The run-time parameters as Rust, for an arm whose description declares a payload or
//! `parameters`: the parameter type (`K1207iParams`, `Default` the description's
//! values), the parameterised entry points beside the fixed-value ones
//! (`hessians_with_into(params, q, …)` and their kin, `parameter_gradients_into`), and
//! an arm value holding its parameters (`K1207iParameterised`) that implements the
//! runtime's traits, and `::swingarm::Carry` when a payload is declared; beside them the
//! gravity torque's regressor (`gravity_regressor_into`, [`super::regressor`]).

use std::collections::BTreeSet;

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

use super::flat::{Inputs, function_with, joint_function_with, step};
use super::print::{expr, float, statements};
use super::single::swing_type;
use super::{chain, denied_lints};
use crate::derive::{Body, Derivation, EntryPoint, Kind, Order, Parametric, Step};
use crate::describe::Declaration;
use crate::doc::doc;
use crate::expr::{Code, Expr};
use crate::model::{Body as Owner, Model};

/// The names of what is emitted for arm `name`.
struct Names {
    arm: Ident,
    params: Ident,
    value: Ident,
}

/// Everything emitted for the parameters of `derivation`, or nothing when it has none.
pub(super) fn parametric(derivation: &Derivation, declaration: &Declaration) -> TokenStream {
    let Some(parametric) = &derivation.parametric else {
        return TokenStream::new();
    };
    let name = &declaration.name;
    let names = Names {
        arm: name.clone(),
        params: format_ident!("{name}Params"),
        value: format_ident!("{name}Parameterised"),
    };
    let vis = &declaration.vis;
    let n = parametric.model.dof();
    let params = params_type(parametric, &names, vis);
    let functions: TokenStream = (parametric.mirrored().iter())
        .map(|e| function(parametric, e, &names, n))
        .collect();
    let gradient = parametric
        .parameter_gradient()
        .map(|e| parameter_gradient(parametric, e, &names, n))
        .unwrap_or_default();
    let all = all_functions(&names, n);
    let regressor = super::regressor::function(&parametric.regressor);
    let value = arm_value(parametric, &names, vis, n);
    let (lints, denied) = (super::allowed_lints(), denied_lints());
    quote! {
        #params

        #lints
        #denied
        impl #name {
            #functions
            #all
            #gradient
            #regressor
        }

        #value
    }
}

/// The fields of the parameter type: `(field, components)`, `components` 1 for a mass
/// and 3 for a centre of mass, in the order of [`Parametric::scalars`].
fn fields(parametric: &Parametric) -> Vec<(String, usize, Option<Owner>)> {
    let mut out: Vec<(String, usize, Option<Owner>)> = Vec::new();
    for scalar in &parametric.scalars {
        let (field, index) = scalar.field();
        match index {
            None => out.push((field, 1, Some(scalar.body))),
            Some(0) => out.push((field, 3, Some(scalar.body))),
            Some(_) => {}
        }
    }
    out
}

/// `params.payload_mass` or `params.payload_com[0]` for scalar `p`, on `of`.
fn read(parametric: &Parametric, p: usize, of: &TokenStream) -> TokenStream {
    let (field, index) = parametric.scalars[p].field();
    let field = format_ident!("{field}");
    match index {
        None => quote!(#of.#field),
        Some(a) => {
            let a = Literal::usize_unsuffixed(a);
            quote!(#of.#field[#a])
        }
    }
}

/// The parameter type, its defaults, its scalars as an array and its check.
fn params_type(parametric: &Parametric, names: &Names, vis: &syn::Visibility) -> TokenStream {
    let Names { arm, params, .. } = names;
    let model = &parametric.model;
    let count = Literal::usize_unsuffixed(parametric.scalars.len());
    let declared = fields(parametric).into_iter().map(|(field, width, body)| {
        let ident = format_ident!("{field}");
        let what = match body {
            Some(Owner::Payload) if width == 1 => "The payload's mass (kg).".to_string(),
            Some(Owner::Payload) => {
                "The payload's centre of mass in the hand frame (m).".to_string()
            }
            Some(Owner::Link(k)) if width == 1 => format!("Link {}'s mass (kg).", k + 1),
            Some(Owner::Link(k)) => {
                format!("Link {}'s centre of mass in frame {} (m).", k + 1, k + 1)
            }
            None => String::new(),
        };
        let doc = doc(&what);
        let ty = if width == 1 {
            quote!(f64)
        } else {
            quote!([f64; 3])
        };
        quote!(#doc pub #ident: #ty)
    });
    let defaults = fields(parametric).into_iter().map(|(field, _, _)| {
        let ident = format_ident!("{field}");
        let values: Vec<TokenStream> = (parametric.scalars.iter())
            .filter(|s| s.field().0 == field)
            .map(|&s| float(model.default_of(s)))
            .collect();
        if values.len() == 1 {
            let v = &values[0];
            quote!(#ident: #v)
        } else {
            quote!(#ident: [#(#values),*])
        }
    });
    let scalar_names = parametric.scalars.iter().map(|s| s.name());
    let this = quote!(self);
    let reads: Vec<TokenStream> = (0..parametric.scalars.len())
        .map(|p| read(parametric, p, &this))
        .collect();
    let writes = (0..parametric.scalars.len()).map(|p| {
        let target = read(parametric, p, &quote!(params));
        let p = Literal::usize_unsuffixed(p);
        quote!(#target = values[#p];)
    });
    let checks = (parametric.scalars.iter().enumerate()).map(|(p, s)| {
        let value = &reads[p];
        let label = format!("{params}::{}", s.name());
        match s.axis {
            None => quote! {
                let value = #value;
                if !(value == 0.0 || (::swingarm::admissible::MIN_MASS..=::swingarm::admissible::MAX_MASS).contains(&value)) {
                    return Err(::swingarm::ParameterError { name: #label, value, admissible: "zero or a finite number from 1e-6 to 1e6 kg" });
                }
            },
            Some(_) => quote! {
                let value = #value;
                if !(-::swingarm::admissible::MAX_LENGTH..=::swingarm::admissible::MAX_LENGTH).contains(&value) {
                    return Err(::swingarm::ParameterError { name: #label, value, admissible: "a finite number from -1e3 to 1e3 m" });
                }
            },
        }
    });
    let lints = super::allowed_lints();
    let type_doc = doc(&format!(
        "The run-time inertial parameters of [`{arm}`]: the swing angles of \
         [`{arm}::hessians_with_into`] and its kin, and of [`{}`], are those of the arm \
         with these values. `Default` gives the description's.",
        names.value
    ));
    quote! {
        #type_doc
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #params {
            #(#declared,)*
        }

        #lints
        impl #params {
            /// The description's values.
            pub const DEFAULT: #params = #params { #(#defaults,)* };
            /// The scalar parameters, in the order of [`Self::to_array`].
            pub const NAMES: [&'static str; #count] = [#(#scalar_names),*];

            /// Every scalar parameter, in the order of [`Self::NAMES`].
            pub fn to_array(&self) -> [f64; #count] {
                [#(#reads),*]
            }

            /// The parameters from their scalars, in the order of [`Self::NAMES`].
            pub fn from_array(values: [f64; #count]) -> Self {
                let mut params = Self::DEFAULT;
                #(#writes)*
                params
            }

            /// `Ok` when every parameter is admissible (a mass zero or from 1e-6 to 1e6
            /// kg, a coordinate within 1e3 m), else the first that is not, named.
            pub fn check(&self) -> ::core::result::Result<(), ::swingarm::ParameterError> {
                #(#checks)*
                Ok(())
            }
        }

        impl ::core::default::Default for #params {
            fn default() -> Self {
                Self::DEFAULT
            }
        }
    }
}

/// The parameter identifiers `code` and the expressions of `steps` read.
fn read_parameters(parametric: &Parametric, code: &Code, steps: &[Step]) -> BTreeSet<usize> {
    let idents: Vec<String> = (0..parametric.scalars.len())
        .map(|p| parametric.ident(p))
        .collect();
    let mut used = BTreeSet::new();
    let mut visit = |e: &Expr| collect(e, &idents, &mut used);
    for l in code.lets() {
        visit(&l.value);
    }
    for root in code.roots.iter().flatten() {
        visit(root);
    }
    for s in steps {
        step_exprs(s, &mut visit);
    }
    used
}

fn collect(e: &Expr, idents: &[String], used: &mut BTreeSet<usize>) {
    match e {
        Expr::Var(name) => {
            if let Some(p) = idents.iter().position(|i| i == name.as_str()) {
                used.insert(p);
            }
        }
        Expr::Sum(terms) => terms.iter().for_each(|t| collect(t, idents, used)),
        Expr::Product { factors, .. } => factors.iter().for_each(|t| collect(t, idents, used)),
        Expr::Quotient(a, b) => {
            collect(a, idents, used);
            collect(b, idents, used);
        }
        Expr::Number(_) | Expr::Cos(_) | Expr::Sin(_) => {}
    }
}

fn step_exprs(s: &Step, visit: &mut dyn FnMut(&Expr)) {
    match s {
        Step::Let(l) => visit(&l.value),
        Step::Store { value, .. } => visit(value),
        Step::Classify {
            u1,
            u2,
            scale_squared,
            ..
        } => {
            visit(u1);
            visit(u2);
            visit(scale_squared);
        }
        Step::Angles(angles) => angles.iter().for_each(|a| {
            visit(&a.u1);
            visit(&a.u2);
        }),
        Step::Regular { then, otherwise } => {
            then.iter()
                .chain(otherwise)
                .for_each(|s| step_exprs(s, visit));
        }
        Step::Scope(steps) => steps.iter().for_each(|s| step_exprs(s, visit)),
        Step::Code(_) | Step::Clear { .. } => {}
    }
}

/// `let payload_mass = params.payload_mass;` for each parameter the entry point reads;
/// `let _ = params;` when it reads none (a joint whose swing angle no parameter moves).
fn bindings(parametric: &Parametric, code: &Code, steps: &[Step]) -> TokenStream {
    let params = quote!(params);
    let read_parameters = read_parameters(parametric, code, steps);
    if read_parameters.is_empty() {
        return quote!(let _ = params;);
    }
    (read_parameters.into_iter())
        .map(|p| {
            let ident = format_ident!("{}", parametric.ident(p));
            let value = read(parametric, p, &params);
            quote!(let #ident = #value;)
        })
        .collect()
}

/// The table's name with `_with` before `_into`, or after it when it has none.
fn with_name(kind: &Kind) -> Ident {
    let name = kind.name();
    match name.strip_suffix("_into") {
        Some(stem) => format_ident!("{stem}_with_into"),
        None => format_ident!("{name}_with"),
    }
}

/// One parameterised entry point of the table.
fn function(parametric: &Parametric, entry: &EntryPoint, names: &Names, n: usize) -> TokenStream {
    let params = &names.params;
    let first = doc(&format!(
        "With the run-time parameters `params` ([`{params}`]); the same with the \
         description's values is the fixed-value entry point of the same name without \
         `_with`."
    ));
    match (&entry.kind, &entry.body) {
        (Kind::Flat { order }, Body::Flat(steps)) => {
            let inputs = Inputs {
                name: Some(with_name(&entry.kind)),
                leading: quote!(params: &#params,),
                bindings: bindings(parametric, &entry.code, steps),
                doc: first,
            };
            function_with(entry, steps, *order, n, &inputs)
        }
        (Kind::Swing { joint, order }, Body::Flat(steps)) => {
            let inputs = Inputs {
                name: Some(with_name(&entry.kind)),
                leading: quote!(params: &#params,),
                bindings: bindings(parametric, &entry.code, steps),
                doc: first,
            };
            let mut out = joint_function_with(entry, steps, *joint, *order, n, &inputs);
            out.extend(swing_function(*joint, *order, n, params));
            out
        }
        (Kind::Terms { joint }, Body::Terms(terms)) => {
            let name = with_name(&entry.kind);
            let lit_n = Literal::usize_unsuffixed(n);
            let bind = bindings(parametric, &entry.code, &[]);
            let read_q = if entry.code.reads_q() {
                quote!(let q: &[f64; #lit_n] = &(*q).into();)
            } else {
                quote!(let _ = q;)
            };
            let statements = statements(&entry.code);
            let (u1, u2, norm) = (expr(&terms.u1), expr(&terms.u2), expr(&terms.norm_squared));
            let g = float(terms.scale);
            let doc = doc(&format!(
                "Joint {}'s terms of Eq. 6 with the run-time parameters `params`: `u_i1`, \
                 `u_i2` and `‖s*‖ ‖g‖` (NaN for a configuration that is not finite).",
                joint + 1
            ));
            quote! {
                #doc
                pub fn #name(params: &#params, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Terms {
                    #bind
                    #read_q
                    #statements
                    ::swingarm::Terms { u1: #u1 * #g, u2: #u2 * #g, scale: ::swingarm::math::sqrt(#norm) * #g }
                }
            }
        }
        (kind, _) => {
            let message = format!("the table gives {} a body it does not have", kind.name());
            quote!(::core::compile_error!(#message);)
        }
    }
}

/// `value_joint_i_with` and its kin: `value_joint_i_with_into` as a `Swing`.
fn swing_function(joint: usize, order: Order, n: usize, params: &Ident) -> TokenStream {
    let lit = Literal::usize_unsuffixed;
    let (n1, n2) = (lit(n), lit(n * n));
    let name = format_ident!("{}_joint_{}_with", order.name(), joint + 1);
    let into = format_ident!("{}_joint_{}_with_into", order.name(), joint + 1);
    let doc = doc(&format!(
        "Joint {}'s swing angle ({}) with the run-time parameters `params`: \
         [`Self::{into}`] as a `Swing`.",
        joint + 1,
        order.describe()
    ));
    let ty = swing_type(order, &n1);
    let body = match order {
        Order::Value => quote! {
            let mut theta = [0.0];
            let state = Self::#into(params, &(*q).into(), &mut theta);
            ::swingarm::Swing::<()>::from_flat(state, theta)
        },
        Order::Gradient => quote! {
            let (mut theta, mut gradient) = ([0.0], [0.0; #n1]);
            let state = Self::#into(params, &(*q).into(), &mut theta, &mut gradient);
            ::swingarm::Swing::<::swingarm::Gradient<#n1>>::from_flat(state, theta, &gradient)
        },
        Order::Hessian => quote! {
            let (mut theta, mut gradient, mut hessian) = ([0.0], [0.0; #n1], [0.0; #n2]);
            let state = Self::#into(params, &(*q).into(), &mut theta, &mut gradient, &mut hessian);
            ::swingarm::Swing::<::swingarm::Derivatives<#n1>>::from_flat(state, theta, &gradient, &hessian)
        },
    };
    quote! {
        #doc
        pub fn #name(params: &#params, q: &::swingarm::Config<#n1>) -> #ty {
            #body
        }
    }
}

/// The three all-joint `Swing` forms of the parameterised flat entry points.
fn all_functions(names: &Names, n: usize) -> TokenStream {
    let params = &names.params;
    let lit = Literal::usize_unsuffixed;
    let (n1, n2, n3) = (lit(n), lit(n * n), lit(n * n * n));
    let [value, gradient, hessian] = Order::ALL.map(|o| swing_type(o, &n1));
    quote! {
        /// Every joint's swing angle (value only) with the run-time parameters `params`
        /// ([`Self::values_with_into`]).
        pub fn values_with(params: &#params, q: &::swingarm::Config<#n1>) -> [#value; #n1] {
            let mut theta = [0.0; #n1];
            let states = Self::values_with_into(params, &(*q).into(), &mut theta);
            ::swingarm::Swing::<()>::all_from_flat(&states, &theta)
        }
        /// Every joint's swing angle with its gradient, with the run-time parameters
        /// `params` ([`Self::gradients_with_into`]).
        pub fn gradients_with(params: &#params, q: &::swingarm::Config<#n1>) -> [#gradient; #n1] {
            let (mut theta, mut gradient) = ([0.0; #n1], [0.0; #n2]);
            let states = Self::gradients_with_into(params, &(*q).into(), &mut theta, &mut gradient);
            ::swingarm::Swing::<::swingarm::Gradient<#n1>>::all_from_flat(&states, &theta, &gradient)
        }
        /// Every joint's swing angle with its gradient and Hessian, with the run-time
        /// parameters `params` ([`Self::hessians_with_into`]).
        pub fn hessians_with(params: &#params, q: &::swingarm::Config<#n1>) -> [#hessian; #n1] {
            let (mut theta, mut gradient, mut hessian) = ([0.0; #n1], [0.0; #n2], [0.0; #n3]);
            let states = Self::hessians_with_into(params, &(*q).into(), &mut theta, &mut gradient, &mut hessian);
            ::swingarm::Swing::<::swingarm::Derivatives<#n1>>::all_from_flat(&states, &theta, &gradient, &hessian)
        }
    }
}

/// `parameter_gradients_into`: every joint's `θ̂_i` and `∂θ̂_i/∂π_p`.
fn parameter_gradient(
    parametric: &Parametric,
    entry: &EntryPoint,
    names: &Names,
    n: usize,
) -> TokenStream {
    let Body::Flat(steps) = &entry.body else {
        return quote!(::core::compile_error!("the parameters' gradient has no steps"););
    };
    let params = &names.params;
    let count = parametric.scalars.len();
    let (n1, np) = (
        Literal::usize_unsuffixed(n),
        Literal::usize_unsuffixed(n * count),
    );
    let bind = bindings(parametric, &entry.code, steps);
    let read_q = if entry.code.reads_q() {
        TokenStream::new()
    } else {
        quote!(let _ = q;)
    };
    let states = if steps.iter().any(Step::classifies) {
        quote!(let mut states = [::swingarm::SwingState::AxisAligned; #n1];)
    } else {
        quote!(let states = [::swingarm::SwingState::AxisAligned; #n1];)
    };
    let body: TokenStream = steps.iter().map(|s| step(&entry.code, s, false)).collect();
    let listed = (parametric.scalars.iter())
        .map(|s| format!("`{}`", s.name()))
        .collect::<Vec<_>>()
        .join(", ");
    let doc = doc(&format!(
        "Every joint's swing angle and its partials by the run-time parameters: \
         `theta[i]` is `θ̂_{{i+1}}`, `gradient[{count} i + p]` is `∂θ̂_{{i+1}}/∂π_p` for \
         the parameters in the order of [`{params}::NAMES`] ({listed}). The states say \
         which joints are regular; the partials of the others are 0 (undefined there). A \
         configuration that is not finite writes 0 everywhere and answers `Invalid`."
    ));
    quote! {
        #doc
        pub fn parameter_gradients_into(params: &#params, q: &[f64; #n1], theta: &mut [f64; #n1], gradient: &mut [f64; #np]) -> [::swingarm::SwingState; #n1] {
            if !::swingarm::math::finite(q) {
                *theta = [0.0; #n1];
                *gradient = [0.0; #np];
                return [::swingarm::SwingState::Invalid; #n1];
            }
            #bind
            #read_q
            #states
            #body
            states
        }
    }
}

/// The chain literal of `model`'s links with no payload (the description's values).
fn bare_chain(model: &Model) -> TokenStream {
    let mut bare = model.clone();
    bare.parameters = Default::default();
    chain::chain(&bare)
}

/// The arm value holding its parameters, and its trait impls.
fn arm_value(
    parametric: &Parametric,
    names: &Names,
    vis: &syn::Visibility,
    n: usize,
) -> TokenStream {
    let Names { arm, params, value } = names;
    let lit_n = Literal::usize_unsuffixed(n);
    let model = &parametric.model;
    let bare = bare_chain(model);
    let name_text = arm.to_string();
    let (lints, denied) = (super::allowed_lints(), denied_lints());
    let links = model.parameters.links.iter().map(|l| {
        let k = Literal::usize_unsuffixed(l.link);
        let mut out = TokenStream::new();
        if l.mass {
            let field = format_ident!("link{}_mass", l.link + 1);
            out.extend(quote!(chain.links[#k].mass = params.#field;));
        }
        if l.com {
            let field = format_ident!("link{}_com", l.link + 1);
            out.extend(quote!(chain.links[#k].com = params.#field;));
        }
        out
    });
    let payload = model.parameters.payload;
    let (payload_field, payload_of, carry) = match payload {
        None => (quote!(), quote!(), quote!()),
        Some(p) => {
            let inertia = p.inertia.unwrap_or([[0.0; 3]; 3]);
            let rows = inertia.iter().map(|row| {
                let row = row.iter().map(|&x| float(x));
                quote!([#(#row),*])
            });
            (
                quote!(payload: ::swingarm::Payload,),
                quote! {
                    /// The payload the description gives: its values and its inertia.
                    pub const DEFAULT_PAYLOAD: ::swingarm::Payload = ::swingarm::Payload {
                        mass: #params::DEFAULT.payload_mass,
                        com: #params::DEFAULT.payload_com,
                        inertia: [#(#rows),*],
                    };
                },
                quote! {
                    #denied
                    impl ::swingarm::Carry<#lit_n> for #value {
                        fn payload(&self) -> &::swingarm::Payload {
                            &self.payload
                        }

                        fn carry(&mut self, payload: ::swingarm::Payload) -> ::core::result::Result<(), ::swingarm::ParameterError> {
                            payload.check()?;
                            self.params.payload_mass = payload.mass;
                            self.params.payload_com = payload.com;
                            self.payload = payload;
                            self.chain = Self::chain_of(&self.params, &self.payload);
                            Ok(())
                        }
                    }
                },
            )
        }
    };
    let (payload_init, payload_set, carried) = if payload.is_some() {
        (
            quote!(payload: Self::DEFAULT_PAYLOAD,),
            quote! {
                self.payload.mass = params.payload_mass;
                self.payload.com = params.payload_com;
            },
            quote!(chain.carrying(payload)),
        )
    } else {
        (quote!(), quote!(), quote!(chain))
    };
    let start = if model.parameters.links.is_empty() {
        quote!(let chain = Self::BARE_CHAIN; let _ = params;)
    } else {
        quote!(let mut chain = Self::BARE_CHAIN;)
    };
    let payload_arg = if payload.is_some() {
        quote!(payload: &::swingarm::Payload)
    } else {
        quote!(_payload: &())
    };
    let payload_ref = if payload.is_some() {
        quote!(&self.payload)
    } else {
        quote!(&())
    };
    let default_payload_ref = if payload.is_some() {
        quote!(&Self::DEFAULT_PAYLOAD)
    } else {
        quote!(&())
    };
    let dispatch = |prefix: &str| {
        let arms = (0..n).map(|i| {
            let f = format_ident!("{prefix}_joint_{}_with", i + 1);
            let call = quote!(#arm::#f(&self.params, q));
            if i + 1 == n {
                quote!(_ => #call)
            } else {
                let index = Literal::usize_unsuffixed(i);
                quote!(#index => #call)
            }
        });
        if n == 1 {
            let f = format_ident!("{prefix}_joint_1_with");
            quote!({ let _ = joint; #arm::#f(&self.params, q) })
        } else {
            quote!(match joint.index() { #(#arms),* })
        }
    };
    let terms = dispatch("terms");
    let [one_value, one_gradient, one_hessian] = Order::ALL.map(|o| dispatch(o.name()));
    let value_doc = doc(&format!(
        "[`{arm}`] with its run-time parameters held: the runtime's traits evaluate the \
         arm as it is now{}. `Default` holds the description's values.",
        if payload.is_some() {
            ", and `::swingarm::Carry` changes its payload between evaluations without \
             allocating"
        } else {
            ""
        }
    ));
    quote! {
        #value_doc
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #value {
            params: #params,
            #payload_field
            chain: ::swingarm::Chain<#lit_n>,
        }

        #lints
        #denied
        impl #value {
            /// The description's links, before any parameter is applied and with no
            /// payload.
            pub const BARE_CHAIN: ::swingarm::Chain<#lit_n> = #bare;
            #payload_of

            /// The arm with `params`, each checked ([`#params::check`]).
            pub fn new(params: #params) -> ::core::result::Result<Self, ::swingarm::ParameterError> {
                let mut arm = Self::default();
                arm.set_params(params)?;
                Ok(arm)
            }

            /// The parameters held now.
            pub fn params(&self) -> &#params {
                &self.params
            }

            /// Hold `params` from the next evaluation on; inadmissible ones are refused
            /// and the ones held before kept.
            pub fn set_params(&mut self, params: #params) -> ::core::result::Result<(), ::swingarm::ParameterError> {
                params.check()?;
                self.params = params;
                #payload_set
                self.chain = Self::chain_of(&self.params, #payload_ref);
                Ok(())
            }

            /// The chain with `params` and `payload`.
            fn chain_of(params: &#params, #payload_arg) -> ::swingarm::Chain<#lit_n> {
                #start
                #(#links)*
                #carried
            }
        }

        impl ::core::default::Default for #value {
            fn default() -> Self {
                let params = #params::DEFAULT;
                Self {
                    params,
                    #payload_init
                    chain: Self::chain_of(&params, #default_payload_ref),
                }
            }
        }

        #denied
        impl ::swingarm::Arm<#lit_n> for #value {
            fn name(&self) -> &str {
                #name_text
            }

            fn chain(&self) -> &::swingarm::Chain<#lit_n> {
                &self.chain
            }
        }

        #denied
        impl ::swingarm::Kinematics<#lit_n> for #value {
            fn hand_pose(&self, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Pose {
                #arm::hand_pose_of(q)
            }

            fn jacobian(&self, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Jacobian<#lit_n> {
                #arm::jacobian_of(q)
            }
        }

        #denied
        impl ::swingarm::SwingAngles<#lit_n> for #value {
            fn swing_terms(&self, joint: ::swingarm::Joint<#lit_n>, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Terms {
                #terms
            }

            fn swing_angle(&self, joint: ::swingarm::Joint<#lit_n>, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Swing<()> {
                #one_value
            }

            fn swing_gradient(&self, joint: ::swingarm::Joint<#lit_n>, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Swing<::swingarm::Gradient<#lit_n>> {
                #one_gradient
            }

            fn swing_hessian(&self, joint: ::swingarm::Joint<#lit_n>, q: &::swingarm::Config<#lit_n>) -> ::swingarm::Swing<::swingarm::Derivatives<#lit_n>> {
                #one_hessian
            }

            fn swing_angles(&self, q: &::swingarm::Config<#lit_n>) -> [::swingarm::Swing<()>; #lit_n] {
                #arm::values_with(&self.params, q)
            }

            fn swing_gradients(&self, q: &::swingarm::Config<#lit_n>) -> [::swingarm::Swing<::swingarm::Gradient<#lit_n>>; #lit_n] {
                #arm::gradients_with(&self.params, q)
            }

            fn swing_hessians(&self, q: &::swingarm::Config<#lit_n>) -> [::swingarm::Swing<::swingarm::Derivatives<#lit_n>>; #lit_n] {
                #arm::hessians_with(&self.params, q)
            }
        }

        #carry
    }
}
