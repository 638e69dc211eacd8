//! The closed loop of avoidance.md §1: both aircraft at dt = 0.1 s, 1 Hz ticks (DAIDALUS →
//! alert filter → pilot → command formatter), 1 s slow→fast rate-transition delay, per-aircraft
//! visual observers, DEGAS StopConditions. Every 10 Hz step is handed to a sink as a
//! [`StepRecord`]; outcome metrics live downstream (the metrics module consumes the records).

use std::sync::Arc;

use crate::acquisition::{AcquisitionProcess, ObserverStreams};
use crate::daa::alert_filter::AlertFilter;
use crate::dynamics::{AircraftState, Command, DT_S, PointMass, ScriptCursor, StateRates, TrigMemo, Vertical};
use crate::look::batch::step_pair_looks;
use crate::look::{AreaLookup, Kinematics, Look};
use crate::pilot::{AircraftCommand, CommandFormatter, Guidance, OwnState, PilotInput, PilotKey, PilotModel, Trigger};

use super::SimError;
use super::alert_window::AlertWindow;
use super::config::{SimConfig, TrackLoss, TriggerMode};
use super::daa_tick::{DaaCache, GuidanceMemo, KeyedMemo, TickGuidance, raw_alert};
use super::encounter::{SimEncounter, row_at};
use super::flight::{RunSummary, STEPS_PER_TICK, StopLatch, check_finite, check_trigger, inside_stop_cylinder, pose};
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

/// One observer's facts at a step (the interval ending at this step).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ObserverStep {
    /// The target was in the field of view of a searching seat.
    pub in_view: bool,
    /// The target was within RLIM.
    pub inside_rlim: bool,
    /// An acquisition (first or re-acquisition) happened in this interval.
    pub acquired_now: bool,
    /// The target is tracked after this interval.
    pub tracking: bool,
    /// Slant range at the interval midpoint, ft.
    pub range_ft: f64,
    /// Bearing of the target in the observer's body frame, deg (right positive).
    pub bearing_deg: f64,
    /// Elevation of the target in the observer's body frame, deg (up positive).
    pub elevation_deg: f64,
}

/// One aircraft at one 10 Hz step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AircraftStep {
    /// True state y(n).
    pub state: AircraftState,
    /// State rates f(y(n−1)) (velocity = backward difference; at n = 0 the rates at the IC).
    pub rates: StateRates,
    /// AvoidFlag the dynamics see (filtered level > 0, delayed 1 s).
    pub avoid_flag: bool,
    /// ManeuverFlag the dynamics see (delayed 1 s).
    pub maneuver_flag: bool,
    /// The visual observer of the other aircraft, when configured.
    pub observer: Option<ObserverStep>,
}

/// One 10 Hz step of the run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepRecord {
    /// Step index n.
    pub n: usize,
    /// t = n·0.1 s.
    pub t_s: f64,
    /// [ownship, intruder].
    pub aircraft: [AircraftStep; 2],
}

/// A step of a run on a nominal track whose states are still the track's (no pilot command
/// flown yet): only the flags and the observer facts are the run's own; states and rates are
/// `track.step_states(n)` ([`NominalTrack`]).
#[derive(Debug, Clone, Copy)]
pub struct TrackStep<'a> {
    /// Step index n.
    pub n: usize,
    /// t = n·0.1 s.
    pub t_s: f64,
    /// AvoidFlag the dynamics see, [ownship, intruder].
    pub avoid_flag: [bool; 2],
    /// ManeuverFlag the dynamics see, [ownship, intruder].
    pub maneuver_flag: [bool; 2],
    /// The visual observers, [ownship, intruder].
    pub observer: &'a [Option<ObserverStep>; 2],
}

impl TrackStep<'_> {
    /// The full record of this step (states and rates from `track`).
    pub fn record(&self, track: &NominalTrack) -> StepRecord {
        let s = track.step_states(self.n);
        let a = |i: usize| AircraftStep {
            state: s[i].state,
            rates: s[i].rates,
            avoid_flag: self.avoid_flag[i],
            maneuver_flag: self.maneuver_flag[i],
            observer: self.observer[i],
        };
        StepRecord { n: self.n, t_s: self.t_s, aircraft: [a(0), a(1)] }
    }
}

