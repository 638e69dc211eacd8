//! The nominal track of one encounter (both aircraft on their scripts, no observers), with the
//! configuration-independent facts every run of the encounter can reuse ([`super::RunPlan`]):
//! the 10 Hz states and rates, each observer's look geometry per step, both aircraft's raw
//! DAIDALUS alerts per 1 Hz tick, and the DAIDALUS answers the runs share. It does not depend
//! on the visual range, β, scan, field of view, response delay, pilot model or airframe
//! areas — only on the encounter, the dynamics, the DAIDALUS configuration and the
//! StopConditions setting. Flown by [`NominalTrack::fly`] (in [`super::driver`]: the track is
//! the loop's nominal run without observers).

use std::sync::Arc;

use crate::daa::Config as DaaConfig;
use crate::dynamics::PointMass;
use crate::look::Look;
use crate::look::batch::step_pair_looks_by;

use super::SimError;
use super::config::SimConfig;
use super::daa_memo::{DaaCache, GuidanceMemo};
use super::daa_tick::evaluate;
use super::encounter::SimEncounter;
use super::flight::{RunSummary, STEPS_PER_TICK, pose};
use super::role::Role;
use super::surveillance::Surveillance;

/// See the module documentation.
#[derive(Debug, Clone)]
pub struct NominalTrack {
    id: u64,
    dynamics: PointMass,
    daa: Arc<DaaConfig>,
    /// Per step n: [ownship, intruder].
    steps: Vec<[Surveillance; 2]>,
    /// Per step m ≥ 1: the observers' looks over (n − 1, n]; index 0 unused.
    looks: Vec<[Option<Look>; 2]>,
    /// Per tick k: both aircraft's raw alert (`None`: no alerter 1; left `None` for an
    /// aircraft that `raw_for` leaves out).
    raw: Vec<[Option<u8>; 2]>,
    /// Which aircraft have raw alerts: the `pilot` roles of the track's configuration (a `daa`
    /// aircraft's alerts come through its sensor, an `off` one never asks).
    raw_for: [bool; 2],
    /// Per tick k: both aircraft's guidance, filled by the first run that needs it.
    guidance: Vec<[GuidanceMemo; 2]>,
    /// DAIDALUS answers after runs left the track, keyed by their exact inputs.
    daa_cache: DaaCache,
    /// The DAIDALUS configuration of `SimConfig::drone`, if any.
    drone_daa: Option<Arc<DaaConfig>>,
    /// The answers of [`super::Role::Daa`] aircraft (with `drone_daa`, through their sensors),
    /// keyed by their exact inputs, on and off the track.
    drone_cache: DaaCache,
    summary: RunSummary,
}

