#![no_main]
//! Fuzz target `degas_csv`: see `seebeseen_fuzz::degas_csv`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::degas_csv(data));
