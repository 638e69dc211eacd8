//! The closed loop of avoidance.md §1 as one driver, [`ClosedLoop`]: per 10 Hz step n,
//!
//! 1. **tick** (t = n·0.1 s whole): each responding aircraft's 1 Hz decision
//!    ([`Agent::tick`]: DAIDALUS → alert filter → pilot → command formatter);
//! 2. **emit**: the step record to the sink, then the StopConditions test;
//! 3. **fly**: both aircraft n → n + 1 (the dynamics see tick k's command during
//!    [k + 1, k + 2) s, the rate transition);
//! 4. **observe**: each visual observer over (n, n + 1].
//!
//! [`RunPlan::FromScratch`] computes everything and is the reference. [`RunPlan::OnTrack`]
//! is the one reuse seam: while no aircraft has flown a pilot command the run's states equal
//! the encounter's [`NominalTrack`], so [`ClosedLoop::fly`] reads states and looks from it,
//! [`ClosedLoop::tick`] its raw alerts and guidance memos, and [`ClosedLoop::emit`] reports
//! [`TrackStep`]s; after the first maneuver the run flies, and its DAIDALUS answers go through
//! the track's cache. Both plans give the same records and summary, bit for bit (tested here
//! and in `tests/sim_shared.rs`).

use std::borrow::Cow;

use crate::dynamics::DT_S;
use crate::look::Look;

use super::SimError;
use super::agent::{Agent, DaaSource};
use super::config::SimConfig;
use super::encounter::SimEncounter;
use super::flight::{RunSummary, STEPS_PER_TICK, check_finite, check_trigger};
use super::fly_ahead::FlyAhead;
use super::records::{AircraftStep, StepRecord, StepSink, TrackStep};
use super::stop::{StopLatch, inside_stop_cylinder};
use super::surveillance::Surveillance;
use super::track::NominalTrack;

/// Nominal (operator disabled, nobody maneuvers) or mitigated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunMode {
    /// `operatorEnabled = false`: both aircraft fly their scripts. No DAIDALUS calls (alerts
    /// of the unequipped run are not recorded); visual observers still run (recorded only).
    Nominal,
    /// The aircraft allowed by `SimConfig::see` respond per the trigger mode.
    Mitigated,
}

/// How a run obtains what does not depend on its configuration.
#[derive(Debug, Clone, Copy)]
pub enum RunPlan<'t> {
    /// Fly and evaluate everything: the reference.
    FromScratch,
    /// Reuse the encounter's nominal track until the first maneuver, and its DAIDALUS cache
    /// after it (see the module documentation). Same result as `FromScratch`.
    OnTrack(&'t NominalTrack),
}

/// One run of one encounter (see the module documentation).
pub struct ClosedLoop<'a> {
    cfg: &'a SimConfig,
    enc: &'a SimEncounter,
    agents: [Agent; 2],
    /// The nominal track of [`RunPlan::OnTrack`].
    track: Option<&'a NominalTrack>,
    /// The run's states are still the track's.
    on_track: bool,
    /// Both aircraft at the current step, once the run has left the track (on it, the
    /// track's states are read in place).
    states: [Surveillance; 2],
    ahead: FlyAhead,
    latch: StopLatch,
    summary: RunSummary,
}

impl<'a> ClosedLoop<'a> {
    /// A run of `enc` in `mode`. Errors: configuration mismatches (trigger mode vs pilot
    /// trigger, missing visual setup, observer setup), a track of another encounter or
    /// configuration, non-finite initial states.
    pub fn new(cfg: &'a SimConfig, enc: &'a SimEncounter, mode: RunMode, plan: RunPlan<'a>) -> Result<Self, SimError> {
        check_trigger(cfg)?;
        let track = match plan {
            RunPlan::FromScratch => None,
            RunPlan::OnTrack(t) => {
                t.check(cfg, enc)?;
                Some(t)
            }
        };
        let responds = |i: usize| mode == RunMode::Mitigated && cfg.responds(i);
        let agents = [Agent::new(cfg, enc, 0, responds(0))?, Agent::new(cfg, enc, 1, responds(1))?];
        let initial = [enc.aircraft[0].initial, enc.aircraft[1].initial];
        for (i, s) in initial.iter().enumerate() {
            check_finite(enc.id, 0.0, i, s)?;
        }
        let states = initial.map(|s| Surveillance { state: s, rates: cfg.dynamics.rates(&s, &Default::default()) });
        Ok(ClosedLoop {
            cfg,
            enc,
            agents,
            track,
            on_track: track.is_some(),
            states,
            ahead: FlyAhead::new(cfg.dynamics, enc.id),
            latch: StopLatch::default(),
            summary: RunSummary::default(),
        })
    }

