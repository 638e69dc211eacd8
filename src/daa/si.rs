//! DAIDALUS v2.0.1 unit factors (its `Units` class): multiply to get SI, divide to leave it.
//!
//! These are the factors the reference vectors were produced with
//! (`reference/daidalus-v2.0.1/README.md`, "Units and frames"); they differ in the last digits
//! from the DEGAS set in [`crate::units::degas`].

/// Metres per nautical mile.
pub const NMI: f64 = 1852.0;
/// Metres per foot.
pub const FT: f64 = 0.3048;
/// m/s per knot.
pub const KNOT: f64 = 1852.0 / 3600.0;
/// m/s per ft/min.
pub const FPM: f64 = 0.3048 / 60.0;
/// Radians per degree.
pub const DEG: f64 = std::f64::consts::PI / 180.0;
/// m/s² per standard gravity (`[G]` in `.conf` files).
pub const G: f64 = 9.80665;
