//! Scratch.
#![allow(clippy::panic, clippy::unwrap_used, reason = "a test fails by panicking")]
use swingarm::inertial::design::{DesignOptions, Goal, design};
use swingarm::inertial::sweep::{sweep, values, width};
use swingarm::inertial::{Inertial, Inertials};
use swingarm::{Arm, Joint};
use swingarm::ranges::RangeOptions;

#[test]
fn scratch() {
    let arm = Inertials::empty(*swingarm_generated::K1207i.chain());
    let t = std::time::Instant::now();
    let points = sweep(&arm, Inertial::PayloadMass, &values(0.0, 5.0, 1.0).unwrap(), &RangeOptions::default()).unwrap();
    for p in &points {
        let w: Vec<String> = p.ranges.iter().map(|r| format!("{:?}", r.segments.iter().map(|s| (s.lower, s.upper)).collect::<Vec<_>>())).collect();
        println!("{} {:?}", p.value, w);
    }
    println!("sweep {:?}", t.elapsed());
    for (name, goal) in [("link7_com.x", Goal::NonEmpty), ("link7_com.x", Goal::Width(1.0)), ("link7_com.x", Goal::Width(6.0))] {
        let t = std::time::Instant::now();
        let p = Inertial::parse(name).unwrap();
        let d = design(&arm, Joint::new(7).unwrap(), p, goal, &DesignOptions::default()).unwrap();
        match d { Some(d) => println!("{name} {goal:?}: {} -> {} below {:?} w {} / {:?}  evals {} {:?}", d.from, d.to, d.below, width(&d.at), d.below_range.as_ref().map(width), d.evaluations, t.elapsed()), None => println!("none")}
    }
}
