//! Andrews visual acquisition (spec `visual-acquisition.md` §1; ATC-151; the study
//! arXiv:2307.05502): a pilot acquires the target as the first event of a non-homogeneous
//! Poisson process with hazard
//!
//! λ = β_eff·VIS·VDF·A/r²·exp(−2.996·r/R) for r ≤ RLIM = min(1.1284·√A/δ, R), else 0,
//!
//! A the target's projected area along the line of sight (ft², from [`crate::look`]), r the
//! slant range (ft), R the visual range (nmi, converted with [`crate::units::visual`]),
//! δ = DLIM arc-min in rad, β in sr⁻¹·s⁻¹, λ in s⁻¹.
//!
//! * [`Hazard`] — validated rate model (β, alerted β, R, DLIM, VIS, VDF), RLIM.
//! * [`FieldOfView`], [`Crew`] — left-seat limits in the observer body frame (right seat
//!   mirrored); β_eff = β·(PL·1[left FOV] + PR·1[right FOV]), PL/PR real-valued.
//! * [`Scan`] — none (whole FOV), or a DOV [`ScanPattern`] in [`ScanMode`] `Expected`, `Gaze`
//!   or `MeanPreserving`; the study does not say which reading it used. [`ScanPreset`] names
//!   the built-in ones, [`Fov`] the fields of view.
//! * [`limits`] — the one default and validity rule of R, β, alerted β and DLIM.
//! * [`AcquisitionProcess`] — per observer, one [`AcquisitionProcess::step`] per Δt
//!   (default 0.1 s): midpoint hazard, p = 1 − exp(−∫λ dt) against an independent uniform
//!   from the observer's keyed stream; [`PostAcquisition::Latch`] or `TrackWhileInFov`;
//!   records [`AcquisitionEvent`]s. [`Draw::DegasCumulative`] reproduces the DEGAS
//!   cumulative-probability draw (Q22) for sensitivity runs only.
//! * [`degas_compat`] — the DEGAS block as built (§2), opt-in, for comparisons.
//! * [`closed_form`] — exact Λ of a head-on approach with E₁ (the `acquire` command).
//!
//! Departures from DEGAS `VisualAqSurveillance` (§2): consistent units (DEGAS divides A by
//! 6076 once, integrates in hours, uses arc-minutes as radians, drops R from the exponent),
//! body-frame angles instead of compass bearings, PL/PR as intensities, the alerted β and
//! the alert event actually used, and an independent per-step draw against the per-step
//! probability instead of a fresh uniform against the cumulative probability.
//! [`degas_compat`] reproduces the DEGAS block quirk by quirk for comparison runs (V8).
//!
//! ```
//! use seebeseen::acquisition::{AcquisitionProcess, ObserverConfig, ObserverStreams};
//! use seebeseen::look::Look;
//! let cfg = ObserverConfig::default(); // β 17000, R 20 nmi, study FOV, one pilot, latch
//! let mut obs = AcquisitionProcess::new(&cfg, 0.0, ObserverStreams::keyed(1, 42, 0)).unwrap();
//! let v_ftps = 380.0 * seebeseen::units::visual::FTPS_PER_KT;
//! // 400 steps of 0.1 s ending at τ = 12 s; geometry at each step midpoint.
//! for k in 0..400 {
//!     let tau_mid_s = 12.0 + 0.1 * (399 - k) as f64 + 0.05;
//!     obs.step(&Look::head_on(v_ftps * tau_mid_s, v_ftps), 35.0).unwrap();
//! }
//! let p = 1.0 - (-obs.cumulative_hazard()).exp();
//! assert!((p - 0.05723).abs() < 2e-4); // spec V2, full model
//! ```

mod choice;
pub mod closed_form;
pub mod degas_compat;
mod draw;
mod fov;
mod hazard;
pub mod limits;
mod process;
mod scan;
mod scan_preset;

pub use choice::UnknownName;
pub(crate) use choice::named_choice;
pub use draw::{Draw, PostAcquisition};
pub use fov::{Crew, FieldOfView, Fov, FovError};
pub use hazard::{Hazard, HazardParams, KOSCHMIEDER, RAD_PER_ARCMIN, RLIM_FACTOR};
pub use process::{AcquisitionEvent, AcquisitionProcess, DRAW, GAZE, ObserverConfig, ObserverStreams, StepOutcome};
pub use scan::{GazeState, Partition, STUDY_PARTITIONS, Scan, ScanMode, ScanPattern};
pub use scan_preset::ScanPreset;

use crate::math::Real;

impl From<limits::OutOfRange> for AcquisitionError {
    fn from(e: limits::OutOfRange) -> Self {
        AcquisitionError::OutOfRange { field: e.key, value: e.value, expected: e.expected }
    }
}

/// Invalid acquisition configuration or input (never a panic, never a silent NaN).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum AcquisitionError {
    /// A parameter is outside its range (or NaN).
    #[error("{field} = {value} is out of range (expected {expected})")]
    OutOfRange {
        /// Config key.
        field: &'static str,
        /// The value.
        value: Real,
        /// What is allowed.
        expected: &'static str,
    },
    /// A scan partition is invalid.
    #[error("scan partition {index}: {reason}")]
    BadPartition {
        /// 0-based partition index.
        index: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// A config name is not one of the known values.
    #[error("{field}: unknown value {found:?} (expected {expected})")]
    UnknownName {
        /// Config key.
        field: &'static str,
        /// The value given.
        found: String,
        /// The accepted values.
        expected: &'static str,
    },
    /// A per-step input is non-finite or impossible.
    #[error("non-finite or invalid {what}: {value}")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The value.
        value: Real,
    },
}
