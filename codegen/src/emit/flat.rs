//! Flat entry points: every joint's swing angle, gradient and Hessian written into plain
//! row-major arrays (`values_into`, `gradients_into`, `hessians_into`), the form a
//! controller or a C caller wants.
//!
//! The swing angle is classified from `u_i1`, `u_i2` (Eqs. 4–7) as everywhere; its
//! derivatives use the structure of Eq. 6. With `G = g_x + i g_y` the upward gravity
//! direction and `S = s*_x + i s*_y` the first moment, both in frame `i − 1`,
//! `u_i2 + i u_i1 = −G·conj(S)`, so
//!
//! ```text
//! θ̂_i = arg G − arg S + π,   G depends on q_1 … q_{i−1},   S on q_i … q_n
//! ∂θ̂/∂q_j      =  Im y_j            (j < i),   y_j = ∂G/∂q_j / G
//!              = −Im y_j            (j ≥ i),   y_j = ∂S/∂q_j / S
//! ∂²θ̂/∂q_j∂q_k = ±Im(∂²V/∂q_j∂q_k / V) − (Re y_j ∂θ̂/∂q_k + ∂θ̂/∂q_j Re y_k)
//!                                   (both on one side, V = G with +, V = S with −)
//!              = 0                  (j < i ≤ k)
//! ```
//!
//! The Hessian of every swing angle is block-diagonal — the gravity block and the mass
//! block never mix — and no partial of `u` itself is needed: only those of the two
//! projected vectors. Entries the compiler proved constant are written as constants,
//! their rows and columns as zeros; each symmetric entry is computed once and stored in
//! both triangles; every entry of the arrays is written exactly once. Each partial is
//! computed just before the entry that reads it ([`emit_segments`]), inside the branch of
//! a regular angle where only that joint reads it, so few values live long.

use proc_macro2::{Literal, TokenStream};
use quote::{ToTokens as _, format_ident, quote};

use super::with_norms;
use crate::derive::{Derivation, SwingForms};
use crate::expr::{Arena, Emitted, Id, Scope, Segment, emit_segments};

/// `values_into`, `gradients_into` and `hessians_into`.
pub(super) fn flat_functions(d: &Derivation, n: usize) -> TokenStream {
    let (arena, norms, sides) = prepare(d, n);
    (0..3)
        .map(|order| flat_function(d, &arena, &norms, &sides, n, order))
        .collect()
}

/// The arithmetic of each flat entry point (value, gradient, Hessian): binary operators
/// and divisions in the emitted function, the quotient rule included (sines, cosines and
/// `Atan2` not counted).
pub(super) fn flat_operations(d: &Derivation, n: usize) -> [usize; 3] {
    let (arena, norms, sides) = prepare(d, n);
    core::array::from_fn(|order| {
        binary_operators(flat_function(d, &arena, &norms, &sides, n, order))
    })
}

/// The arena with each joint's `‖s*‖²` and its projected vectors' partials added.
fn prepare(d: &Derivation, n: usize) -> (Arena, Vec<Id>, Vec<Sides>) {
    let (mut arena, norms) = with_norms(d);
    let sides: Vec<Sides> = d
        .joints
        .iter()
        .enumerate()
        .map(|(i, forms)| Sides::new(&mut arena, forms, i, n))
        .collect();
    (arena, norms, sides)
}

/// Whether `tokens` or its groups contain the identifier `name`.
fn mentions(tokens: &TokenStream, name: &proc_macro2::Ident) -> bool {
    tokens.clone().into_iter().any(|tree| match tree {
        proc_macro2::TokenTree::Ident(ident) => ident == *name,
        proc_macro2::TokenTree::Group(group) => mentions(&group.stream(), name),
        _ => false,
    })
}

/// `+ - * /` used between two operands, in `tokens` and its groups.
fn binary_operators(tokens: TokenStream) -> usize {
    use proc_macro2::TokenTree;
    let mut count = 0;
    let mut after_operand = false;
    for tree in tokens {
        match tree {
            TokenTree::Group(group) => {
                count += binary_operators(group.stream());
                after_operand = true;
            }
            TokenTree::Ident(_) | TokenTree::Literal(_) => after_operand = true,
            TokenTree::Punct(punct) => {
                if after_operand && matches!(punct.as_char(), '+' | '-' | '*' | '/') {
                    count += 1;
                }
                after_operand = false;
            }
        }
    }
    count
}

