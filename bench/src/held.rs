//! The K-1207i holding the payload of the `parameterised/…` variants, compiled with the
//! payload baked in (`bench/k1207i_held.toml`): what run-time parameters are measured
//! against, the same arithmetic with the numbers known at build time.

swingarm::robot!(pub struct K1207iHeld = "k1207i_held.toml");