    /// Flies the run; `sink` receives every recorded step in order.
    pub fn run<S: StepSink + ?Sized>(mut self, sink: &mut S) -> Result<RunSummary, SimError> {
        let last = self.enc.steps();
        for n in 0..=last {
            if n % STEPS_PER_TICK == 0 {
                self.tick(n / STEPS_PER_TICK)?;
            }
            self.emit(n, sink);
            if self.stops(n) || n == last {
                break;
            }
            let looks = self.fly(n)?;
            self.observe(n + 1, &looks)?;
        }
        for a in &self.agents {
            a.finish(&mut self.summary);
        }
        Ok(self.summary)
    }

    /// The track while the run's states are the track's.
    fn on_track(&self) -> Option<&'a NominalTrack> {
        self.track.filter(|_| self.on_track)
    }

    /// Both aircraft's 1 Hz tick k.
    fn tick(&mut self, k: usize) -> Result<(), SimError> {
        let on_track = self.on_track();
        let states = on_track.map_or(&self.states, |t| t.step_states(k * STEPS_PER_TICK));
        for (i, a) in self.agents.iter_mut().enumerate() {
            if on_track.is_some() {
                // On the track the aircraft flies its script: it is its own shadow.
                a.set_shadow(&states[i].state);
            }
            let daa = match (on_track, self.track) {
                // A drone's inputs pass its sensor: its answers are keyed by them.
                (_, Some(t)) if a.is_drone() => DaaSource::Cached(t.drone_cache()),
                (Some(t), _) => DaaSource::Track { raw: t.raw_alert(k, i), memo: t.guidance_memo(k, i) },
                (None, Some(t)) => DaaSource::Cached(t.daa_cache()),
                (None, None) => DaaSource::Fresh,
            };
            a.tick(self.cfg, &self.enc.aircraft[i].script, k, states, daa)?;
        }
        Ok(())
    }

    /// Step n to the sink.
    fn emit<S: StepSink + ?Sized>(&mut self, n: usize, sink: &mut S) {
        let t_s = n as f64 * DT_S;
        let flags = [self.agents[0].flags_at(n), self.agents[1].flags_at(n)];
        let observer = [self.agents[0].last_observed(), self.agents[1].last_observed()];
        match self.on_track() {
            Some(t) => {
                let (avoid_flag, maneuver_flag) = ([flags[0].0, flags[1].0], [flags[0].1, flags[1].1]);
                sink.track_step(t, &TrackStep { n, t_s, avoid_flag, maneuver_flag, observer });
            }
            None => {
                let a = |i: usize| AircraftStep {
                    state: self.states[i].state,
                    rates: self.states[i].rates,
                    avoid_flag: flags[i].0,
                    maneuver_flag: flags[i].1,
                    observer: observer[i],
                };
                sink.step(&StepRecord { n, t_s, aircraft: [a(0), a(1)] });
            }
        }
        self.summary.steps = n + 1;
        self.summary.t_end_s = t_s;
    }

    /// Whether the StopConditions end the run at step n.
    fn stops(&mut self, n: usize) -> bool {
        if !self.cfg.stop_conditions {
            return false;
        }
        let s = self.on_track().map_or(&self.states, |t| t.step_states(n));
        let stop = self.latch.stops_at(inside_stop_cylinder(&s[0].state, &s[1].state));
        self.summary.stopped_early = stop && n < self.enc.steps();
        stop
    }

    /// Both aircraft n → n + 1 with the commands held at t_{n+1}; the observers' looks over
    /// the step.
    fn fly(&mut self, n: usize) -> Result<Cow<'a, [Option<Look>; 2]>, SimError> {
        let m = n + 1;
        if let Some(t) = self.on_track() {
            if m < t.len() && !self.agents.iter().any(|a| a.maneuvers_at(m)) {
                return Ok(Cow::Borrowed(t.looks_at(m)));
            }
            // Leaving the track: the states at n are the track's, and so are the shadows.
            self.states = *t.step_states(n);
            for (a, s) in self.agents.iter_mut().zip(&self.states) {
                a.set_shadow(&s.state);
            }
            self.on_track = false;
        }
        if !self.ahead.covers(m) {
            let end = ((n / STEPS_PER_TICK + 1) * STEPS_PER_TICK).min(self.enc.steps());
            let looks = self.agents.iter().any(Agent::observes);
            let (agents, enc) = (&mut self.agents, self.enc);
            let command = |i: usize, m: usize| agents[i].command_at(&enc.aircraft[i].script, m);
            self.ahead.fly(&self.states, n..end, looks, command);
        }
        let step = self.ahead.take(m)?;
        self.states = step.states;
        for (i, a) in self.agents.iter_mut().enumerate() {
            a.advance_shadow(&self.cfg.dynamics, &self.enc.aircraft[i].script, m, self.track);
        }
        Ok(Cow::Owned(step.looks))
    }

    /// Each observer's step over (m − 1, m].
    fn observe(&mut self, m: usize, looks: &[Option<Look>; 2]) -> Result<(), SimError> {
        for (a, look) in self.agents.iter_mut().zip(looks) {
            a.observe(self.enc.id, m, look.as_ref())?;
        }
        Ok(())
    }
}

