//! `robot!` input: any text that lexes as Rust tokens is expanded without a panic.
#![no_main]

use std::str::FromStr;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|text: &str| {
    if let Ok(tokens) = proc_macro2::TokenStream::from_str(text) {
        let _ = swingarm_codegen::robot_macro(tokens);
    }
});
