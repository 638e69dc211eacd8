#![no_main]
//! Fuzz target `daa_file`: see `seebeseen_fuzz::daa_file`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::daa_file(data));
