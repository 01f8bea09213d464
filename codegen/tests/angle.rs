//! The angle syntax: what parses to what, exactness of cos and sin, and what is rejected.
#![allow(
    clippy::approx_constant,
    reason = "near-misses of pi are what the warning tests are about"
)]

use std::f64::consts::PI;

use swingarm_codegen::Angle;

fn exact(num: i64, den: i64) -> Angle {
    Angle::PiRational { num, den }
}

/// `text` parses to `expected`.
fn check(text: &str, expected: Angle) {
    assert_eq!(Angle::parse(text), Ok(expected), "parsing {text:?}");
}

/// `text` is rejected with a message that starts with `start` and says what is accepted.
fn check_rejected(text: &str, start: &str) {
    let message = Angle::parse(text).map(|a| format!("accepted as {a:?}"));
    let message = message.err().unwrap_or_default();
    assert!(message.starts_with(start), "{text:?}: {message}");
    assert!(
        message.contains("\"3pi/4\"") && message.contains("\"90deg\""),
        "{message}"
    );
}

#[test]
fn multiples_of_pi() {
    check("pi", exact(1, 1));
    check("-pi", exact(-1, 1));
    check("pi/2", exact(1, 2));
    check("-pi/2", exact(-1, 2));
    check("3pi/4", exact(3, 4));
    check("3*pi/4", exact(3, 4));
    check(" 3 * pi / 4 ", exact(3, 4));
    check("-3pi/4", exact(-3, 4));
    check("2pi", exact(2, 1));
    check("4pi/8", exact(1, 2));
    check("0", Angle::ZERO);
    check("-0", Angle::ZERO);
}

#[test]
fn degrees_are_exact() {
    check("90deg", exact(1, 2));
    check("-45deg", exact(-1, 4));
    check("22.5deg", exact(1, 8));
    check("180deg", exact(1, 1));
    check("0deg", Angle::ZERO);
    assert_eq!(Angle::parse("90deg"), Angle::parse("pi/2"));
}

#[test]
fn decimals_are_radians_as_written() {
    check("1.5708", Angle::Radians(1.5708));
    check("-0.25", Angle::Radians(-0.25));
    check("0.0", Angle::ZERO);
}

#[test]
fn rejects_everything_else() {
    check_rejected("3pie/4", "\"3pie/4\" is not an angle; write");
    check_rejected("pi/0", "\"pi/0\" divides by zero; write");
    check_rejected("", "\"\" is not an angle; write");
    check_rejected("deg", "\"deg\" is not an angle; write");
    check_rejected("*pi", "\"*pi\" is not an angle; write");
    check_rejected("pi/", "\"pi/\" is not an angle; write");
    check_rejected("1.5pi", "\"1.5pi\" is not an angle; write");
    check_rejected("--pi", "\"--pi\" is not an angle; write");
    check_rejected("inf", "\"inf\" is not an angle; write");
    check_rejected("nan", "\"nan\" is not an angle; write");
    check_rejected("1e999", "\"1e999\" is not a finite angle; write");
    check_rejected("1e3deg", "\"1e3deg\" is not an angle; write");
    check_rejected(
        "99999999999999999999pi",
        "\"99999999999999999999pi\" is not an angle; write",
    );
}

#[test]
fn quarter_turns_have_exact_cos_and_sin() {
    assert_eq!(Angle::parse("pi/2").map(Angle::cos_sin), Ok((0.0, 1.0)));
    for (text, expected) in [
        ("0", (1.0, 0.0)),
        ("pi/2", (0.0, 1.0)),
        ("pi", (-1.0, 0.0)),
        ("-pi/2", (0.0, -1.0)),
        ("3pi/2", (0.0, -1.0)),
        ("2pi", (1.0, 0.0)),
        ("-270deg", (0.0, 1.0)),
    ] {
        assert_eq!(
            Angle::parse(text).map(Angle::cos_sin),
            Ok(expected),
            "{text}"
        );
    }
    assert_eq!(exact(-1, 2).quarter_turns(), Some(-1));
    assert_eq!(exact(3, 1).quarter_turns(), Some(6));
    assert_eq!(exact(3, 4).quarter_turns(), None);
    assert_eq!(Angle::Radians(1.5708).quarter_turns(), None);
}

#[test]
fn other_angles_are_accurate() {
    let (c, s) = exact(3, 4).cos_sin();
    assert!((c + 0.5_f64.sqrt()).abs() < 1e-15 && (s - 0.5_f64.sqrt()).abs() < 1e-15);
    // Reduced modulo 2π first: 101π/3 is 5π/3.
    let (c, s) = exact(101, 3).cos_sin();
    assert!(
        (c - 0.5).abs() < 1e-15 && (s + 0.75_f64.sqrt()).abs() < 1e-15,
        "{c} {s}"
    );
    assert_eq!(
        Angle::Radians(0.3).cos_sin(),
        (0.3_f64.cos(), 0.3_f64.sin())
    );
    assert_eq!(exact(-1, 2).radians(), -PI / 2.0);
}

#[test]
fn exactness_and_display() {
    assert!(exact(3, 4).is_exact());
    assert!(!Angle::Radians(1.5708).is_exact());
    for (angle, text) in [
        (Angle::ZERO, "0"),
        (exact(1, 1), "pi"),
        (exact(-1, 2), "-pi/2"),
        (exact(3, 4), "3pi/4"),
        (exact(2, 1), "2pi"),
        (Angle::Radians(-1.5708), "-1.5708"),
    ] {
        assert_eq!(angle.to_string(), text);
    }
}

#[test]
fn near_quarter_turns_are_noticed() {
    for (x, expected) in [
        (1.5708, Some(exact(1, 2))),
        (-1.5708, Some(exact(-1, 2))),
        (3.14159, Some(exact(1, 1))),
        (3.141, None),
        (1e-5, None),
        (-6.28, None),
    ] {
        assert_eq!(Angle::Radians(x).near_quarter_turn(), expected, "{x}");
    }
    assert_eq!(exact(1, 2).near_quarter_turn(), None);
}
