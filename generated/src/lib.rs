//! Code the swingarm compiler emits for the bundled robots, checked in so that a
//! controller can embed it with only the runtime as a dependency.
//!
//! It holds no arm yet: the compiler that writes these files is the next stage of the
//! roadmap. Until then the numeric reference (`swingarm::Reference`) evaluates the
//! bundled descriptions at run time.
#![no_std]
