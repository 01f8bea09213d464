//! `instructions VARIANT CALLS`: evaluates `VARIANT` `CALLS` times over a fixed cycle of
//! configurations, for `bench/instructions.sh` to count under callgrind;
//! `instructions --list` prints the variants.

use std::process::ExitCode;

use swingarm_bench::{Outputs, VARIANTS, configurations, evaluate, find};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [flag] if flag == "--list" => {
            for v in VARIANTS {
                println!("{}", v.name);
            }
            ExitCode::SUCCESS
        }
        [name, calls] => {
            let Some(variant) = find(name) else {
                eprintln!("error: unknown variant `{name}` (see `instructions --list`)");
                return ExitCode::FAILURE;
            };
            let Ok(calls) = calls.parse::<usize>() else {
                eprintln!("error: CALLS must be a whole number, not `{calls}`");
                return ExitCode::FAILURE;
            };
            let qs = configurations(64);
            let mut out = Outputs::default();
            let mut checksum = 0.0;
            for q in qs.iter().cycle().take(calls) {
                evaluate(&variant, q, &mut out);
                checksum += out.theta[1] + out.gradient[9] + out.hessian[60];
            }
            // Printed so the evaluations cannot be optimised away.
            println!("{checksum}");
            ExitCode::SUCCESS
        }
        _ => {
            eprintln!("usage: instructions VARIANT CALLS | instructions --list");
            ExitCode::FAILURE
        }
    }
}
