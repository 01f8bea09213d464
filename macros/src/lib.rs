//! The `robot!` proc macro of swingarm.
//!
//! This crate is the thin shell that will parse a robot declaration, call
//! `swingarm-codegen`, and turn its errors into spanned `compile_error!`s. It defines no
//! macro yet: the compiler that the macro calls is the next stage of the roadmap, and a
//! macro that expanded to anything less than the derived code would mislead.
