#![no_main]
//! Fuzz target `catalog`: see `seebeseen_fuzz::catalog`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::catalog(data));
