#![no_main]
//! Fuzz target `encounter_jsonl`: see `seebeseen_fuzz::encounter_jsonl`.
libfuzzer_sys::fuzz_target!(|data: &[u8]| seebeseen_fuzz::encounter_jsonl(data));
