#![no_main]
//! Fuzz target `model_file`: see `seebeseen_fuzz::model_file`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::model_file(data));