/// Which projected vector a joint's angle moves: `G` (gravity, joints before `i`) or `S`
/// (the first moment, joint `i` and after).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    Gravity,
    Mass,
}

/// One joint's projected vectors and their partials, by joint.
struct Sides {
    gravity: [Id; 2],
    mass: [Id; 2],
    /// `∂/∂q_j` of the vector joint `j` moves.
    first: Vec<(Side, [Id; 2])>,
    /// `∂²/∂q_j∂q_k` for `j ≤ k` on one side (zero across).
    second: Vec<Vec<[Id; 2]>>,
}

impl Sides {
    fn new(arena: &mut Arena, forms: &SwingForms, i: usize, n: usize) -> Self {
        let gravity = [forms.gravity[0], forms.gravity[1]];
        let mass = [forms.s_star[0], forms.s_star[1]];
        let side = |j: usize| if j < i { Side::Gravity } else { Side::Mass };
        let known = |j: usize| {
            forms
                .facts
                .gradient_constant
                .get(j)
                .is_some_and(Option::is_some)
        };
        let zero = arena.number(0.0);
        let mut first = Vec::with_capacity(n);
        for j in 0..n {
            let v = if side(j) == Side::Gravity {
                gravity
            } else {
                mass
            };
            first.push(if known(j) || forms.facts.swing_identically_zero {
                (side(j), [zero, zero])
            } else {
                (
                    side(j),
                    [arena.derivative(v[0], j), arena.derivative(v[1], j)],
                )
            });
        }
        let mut second = Vec::with_capacity(n);
        for j in 0..n {
            let mut row = Vec::with_capacity(n);
            for k in 0..n {
                let skip = k < j
                    || known(j)
                    || known(k)
                    || side(j) != side(k)
                    || forms.facts.swing_identically_zero;
                row.push(if skip {
                    [zero, zero]
                } else {
                    let [x, y] = first[j].1;
                    [arena.derivative(x, k), arena.derivative(y, k)]
                });
            }
            second.push(row);
        }
        Sides {
            gravity,
            mass,
            first,
            second,
        }
    }
}

