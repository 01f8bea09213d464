//! TOML descriptions: any text is answered, and a model accepted is admissible.
#![no_main]

use libfuzzer_sys::fuzz_target;
use swingarm_codegen::describe::bounds;

fuzz_target!(|text: &str| {
    if let Ok(described) = swingarm_codegen::parse_toml(text, "fuzz.toml") {
        assert_eq!(bounds::model(&described.model), []);
    }
});
