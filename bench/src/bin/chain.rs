//! Prints the URDF of the general spatial chain of N joints (`chain N`), for
//! `bench/compile_cost.sh`.

use std::process::ExitCode;

fn main() -> ExitCode {
    let joints = std::env::args()
        .nth(1)
        .and_then(|a| a.parse::<usize>().ok());
    match joints {
        Some(n @ 1..=12) => {
            print!("{}", swingarm_bench::chain::urdf(n));
            ExitCode::SUCCESS
        }
        _ => {
            eprintln!("usage: chain N   (N joints, 1 to 12)");
            ExitCode::from(2)
        }
    }
}