/// The consumer of a run's 10 Hz steps, in order n = 0, 1, …. Every `FnMut(&StepRecord)` is
/// one. A run on a nominal track reports the steps whose states are the track's through
/// [`StepSink::track_step`] (always a prefix of the run), the rest through
/// [`StepSink::step`]; the default `track_step` builds the full record, so every sink sees
/// the same records as from [`run`].
pub trait StepSink {
    /// One step with everything.
    fn step(&mut self, r: &StepRecord);

    /// One step of a run on `track` whose states and rates are the track's step `s.n`.
    fn track_step(&mut self, track: &NominalTrack, s: &TrackStep<'_>) {
        self.step(&s.record(track));
    }

    /// The run leaves the track after step `n` (called once, before the next step; a sink
    /// that forks a nominal reduction takes its snapshot here).
    fn leave_track(&mut self, n: usize) {
        let _ = n;
    }
}

impl<F: FnMut(&StepRecord)> StepSink for F {
    fn step(&mut self, r: &StepRecord) {
        self(r)
    }
}

#[derive(Debug, Clone, Copy, Default)]
struct TickOut {
    cmd: Command,
    maneuver: bool,
    avoid: bool,
}

struct Agent {
    responds: bool,
    filter: AlertFilter,
    pilot: PilotModel,
    fmt: CommandFormatter,
    triggered: bool,
    ticks: Vec<TickOut>,
    cursor: ScriptCursor,
    shadow: AircraftState,
    shadow_cursor: ScriptCursor,
    /// The shadow's trig memo ([`TrigMemo`]).
    shadow_trig: TrigMemo,
    observer: Option<(AcquisitionProcess, Arc<AreaLookup>)>,
    first_acq_s: Option<f64>,
}

/// The bus → the fields the point-mass model uses (`dh`/`ddh` flags → vertical channel).
pub fn to_dynamics(c: &AircraftCommand) -> Command {
    let vertical = match (c.dh_flag, c.ddh_flag) {
        (true, false) => Vertical::RateFtps(c.dh_ftps),
        (false, true) => Vertical::AccelFtps2(c.ddh_ftps2),
        _ => Vertical::Hold,
    };
    Command {
        vertical,
        dv_ftps2: if c.dv_flag { c.dv_ftps2 } else { 0.0 },
        dpsi_radps: if c.dpsi_flag { c.dpsi_radps } else { 0.0 },
    }
}

/// Flies `enc` once. `sink` receives every recorded 10 Hz step in order.
///
/// Errors: configuration mismatches (trigger mode vs pilot trigger, missing visual setup,
/// no DAIDALUS alerter 1) and non-finite states ([`SimError::NonFinite`], with encounter id,
/// time, aircraft and field).
pub fn run(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    mut sink: impl FnMut(&StepRecord),
) -> Result<RunSummary, SimError> {
    run_with(cfg, enc, mode, None, true, &mut sink, Fork::None)
}

/// [`run`] reusing the nominal track of `enc` (from [`NominalTrack::fly`]): bit-identical
/// records and summary, but while neither aircraft flies a pilot command the states, the
/// observer geometry and the raw DAIDALUS alerts are taken from the track instead of being
/// recomputed (the trajectory equals the nominal one until the first maneuver). Only the
/// observers, the alert filters and the pilots run then; a run in which nobody maneuvers never
/// integrates. Errors as [`run`], plus [`SimError::Config`] when the track belongs to another
/// encounter, dynamics or DAIDALUS configuration.
pub fn run_on_track(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    track: &NominalTrack,
    mut sink: impl FnMut(&StepRecord),
) -> Result<RunSummary, SimError> {
    run_on_track_with(cfg, enc, mode, track, &mut sink)
}

/// [`run_on_track`] into a [`StepSink`]: the steps on the track go to
/// [`StepSink::track_step`] (no state copies), the rest to [`StepSink::step`].
pub fn run_on_track_with<S: StepSink + ?Sized>(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    track: &NominalTrack,
    sink: &mut S,
) -> Result<RunSummary, SimError> {
    track.check(cfg, enc)?;
    run_with(cfg, enc, mode, Some(track), true, sink, Fork::None)
}

