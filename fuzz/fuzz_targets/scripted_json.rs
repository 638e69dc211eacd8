#![no_main]
//! Fuzz target `scripted_json`: see `seebeseen_fuzz::scripted_json`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::scripted_json(data));
