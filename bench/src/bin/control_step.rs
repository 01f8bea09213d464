//! `control_step --worst SCENARIO`: the ticks of a bundled scenario worth measuring (per
//! phase, the first and the three with the most calls of the arm), one per line as
//! `TICK PHASE CALLS`; `control_step SCENARIO TICK…`: replays the scenario and steps a copy
//! of the controller once at each tick through `swingarm_bench::control::step_*`, the
//! functions `bench/control_instructions.sh` has callgrind count.

use std::process::ExitCode;

use swingarm::control::scenario::{K1207I_JOINT2, PLANAR_FIG5, PLANAR_LINE};
use swingarm_bench::control::{
    SCENARIOS, counted_steps, paused, replay, step_k1207i, step_planar3r, worst_ticks,
};
use swingarm_generated::{K1207i, Planar3R};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let outcome = match args.as_slice() {
        [flag, name] if flag == "--worst" => worst(name),
        [name, ticks @ ..] if !ticks.is_empty() => measure(name, ticks),
        _ => Err(format!(
            "usage: control_step --worst SCENARIO | control_step SCENARIO TICK…\n(scenarios: {})",
            SCENARIOS.join(", ")
        )),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(why) => {
            eprintln!("error: {why}");
            ExitCode::FAILURE
        }
    }
}

/// Prints the ticks worth measuring.
fn worst(name: &str) -> Result<(), String> {
    let steps = match name {
        n if n == PLANAR_FIG5.name => counted_steps(&Planar3R, &PLANAR_FIG5)?,
        n if n == PLANAR_LINE.name => counted_steps(&Planar3R, &PLANAR_LINE)?,
        n if n == K1207I_JOINT2.name => counted_steps(&K1207i, &K1207I_JOINT2)?,
        other => return Err(format!("no scenario `{other}`")),
    };
    for step in worst_ticks(&steps) {
        println!("{} {} {}", step.tick, step.phase, step.work.total());
    }
    Ok(())
}

/// Steps the controller once at each of `ticks`.
fn measure(name: &str, ticks: &[String]) -> Result<(), String> {
    let ticks = ticks
        .iter()
        .map(|t| {
            t.parse::<u64>()
                .map_err(|_| format!("TICK must be a whole number, not `{t}`"))
        })
        .collect::<Result<Vec<u64>, String>>()?;
    if !ticks.is_sorted() {
        return Err("the ticks must be in increasing order".into());
    }
    let measured = match name {
        n if n == PLANAR_FIG5.name => {
            replay(&paused(&Planar3R, &PLANAR_FIG5, &ticks)?, step_planar3r)
        }
        n if n == PLANAR_LINE.name => {
            replay(&paused(&Planar3R, &PLANAR_LINE, &ticks)?, step_planar3r)
        }
        n if n == K1207I_JOINT2.name => {
            replay(&paused(&K1207i, &K1207I_JOINT2, &ticks)?, step_k1207i)
        }
        other => return Err(format!("no scenario `{other}`")),
    };
    println!("{measured} steps measured");
    Ok(())
}
