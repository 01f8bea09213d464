//! A TOML description pointing to a URDF, both in one input (split at the first
//! `---- urdf ----` line, as in `codegen/tests/corpus/*.pointer`): answered, and a model
//! accepted is admissible.
#![no_main]

use libfuzzer_sys::fuzz_target;
use swingarm_codegen::describe::{Unread, bounds, described};

fuzz_target!(|text: &str| {
    let (toml, urdf) = text.split_once("\n---- urdf ----\n").unwrap_or((text, ""));
    let mut resolve = |_: &str| -> Result<(String, String), Unread> {
        Ok((urdf.to_owned(), "fuzz.urdf".to_owned()))
    };
    if let Ok(described) = described(toml, "fuzz.toml", &mut resolve) {
        assert_eq!(bounds::model(&described.model), []);
    }
});