/// The observer side of a run on a nominal track at the last step it spent on the track: the
/// visual observers (with their random streams and events), their last step facts and the
/// StopConditions latch. Until a run leaves the track its observers see exactly what the
/// nominal run's observers see (same geometry, areas and streams; alerts change nothing
/// without alerted search), so the nominal run can resume from here
/// ([`resume_nominal_on_track`]) instead of replaying the shared part.
#[derive(Debug, Clone)]
pub struct TrackFork {
    /// The last step on the track (its observers have seen the steps 1 … n).
    n: usize,
    observers: [Option<AcquisitionProcess>; 2],
    first_acq_s: [Option<f64>; 2],
    obs_steps: [Option<ObserverStep>; 2],
    latch: StopLatch,
}

impl TrackFork {
    /// The last step the run spent on the track.
    pub fn n(&self) -> usize {
        self.n
    }
}

/// How [`run_with`] relates to a [`TrackFork`].
pub(super) enum Fork<'a> {
    /// Neither.
    None,
    /// Record the fork when the run leaves the track (not with alerted search).
    Capture(&'a mut Option<TrackFork>),
    /// A nominal run on the track starting from this fork.
    Resume(Box<TrackFork>),
}

/// [`run_on_track_with`] in the mitigated mode that also returns the [`TrackFork`] where the run
/// left the track (`None`: it never left, or alerted search is on); the sink learns the step
/// through [`StepSink::leave_track`].
pub fn run_mitigated_on_track_forking<S: StepSink + ?Sized>(
    cfg: &SimConfig,
    enc: &SimEncounter,
    track: &NominalTrack,
    sink: &mut S,
) -> Result<(RunSummary, Option<TrackFork>), SimError> {
    track.check(cfg, enc)?;
    let mut fork = None;
    let summary = run_with(cfg, enc, RunMode::Mitigated, Some(track), true, sink, Fork::Capture(&mut fork))?;
    Ok((summary, fork))
}

/// The nominal run on `track` from `fork` on: equals [`run_on_track_with`] in the nominal mode
/// for the steps after `fork.n()` (the sink gets only those; it must already hold the steps
/// 0 … n of the nominal run) and the same summary. `fork` must come from a run of `enc` with
/// `cfg` on this track.
pub fn resume_nominal_on_track<S: StepSink + ?Sized>(
    cfg: &SimConfig,
    enc: &SimEncounter,
    track: &NominalTrack,
    fork: TrackFork,
    sink: &mut S,
) -> Result<RunSummary, SimError> {
    track.check(cfg, enc)?;
    if fork.n + 1 >= track.len() {
        return Err(SimError::Config(format!(
            "track fork at step {} beyond the track ({} steps)",
            fork.n,
            track.len()
        )));
    }
    run_with(cfg, enc, RunMode::Nominal, Some(track), true, sink, Fork::Resume(Box::new(fork)))
}

