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
//! | [`look`] | two aircraft states → body-frame view angles, bearing, bilinear area lookup |
//! | [`acquisition`] | Andrews hazard with R and RLIM, FOV and seats, scan, per-step draw, latch |
//! | [`dynamics`] | point-mass aircraft state, commands, scripts, 10 Hz Euler step |
//! | [`encounter`] | MIT LL encounter models, importance-sampled pairing, encounter files |
//! | [`pilot`] | UAS Pilot Model R6.1 (deterministic / stochastic) and command formatting |
//! | [`metrics`] | segment HMD/VMD, latched NMAC, LoWC, weighted risk ratio with bootstrap CI |
//! | [`daa`] | DAIDALUS v2.0.1-compatible detectors, alerting, bands; DEGAS guidance and alert filter |
//! | [`sim`] | closed loop: dynamics, 1 Hz DAA → alert filter → pilot → formatter, visual observers |
//! | [`sweep`] | paired nominal / mitigated runs over an encounter set (rayon), failures recorded |
//! | [`study`] | experiment files, grids, encounter-major sweeps with shards, resume and merge, results directory |
//! | [`report`] | figures (PNG/SVG, embedded font), report.html, summary.md, safety-case numbers |
//!
//! Dependencies point one way (down this list); `tests/layering.rs` enforces the map.
#![cfg_attr(not(test), deny(clippy::unwrap_used))]

pub mod acquisition;
pub mod daa;
pub mod dynamics;
pub mod encounter;
pub mod io;
pub mod look;
pub mod math;
pub mod metrics;
pub mod pilot;
pub mod report;
pub mod rng;
pub mod sim;
pub mod study;
pub mod sweep;
pub mod tables;
pub mod units;
