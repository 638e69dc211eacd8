//! The one integration-test binary (one link step). One module per oracle or concern.

mod util;

mod acquisition_cli;
mod acquisition_vectors;
mod area_layering;
mod bad_input;
mod bad_input_faults;
mod bad_input_replay;
mod daa_builtin;
mod daa_cli;
mod daidalus_scenarios;
mod daidalus_vectors;
mod degas_closed_loop;
mod degas_dynamics;
mod degas_guidance;
mod degas_tables;
mod drone_daa;
mod drone_visibility;
mod em_model;
mod em_pairing;
mod encounter_drone;
mod encounter_files;
mod layering;
mod models_fetch;
mod report;

mod degas_metrics;
mod degas_pilot;
mod oracle_csv;
mod risk_ratio;
mod sim_cli;
mod sim_delay;
mod sim_shared;
mod sim_sweep;
mod study;
mod study_cli;
