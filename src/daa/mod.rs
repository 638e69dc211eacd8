//! DAIDALUS v2.0.1-compatible detect-and-avoid logic (avoidance.md §2, §6): detectors,
//! alerting, kinematic bands of four maneuver families, the DEGAS guidance vector and the
//! DEGAS alert-filter chain.
//!
//! Inputs: ownship and intruder [`UserState`]s (nmi, ft, kt, fpm; x East, y North), converted
//! to SI with DAIDALUS's factors ([`si`]); a [`Config`] (defaults of `new Daidalus()` v2.0.1,
//! or a `.conf` file via [`conf_file::read`]). Outputs: alert level, per-level conflict
//! intervals, coloured bands per family (SI), recovery information, resolutions, preferred
//! directions; [`guidance`] turns direction and altitude bands into DEGAS codes.
//!
//! Every evaluation is fresh ([`Evaluation`]): no hysteresis, persistence or M-of-N inside
//! (the DEGAS pattern); DEGAS's own filter chain is [`alert_filter::AlertFilter`].
//!
//! Clean-room implementation from the specification; see `docs/daa.md` for deviations.
//!
//! ```
//! use seebeseen::daa::{Config, Evaluation, TrafficState, UserState};
//! let cfg = seebeseen::daa::conf_file::parse(
//!     "alerters = A\nA_alert_1_region = NEAR\nA_alert_1_alerting_time = 30 [s]\n\
//!      A_alert_1_detector = det_1\nA_det_1_WCV_DTHR = 0.66 [nmi]\nA_det_1_WCV_ZTHR = 450 [ft]\n\
//!      A_det_1_WCV_TTHR = 35 [s]\nA_det_1_WCV_TCOA = 0 [s]\n\
//!      A_load_core_detection_det_1 = gov.nasa.larcfm.ACCoRD.WCV_TAUMOD\n",
//!     std::path::Path::new("inline.conf")).unwrap();
//! let own = TrafficState::from_user(&UserState { sz_ft: 1000.0, vy_kt: 100.0, ..Default::default() });
//! let intr = TrafficState::from_user(&UserState { sy_nmi: 1.0, sz_ft: 1000.0, vy_kt: -100.0, ..Default::default() });
//! let e = Evaluation::new(&cfg, 1, own, intr).unwrap();
//! assert_eq!(e.alert_level(), 1); // head-on, 18 s to the 0.66 nmi circle
//! ```

pub mod alert_filter;
pub mod alerter;
pub mod alerting;
pub mod almost;
pub mod bands;
pub mod builtin;
pub mod conf_file;
pub mod config;

pub mod daa_file;
pub mod detector;
pub mod eval;
pub mod guidance;
pub mod region;
pub mod report;
pub mod si;
pub mod state;
pub mod vect;

pub use config::{AlertLevel, Alerter, Config};
pub use eval::Evaluation;
pub use region::Region;
pub use state::{TrafficState, UserState};
