//! MJCF files: any text is answered, and a model accepted is admissible.
#![no_main]

use libfuzzer_sys::fuzz_target;
use swingarm_codegen::describe::bounds;
use swingarm_codegen::describe::mjcf::parse;
use swingarm_codegen::describe::urdf::UrdfOptions;

fuzz_target!(|text: &str| {
    if let Ok(described) = parse(text, "fuzz.xml", &UrdfOptions::default()) {
        assert_eq!(bounds::model(&described.model), []);
    }
});
