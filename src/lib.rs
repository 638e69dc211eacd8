//! # seebeseen — how well pilots see and are seen
//!
//! A simulator of J.W. Andrews' visual-acquisition model inside importance-sampled pairwise
//! encounters, with DAIDALUS-compatible avoidance guidance and weighted NMAC risk ratios.
//!
//! Modules follow the dataflow (see `../shared/style.md`, module map):
//!
//! | module | job |
//! |---|---|
//! | [`units`] | unit constants and conversions, one set per upstream source |
//! | [`math`] | `Real`, vectors, Euler attitudes, NED ↔ body, angle wrap |
//! | [`rng`] | random streams keyed by (seed, encounter id, purpose) |
//! | [`io`] | located errors, atomic writes |
//! | [`tables`] | projected-area tables: grid, DEGAS CSV, packed `areas.bin` |
//! | [`daa`] | DAIDALUS v2.0.1-compatible detectors, alerting, bands; DEGAS guidance and alert filter |
//!
//! Dependencies point one way (down this list); `tests/layering.rs` enforces the map.
#![cfg_attr(not(test), deny(clippy::unwrap_used))]

pub mod daa;
pub mod io;
pub mod math;
pub mod rng;
pub mod tables;
pub mod units;
