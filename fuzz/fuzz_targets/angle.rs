//! The angle syntax: an angle read has finite radians and prints as text that reads back
//! as the same angle.
#![no_main]

use libfuzzer_sys::fuzz_target;
use swingarm_codegen::Angle;

fuzz_target!(|text: &str| {
    if let Ok(angle) = Angle::parse(text) {
        assert!(angle.radians().is_finite(), "{text:?}: {angle:?}");
        assert_eq!(Angle::parse(&angle.to_string()), Ok(angle), "{text:?}");
    }
});