/// The loop. `track`: reuse a nominal track while not diverged; `observers`: run the visual
/// observers (off only to fly the observer-free nominal track); `fork`: record where the run
/// leaves the track, or resume a nominal run from such a record.
#[allow(clippy::too_many_arguments)]
pub(super) fn run_with<S: StepSink + ?Sized>(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    track: Option<&NominalTrack>,
    observers: bool,
    sink: &mut S,
    fork: Fork<'_>,
) -> Result<RunSummary, SimError> {
    let visual = cfg.trigger == TriggerMode::Visual;
    check_trigger(cfg)?;
    let n_steps = enc.steps();
    let n_ticks = n_steps / STEPS_PER_TICK + 1;
    let mut agents: Vec<Agent> = Vec::with_capacity(2);
    for i in 0..2 {
        let responds = mode == RunMode::Mitigated && cfg.see.allows(i);
        if visual && responds && cfg.visual[i].is_none() {
            return Err(SimError::Config(format!("visual trigger needs a visual model for aircraft {i}")));
        }
        let observer = match cfg.visual[i].as_ref().filter(|_| observers) {
            Some(v) => {
                let streams = ObserverStreams::keyed(cfg.seed, enc.id, i as u64);
                let p = AcquisitionProcess::new(&v.observer, 0.0, streams)
                    .map_err(|e| SimError::Config(format!("aircraft {i} observer: {e}")))?;
                Some((p, v.target_area.clone()))
            }
            None => None,
        };
        let key = PilotKey { seed: cfg.seed, encounter_id: enc.id, aircraft: i as u64 };
        agents.push(Agent {
            responds,
            filter: AlertFilter::new(cfg.alert_filter),
            pilot: PilotModel::new(cfg.pilot.clone(), key),
            fmt: CommandFormatter::new(),
            triggered: false,
            ticks: Vec::with_capacity(if responds { n_ticks } else { 0 }),
            cursor: ScriptCursor::default(),
            shadow: enc.aircraft[i].initial,
            shadow_cursor: ScriptCursor::default(),
            shadow_trig: TrigMemo::default(),
            observer,
            first_acq_s: None,
        });
    }
    let dyn_ = &cfg.dynamics;
    let mut states = [enc.aircraft[0].initial, enc.aircraft[1].initial];
    for (i, s) in states.iter().enumerate() {
        check_finite(enc.id, 0.0, i, s)?;
    }
    let mut rates = [dyn_.rates(&states[0], &Command::default()), dyn_.rates(&states[1], &Command::default())];
    let mut trig = [TrigMemo::default(); 2];
    let mut summary = RunSummary::default();
    let mut obs_steps: [Option<ObserverStep>; 2] = [None, None];
    let mut latch = StopLatch::default();
    let window = if cfg.daa_prefilter { AlertWindow::new(&cfg.daa) } else { None };
    let mut ahead = Ahead::default();
    // States equal the track's until the first step flown with a pilot command; while they do,
    // they are read from the track (`states`/`rates` are loaded when the run leaves it).
    let mut diverged = track.is_none();
    // A resumed run has done steps 0 … n: it starts after the head of step n (tick, sink,
    // stop test).
    let (mut capture, mut resumed_at) = (None, None);
    match fork {
        Fork::None => {}
        Fork::Capture(out) => capture = Some(out).filter(|_| !cfg.alerted_search && mode == RunMode::Mitigated),
        Fork::Resume(f) => {
            let f = *f;
            for (a, (p, t)) in agents.iter_mut().zip(f.observers.into_iter().zip(f.first_acq_s)) {
                if let (Some((mine, _)), Some(p)) = (a.observer.as_mut(), p) {
                    *mine = p;
                }
                a.first_acq_s = t;
            }
            (obs_steps, latch, resumed_at) = (f.obs_steps, f.latch, Some(f.n));
            summary.steps = f.n + 1;
            summary.t_end_s = f.n as f64 * DT_S;
        }
    }
    for n in resumed_at.unwrap_or(0)..=n_steps {
        let t_s = n as f64 * DT_S;
        let on_track = track.filter(|_| !diverged);
        let head = resumed_at != Some(n);
        if head && n % STEPS_PER_TICK == 0 {
            let k = n / STEPS_PER_TICK;
            let both = match on_track {
                Some(t) => *t.step_states(n),
                None => [0, 1].map(|i| Surveillance { state: states[i], rates: rates[i] }),
            };
            for i in 0..2 {
                // On the track the shadow (nominal) state is the aircraft's own state.
                let shadow = if on_track.is_some() { None } else { Some(agents[i].shadow) };
                let known = on_track.and_then(|t| t.raw_alert(k, i));
                let memo = on_track.and_then(|t| t.guidance_memo(k, i));
                let cache = track.map(NominalTrack::daa_cache).filter(|_| on_track.is_none());
                let raw = RawAlert { window: window.as_ref(), known, memo, cache };
                tick(cfg, enc, &mut agents[i], i, k, &both[i], &both[1 - i], shadow.as_ref(), raw, &mut summary)?;
            }
        }
        if head {
            let held = (n / STEPS_PER_TICK).checked_sub(1);
            let flags = |a: &Agent| held.and_then(|k| a.ticks.get(k)).map_or((false, false), |o| (o.avoid, o.maneuver));
            let (f0, f1) = (flags(&agents[0]), flags(&agents[1]));
            match on_track {
                Some(t) => sink.track_step(
                    t,
                    &TrackStep { n, t_s, avoid_flag: [f0.0, f1.0], maneuver_flag: [f0.1, f1.1], observer: &obs_steps },
                ),
                None => {
                    let a = |i: usize, f: (bool, bool)| AircraftStep {
                        state: states[i],
                        rates: rates[i],
                        avoid_flag: f.0,
                        maneuver_flag: f.1,
                        observer: obs_steps[i],
                    };
                    sink.step(&StepRecord { n, t_s, aircraft: [a(0, f0), a(1, f1)] });
                }
            }
            summary.steps = n + 1;
            summary.t_end_s = t_s;
            if cfg.stop_conditions {
                let inside = match on_track {
                    Some(t) => t.inside_stop_cylinder(n),
                    None => inside_stop_cylinder(&states[0], &states[1]),
                };
                if latch.stops_at(inside) {
                    summary.stopped_early = n < n_steps;
                    break;
                }
            }
        }
        if n == n_steps {
            break;
        }
        // Step n → n + 1 with the command sampled at t_{n+1}.
        let m = n + 1;
        let t_m = m as f64 * DT_S;
        let held_m = (m / STEPS_PER_TICK).checked_sub(1);
        let maneuvers = |a: &Agent| held_m.and_then(|k| a.ticks.get(k)).is_some_and(|o| o.maneuver);
        let maneuver = [maneuvers(&agents[0]), maneuvers(&agents[1])];
        let computed;
        let stays = on_track.filter(|t| !maneuver[0] && !maneuver[1] && m < t.len());
        let looks: &[Option<Look>; 2] = match stays {
            // Both aircraft fly their scripts: the nominal step (identical arithmetic).
            Some(t) => t.looks_at(m),
            None => {
                if let Some(t) = on_track {
                    // Leaving the track: the observers so far are the nominal run's too, and
                    // the states at n are the track's.
                    sink.leave_track(n);
                    if let Some(out) = capture.take() {
                        *out = Some(TrackFork {
                            n,
                            observers: [0, 1].map(|i| agents[i].observer.as_ref().map(|(p, _)| p.clone())),
                            first_acq_s: [agents[0].first_acq_s, agents[1].first_acq_s],
                            obs_steps,
                            latch: latch.clone(),
                        });
                    }
                    let s = t.step_states(n);
                    for (i, a) in agents.iter_mut().enumerate() {
                        (states[i], rates[i]) = (s[i].state, s[i].rates);
                        a.shadow = s[i].state;
                    }
                }
                diverged = true;
                if !ahead.covers(m) {
                    let end = ((n / STEPS_PER_TICK + 1) * STEPS_PER_TICK).min(n_steps);
                    ahead.fly(dyn_, enc, &mut agents, track, (states, rates), &mut trig, n..end);
                }
                (states, rates, computed) = ahead.take(m)?;
                &computed
            }
        };
        for i in 0..2 {
            let agent = &mut agents[i];
            let Some((proc_, area)) = agent.observer.as_mut() else { continue };
            let Some(look) = looks[i].as_ref() else {
                return Err(SimError::NonFinite { id: enc.id, t_s: t_m, aircraft: i, field: "pose", value: f64::NAN });
            };
            let a_ft2 = || area.area_ft2(look.view_az_deg, look.view_el_deg);
            let out = proc_.step_with(look, a_ft2).map_err(|e| SimError::Observer {
                id: enc.id,
                t_s: t_m,
                aircraft: i,
                reason: e.to_string(),
            })?;
            let inside_rlim = out.in_rlim;
            if out.acquired && agent.first_acq_s.is_none() {
                agent.first_acq_s = Some(t_m);
            }
            obs_steps[i] = Some(ObserverStep {
                in_view: out.in_view,
                inside_rlim,
                acquired_now: out.acquired,
                tracking: out.tracking,
                range_ft: look.range_ft,
                bearing_deg: look.bearing_deg,
                elevation_deg: look.elevation_deg,
            });
        }
    }
    for (i, a) in agents.iter().enumerate() {
        summary.decisions[i] = a.pilot.decisions();
        if let Some((p, _)) = &a.observer {
            summary.acquisitions[i] = p.events().to_vec();
        }
    }
    Ok(summary)
}

