#![no_main]
//! Fuzz target `obj`: see `seebeseen_fuzz::obj`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::obj(data));
