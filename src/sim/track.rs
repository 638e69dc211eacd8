//! The nominal track of one encounter (both aircraft on their scripts, no observers), with the
//! configuration-independent facts every mitigated run of the encounter can reuse: the 10 Hz
//! states and rates, each observer's look geometry per step and both aircraft's raw DAIDALUS
//! alerts per 1 Hz tick. It does not depend on the visual range, β, scan, field of view,
//! response delay, pilot model or airframe areas — only on the encounter, the dynamics, the
//! DAIDALUS configuration and the StopConditions setting.

use std::sync::Arc;

use crate::daa::Config as DaaConfig;
use crate::dynamics::{Command, DT_S, PointMass, ScriptCursor, StateRates, TrigMemo};
use crate::look::Look;
use crate::look::batch::step_pair_looks_by;

use super::SimError;
use super::alert_window::AlertWindow;
use super::config::SimConfig;
use super::daa_tick::{DaaCache, GuidanceMemo, raw_alert};
use super::encounter::SimEncounter;
use super::flight::{RunSummary, STEPS_PER_TICK, StopLatch, check_finite, check_trigger, inside_stop_cylinder, pose};
use super::surveillance::Surveillance;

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
    /// Per step n: the aircraft are inside the StopConditions cylinder.
    inside: Vec<bool>,
    /// DAIDALUS answers after runs left the track, keyed by their exact inputs.
    daa_cache: DaaCache,
    summary: RunSummary,
}

/// Both aircraft flown on their scripts without observers: the states and rates of every
/// recorded step, the StopConditions cylinder flag per step and the loop summary — exactly
/// what `run_with(cfg, enc, RunMode::Nominal, None, false, …)` records (same commands, same
/// step and stop order, same errors), without building step records, poses or ticks (in the
/// nominal mode no aircraft responds, so ticks change nothing).
fn fly_states(cfg: &SimConfig, enc: &SimEncounter) -> Result<FlownStates, SimError> {
    check_trigger(cfg)?;
    let dyn_ = &cfg.dynamics;
    let n_steps = enc.steps();
    let mut states = [enc.aircraft[0].initial, enc.aircraft[1].initial];
    for (i, s) in states.iter().enumerate() {
        check_finite(enc.id, 0.0, i, s)?;
    }
    let mut rates: [StateRates; 2] = std::array::from_fn(|i| dyn_.rates(&states[i], &Command::default()));
    let mut cursors = [ScriptCursor::default(); 2];
    let mut trig = [TrigMemo::default(); 2];
    let mut commands = [Command::default(); 2];
    let mut steps = Vec::with_capacity(n_steps + 1);
    let mut inside = Vec::with_capacity(n_steps + 1);
    let mut summary = RunSummary::default();
    let mut latch = StopLatch::default();
    for n in 0..=n_steps {
        steps.push([
            Surveillance { state: states[0], rates: rates[0] },
            Surveillance { state: states[1], rates: rates[1] },
        ]);
        let now_inside = inside_stop_cylinder(&states[0], &states[1]);
        inside.push(now_inside);
        summary.steps = n + 1;
        summary.t_end_s = n as f64 * DT_S;
        if cfg.stop_conditions && latch.stops_at(now_inside) {
            summary.stopped_early = n < n_steps;
            break;
        }
        if n == n_steps {
            break;
        }
        let t_m = (n + 1) as f64 * DT_S;
        for i in 0..2 {
            commands[i] = cursors[i].command_at(&enc.aircraft[i].script, t_m);
        }
        // Both aircraft in one call: their computations overlap (each as `step_memo`).
        rates = dyn_.step_memo_lanes(&mut states, std::array::from_fn(|i| &commands[i]), &mut trig);
        for (i, s) in states.iter().enumerate() {
            check_finite(enc.id, t_m, i, s)?;
        }
    }
    Ok((steps, inside, summary))
}

/// [`fly_states`]' result: per step both aircraft, per step the cylinder flag, the summary.
type FlownStates = (Vec<[Surveillance; 2]>, Vec<bool>, RunSummary);

impl NominalTrack {
    /// Flies the nominal run of `enc` without observers and precomputes the looks and the raw
    /// alerts (alerter 1, with `cfg.daa_prefilter`). Errors: non-finite states, as [`super::run`].
    pub fn fly(cfg: &SimConfig, enc: &SimEncounter) -> Result<Self, SimError> {
        Self::from_flown(cfg, enc, fly_states(cfg, enc)?)
    }