/// Off-track steps flown ahead of their observers: the steps from n to the next tick take
/// their commands from ticks already made, so they are flown first and the looks of the
/// whole block come from one batched call ([`step_pair_looks`]: `Look::pair` of the two
/// midpoint poses per step). The loop then takes them one by one, in the same order as
/// flying them one at a time: states, observers, sink, stop test and errors are unchanged.
#[derive(Default)]
struct Ahead {
    /// Step index m of `steps[0]`.
    first_m: usize,
    /// Per step: states, rates and the observers' looks over (m − 1, m].
    steps: Vec<AheadStep>,
    /// A non-finite state at the step after the last of `steps`.
    error: Option<SimError>,
    /// Both poses at the block's start and at each of its steps (the last one starts the next
    /// block, which begins where this one ends).
    poses: Vec<[Option<Kinematics>; 2]>,
}

/// One step flown ahead: both aircraft's states and rates, both observers' looks.
type AheadStep = ([AircraftState; 2], [StateRates; 2], [Option<Look>; 2]);

impl Ahead {
    /// Whether step m is flown (or is the failing one).
    fn covers(&self, m: usize) -> bool {
        let j = m.wrapping_sub(self.first_m);
        j < self.steps.len() || (j == self.steps.len() && self.error.is_some())
    }

