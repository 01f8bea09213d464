//! `gravity_regressor_into`: the gravity torque's regressor of [`Regressor`] as Rust, on an
//! arm with run-time parameters (`τ_g(q) = Y(q) · π`, the identification of issue 19 §4).

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::print::{expr, statements};
use crate::derive::Regressor;
use crate::doc::doc;

/// `gravity_regressor_into(q, regressor)`: every entry written, row-major.
pub(super) fn function(regressor: &Regressor) -> TokenStream {
    let n = regressor.joints;
    let columns = 4 * n;
    let lit = Literal::usize_unsuffixed;
    let (n1, size) = (lit(n), lit(n * columns));
    let mut stores = TokenStream::new();
    let mut zeros: Option<(usize, usize)> = None;
    let clear = |run: Option<(usize, usize)>| match run {
        Some((start, 1)) => {
            let start = lit(start);
            quote!(regressor[#start] = 0.0;)
        }
        Some((start, len)) => {
            let (start, len) = (lit(start), lit(len));
            quote!(::swingarm::math::clear(regressor, #start, #len);)
        }
        None => TokenStream::new(),
    };
    for (slot, value) in regressor.values.iter().enumerate() {
        match value {
            Some(value) => {
                stores.extend(clear(zeros.take()));
                let (slot, value) = (lit(slot), expr(value));
                stores.extend(quote!(regressor[#slot] = #value;));
            }
            None => match &mut zeros {
                Some((_, len)) => *len += 1,
                None => zeros = Some((slot, 1)),
            },
        }
    }
    stores.extend(clear(zeros));
    let read_q = if regressor.code.reads_q() {
        statements(&regressor.code)
    } else {
        quote!(let _ = q;)
    };
    let docs = doc(&format!(
        "The gravity torque's regressor `Y(q)`: the torques holding the arm still \
         against gravity are `τ_g(q) = Y(q) · π`, linear in every link's mass and first \
         moment, `π = (m_1, m_1 c_1x, m_1 c_1y, m_1 c_1z, m_2, …)` ({columns} numbers, \
         `c_l` in frame `l`, kg and kg·m; a payload adds to link {n}'s). \
         `regressor[{columns} i + 4 l + k]` is joint `i + 1`'s coefficient of link \
         `l + 1`'s moment `k` (0 the mass, 1–3 the first moment's x, y, z), in N·m per \
         kg or per kg·m; every entry is written, allocating nothing. A configuration that \
         is not finite writes 0 everywhere and is an error."
    ));
    quote! {
        #docs
        pub fn gravity_regressor_into(q: &[f64; #n1], regressor: &mut [f64; #size]) -> ::core::result::Result<(), ::swingarm::dynamics::DynamicsError> {
            if !::swingarm::math::finite(q) {
                *regressor = [0.0; #size];
                return Err(::swingarm::dynamics::DynamicsError::NonFinite { what: "q" });
            }
            #read_q
            #stores
            Ok(())
        }
    }
}
