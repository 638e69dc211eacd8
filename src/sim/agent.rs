//! One aircraft in the closed loop (avoidance.md §1 steps 2–5): its visual observer, alert
//! filter, pilot model and command formatter, the commands it has issued, and the nominal
//! "shadow" state the command formatter compares against.

use std::sync::Arc;

use crate::acquisition::{AcquisitionProcess, ObserverStreams};
use crate::daa::Config as DaaConfig;
use crate::daa::alert_filter::AlertFilter;
use crate::dynamics::{AircraftState, Command, ControlScript, DT_S, PointMass, ScriptCursor, TrigMemo, Vertical};
use crate::look::{AreaLookup, Look};
use crate::pilot::{
    AircraftCommand, CommandFormatter, Guidance, OwnState, PilotConfig, PilotInput, PilotKey, PilotMode, PilotModel,
    Trigger,
};

use super::SimError;
use super::config::{SimConfig, TrackLoss, TriggerMode};
use super::daa_memo::{DaaCache, GuidanceMemo, KeyedMemo, TickGuidance};
use super::daa_tick::evaluate;
use super::encounter::{SimEncounter, row_at};
use super::flight::{RunSummary, STEPS_PER_TICK};
use super::records::ObserverStep;
use super::role::{DaaEquipment, DaaResponse, Role};
use super::sensor::SensorTrack;
use super::surveillance::Surveillance;
use super::track::NominalTrack;

