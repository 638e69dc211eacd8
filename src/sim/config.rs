//! Closed-loop configuration (avoidance.md §1): [`SimConfig`] with its see-and-avoid setup
//! ([`SimConfig::see_and_avoid`], [`SimConfig::with_pilot`]) and the response delay's default
//! and rule, and the spellings of the closed-loop choices as experiment files, flags and
//! result rows write them: [`See`], [`TriggerMode`], [`DelayReference`] and the pilot's
//! [`PilotMode`] (named here because `pilot` may not depend on `acquisition`, which holds the
//! naming macro).

use std::sync::Arc;

use crate::acquisition::limits::Rule;
use crate::acquisition::{ObserverConfig, named_choice};
use crate::daa::Config as DaaConfig;
use crate::daa::alert_filter::AlertFilterParams;
use crate::dynamics::PointMass;
use crate::look::AreaLookup;
use crate::pilot::{PilotConfig, PilotMode, PilotParams, Trigger};

use super::role::{DaaEquipment, Role};

/// Which aircraft may see (and maneuver): `--see own|int|both|none`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum See {
    /// Nobody responds (equals the nominal run).
    None,
    /// Only the ownship (aircraft 0).
    Own,
    /// Only the intruder (aircraft 1).
    Int,
    /// Both aircraft (the study).
    #[default]
    Both,
}

impl See {
    /// Whether aircraft `i` (0 = ownship, 1 = intruder) responds.
    pub fn allows(self, i: usize) -> bool {
        matches!((self, i), (See::Both, _) | (See::Own, 0) | (See::Int, 1))
    }
}

named_choice!(See { None => "none", Own => "own", Int => "int", Both => "both" });

/// What starts a pilot's avoidance (avoidance.md §5.5, "Maneuver start").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TriggerMode {
    /// DEGAS reference: the filtered DAIDALUS alert with the pilot model's own delays. The
    /// pilot config must use `Trigger::DaaAlert`.
    DaaAlert,
    /// The study: visual acquisition + `response_delay_s`; the pilot config must use
    /// `Trigger::Visual` (model delays zero, latency counted once). Default.
    #[default]
    Visual,
}

named_choice!(TriggerMode { DaaAlert => "daa-alert", Visual => "visual" });

// `FromStr`, `Display` and serde of the pilot's mode (module doc).
named_choice!(PilotMode { Stochastic => "stochastic", Deterministic => "deterministic" });

/// What the visual trigger's response delay d is counted to (visual trigger).
///
/// Tick arithmetic: acquisition happens at the end of a 0.1 s step, t_acq; the pilot runs at
/// the whole-second ticks k; a command made at tick k is flown from the step ending at k + 1
/// (the 1 s slow→fast rate transition), which is where the dynamics first change.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DelayReference {
    /// d runs from acquisition to the first change in the commanded dynamics (the study:
    /// "maneuvers commence 10 s after visual acquisition"): the pilot triggers at the first
    /// tick k ≥ t_acq + d − 1 s, so the dynamics change after k + 1 − t_acq ∈ [d, d + 1) for
    /// d ≥ 1 s (for d < 1 s the first tick after acquisition, [1, 2) s). Default.
    #[default]
    Maneuver,
    /// d runs from acquisition to the pilot block's trigger, as DEGAS counts its pilot-model
    /// delays (to the block output, ahead of the rate transition): the trigger is the first
    /// tick k ≥ t_acq + d and the dynamics change after [d + 1, d + 2).
    PilotOutput,
}

named_choice!(DelayReference { Maneuver => "maneuver", PilotOutput => "pilot-output" });

impl DelayReference {
    /// The trigger time after acquisition for a response delay `delay_s`, s.
    pub fn trigger_after_acquisition_s(self, delay_s: f64) -> f64 {
        match self {
            DelayReference::Maneuver => delay_s - RATE_TRANSITION_S,
            DelayReference::PilotOutput => delay_s,
        }
    }
}

/// The closed loop's slow→fast rate transition: a 1 Hz command reaches the 10 Hz dynamics one
/// tick later, s.
pub const RATE_TRANSITION_S: f64 = 1.0;

/// After the track of an acquired intruder is lost (visual trigger).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TrackLoss {
    /// The pilot block is disabled while not tracking: outputs held (the last commanded
    /// maneuver is flown) until re-acquisition (default).
    #[default]
    HoldLastManeuver,
    /// The pilot keeps updating on the true intruder state as if still tracking.
    KeepUpdating,
}

/// One observer's visual model: acquisition parameters and the *target's* area lookup.
#[derive(Debug, Clone)]
pub struct VisualSetup {
    /// Acquisition model of the observer.
    pub observer: ObserverConfig,
    /// Projected-area lookup of the aircraft it looks at.
    pub target_area: Arc<AreaLookup>,
}

