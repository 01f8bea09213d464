//! The planar arm of Sec. 6.1, inline (the fixture the tests share): it must expand to
//! code that compiles.

include!("../../../tests/fixtures/planar3r_inline.rs");

fn main() {
    let _ = Planar3R;
}
