#![no_main]
//! Fuzz target `stl`: see `seebeseen_fuzz::stl`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::stl(data));
