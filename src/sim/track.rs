//! The nominal track of one encounter (both aircraft on their scripts, no observers), with the
//! configuration-independent facts every mitigated run of the encounter can reuse: the 10 Hz
//! states and rates, each observer's look geometry per step and both aircraft's raw DAIDALUS
//! alerts per 1 Hz tick. It does not depend on the visual range, β, scan, field of view,
//! response delay, pilot model or airframe areas — only on the encounter, the dynamics, the
//! DAIDALUS configuration and the StopConditions setting.

use std::sync::Arc;

use crate::daa::Config as DaaConfig;
use crate::dynamics::PointMass;
use crate::look::Look;
use crate::look::batch::step_pair_looks;

use super::SimError;
use super::alert_window::AlertWindow;
use super::closed_loop::{RunMode, RunSummary, STEPS_PER_TICK, pose, run_with};
use super::config::SimConfig;
use super::daa_tick::{GuidanceMemo, Surveillance, raw_alert};
use super::encounter::SimEncounter;

/// See the module documentation. Built by [`NominalTrack::fly`], used by
/// [`super::run_on_track`].
#[derive(Debug, Clone)]
pub struct NominalTrack {
    id: u64,
    dynamics: PointMass,
    daa: Arc<DaaConfig>,
    /// Per step n: [ownship, intruder].
    steps: Vec<[Surveillance; 2]>,
    /// Per step m ≥ 1: the observers' looks over (n − 1, n]; index 0 unused.
    looks: Vec<[Option<Look>; 2]>,
    /// Per tick k: both aircraft's raw alert (`None`: no alerter 1).
    raw: Vec<[Option<u8>; 2]>,
    /// Per tick k: both aircraft's guidance, filled by the first run that needs it.
    guidance: Vec<[GuidanceMemo; 2]>,
    summary: RunSummary,
}

impl NominalTrack {
    /// Flies the nominal run of `enc` without observers and precomputes the looks and the raw
    /// alerts (alerter 1, with `cfg.daa_prefilter`). Errors: non-finite states, as [`super::run`].
    pub fn fly(cfg: &SimConfig, enc: &SimEncounter) -> Result<Self, SimError> {
        let mut steps = Vec::with_capacity(enc.steps() + 1);
        let summary = run_with(cfg, enc, RunMode::Nominal, None, false, |r| {
            let [a, b] = &r.aircraft;
            steps.push([
                Surveillance { state: a.state, rates: a.rates },
                Surveillance { state: b.state, rates: b.rates },
            ]);
        })?;
        let poses: Vec<_> = steps.iter().map(|[a, b]| [pose(&a.state, &a.rates), pose(&b.state, &b.rates)]).collect();
        // Both observers at every step midpoint, batched (bit-identical to `looks_between`).
        let mut looks = Vec::with_capacity(steps.len());
        looks.push([None, None]);
        step_pair_looks(&poses, &mut looks);
        let window = if cfg.daa_prefilter { AlertWindow::new(&cfg.daa) } else { None };
        let raw: Vec<[Option<u8>; 2]> = steps
            .iter()
            .step_by(STEPS_PER_TICK)
            .map(|s| [0, 1].map(|i| raw_alert(&cfg.daa, &s[i], &s[1 - i], window.as_ref())))
            .collect();
        let guidance = raw.iter().map(|_| Default::default()).collect();
        Ok(NominalTrack {
            id: enc.id,
            dynamics: cfg.dynamics,
            daa: cfg.daa.clone(),
            steps,
            looks,
            raw,
            guidance,
            summary,
        })
    }

    /// Encounter id.
    pub fn id(&self) -> u64 {
        self.id
    }

    /// Recorded steps (n = 0 … len − 1).
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Whether no step was recorded (never for a flown track).
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// Aircraft `i` at step `n` (panics when out of range).
    pub fn surveillance(&self, n: usize, i: usize) -> Surveillance {
        self.steps[n][i]
    }

    /// Both observers' looks over the step ending at `m ≥ 1`.
    pub fn looks(&self, m: usize) -> [Option<Look>; 2] {
        self.looks[m]
    }

    /// Raw alert of aircraft `i` at tick `k`, when the track reaches that tick.
    pub fn raw_alert(&self, k: usize, i: usize) -> Option<Option<u8>> {
        self.raw.get(k).map(|r| r[i])
    }

    /// The guidance memo of aircraft `i` at tick `k` ([`GuidanceMemo`]), when the track
    /// reaches that tick.
    pub fn guidance_memo(&self, k: usize, i: usize) -> Option<&GuidanceMemo> {
        self.guidance.get(k).map(|g| &g[i])
    }

    /// The loop summary of the observer-free nominal run.
    pub fn summary(&self) -> &RunSummary {
        &self.summary
    }

    /// Errors unless the track was flown for `enc` with `cfg`'s dynamics and DAIDALUS setup.
    pub fn check(&self, cfg: &SimConfig, enc: &SimEncounter) -> Result<(), SimError> {
        let same_daa = Arc::ptr_eq(&self.daa, &cfg.daa) || *self.daa == *cfg.daa;
        let first = self.steps.first().map(|s| [s[0].state, s[1].state]);
        let same_enc = self.id == enc.id && first == Some([enc.aircraft[0].initial, enc.aircraft[1].initial]);
        if !same_enc {
            return Err(SimError::Config(format!(
                "nominal track of encounter {} used for encounter {}",
                self.id, enc.id
            )));
        }
        if !(same_daa && self.dynamics == cfg.dynamics) {
            return Err(SimError::Config(format!(
                "nominal track of encounter {} was flown with other dynamics or DAIDALUS parameters",
                self.id
            )));
        }
        Ok(())
    }
}
