#![no_main]
//! Fuzz target `experiment_toml`: see `seebeseen_fuzz::experiment_toml`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::experiment_toml(data));
