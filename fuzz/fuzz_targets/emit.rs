//! Emission of extreme but admissible numbers: an arm of 1 to 7 joints whose every number
//! is drawn across its whole admissible range (log-uniform magnitudes from the smallest to
//! the largest, exact quarter turns among the twists) is described, derived and printed
//! without a panic or an error, and the derived swing terms are finite at any
//! configuration.
#![no_main]

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use swingarm_codegen::describe::bounds;

/// A magnitude between `lower` and `upper` (both positive), log-uniform, with a sign when
/// `signed`; zero one time in eight.
fn magnitude(u: &mut Unstructured<'_>, (lower, upper): (f64, f64), signed: bool) -> Result<f64> {
    if u.ratio(1, 8)? {
        return Ok(0.0);
    }
    let t = f64::from(u.int_in_range(0..=u16::MAX)?) / f64::from(u16::MAX);
    let x = (lower.ln() + t * (upper.ln() - lower.ln()))
        .exp()
        .clamp(lower, upper);
    Ok(if signed && u.arbitrary::<bool>()? {
        -x
    } else {
        x
    })
}

/// A twist: an exact quarter turn or a plain angle.
fn twist(u: &mut Unstructured<'_>) -> Result<String> {
    Ok(match u.int_in_range(0..=4)? {
        0 => "\"pi/2\"".to_owned(),
        1 => "\"-pi/2\"".to_owned(),
        2 => "0.0".to_owned(),
        3 => "\"pi\"".to_owned(),
        _ => format!("{:?}", f64::from(u.int_in_range(-3141..=3141)?) / 1000.0),
    })
}

/// The TOML text of the arm `u` chooses.
fn arm(u: &mut Unstructured<'_>) -> Result<String> {
    let length = (1e-9, bounds::MAX_LENGTH);
    let mass = (bounds::MIN_MASS, bounds::MAX_MASS);
    let direction: [f64; 3] = [u.arbitrary()?, u.arbitrary()?, u.arbitrary()?];
    let g = magnitude(u, (bounds::MIN_GRAVITY, bounds::MAX_GRAVITY), false)?.max(1e-6);
    let norm = direction.iter().map(|x| x * x).sum::<f64>().sqrt();
    let gravity = if norm.is_finite() && norm > 1e-3 {
        direction.map(|x| g * x / norm)
    } else {
        [0.0, g, 0.0]
    };
    let mut text = format!(
        "name = \"Fuzzed\"\nconvention = \"dh-paul\"\ngravity_up = [{:?}, {:?}, {:?}]\n",
        gravity[0], gravity[1], gravity[2]
    );
    for _ in 0..u.int_in_range(1..=7)? {
        text += &format!(
            "\n[[link]]\na = {:?}\nd = {:?}\nalpha = {}\nmass = {:?}\ncom = [{:?}, {:?}, {:?}]\nlimits = \"free\"\n",
            magnitude(u, length, true)?,
            magnitude(u, length, true)?,
            twist(u)?,
            magnitude(u, mass, false)?,
            magnitude(u, length, true)?,
            magnitude(u, length, true)?,
            magnitude(u, length, true)?,
        );
    }
    Ok(text)
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok(text) = arm(&mut u) else {
        return;
    };
    let described = match swingarm_codegen::parse_toml(&text, "fuzz.toml") {
        Ok(described) => described,
        Err(errors) => panic!("an admissible arm is refused:\n{errors}\n{text}"),
    };
    let model = described.model;
    let derivation = swingarm_codegen::derive(&model)
        .unwrap_or_else(|why| panic!("an admissible arm does not derive: {why}\n{text}"));
    if let Err(why) = swingarm_codegen::emit::source_file(&derivation, "fuzz.toml", "fuzz") {
        panic!("an admissible arm does not print: {why}\n{text}");
    }
    let n = model.dof();
    for k in 0..4 {
        let q: Vec<f64> = (0..n)
            .map(|j| ((k * 7 + j * 3) as f64).sin() * 3.0)
            .collect();
        let values = derivation.arena.evaluate(&q);
        for joint in &derivation.joints {
            for id in [joint.u1, joint.u2] {
                let v = values[id.index()];
                assert!(v.is_finite(), "u is {v} at {q:?}\n{text}");
            }
        }
    }
});
