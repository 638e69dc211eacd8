//! The one integration-test binary (one link step). One module per oracle or concern.

mod util;

mod daa_cli;
mod daidalus_scenarios;
mod daidalus_vectors;
mod degas_guidance;
mod degas_tables;
mod layering;