    /// Step m, or the error of the step that failed.
    fn take(&mut self, m: usize) -> Result<AheadStep, SimError> {
        match self.steps.get(m.wrapping_sub(self.first_m)) {
            Some(s) => Ok(*s),
            None => Err(self.error.take().unwrap_or_else(|| SimError::Config(format!("step {m} was not flown")))),
        }
    }

    /// Flies steps `span.start` → … → `span.end` from `at` (both aircraft at `span.start`),
    /// each with the commands the loop would sample (script, or a maneuver held from a tick),
    /// the shadows along, until a state is non-finite.
    #[allow(clippy::too_many_arguments)]
    fn fly(
        &mut self,
        dyn_: &PointMass,
        enc: &SimEncounter,
        agents: &mut [Agent],
        track: Option<&NominalTrack>,
        at: ([AircraftState; 2], [StateRates; 2]),
        trig: &mut [TrigMemo; 2],
        span: std::ops::Range<usize>,
    ) {
        let (mut states, mut rates) = at;
        self.first_m = span.start + 1;
        self.steps.clear();
        self.error = None;
        let start = self.poses.last().copied();
        self.poses.clear();
        self.poses.push(start.unwrap_or_else(|| [pose(&states[0], &rates[0]), pose(&states[1], &rates[1])]));
        for n in span {
            let m = n + 1;
            let t_m = m as f64 * DT_S;
            let held_m = (m / STEPS_PER_TICK).checked_sub(1);
            let command = |i: usize, a: &mut Agent| {
                let nominal = a.cursor.command_at(&enc.aircraft[i].script, t_m);
                let held = held_m.and_then(|k| a.ticks.get(k)).filter(|o| o.maneuver);
                held.map_or(nominal, |o| o.cmd)
            };
            let [a0, a1] = agents else { unreachable!("two agents") };
            let (c0, c1) = (command(0, a0), command(1, a1));
            // Both aircraft in one call: their computations overlap (each as `step_memo`).
            rates = dyn_.step_memo_lanes(&mut states, [&c0, &c1], trig);
            for (i, a) in agents.iter_mut().enumerate() {
                if let Err(e) = check_finite(enc.id, t_m, i, &states[i]) {
                    self.error = Some(e);
                    break;
                }
                if a.responds {
                    // The shadow flies the script from the initial state: it is the nominal
                    // track's state (same arithmetic) while the track lasts.
                    match track.filter(|t| m < t.len()) {
                        Some(t) => a.shadow = t.step_states(m)[i].state,
                        None => {
                            let c = a.shadow_cursor.command_at(&enc.aircraft[i].script, t_m);
                            dyn_.step_memo(&mut a.shadow, &c, &mut a.shadow_trig);
                        }
                    }
                }
            }
            if self.error.is_some() {
                break;
            }
            self.poses.push([pose(&states[0], &rates[0]), pose(&states[1], &rates[1])]);
            self.steps.push((states, rates, [None, None]));
        }
        if agents.iter().any(|a| a.observer.is_some()) {
            let mut looks = Vec::with_capacity(self.steps.len());
            step_pair_looks(&self.poses, &mut looks);
            for (s, l) in self.steps.iter_mut().zip(looks) {
                s.2 = l;
            }
        }
    }
}

/// How a tick obtains its raw alert.
#[derive(Clone, Copy)]
struct RawAlert<'w> {
    /// The exact prefilter, when enabled.
    window: Option<&'w AlertWindow>,
    /// The alert already computed on the nominal track (`Some(None)`: no alerter 1).
    known: Option<Option<u8>>,
    /// The nominal track's guidance memo of this tick, while on the track.
    memo: Option<&'w GuidanceMemo>,
    /// The track's cache of DAIDALUS answers, once the run has left the track.
    cache: Option<&'w DaaCache>,
}