/// Where a tick's DAIDALUS answers come from.
#[derive(Clone, Copy)]
pub(super) enum DaaSource<'t> {
    /// Computed afresh (the reference).
    Fresh,
    /// On the nominal track: the track's raw alert of this tick (`None`: no alerter 1) and
    /// its guidance memo (never for a [`Role::Daa`] aircraft, whose inputs pass its sensor).
    Track { raw: Option<u8>, memo: &'t GuidanceMemo },
    /// Off the track: the track's answers keyed by their exact inputs.
    Cached(&'t DaaCache),
}

/// What one tick decided for the next second.
#[derive(Debug, Clone, Copy, Default)]
struct TickOut {
    cmd: Command,
    maneuver: bool,
    avoid: bool,
}

/// The observer of the other aircraft.
struct Observer {
    process: AcquisitionProcess,
    target_area: Arc<AreaLookup>,
    first_acq_s: Option<f64>,
    /// The facts of the last observed step.
    last: Option<ObserverStep>,
}

/// A [`Role::Daa`] aircraft's DAA: its equipment, its sensor's track of the other aircraft and
/// the tick of its first alert at the response level.
struct Drone {
    equipment: Arc<DaaEquipment>,
    sensor: SensorTrack,
    first_alert_s: Option<f64>,
}

/// One aircraft (index 0 = ownship, 1 = intruder).
pub(super) struct Agent {
    index: usize,
    /// The operator may maneuver this aircraft (mitigated run, allowed by `SimConfig::see`).
    responds: bool,
    filter: AlertFilter,
    /// The pilot model's configuration (the drone's own for [`Role::Daa`]).
    pilot_cfg: PilotConfig,
    pilot: PilotModel,
    /// `Some` for [`Role::Daa`].
    drone: Option<Drone>,
    fmt: CommandFormatter,
    triggered: bool,
    /// Per tick k: its decision (only a responding aircraft ticks).
    ticks: Vec<TickOut>,
    cursor: ScriptCursor,
    /// The aircraft flying its script: the formatter's reference vertical speed.
    shadow: AircraftState,
    shadow_cursor: ScriptCursor,
    shadow_trig: TrigMemo,
    observer: Option<Observer>,
    first_raw_alert_s: Option<f64>,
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

impl Agent {
    /// Aircraft `index` of `enc`; `responds` per the run mode and `cfg.see`.
    pub(super) fn new(cfg: &SimConfig, enc: &SimEncounter, index: usize, responds: bool) -> Result<Self, SimError> {
        let pilot_sees = cfg.trigger == TriggerMode::Visual && cfg.roles[index] == Role::Pilot;
        if pilot_sees && responds && cfg.visual[index].is_none() {
            return Err(SimError::MissingVisualModel { aircraft: index });
        }
        let observer = match &cfg.visual[index] {
            Some(v) => {
                let streams = ObserverStreams::keyed(cfg.seed, enc.id, index as u64);
                let process = AcquisitionProcess::new(&v.observer, 0.0, streams)
                    .map_err(|reason| SimError::ObserverSetup { aircraft: index, reason })?;
                Some(Observer { process, target_area: v.target_area.clone(), first_acq_s: None, last: None })
            }
            None => None,
        };
        let key = PilotKey { seed: cfg.seed, encounter_id: enc.id, aircraft: index as u64 };
        let equipment = match (cfg.roles[index], &cfg.drone) {
            (Role::Daa, Some(e)) => Some(e.clone()),
            (Role::Daa, None) => return Err(SimError::NoDaaEquipment { aircraft: index }),
            _ => None,
        };

        // A drone's response starts at its alert plus its delay, the visual trigger's timing.
        let pilot_cfg = match &equipment {
            None => cfg.pilot.clone(),
            Some(e) => {
                let params = match e.response {
                    DaaResponse::RemotePilot => cfg.pilot.params.clone(),
                    DaaResponse::Automatic => PilotMode::Deterministic.params(),
                };
                PilotConfig { params, trigger: Trigger::Visual, ..cfg.pilot.clone() }
            }
        };
        Ok(Agent {
            index,
            responds,
            filter: AlertFilter::new(cfg.alert_filter),
            pilot: PilotModel::new(pilot_cfg.clone(), key),
            pilot_cfg,
            drone: equipment.map(|e| Drone { sensor: SensorTrack::new(e.sensor), equipment: e, first_alert_s: None }),
            fmt: CommandFormatter::new(),
            triggered: false,
            ticks: Vec::with_capacity(if responds { enc.steps() / STEPS_PER_TICK + 1 } else { 0 }),
            cursor: ScriptCursor::default(),
            shadow: enc.aircraft[index].initial,
            shadow_cursor: ScriptCursor::default(),
            shadow_trig: TrigMemo::default(),
            observer,
            first_raw_alert_s: None,
        })
    }

    /// Whether this aircraft has the DAA role.
    pub(super) fn is_drone(&self) -> bool {
        self.drone.is_some()
    }

    /// Whether this aircraft has a visual observer.
    pub(super) fn observes(&self) -> bool {
        self.observer.is_some()
    }

    /// The decision the dynamics see at step n: that of tick ⌊n/10⌋ − 1 (the 1 s rate
    /// transition), none before 1 s.
    fn held(&self, n: usize) -> Option<&TickOut> {
        (n / STEPS_PER_TICK).checked_sub(1).and_then(|k| self.ticks.get(k))
    }

    /// (AvoidFlag, ManeuverFlag) the dynamics see at step n.
    pub(super) fn flags_at(&self, n: usize) -> (bool, bool) {
        self.held(n).map_or((false, false), |o| (o.avoid, o.maneuver))
    }

    /// Whether the step into n flies a pilot command.
    pub(super) fn maneuvers_at(&self, n: usize) -> bool {
        self.held(n).is_some_and(|o| o.maneuver)
    }

    /// The command of the step into m: the held maneuver, else the script at t_m.
    pub(super) fn command_at(&mut self, script: &ControlScript, m: usize) -> Command {
        let nominal = self.cursor.command_at(script, m as f64 * DT_S);
        self.held(m).filter(|o| o.maneuver).map_or(nominal, |o| o.cmd)
    }

    /// Moves the shadow to step m: the track's state while the track lasts (same
    /// arithmetic), else one scripted step of the point-mass model.
    pub(super) fn advance_shadow(
        &mut self,
        dynamics: &PointMass,
        script: &ControlScript,
        m: usize,
        track: Option<&NominalTrack>,
    ) {
        if !self.responds {
            return;
        }
        match track.filter(|t| m < t.len()) {
            Some(t) => self.shadow = t.step_states(m)[self.index].state,
            None => {
                let c = self.shadow_cursor.command_at(script, m as f64 * DT_S);
                dynamics.step_memo(&mut self.shadow, &c, &mut self.shadow_trig);
            }
        }
    }

    /// The shadow equals the aircraft's own state (on the nominal track).
    pub(super) fn set_shadow(&mut self, s: &AircraftState) {
        self.shadow = *s;
    }

    /// The facts of the observer's last step.
    pub(super) fn last_observed(&self) -> Option<ObserverStep> {
        self.observer.as_ref().and_then(|o| o.last)
    }

    /// The observer's step over (m − 1, m] with the look `look` (`None`: a pose was
    /// non-finite).
    pub(super) fn observe(&mut self, id: u64, m: usize, look: Option<&Look>) -> Result<(), SimError> {
        let Some(o) = self.observer.as_mut() else { return Ok(()) };
        let t_s = m as f64 * DT_S;
        let aircraft = self.index;
        let Some(look) = look else {
            return Err(SimError::NonFinite { id, t_s, aircraft, field: "pose", value: f64::NAN });
        };
        let a_ft2 = || o.target_area.area_ft2(look.view_az_deg, look.view_el_deg);
        let out =
            o.process.step_with(look, a_ft2).map_err(|reason| SimError::Observer { id, t_s, aircraft, reason })?;
        if out.acquired && o.first_acq_s.is_none() {
            o.first_acq_s = Some(t_s);
        }
        o.last = Some(ObserverStep {
            in_view: out.in_view,
            inside_rlim: out.in_rlim,
            acquired_now: out.acquired,
            tracking: out.tracking,
            range_ft: look.range_ft,
            bearing_deg: look.bearing_deg,
            elevation_deg: look.elevation_deg,
        });
        Ok(())
    }

    /// The 1 Hz tick k on the surveillance `both` ([ownship, intruder]): raw alert → alert
    /// filter → (alerted search) → pilot → command formatter. Only a responding aircraft
    /// ticks.
    pub(super) fn tick(
        &mut self,
        cfg: &SimConfig,
        script: &ControlScript,
        k: usize,
        both: &[Surveillance; 2],
        daa: DaaSource<'_>,
    ) -> Result<(), SimError> {
        if !self.responds {
            return Ok(());
        }
        let (own, truth) = (&both[self.index], &both[1 - self.index]);
        let t_s = k as f64;
        // What this aircraft's DAIDALUS sees of the other, and with which configuration: a
        // drone through its sensor (`None`: no track), a pilot perfectly.
        let other: Option<Surveillance> = match self.drone.as_mut() {
            Some(d) => d.sensor.tick(k, own, truth),
            None => Some(*truth),
        };
        let equipment = self.drone.as_ref().map(|d| Arc::clone(&d.equipment));
        let daa_cfg: &DaaConfig = equipment.as_deref().map_or(&cfg.daa, |e| &e.daa);
        // Off the track, the answers for these exact inputs come from (or go to) the cache.
        let mut keyed: Option<Arc<KeyedMemo>> = None;
        let raw = match &other {
            None => 0,
            Some(other) => match daa {
                DaaSource::Track { raw, .. } => raw,
                DaaSource::Cached(c) => keyed.get_or_insert_with(|| c.entry(own, other)).alert(daa_cfg, own, other),
                DaaSource::Fresh => evaluate(daa_cfg, own, other, false, false).map(|(a, _)| a),
            }
            .ok_or(SimError::NoAlerter1)?,
        };
        if raw > 0 && self.first_raw_alert_s.is_none() {
            self.first_raw_alert_s = Some(t_s);
        }
        let f = self.filter.step(i32::from(raw)).clamp(0, 3) as u8;
        if cfg.alerted_search && f > 0 {
            if let Some(o) = self.observer.as_mut() {
                o.process.alert();
            }
        }
        // The cue the response is timed from: a drone's first alert at its level, a pilot's
        // first acquisition; and the delay after it.
        let (cue_s, delay_s, lost) = match self.drone.as_mut() {
            Some(d) => {
                if f >= d.equipment.alert_level && d.first_alert_s.is_none() {
                    d.first_alert_s = Some(t_s);
                }
                (d.first_alert_s, d.equipment.response_delay_s(), d.first_alert_s.is_some() && other.is_none())
            }
            None => {
                let first_acq_s = self.observer.as_ref().and_then(|o| o.first_acq_s);
                let tracking = self.observer.as_ref().is_some_and(|o| o.process.tracking());
                let lost = cfg.trigger == TriggerMode::Visual
                    && cfg.track_loss == TrackLoss::HoldLastManeuver
                    && first_acq_s.is_some()
                    && !tracking;
                (first_acq_s, cfg.response_delay_s, lost)
            }
        };
        let visual_trigger_s = cue_s.map(|t| t + cfg.delay_reference.trigger_after_acquisition_s(delay_s));
        self.triggered |= match self.pilot_cfg.trigger {
            Trigger::DaaAlert { trigger_level } => f + 1 >= trigger_level,
            Trigger::Visual => visual_trigger_s.is_some_and(|ts| t_s >= ts),
        };
        let own_vs_ftps = own.state.vertical_speed_ftps();
        let own_state = OwnState { psi_rad: own.state.psi_rad, h_ft: own.state.h_ft, dh_ftps: own_vs_ftps };
        let base = PilotInput {
            t_s,
            own: own_state,
            daa_alert_level: f,
            guidance: &Guidance::NONE,
            valid: !lost,
            visual_trigger_s,
        };
        // Guidance is read only at decisions (and for the heading-recovery update level), and
        // no decision happens before the first trigger, so it is offered from then on; the
        // pilot evaluates only the stages its tick reads (`PilotModel::tick_with`).
        let out = match other.as_ref().filter(|_| self.triggered) {
            Some(other) => {
                let memo = match daa {
                    DaaSource::Track { memo, .. } => Some(memo),
                    DaaSource::Cached(c) => Some(&keyed.get_or_insert_with(|| c.entry(own, other)).guidance),
                    DaaSource::Fresh => None,
                };
                match TickGuidance::new(daa_cfg, own, other, false, memo) {
                    None => self.pilot.tick(&base),
                    Some(mut g) => self.pilot.tick_with(&base, &mut g),
                }
            }
            None => self.pilot.tick(&base),
        };
        let row = row_at(script, t_s);
        let nominal = AircraftCommand::nominal_script(row.dh_ftps, row.dpsi_radps, row.dv_ftps2);
        let cmd = self.fmt.format(&self.pilot_cfg, &out, &own_state, &nominal, self.shadow.vertical_speed_ftps());
        self.ticks.push(TickOut { cmd: to_dynamics(&cmd), maneuver: out.maneuver_flag, avoid: f > 0 });
        Ok(())
    }

    /// This aircraft's part of the run summary.
    pub(super) fn finish(&self, summary: &mut RunSummary) {
        let i = self.index;
        summary.decisions[i] = self.pilot.decisions();
        summary.t_first_raw_alert_s[i] = self.first_raw_alert_s;
        if let Some(o) = &self.observer {
            summary.acquisitions[i] = o.process.events().to_vec();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bus_flags_select_the_dynamics_channels() {
        let mut c = AircraftCommand::nominal_script(5.0, 0.1, 2.0);
        c.dh_flag = true;
        c.ddh_flag = false;
        c.dv_flag = false;
        c.dpsi_flag = true;
        let d = to_dynamics(&c);
        assert_eq!(d.vertical, Vertical::RateFtps(5.0));
        assert_eq!((d.dv_ftps2, d.dpsi_radps), (0.0, 0.1));
        c.dh_flag = false;
        c.ddh_flag = true;
        c.ddh_ftps2 = -3.0;
        assert_eq!(to_dynamics(&c).vertical, Vertical::AccelFtps2(-3.0));
        c.dh_flag = true;
        assert_eq!(to_dynamics(&c).vertical, Vertical::Hold);
    }

    /// An aircraft that does not respond never ticks, and so always flies its script with
    /// both flags down; a responding one holds each decision for the second after the next.
    #[test]
    fn decisions_reach_the_dynamics_one_second_late() {
        let cfg = SimConfig::degas_integration_test(Arc::new(crate::daa::Config::builtin_noncoop()));
        let enc = crate::sim::tests::synthetic_encounters(3, 1..=1).remove(0);
        let both = [0, 1].map(|i| Surveillance {
            state: enc.aircraft[i].initial,
            rates: cfg.dynamics.rates(&enc.aircraft[i].initial, &Command::default()),
        });
        let mut quiet = Agent::new(&cfg, &enc, 1, false).expect("agent");
        quiet.tick(&cfg, &enc.aircraft[1].script, 0, &both, DaaSource::Fresh).expect("tick");
        assert!(quiet.ticks.is_empty());
        let mut a = Agent::new(&cfg, &enc, 0, true).expect("agent");
        a.tick(&cfg, &enc.aircraft[0].script, 0, &both, DaaSource::Fresh).expect("tick");
        a.ticks[0] = TickOut { cmd: Command { dv_ftps2: 1.5, ..Command::default() }, maneuver: true, avoid: true };
        assert_eq!(a.flags_at(9), (false, false));
        assert!(!a.maneuvers_at(9));
        assert_eq!(a.flags_at(10), (true, true));
        assert_eq!(a.flags_at(19), (true, true));
        assert_eq!(a.command_at(&enc.aircraft[0].script, 10).dv_ftps2, 1.5);
        assert_eq!(a.flags_at(20), (false, false), "no tick 1 yet");
    }
}