/// Everything one closed-loop run needs besides the encounter.
#[derive(Debug, Clone)]
pub struct SimConfig {
    /// Shared point-mass dynamics (DEGAS `BasicAircraftDynamics`).
    pub dynamics: PointMass,
    /// DAIDALUS configuration (e.g. `DEGAS_noncoop.conf`), alerter 1 is used.
    pub daa: Arc<DaaConfig>,
    /// DEGAS alert-filter chain (§2.4).
    pub alert_filter: AlertFilterParams,
    /// Pilot model (same for both aircraft; streams keyed per aircraft).
    pub pilot: PilotConfig,
    /// Trigger mode.
    pub trigger: TriggerMode,
    /// Who may see and maneuver.
    pub see: See,
    /// Per aircraft [ownship, intruder]: what starts its response (default: both
    /// [`Role::Pilot`]). An aircraft responds when `see` allows it and its role is not `Off`.
    pub roles: [Role; 2],
    /// The DAA of the aircraft with [`Role::Daa`] (required by that role).
    pub drone: Option<Arc<DaaEquipment>>,
    /// Visual trigger: response delay after acquisition, s (default 10), counted to
    /// `delay_reference`.
    pub response_delay_s: f64,
    /// Visual trigger: what `response_delay_s` is counted to (default: the first change in
    /// the commanded dynamics).
    pub delay_reference: DelayReference,
    /// Visual trigger: behaviour after the track is lost.
    pub track_loss: TrackLoss,
    /// Visual models, [ownship observing intruder, intruder observing ownship]; required for
    /// [`TriggerMode::Visual`], optional (recorded only) for `DaaAlert`.
    pub visual: [Option<VisualSetup>; 2],
    /// Alerted search (visual-acquisition.md §1.5): a responding aircraft's observer switches
    /// to its alerted β (`HazardParams::beta_alerted_per_sr_s`) from the first tick at which
    /// its filtered DAIDALUS alert is > 0 (its AvoidFlag, the traffic-alert cue). Default off
    /// (the study: β does not switch). No effect without an alerted β.
    pub alerted_search: bool,
    /// DEGAS StopConditions (range 5 nmi, |Δh| 5000 ft, latched) — default on.
    pub stop_conditions: bool,
    /// Run seed (pilot and acquisition streams are keyed by (seed, encounter id, aircraft)).
    pub seed: u64,
}

impl SimConfig {
    /// Default response delay after acquisition, s (the study: "maneuvers commence 10 s after
    /// visual acquisition"). Everywhere: here, experiment files, `seebeseen run`.
    pub const DEFAULT_RESPONSE_DELAY_S: f64 = 10.0;

    /// The response delay's rule: finite, ≥ 0 s (key `delay_s`).
    pub const RESPONSE_DELAY_S: Rule = Rule::new("delay_s", "a finite delay ≥ 0 s", |v| v.is_finite() && v >= 0.0);

    /// The DEGAS integration-test setup: deterministic pilot (`noBufferMode`), `daa-alert`,
    /// ownship equipped, intruder unequipped, no visual model.
    pub fn degas_integration_test(daa: Arc<DaaConfig>) -> Self {
        SimConfig {
            dynamics: PointMass::degas_basic(),
            daa,
            alert_filter: AlertFilterParams::default(),
            pilot: PilotConfig::degas_integration_test(),
            trigger: TriggerMode::DaaAlert,
            see: See::Own,
            roles: [Role::Pilot; 2],
            drone: None,
            response_delay_s: Self::DEFAULT_RESPONSE_DELAY_S,
            delay_reference: DelayReference::default(),
            track_loss: TrackLoss::default(),
            visual: [None, None],
            alerted_search: false,
            stop_conditions: true,
            seed: 0,
        }
    }

    /// The see-and-avoid setup shared by `seebeseen run` and the study sweeps: the DEGAS
    /// integration-test dynamics, alert filter and stop conditions, the stochastic pilot with
    /// the visual trigger (change both with [`SimConfig::with_pilot`]), both aircraft seeing
    /// and maneuvering, [`TrackLoss::HoldLastManeuver`], and both observing each other with
    /// the same `observer` model: the ownship looks at `target_areas[1]` (the intruder's
    /// airframe), the intruder at `target_areas[0]`. Delay, delay reference, alerted search and
    /// seed are the defaults of [`SimConfig::degas_integration_test`]; set them as fields.
    pub fn see_and_avoid(daa: Arc<DaaConfig>, observer: ObserverConfig, target_areas: [Arc<AreaLookup>; 2]) -> Self {
        let [own_area, int_area] = target_areas;
        SimConfig {
            see: See::Both,
            track_loss: TrackLoss::HoldLastManeuver,
            visual: [
                Some(VisualSetup { observer: observer.clone(), target_area: int_area }),
                Some(VisualSetup { observer, target_area: own_area }),
            ],
            ..SimConfig::degas_integration_test(daa)
        }
        .with_pilot(PilotMode::Stochastic.params(), TriggerMode::Visual)
    }

    /// Whether aircraft `i` may respond in a mitigated run (`see` and its role).
    pub fn responds(&self, i: usize) -> bool {
        self.see.allows(i) && self.roles[i] != Role::Off
    }

    /// The same configuration with a pilot of `params` and the maneuver trigger `trigger`
    /// (the pilot's own trigger set to match: visual for [`TriggerMode::Visual`]).
    pub fn with_pilot(self, params: PilotParams, trigger: TriggerMode) -> Self {
        let mut pilot = PilotConfig::new(params);
        if trigger == TriggerMode::Visual {
            pilot = pilot.with_trigger(Trigger::Visual);
        }
        SimConfig { pilot, trigger, ..self }
    }
}
