#![no_main]
//! Fuzz target `area_pack`: see `seebeseen_fuzz::area_pack`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::area_pack(data));
