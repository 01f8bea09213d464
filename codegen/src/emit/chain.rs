//! The `CHAIN` constant: the description's numbers as a `::swingarm::Chain` literal, with
//! exact cosines and sines.

use proc_macro2::TokenStream;
use quote::quote;

use super::print::float;
use crate::model::{Limits, Model, Transform};

fn vector(v: &[f64; 3]) -> TokenStream {
    let entries = v.iter().map(|&x| float(x));
    quote!([#(#entries),*])
}

fn matrix(m: &[[f64; 3]; 3]) -> TokenStream {
    let rows = m.iter().map(vector);
    quote!([#(#rows),*])
}

/// `::swingarm::Chain { … }` for `model`.
pub(super) fn chain(model: &Model) -> TokenStream {
    let links = model.links.iter().map(|link| {
        let fixed = link.fixed();
        let (rotation, translation) = (matrix(&fixed.rotation), vector(&fixed.translation));
        let (mass, com) = (float(link.mass), vector(&link.com));
        let inertia = matrix(&link.inertia.unwrap_or([[0.0; 3]; 3]));
        let limits = match link.limits {
            Limits::Free => quote!(::swingarm::JointLimits::Free),
            Limits::Range { lower, upper } => {
                let (lower, upper) = (float(lower.radians()), float(upper.radians()));
                quote!(::swingarm::JointLimits::Range { lower: #lower, upper: #upper })
            }
        };
        let friction = float(link.friction);
        quote! {
            ::swingarm::Link {
                fixed: ::swingarm::Frame { rotation: #rotation, translation: #translation },
                mass: #mass,
                com: #com,
                inertia: #inertia,
                limits: #limits,
                friction: #friction,
            }
        }
    });
    let gravity = vector(&model.gravity_up);
    let base = if model.base == Transform::IDENTITY {
        quote!(::swingarm::Frame::IDENTITY)
    } else {
        let (rotation, translation) = (
            matrix(&model.base.rotation),
            vector(&model.base.translation),
        );
        quote!(::swingarm::Frame { rotation: #rotation, translation: #translation })
    };
    quote! {
        ::swingarm::Chain {
            base: #base,
            links: [#(#links),*],
            gravity_up: #gravity,
        }
    }
}