/// Flies `enc` from scratch ([`RunPlan::FromScratch`]); `sink` receives every step in order.
pub fn run(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    mut sink: impl FnMut(&StepRecord),
) -> Result<RunSummary, SimError> {
    ClosedLoop::new(cfg, enc, mode, RunPlan::FromScratch)?.run(&mut sink)
}

/// Flies `enc` with `plan`; `sink` receives every step in order.
pub fn run_planned<S: StepSink + ?Sized>(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    plan: RunPlan<'_>,
    sink: &mut S,
) -> Result<RunSummary, SimError> {
    ClosedLoop::new(cfg, enc, mode, plan)?.run(sink)
}

impl NominalTrack {
    /// The nominal track of `enc`: the nominal run of this loop without observers, then its
    /// looks and raw alerts. `cfg` supplies the dynamics, the DAIDALUS configuration and
    /// `stop_conditions`. Errors: those of [`run`].
    pub fn fly(cfg: &SimConfig, enc: &SimEncounter) -> Result<Self, SimError> {
        let blind = SimConfig { visual: [None, None], ..cfg.clone() };
        let mut steps = Vec::with_capacity(enc.steps() + 1);
        let summary = run(&blind, enc, RunMode::Nominal, |r| {
            steps.push(r.aircraft.map(|a| Surveillance { state: a.state, rates: a.rates }))
        })?;
        Ok(NominalTrack::new(cfg, enc, steps, summary))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::acquisition::{HazardParams, ObserverConfig};
    use crate::pilot::{PilotConfig, PilotParams, Trigger};
    use crate::sim::{See, TriggerMode, VisualSetup};
    use std::sync::Arc;

    /// A see-and-avoid setup in which both pilots see a 200 ft² target.
    fn visual(see: See, delay_s: f64) -> SimConfig {
        let mut cfg = SimConfig::degas_integration_test(Arc::new(crate::daa::Config::builtin_noncoop()));
        cfg.pilot = PilotConfig::new(PilotParams::stochastic()).with_trigger(Trigger::Visual);
        cfg.trigger = TriggerMode::Visual;
        cfg.see = see;
        cfg.response_delay_s = delay_s;
        let observer = ObserverConfig {
            hazard: HazardParams { beta_per_sr_s: 9000.0, visual_range_nmi: 4.0, ..Default::default() },
            ..ObserverConfig::default()
        };
        let area = crate::sim::tests::flat_area(200.0);
        cfg.visual = [0, 1].map(|_| Some(VisualSetup { observer: observer.clone(), target_area: area.clone() }));
        cfg
    }

    /// The reuse seam: on the nominal track every record and the summary equal the run flown
    /// from scratch, for runs that maneuver and runs that do not, with and without
    /// StopConditions.
    #[test]
    fn a_run_on_the_track_equals_the_run_from_scratch() {
        let mut encs = crate::sim::tests::synthetic_encounters(21, 1..=16);
        // Half of them flown 3× longer: they leave the StopConditions cylinder after CPA.
        for e in encs.iter_mut().skip(8) {
            e.run_time_s *= 3.0;
        }
        let (mut left, mut stayed) = (0, 0);
        for (c, mut cfg) in
            [visual(See::Both, 10.0), visual(See::Own, 3.0), visual(See::None, 0.0)].into_iter().enumerate()
        {
            for stop_conditions in [true, false] {
                cfg.stop_conditions = stop_conditions;
                for e in &encs {
                    let track = NominalTrack::fly(&cfg, e).expect("track");
                    for mode in [RunMode::Nominal, RunMode::Mitigated] {
                        let (mut want, mut got) = (Vec::new(), Vec::new());
                        let a = run(&cfg, e, mode, |r| want.push(*r)).expect("scratch");
                        let b =
                            run_planned(&cfg, e, mode, RunPlan::OnTrack(&track), &mut |r: &StepRecord| got.push(*r))
                                .expect("on track");
                        assert_eq!(a, b, "config {c} encounter {} {mode:?}", e.id);
                        assert_eq!(want, got, "config {c} encounter {} {mode:?}", e.id);
                        let maneuvered = want.iter().any(|r| r.aircraft.iter().any(|a| a.maneuver_flag));
                        if maneuvered { left += 1 } else { stayed += 1 }
                    }
                }
            }
        }
        assert!(left > 10 && stayed > 10, "{left} runs left the track, {stayed} stayed on it");
    }

    /// The track is the nominal run's states, also when the StopConditions end it early (the
    /// encounters flown 3× longer leave the cylinder after CPA).
    #[test]
    fn the_track_is_the_nominal_run_without_observers() {
        let cfg = visual(See::Both, 10.0);
        let mut stopped = 0;
        for mut e in crate::sim::tests::synthetic_encounters(5, 1..=8) {
            e.run_time_s *= 3.0;
            let e = &e;
            let track = NominalTrack::fly(&cfg, e).expect("track");
            let mut states = Vec::new();
            let s =
                run(&cfg, e, RunMode::Nominal, |r| states.push(r.aircraft.map(|a| (a.state, a.rates)))).expect("run");
            assert_eq!(track.len(), states.len());
            assert_eq!((track.summary().steps, track.summary().stopped_early), (s.steps, s.stopped_early));
            for (n, w) in states.iter().enumerate() {
                let t = track.step_states(n);
                assert_eq!([(t[0].state, t[0].rates), (t[1].state, t[1].rates)], *w, "encounter {} step {n}", e.id);
            }
            stopped += usize::from(s.stopped_early);
            assert!(track.summary().acquisitions.iter().all(Vec::is_empty), "no observers on the track");
        }
        assert!(stopped > 0, "no run ended early: the stop rule is untested here");
    }

    /// A non-finite state ends the run with an error naming the aircraft, field and time,
    /// on either plan.
    #[test]
    fn a_non_finite_state_is_reported_at_its_step() {
        let cfg = visual(See::Both, 10.0);
        let mut e = crate::sim::tests::synthetic_encounters(5, 1..=1).remove(0);
        e.aircraft[1].initial.v_ftps = f64::NAN;
        let err = run(&cfg, &e, RunMode::Mitigated, |_| {}).expect_err("non-finite");
        assert!(matches!(err, SimError::NonFinite { aircraft: 1, field: "v_ftps", .. }), "{err}");
        assert!(NominalTrack::fly(&cfg, &e).is_err());
    }
}
