//! Random arms for the property tests and the compiled fixture set: D-H parameters with
//! exact ±π/2 and 0 twists among the plain ones, masses (some zero), centres of mass and
//! gravity (some along a base axis), written as TOML so that they pass through the same
//! front end and validation as a user's description.

use std::fmt::Write as _;

use swingarm_codegen::Model;

use super::Sampler;

/// A twist as a description writes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Twist {
    /// Exactly 0.
    Zero,
    /// Exactly `"pi/2"`.
    HalfTurnUp,
    /// Exactly `"-pi/2"`.
    HalfTurnDown,
    /// A plain number of radians.
    Radians(f64),
}

impl Twist {
    fn toml(self) -> String {
        match self {
            Twist::Zero => "0.0".into(),
            Twist::HalfTurnUp => "\"pi/2\"".into(),
            Twist::HalfTurnDown => "\"-pi/2\"".into(),
            Twist::Radians(x) => format!("{x:?}"),
        }
    }
}

/// One link of a random arm.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkSpec {
    /// Link length (m).
    pub a: f64,
    /// Link offset (m).
    pub d: f64,
    /// Twist.
    pub alpha: Twist,
    /// Mass (kg), possibly zero.
    pub mass: f64,
    /// Centre of mass in frame `i` (m).
    pub com: [f64; 3],
}

/// A random arm: links base to hand and upward gravity.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmSpec {
    /// Links, base to hand.
    pub links: Vec<LinkSpec>,
    /// Upward gravity in the base frame.
    pub gravity_up: [f64; 3],
}

impl ArmSpec {
    /// The arm as a TOML description named `name`.
    pub fn toml(&self, name: &str) -> String {
        let g = self.gravity_up;
        let mut text = format!(
            "name = \"{name}\"\nsummary = \"A random arm of {} joints for the property tests\"\n\
             convention = \"dh-paul\"\ngravity_up = [{:?}, {:?}, {:?}]\n",
            self.links.len(),
            g[0],
            g[1],
            g[2]
        );
        for link in &self.links {
            let c = link.com;
            let _ = write!(
                text,
                "\n[[link]]\na = {:?}\nd = {:?}\nalpha = {}\nmass = {:?}\ncom = [{:?}, {:?}, {:?}]\nlimits = \"free\"\n",
                link.a,
                link.d,
                link.alpha.toml(),
                link.mass,
                c[0],
                c[1],
                c[2]
            );
        }
        text
    }

    /// The validated model of [`Self::toml`].
    pub fn model(&self, name: &str) -> Model {
        let file = format!("{name}.toml");
        match swingarm_codegen::parse_toml(&self.toml(name), &file) {
            Ok(described) => described.model,
            Err(errors) => panic!("a random arm must be a valid description:\n{errors}"),
        }
    }

    /// A reproducible arm of `joints` joints from `sampler`.
    pub fn sampled(sampler: &mut Sampler, joints: usize) -> ArmSpec {
        let mut pick = |choices: usize| (sampler.unit() * choices as f64) as usize;
        let gravity_choice = pick(4);
        let links = (0..joints).map(|_| LinkSpec::sampled(sampler)).collect();
        let gravity_up = match gravity_choice {
            0 => [0.0, 9.8, 0.0],
            1 => [0.0, 0.0, 9.8],
            2 => [9.8, 0.0, 0.0],
            _ => [3.0, -4.0, 5.0],
        };
        ArmSpec { links, gravity_up }
    }
}

impl LinkSpec {
    /// A reproducible link from `sampler`.
    pub fn sampled(sampler: &mut Sampler) -> LinkSpec {
        let length = |s: &mut Sampler| {
            if s.unit() < 0.3 {
                0.0
            } else {
                round(s.between(-1.0, 1.0))
            }
        };
        let a = length(sampler);
        let d = length(sampler);
        let alpha = match (sampler.unit() * 4.0) as usize {
            0 => Twist::Zero,
            1 => Twist::HalfTurnUp,
            2 => Twist::HalfTurnDown,
            _ => Twist::Radians(round(sampler.between(-3.0, 3.0))),
        };
        let mass = round(sampler.between(0.5, 10.0));
        let com = [0; 3].map(|_| round(sampler.between(-0.5, 0.5)));
        LinkSpec {
            a,
            d,
            alpha,
            mass,
            com,
        }
    }
}

/// `x` to three decimals, so fixture descriptions read well.
fn round(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}
