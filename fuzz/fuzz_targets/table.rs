//! Table files: any bytes read as a table of the planar arm and of the K-1207i are
//! answered, and a table accepted passes every check again (`tests/common/table_fuzz.rs`,
//! which the bounded property tests in CI share).
#![no_main]

#[path = "../../tests/common/table_fuzz.rs"]
mod table_fuzz;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| table_fuzz::fuzz_table(data));
