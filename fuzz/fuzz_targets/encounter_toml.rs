#![no_main]
//! Fuzz target `encounter_toml`: see `seebeseen_fuzz::encounter_toml`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::encounter_toml(data));