    /// The track of `enc` from its flown states.
    fn from_flown(cfg: &SimConfig, enc: &SimEncounter, flown: FlownStates) -> Result<Self, SimError> {
        let (steps, inside, summary) = flown;
        // Both observers at every step midpoint, batched (as the general loop's `Ahead` blocks).
        let mut looks = Vec::with_capacity(steps.len());
        looks.push([None, None]);
        step_pair_looks_by(steps.len(), |n| steps[n].each_ref().map(|a| pose(&a.state, &a.rates)), &mut looks);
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
            inside,
            daa_cache: DaaCache::default(),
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

    /// Both aircraft at step `n` (panics when out of range).
    pub fn step_states(&self, n: usize) -> &[Surveillance; 2] {
        &self.steps[n]
    }

    /// Both observers' looks over the step ending at `m ≥ 1`.
    pub fn looks(&self, m: usize) -> [Option<Look>; 2] {
        self.looks[m]
    }

    /// [`NominalTrack::looks`] by reference (no copy in the loop).
    pub fn looks_at(&self, m: usize) -> &[Option<Look>; 2] {
        &self.looks[m]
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

    /// Whether the aircraft are inside the StopConditions cylinder at step `n`
    /// (`inside_stop_cylinder` of the track's states).
    pub(super) fn inside_stop_cylinder(&self, n: usize) -> bool {
        self.inside[n]
    }

    /// DAIDALUS answers of runs that left the track ([`DaaCache`]).
    pub(super) fn daa_cache(&self) -> &DaaCache {
        &self.daa_cache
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Encounters `ids` of the built-in synthetic set, generated with `seed`.
    fn synthetic_records(seed: u64, ids: std::ops::RangeInclusive<u64>) -> Vec<crate::encounter::EncounterRecord> {
        let g = crate::encounter::EncounterConfig::builtin_synthetic()
            .resolve(std::path::Path::new("builtin"), &[], None)
            .expect("builtin set");
        g.generate(seed, ids, &|| {}).expect("generated").0
    }

    /// The dedicated nominal loop records exactly what the general loop records (states,
    /// rates, summary), with and without StopConditions.
    #[test]
    fn fly_states_equals_the_general_nominal_loop() {
        use super::super::closed_loop::{Fork, RunMode, run_with};
        let records = synthetic_records(7, 1..=12);
        let mut stopped = 0;
        for stop_conditions in [true, false] {
            let mut cfg = SimConfig::degas_integration_test(Arc::new(DaaConfig::builtin_noncoop()));
            cfg.stop_conditions = stop_conditions;
            // As generated, and flown 3× longer (the aircraft leave the cylinder after CPA).
            for (r, stretch) in records.iter().flat_map(|r| [(r, 1.0), (r, 3.0)]) {
                let mut enc = SimEncounter::from_record(r).expect("encounter");
                enc.run_time_s *= stretch;
                let mut want = Vec::new();
                let summary = run_with(
                    &cfg,
                    &enc,
                    RunMode::Nominal,
                    None,
                    false,
                    &mut |r: &super::super::StepRecord| {
                        want.push(r.aircraft.map(|a| (a.state, a.rates)));
                    },
                    Fork::None,
                )
                .expect("general loop");
                let (steps, inside, got) = fly_states(&cfg, &enc).expect("nominal loop");
                assert_eq!(got, summary);
                assert_eq!(steps.len(), want.len());
                assert_eq!(inside.len(), want.len());
                stopped += usize::from(got.stopped_early);
                for (n, (s, w)) in steps.iter().zip(&want).enumerate() {
                    for i in 0..2 {
                        assert_eq!((s[i].state, s[i].rates), w[i], "encounter {} step {n} aircraft {i}", enc.id);
                    }
                    assert_eq!(inside[n], inside_stop_cylinder(&s[0].state, &s[1].state));
                }
            }
        }
        assert!(stopped > 0, "no encounter ended early: the StopConditions branch is untested");
    }

    /// A non-finite state stops both loops with the same error.
    #[test]
    fn fly_states_reports_non_finite_states_as_the_general_loop() {
        use super::super::closed_loop::{Fork, RunMode, run_with};
        let records = synthetic_records(7, 1..=1);
        let cfg = SimConfig::degas_integration_test(Arc::new(DaaConfig::builtin_noncoop()));
        let mut enc = SimEncounter::from_record(&records[0]).expect("encounter");
        enc.aircraft[1].initial.v_ftps = f64::NAN;
        let want =
            run_with(&cfg, &enc, RunMode::Nominal, None, false, &mut |_: &super::super::StepRecord| {}, Fork::None)
                .expect_err("non-finite");
        let got = fly_states(&cfg, &enc).expect_err("non-finite");
        assert_eq!(got.to_string(), want.to_string());
    }

    /// The per-track stop-cylinder flags equal the per-step computation.
    #[test]
    fn stop_flags_equal_per_step_values() {
        let records = synthetic_records(5, 1..=3);
        let cfg = SimConfig::degas_integration_test(Arc::new(DaaConfig::builtin_noncoop()));
        for r in &records {
            let enc = SimEncounter::from_record(r).expect("encounter");
            let t = NominalTrack::fly(&cfg, &enc).expect("track");
            for n in 0..t.len() {
                let s = t.step_states(n);
                assert_eq!(t.inside_stop_cylinder(n), inside_stop_cylinder(&s[0].state, &s[1].state));
            }
        }
    }
}
