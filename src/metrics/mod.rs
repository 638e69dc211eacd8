//! Encounter outcome metrics and weighted risk ratios (avoidance.md §5).
//!
//! - [`CommonMetricsTracker`] (§5.1): per 10 Hz step the minimum separation over the segment from
//!   the previous step (horizontal, vertical, 3-D; ft), NMAC latched when hsep < 500 ft ∧ vsep <
//!   100 ft in the same step, TCA/HMD/VMD by the DEGAS update rule, running minima.
//! - [`WellClearTracker`] (§5.2): WCV per step on true states (thresholds [`WellClearThresholds`],
//!   DEGAS default or noncoop), LoWC = WCV exists ∧ last − first ≥ 1 s.
//! - [`AlertTracker`] (§5.3): alert, numAlerts, first/last alert, first maneuver from the 10 Hz
//!   flags the dynamics see.
//! - [`risk_ratio`] / [`bootstrap_ci`] / [`evaluate`] (§5.4): RR = Σw·M / Σw·N split into
//!   unresolved + induced, analytic σ, bias-corrected percentile bootstrap paired over encounters
//!   (B default 1000, streams keyed by seed and replicate), warnings for RR ≥ 1 and a CI
//!   half-width > RR/2, error when there is no nominal event. Use it with LoWC indicators for the
//!   LoWC ratio.
//! - [`ratio_difference`]: RR_a − RR_b with a bootstrap interval, resampled jointly for two
//!   configurations on the same encounters or independently for two sets (Figures 6 and 7).
//! - [`shared_replicates`] / [`replicate_interval`]: replicated ratios of many configurations of
//!   one set from one shared resample, so any difference or mean of differences between them
//!   is a paired bootstrap (the report's "Against the paper" section).
//! - [`RunTracker`]: the three trackers above stepped together → [`RunOutcome`]; its separation
//!   part ([`SeparationTracker`]: CommonMetrics + well clear) can be snapshotted and restored.
//! - [`AcquisitionTracker`]: per observer, acquired, acquisition times, geometry at the first
//!   acquisition, time inside RLIM / in view before it, first maneuver.
//! - [`SafetyCase`] (§5.5): P(MAC) = P(NMAC) × RR × P(MAC|NMAC) (0.025), ASTM F3442 RR ≤ 0.30.
//!
//! Inputs are plain samples ([`TrackSample`]: t s, N/E/h ft, velocities ft/s) so the trackers can
//! be fed by the closed loop or by recorded trajectories. Not implemented: the pNMAC altimetry-
//! error model of §5.1 (not used by the risk ratio).
//!
//! ```
//! use seebeseen::metrics::*;
//! let own = [TrackSample { t_s: 0.0, h_ft: 1000.0, ..Default::default() },
//!            TrackSample { t_s: 0.1, h_ft: 1000.0, ..Default::default() }];
//! let int = [TrackSample { t_s: 0.0, n_ft: 600.0, e_ft: 200.0, h_ft: 1050.0, ..Default::default() },
//!            TrackSample { t_s: 0.1, n_ft: -600.0, e_ft: 200.0, h_ft: 1050.0, ..Default::default() }];
//! let m = common_metrics(&own, &int);
//! assert!(m.nmac && m.hmd_ft == 200.0 && m.vmd_ft == 50.0);
//! let pairs = [PairedOutcome { weight: 2.0, mitigated: false, nominal: true },
//!              PairedOutcome { weight: 1.0, mitigated: true, nominal: true }];
//! assert_eq!(risk_ratio(&pairs).unwrap().ratio, 1.0 / 3.0);
//! ```

mod acquisition;
mod common;
mod difference;
mod events;
mod normal;
mod replicates;
mod risk_ratio;
mod run;
mod safety;
mod well_clear;

pub use acquisition::{AcquisitionGeometry, AcquisitionOutcome, AcquisitionStep, AcquisitionTracker};
pub use common::{
    CommonMetrics, CommonMetricsTracker, NMAC_HORIZONTAL_FT, NMAC_VERTICAL_FT, TrackSample, common_metrics,
    segment_min_distance,
};
pub use difference::{DIFFERENCE, DifferenceError, Pairing, RatioDifference, ratio_difference};
pub use events::{AlertOutcome, AlertTracker, alert_outcome};
pub use normal::{normal_cdf, normal_quantile};
pub use replicates::{IndexedOutcome, replicate_interval, shared_replicates};
pub use risk_ratio::{
    BOOTSTRAP, BootstrapConfig, ConfidenceInterval, PairedOutcome, RatioEstimate, RiskRatioError, RiskRatioReport,
    RiskRatioWarning, SplitIntervals, bootstrap_ci, bootstrap_split_ci, evaluate, risk_ratio,
};
pub use run::{RunOutcome, RunTracker, SeparationTracker};
pub use safety::{ASTM_F3442_MAX_RISK_RATIO, P_MAC_GIVEN_NMAC, SafetyCase};
pub use well_clear::{WellClearOutcome, WellClearThresholds, WellClearTracker, is_lowc, is_wcv};
