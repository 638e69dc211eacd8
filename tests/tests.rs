//! The one integration-test binary (one link step). One module per oracle or concern.

mod util;

mod degas_tables;
mod layering;

mod degas_metrics;
mod degas_pilot;
mod oracle_csv;
mod risk_ratio;
