//! The K-1207i holding the payload of the `parameterised/…` variants, compiled with the
//! payload baked in (`bench/k1207i_held.toml`): what run-time parameters are measured
//! against, the same arithmetic with the numbers known at build time.

swingarm::robot! {
    /// The K-1207i with a 2 kg payload at `(0.05, 0.02, 0.1)` in the hand, compiled in.
    pub struct K1207iHeld = "k1207i_held.toml"
}
