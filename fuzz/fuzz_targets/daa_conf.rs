#![no_main]
//! Fuzz target `daa_conf`: see `seebeseen_fuzz::daa_conf`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::daa_conf(data));
