//! The library behind the `swingarm` command line: turning a validated description into
//! the runtime's numbers, and the commands themselves.

pub mod bridge;
pub mod compile;
pub mod draw;
pub mod eval;
pub mod formulas;
pub mod plan;
pub mod plots;
pub mod ranges;
pub mod report;
pub mod settle;
pub mod simulate;
pub mod table;
pub mod trace;
pub mod workspace;