/// The flat entry point of `order` (0 value, 1 gradient, 2 Hessian).
fn flat_function(
    d: &Derivation,
    arena: &Arena,
    norms: &[Id],
    sides: &[Sides],
    n: usize,
    order: usize,
) -> TokenStream {
    let joints: Vec<Joint> = d
        .joints
        .iter()
        .zip(norms)
        .zip(sides)
        .enumerate()
        .map(|(i, ((forms, &norm), sides))| Joint {
            arena,
            forms,
            sides,
            norm,
            n,
            i,
            order,
        })
        .collect();
    let mut segments = vec![Segment {
        roots: Vec::new(),
        scope: Scope::Outside,
    }];
    for joint in &joints {
        segments.extend(joint.segments());
    }
    let block = emit_segments(arena, &segments);
    let mut pieces = block.segments.iter();
    let top = pieces.next().cloned().unwrap_or_default();
    let read = if block.reads_q {
        TokenStream::new()
    } else {
        quote!(let _ = q;)
    };
    let bodies: Vec<TokenStream> = joints
        .iter()
        .map(|joint| joint.code(&block, &mut pieces))
        .collect();
    let lit = Literal::usize_unsuffixed;
    let (n1, n2, n3) = (lit(n), lit(n * n), lit(n * n * n));
    let (name, doc, params) = match order {
        0 => ("values_into", "value only", quote!()),
        1 => (
            "gradients_into",
            "with its gradient",
            quote!(gradient: &mut [f64; #n2]),
        ),
        _ => (
            "hessians_into",
            "with its gradient and Hessian",
            quote!(gradient: &mut [f64; #n2], hessian: &mut [f64; #n3]),
        ),
    };
    let name = format_ident!("{name}");
    // Joints whose swing angle is identically zero keep the initial state.
    let states = if d.joints.iter().any(|j| !j.facts.swing_identically_zero) {
        quote!(let mut states = [::swingarm::SwingState::AxisAligned; #n1];)
    } else {
        quote!(let states = [::swingarm::SwingState::AxisAligned; #n1];)
    };
    let doc = format!(
        " Every joint's swing angle ({doc}) written into flat arrays: `theta[i]` is \
         `θ̂_{{i+1}}`, `gradient[{n} i + j]` is `∂θ̂_{{i+1}}/∂q_{{j+1}}`, `hessian[{nn} i + {n} j + k]` \
         is `∂²θ̂_{{i+1}}/∂q_{{j+1}}∂q_{{k+1}}` (both triangles); every entry is written once. \
         The states say which joints are regular; the derivatives of the others are 0 \
         (undefined there), their angles 0 (Eq. 7) or π.",
        nn = n * n
    );
    quote! {
        #[doc = #doc]
        pub fn #name(q: &[f64; #n1], theta: &mut [f64; #n1], #params) -> [::swingarm::SwingState; #n1] {
            #read
            #top
            #states
            #(#bodies)*
            states
        }
    }
}

/// Stores into one output array: `(slot, value)`, value `None` for 0. Runs of zeros
/// become one `clear`.
fn stores(array: &str, slots: &[(usize, Option<TokenStream>)]) -> TokenStream {
    let array = format_ident!("{array}");
    let mut out = TokenStream::new();
    let mut sorted: Vec<&(usize, Option<TokenStream>)> = slots.iter().collect();
    sorted.sort_by_key(|(slot, _)| *slot);
    let mut k = 0;
    while let Some((slot, value)) = sorted.get(k) {
        let at = Literal::usize_unsuffixed(*slot);
        match value {
            Some(v) => {
                out.extend(quote!(#array[#at] = #v;));
                k += 1;
            }
            None => {
                let run = sorted[k..]
                    .iter()
                    .zip(*slot..)
                    .take_while(|((s, v), expected)| v.is_none() && s == expected)
                    .count();
                if run == 1 {
                    out.extend(quote!(#array[#at] = 0.0;));
                } else {
                    let len = Literal::usize_unsuffixed(run);
                    out.extend(quote!(::swingarm::math::clear(#array, #at, #len);));
                }
                k += run;
            }
        }
    }
    out
}

/// One joint's part of a flat entry point.
struct Joint<'a> {
    arena: &'a Arena,
    forms: &'a SwingForms,
    sides: &'a Sides,
    norm: Id,
    n: usize,
    i: usize,
    order: usize,
}

/// The names of one side's `conj(V)/|V|²` parts and the prefix of `y_j`'s (`re`, and
/// `im` for `±Im y_j`, the gradient entry).
fn names(side: Side) -> (&'static str, &'static str, &'static str) {
    match side {
        Side::Gravity => ("gxn", "gyn", "g"),
        Side::Mass => ("sxn", "syn", "s"),
    }
}

impl Joint<'_> {
    fn defined(&self) -> bool {
        !self.forms.facts.swing_identically_zero
    }

    /// Whether entry `j` of the gradient is computed (not proven constant).
    fn active(&self, j: usize) -> bool {
        self.forms
            .facts
            .gradient_constant
            .get(j)
            .is_some_and(Option::is_none)
    }

    fn actives(&self) -> Vec<usize> {
        (0..self.n).filter(|&j| self.active(j)).collect()
    }

    fn side(&self, j: usize) -> Side {
        self.sides.first.get(j).map_or(Side::Mass, |f| f.0)
    }

    /// The Hessian entries computed: `j ≤ k`, both active, on one side.
    fn pairs(&self) -> Vec<(usize, usize)> {
        let actives = self.actives();
        let mut out = Vec::new();
        for (a, &j) in actives.iter().enumerate() {
            for &k in &actives[a..] {
                if self.side(j) == self.side(k) {
                    out.push((j, k));
                }
            }
        }
        out
    }

    /// The sides some computed entry moves.
    fn used_sides(&self) -> Vec<Side> {
        let actives = self.actives();
        [Side::Gravity, Side::Mass]
            .into_iter()
            .filter(|&side| actives.iter().any(|&j| self.side(j) == side))
            .collect()
    }

    fn vector(&self, side: Side) -> [Id; 2] {
        match side {
            Side::Gravity => self.sides.gravity,
            Side::Mass => self.sides.mass,
        }
    }

    /// What this joint reads, in the order its code reads it: the terms (outside the
    /// branch), then inside it the projected vectors, each gradient entry's partials and
    /// each Hessian entry's.
    fn segments(&self) -> Vec<Segment> {
        if !self.defined() {
            return Vec::new();
        }
        let inside = Scope::Inside(self.i);
        let mut out = vec![Segment {
            roots: vec![self.forms.u1, self.forms.u2, self.norm],
            scope: Scope::Outside,
        }];
        if self.order == 0 {
            return out;
        }
        for side in self.used_sides() {
            out.push(Segment {
                roots: self.vector(side).to_vec(),
                scope: inside,
            });
        }
        for j in self.actives() {
            out.push(Segment {
                roots: self.sides.first[j].1.to_vec(),
                scope: inside,
            });
        }
        if self.order >= 2 {
            for (j, k) in self.pairs() {
                out.push(Segment {
                    roots: self.sides.second[j][k].to_vec(),
                    scope: inside,
                });
            }
        }
        out
    }

    /// `x·a ± y·b` over two nodes and two names, zeros dropped.
    fn combination(
        &self,
        block: &Emitted,
        a: (Id, &str),
        b: (Id, &str),
        minus: bool,
    ) -> Option<TokenStream> {
        let term = |(id, factor): (Id, &str)| {
            let factor = format_ident!("{factor}");
            match self.arena.constant(id) {
                Some(0.0) => None,
                Some(c) => {
                    let c = Literal::f64_unsuffixed(c);
                    Some(quote!(#factor * (#c)))
                }
                None => {
                    let v = block.value(id);
                    Some(quote!(#factor * #v))
                }
            }
        };
        match (term(a), term(b)) {
            (Some(x), Some(y)) if minus => Some(quote!(#x - #y)),
            (Some(x), Some(y)) => Some(quote!(#x + #y)),
            (Some(x), None) => Some(x),
            (None, Some(y)) if minus => Some(quote!(-#y)),
            (None, Some(y)) => Some(y),
            (None, None) => None,
        }
    }

    /// `±Im(V' · conj(V)/|V|²)` for a partial `V' = (x, y)`, `+` on the gravity side
    /// (`y·xn − x·yn`), `−` on the mass side (`x·yn − y·xn`): the sign `θ̂` takes, so no
    /// negation is emitted.
    fn imaginary(&self, block: &Emitted, v: [Id; 2], side: Side) -> TokenStream {
        let (xn, yn, _) = names(side);
        let value = match side {
            Side::Gravity => self.combination(block, (v[1], xn), (v[0], yn), true),
            Side::Mass => self.combination(block, (v[0], yn), (v[1], xn), true),
        };
        value.unwrap_or_else(|| quote!(0.0))
    }

    /// This joint's code, taking its segments' statements from `pieces` in the order of
    /// [`Self::segments`].
    fn code<'p>(
        &self,
        block: &Emitted,
        pieces: &mut impl Iterator<Item = &'p TokenStream>,
    ) -> TokenStream {
        let (n, i) = (self.n, self.i);
        let index = Literal::usize_unsuffixed(i);
        let range = |width: usize| {
            (
                Literal::usize_unsuffixed(width * i),
                Literal::usize_unsuffixed(width),
            )
        };
        let ((g_start, g_len), (h_start, h_len)) = (range(n), range(n * n));
        let undefined = match self.order {
            0 => TokenStream::new(),
            1 => quote!(::swingarm::math::clear(gradient, #g_start, #g_len);),
            _ => quote! {
                ::swingarm::math::clear(gradient, #g_start, #g_len);
                ::swingarm::math::clear(hessian, #h_start, #h_len);
            },
        };
        if !self.defined() {
            return quote! {
                theta[#index] = 0.0;
                #undefined
            };
        }
        let mut next = || pieces.next().cloned().unwrap_or_default();
        let terms = next();
        let (u1, u2, norm) = (
            block.value(self.forms.u1),
            block.value(self.forms.u2),
            block.value(self.norm),
        );
        let classify = quote! {
            let (u1, u2) = (#u1, #u2);
            let (state, angle) = ::swingarm::SwingState::classify(u1, u2, #norm);
            theta[#index] = angle;
            states[#index] = state;
        };
        if self.order == 0 {
            return quote!(#terms { #classify });
        }
        // conj(V)/|V|² of each side used (bound below, only the parts the entries read).
        let mut normalisations = Vec::new();
        let mut derivatives = TokenStream::new();
        for side in self.used_sides() {
            let statements = next();
            let v = self.vector(side);
            let (x, y) = (block.value(v[0]), block.value(v[1]));
            let (xn, yn, _) = names(side);
            let (xn, yn) = (format_ident!("{xn}"), format_ident!("{yn}"));
            normalisations.push((statements, x, y, xn, yn));
        }
        // The gradient: known entries as constants, the others ±Im y_j.
        let mut gradient_slots = Vec::with_capacity(n);
        for j in 0..n {
            let slot = n * i + j;
            if !self.active(j) {
                let known = self.forms.facts.gradient_constant.get(j).copied().flatten();
                let value = known
                    .filter(|&c| c != 0.0)
                    .map(|c| Literal::f64_unsuffixed(c).into_token_stream());
                gradient_slots.push((slot, value));
                continue;
            }
            let statements = next();
            let side = self.side(j);
            let v = self.sides.first[j].1;
            let (xn, yn, prefix) = names(side);
            let (re, im) = (
                format_ident!("{prefix}re{}", j + 1),
                format_ident!("{prefix}im{}", j + 1),
            );
            let imaginary = self.imaginary(block, v, side);
            let at = Literal::usize_unsuffixed(slot);
            derivatives.extend(quote!(#statements let #im = #imaginary; gradient[#at] = #im;));
            if self.order >= 2 {
                let real = self
                    .combination(block, (v[0], xn), (v[1], yn), false)
                    .unwrap_or_else(|| quote!(0.0));
                derivatives.extend(quote!(let #re = #real;));
            }
        }
        derivatives.extend(stores("gradient", &gradient_slots));
        if self.order >= 2 {
            derivatives.extend(self.hessian(block, &mut next));
        }
        let mut prelude = TokenStream::new();
        for (statements, x, y, xn, yn) in normalisations {
            let parts = [(xn, quote!(x)), (yn, quote!(y))]
                .into_iter()
                .filter(|(name, _)| mentions(&derivatives, name))
                .map(|(name, part)| quote!(let #name = #part * inverse;));
            prelude.extend(quote! {
                #statements
                let (x, y) = (#x, #y);
                let inverse = 1.0 / (x * x + y * y);
                #(#parts)*
            });
        }
        let derivatives = quote!(#prelude #derivatives);
        quote! {
            #terms
            {
                #classify
                if state == ::swingarm::SwingState::Regular {
                    #derivatives
                } else {
                    #undefined
                }
            }
        }
    }

    /// The Hessian entries, each stored in both triangles as soon as it is computed, and
    /// the block's zeros (the rows and columns of known entries, and the mixed block).
    fn hessian(&self, block: &Emitted, next: &mut impl FnMut() -> TokenStream) -> TokenStream {
        let n = self.n;
        let base = n * n * self.i;
        let mut out = TokenStream::new();
        let mut zeros: Vec<(usize, Option<TokenStream>)> =
            (0..n * n).map(|k| (base + k, None)).collect();
        for (j, k) in self.pairs() {
            let statements = next();
            let side = self.side(j);
            let (_, _, prefix) = names(side);
            let (rj, rk) = (
                format_ident!("{prefix}re{}", j + 1),
                format_ident!("{prefix}re{}", k + 1),
            );
            let (ij, ik) = (
                format_ident!("{prefix}im{}", j + 1),
                format_ident!("{prefix}im{}", k + 1),
            );
            let product = if j == k {
                quote!(2.0 * #rj * #ij)
            } else {
                quote!(#rj * #ik + #ij * #rk)
            };
            let second = self.imaginary(block, self.sides.second[j][k], side);
            let value = quote!(#second - (#product));
            let upper = Literal::usize_unsuffixed(base + n * j + k);
            if j == k {
                out.extend(quote!(#statements hessian[#upper] = #value;));
            } else {
                let lower = Literal::usize_unsuffixed(base + n * k + j);
                let h = format_ident!("h{}_{}", j + 1, k + 1);
                out.extend(quote!(#statements let #h = #value; hessian[#upper] = #h; hessian[#lower] = #h;));
            }
            zeros.retain(|(slot, _)| *slot != base + n * j + k && *slot != base + n * k + j);
        }
        out.extend(stores("hessian", &zeros));
        out
    }
}