impl NominalTrack {
    /// The track of `enc` from its flown steps and summary: the looks of every step (batched)
    /// and the raw alerts of every tick.
    pub(super) fn new(cfg: &SimConfig, enc: &SimEncounter, steps: Vec<[Surveillance; 2]>, summary: RunSummary) -> Self {
        let mut looks = Vec::with_capacity(steps.len());
        looks.push([None, None]);
        step_pair_looks_by(steps.len(), |n| steps[n].each_ref().map(|a| pose(&a.state, &a.rates)), &mut looks);
        let raw_for = cfg.roles.map(|r| r == Role::Pilot);
        let raw: Vec<[Option<u8>; 2]> = steps
            .iter()
            .step_by(STEPS_PER_TICK)
            .map(|s| {
                [0, 1].map(|i| {
                    if raw_for[i] { evaluate(&cfg.daa, &s[i], &s[1 - i], false, false).map(|(a, _)| a) } else { None }
                })
            })
            .collect();
        let guidance = raw.iter().map(|_| Default::default()).collect();
        NominalTrack {
            id: enc.id,
            dynamics: cfg.dynamics,
            daa: cfg.daa.clone(),
            steps,
            looks,
            raw,
            raw_for,
            guidance,
            daa_cache: DaaCache::default(),
            drone_daa: cfg.drone.as_ref().map(|d| d.daa.clone()),
            drone_cache: DaaCache::default(),
            summary,
        }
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

    /// Both aircraft at step `n` (panics when out of range).
    pub fn step_states(&self, n: usize) -> &[Surveillance; 2] {
        &self.steps[n]
    }

    /// Both observers' looks over the step ending at `m ≥ 1` (panics when out of range).
    pub fn looks_at(&self, m: usize) -> &[Option<Look>; 2] {
        &self.looks[m]
    }

    /// Raw alert of aircraft `i` at tick `k` (`None`: no alerter 1; panics beyond the track).
    pub fn raw_alert(&self, k: usize, i: usize) -> Option<u8> {
        self.raw[k][i]
    }

    /// The guidance memo of aircraft `i` at tick `k` (panics beyond the track).
    pub(super) fn guidance_memo(&self, k: usize, i: usize) -> &GuidanceMemo {
        &self.guidance[k][i]
    }

    /// DAIDALUS answers of runs that left the track ([`DaaCache`]).
    pub(super) fn daa_cache(&self) -> &DaaCache {
        &self.daa_cache
    }

    /// DAIDALUS answers of [`super::Role::Daa`] aircraft ([`DaaCache`] with the drone's
    /// configuration).
    pub(super) fn drone_cache(&self) -> &DaaCache {
        &self.drone_cache
    }

    /// The loop summary of the observer-free nominal run.
    pub fn summary(&self) -> &RunSummary {
        &self.summary
    }

    /// Errors unless the track was flown for `enc` with `cfg`'s dynamics and DAIDALUS setup,
    /// with raw alerts for every `pilot` aircraft of `cfg`.
    pub fn check(&self, cfg: &SimConfig, enc: &SimEncounter) -> Result<(), SimError> {
        let same = |a: &Arc<DaaConfig>, b: &Arc<DaaConfig>| Arc::ptr_eq(a, b) || **a == **b;
        let same_drone = match (&self.drone_daa, &cfg.drone) {
            (None, None) => true,
            (Some(a), Some(d)) => same(a, &d.daa),
            _ => false,
        };
        let has_raw = (0..2).all(|i| self.raw_for[i] || cfg.roles[i] != Role::Pilot);
        let same_daa = same(&self.daa, &cfg.daa) && same_drone && has_raw;
        let first = self.steps.first().map(|s| [s[0].state, s[1].state]);
        let same_enc = self.id == enc.id && first == Some([enc.aircraft[0].initial, enc.aircraft[1].initial]);
        if !same_enc {
            return Err(SimError::TrackOfOtherEncounter { track: self.id, encounter: enc.id });
        }
        if !(same_daa && self.dynamics == cfg.dynamics) {
            return Err(SimError::TrackOfOtherSetup { track: self.id });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The raw alerts and looks of the track equal fresh evaluations of its states, and the
    /// track refuses another encounter or DAIDALUS setup.
    #[test]
    fn the_track_holds_fresh_answers_and_knows_its_setup() {
        let cfg = SimConfig::degas_integration_test(Arc::new(DaaConfig::builtin_noncoop()));
        let encs = crate::sim::tests::synthetic_encounters(5, 1..=3);
        let mut alerts = 0;
        for e in &encs {
            let t = NominalTrack::fly(&cfg, e).expect("track");
            for k in 0..=(t.len() - 1) / STEPS_PER_TICK {
                let s = t.step_states(k * STEPS_PER_TICK);
                for i in 0..2 {
                    let want = evaluate(&cfg.daa, &s[i], &s[1 - i], false, false).map(|(a, _)| a);
                    assert_eq!(t.raw_alert(k, i), want);
                    alerts += usize::from(want.is_some_and(|a| a > 0));
                }
            }
            let poses = |n: usize| t.step_states(n).each_ref().map(|a| pose(&a.state, &a.rates));
            for m in 1..t.len() {
                let want = crate::sim::tests::scalar_looks(&poses(m - 1), &poses(m));
                assert!(want[0].is_some() && want[1].is_some(), "step {m}: non-finite pose");
                assert_eq!(*t.looks_at(m), want, "step {m}");
            }
        }
        assert!(alerts > 0, "no alert on the tracks");
        let t = NominalTrack::fly(&cfg, &encs[0]).expect("track");
        let other = t.check(&cfg, &encs[1]).expect_err("other encounter");
        assert_eq!(
            other.to_string(),
            format!("nominal track of encounter {} used for encounter {}", encs[0].id, encs[1].id)
        );
        let mut daa = (*cfg.daa).clone();
        daa.turn_rate *= 2.0;
        let changed = SimConfig { daa: Arc::new(daa), ..cfg.clone() };
        assert!(matches!(t.check(&changed, &encs[0]), Err(SimError::TrackOfOtherSetup { .. })));
        // A track flown for a drone ownship holds no pilot alerts for it: a run whose ownship
        // is a pilot cannot use it, a drone or `off` run can.
        let equipment = super::super::DaaEquipment::remote_pilot(
            cfg.daa.clone(),
            super::super::SensorModel::preset(super::super::SensorPreset::Radar),
        );
        let drone = SimConfig { roles: [Role::Daa, Role::Pilot], drone: Some(Arc::new(equipment)), ..cfg.clone() };
        let t = NominalTrack::fly(&drone, &encs[0]).expect("track");
        assert!((0..t.raw.len()).all(|k| t.raw_alert(k, 0).is_none()));
        assert!(matches!(t.check(&cfg, &encs[0]), Err(SimError::TrackOfOtherSetup { .. })));
        assert!(t.check(&drone, &encs[0]).is_ok());
        assert!(t.check(&SimConfig { roles: [Role::Off, Role::Pilot], ..drone.clone() }, &encs[0]).is_ok());
    }
}