/// One aircraft's 1 Hz tick k (§1 steps 2–5).
#[allow(clippy::too_many_arguments)]
fn tick(
    cfg: &SimConfig,
    enc: &SimEncounter,
    a: &mut Agent,
    i: usize,
    k: usize,
    own: &Surveillance,
    other: &Surveillance,
    shadow: Option<&AircraftState>,
    alert: RawAlert<'_>,
    summary: &mut RunSummary,
) -> Result<(), SimError> {
    if !a.responds {
        return Ok(());
    }
    let t_s = k as f64;
    let sdr = false;
    // Off the track, the answers for these exact inputs come from (or go to) the track's cache.
    let mut keyed: Option<Arc<KeyedMemo>> = None;
    let raw = match (alert.known, alert.cache) {
        (Some(known), _) => known,
        (None, Some(c)) if !alert.window.is_some_and(|w| w.alert_impossible(own, other)) => {
            keyed.get_or_insert_with(|| c.entry(own, other)).alert(&cfg.daa, own, other)
        }
        (None, _) => raw_alert(&cfg.daa, own, other, alert.window),
    }
    .ok_or_else(|| SimError::Config("DAIDALUS configuration has no alerter 1".into()))?;
    if raw > 0 && summary.t_first_raw_alert_s[i].is_none() {
        summary.t_first_raw_alert_s[i] = Some(t_s);
    }
    let f = a.filter.step(i32::from(raw)).clamp(0, 3) as u8;
    if cfg.alerted_search && f > 0 {
        if let Some((p, _)) = a.observer.as_mut() {
            p.alert();
        }
    }
    let after_s = cfg.delay_reference.trigger_after_acquisition_s(cfg.response_delay_s);
    let visual_trigger_s = a.first_acq_s.map(|t| t + after_s);
    let trigger_now = match cfg.pilot.trigger {
        Trigger::DaaAlert { trigger_level } => f + 1 >= trigger_level,
        Trigger::Visual => visual_trigger_s.is_some_and(|ts| t_s >= ts),
    };
    a.triggered |= trigger_now;
    let tracking = a.observer.as_ref().is_some_and(|(p, _)| p.tracking());
    let valid = !(cfg.trigger == TriggerMode::Visual
        && cfg.track_loss == TrackLoss::HoldLastManeuver
        && a.first_acq_s.is_some()
        && !tracking);
    let own_vs_ftps = own.state.vertical_speed_ftps();
    let shadow_vs_ftps = shadow.map_or(own_vs_ftps, AircraftState::vertical_speed_ftps);
    let own_state = OwnState { psi_rad: own.state.psi_rad, h_ft: own.state.h_ft, dh_ftps: own_vs_ftps };
    let base =
        PilotInput { t_s, own: own_state, daa_alert_level: f, guidance: &Guidance::NONE, valid, visual_trigger_s };
    // Guidance is only read at decisions (and for the heading-recovery update level), and no
    // decision happens before the first trigger (the maneuver sub-block's counters stay at
    // zero), so it is offered from then on. The pilot asks for it only where the tick's
    // outcome depends on it (`PilotModel::tick_with`): the recovery test from the heading-only
    // G (exact, see `StagedGuidance::heading_only`), the altitude bands only for a decision.
    let out = if a.triggered {
        if let (None, Some(c)) = (alert.memo, alert.cache) {
            keyed.get_or_insert_with(|| c.entry(own, other));
        }
        let memo = alert.memo.or(keyed.as_deref().map(|m| &m.guidance));
        match TickGuidance::new(&cfg.daa, own, other, sdr, memo) {
            None => a.pilot.tick(&base),
            // G is evaluated only where the tick reads it (`TickGuidance` as the source).
            Some(mut sg) => a.pilot.tick_with(&base, &mut sg),
        }
    } else {
        a.pilot.tick(&base)
    };
    let row = row_at(&enc.aircraft[i].script, t_s);
    let nominal = AircraftCommand::nominal_script(row.dh_ftps, row.dpsi_radps, row.dv_ftps2);
    let cmd = a.fmt.format(&cfg.pilot, &out, &own_state, &nominal, shadow_vs_ftps);
    a.ticks.push(TickOut { cmd: to_dynamics(&cmd), maneuver: out.maneuver_flag, avoid: f > 0 });
    Ok(())
}
