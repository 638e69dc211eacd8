//! The R6.1 per-tick state machine (avoidance.md §3.2): update gate, decision sub-block with
//! initial and coordination delays, execution gate, held outputs.

use super::choice::{AltitudeManeuver, TurnManeuver, TurnMemory, choose_turn, decide_altitude, decide_turn};
use super::config::{DelayDist, DelayParams, PilotConfig, Trigger};
use super::draws::{self, PilotKey, gamma, per_tick_probability, uniform};
use super::guidance::{CODE_NEAR, Guidance};
use super::own_state::OwnState;
use crate::rng::Stream;

/// One 1 Hz pilot tick's inputs.
#[derive(Debug, Clone, Copy)]
pub struct PilotInput<'a> {
    /// Tick time t = k s (integer seconds; the gates compare time differences with ≤ / <).
    pub t_s: f64,
    /// Own true state at t.
    pub own: OwnState,
    /// Filtered DAIDALUS alert level f (0 none, 1 preventive, 2 corrective, 3 warning; §2.4).
    /// The pilot sees L = f + 1 (§3.1).
    pub daa_alert_level: u8,
    /// Processed guidance G at t (before the pilot-side enablers; the model applies them).
    pub guidance: &'a Guidance,
    /// Valid flag (§2.4): false disables the whole block for this tick (outputs and every state
    /// held). DEGAS: sensor valid ∧ raw alert ≠ −1. For a see-and-avoid pilot: intruder in track.
    pub valid: bool,
    /// [`Trigger::Visual`] only: the trigger time (acquisition + response delay), s. The trigger
    /// is `t ≥ visual_trigger_s`; `None` = not (yet) acquired. Ignored for `DaaAlert`.
    pub visual_trigger_s: Option<f64>,
}

/// The block outputs (§3.2 step 6), held between releases.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PilotOutput {
    /// ManeuverFlag: a decision has been released.
    pub maneuver_flag: bool,
    /// "Hrz Maneuver" bus: `None` = Null (type 0).
    pub turn: Option<TurnManeuver>,
    /// "Vrt Maneuver" bus: `None` = Null (type 0).
    pub altitude: Option<AltitudeManeuver>,
}

/// Delays drawn once at t = 0 (§3.2), s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrawnDelays {
    /// Initial delay D_init, s.
    pub initial_s: f64,
    /// Coordination delay D_coord, s.
    pub coordination_s: f64,
}

/// Where a pilot tick reads the processed guidance G ([`PilotModel::tick_with`]); each
/// method is called at most once per tick, only when the tick's outcome depends on it.
pub trait GuidanceSource {
    /// Whether G holds a heading-recovery cell ([`Guidance::has_heading_recovery`]).
    fn has_heading_recovery(&mut self) -> bool;
    /// G itself (for a decision).
    fn guidance(&mut self) -> Guidance;
}

/// A [`GuidanceSource`] answering from one given G.
#[derive(Debug, Clone, Copy)]
pub struct GivenGuidance<'a>(pub &'a Guidance);

impl GuidanceSource for GivenGuidance<'_> {
    fn has_heading_recovery(&mut self) -> bool {
        self.0.has_heading_recovery()
    }

    fn guidance(&mut self) -> Guidance {
        self.0.clone()
    }
}

/// The UAS Pilot Model R6.1 of one aircraft (avoidance.md §3). Call [`PilotModel::tick`] once per
/// 1 Hz decision tick, in time order. Deterministic given (config, key).
#[derive(Debug, Clone)]
pub struct PilotModel {
    cfg: PilotConfig,
    key: PilotKey,
    delays: DrawnDelays,
    exec_min_s: f64,
    exec_mean_s: f64,
    s_exec: Stream,
    s_update: Stream,
    s_turn: Stream,
    s_vert: Stream,
    s_choose: Stream,
    // Update and execution gates (run every tick). `c_upd` and `upd_edge` are read only by
    // the deterministic update gate and are not maintained in the stochastic mode.
    c_upd: u32,
    upd_edge: bool,
    c_exec: u32,
    exec_edge: bool,
    // Maneuver sub-block (runs when enabled).
    man_mem: bool,
    c1: u32,
    c2: u32,
    m_run: f64,
    sel: PilotOutput,
    t_dec_s: f64,
    decided: bool,
    // Decision sub-block memory.
    turn_mem: TurnMemory,
    // Held outputs.
    out: PilotOutput,
    decisions: u32,
}

fn draw_delay(d: DelayParams, s: &mut Stream) -> f64 {
    let x = match d.dist {
        DelayDist::Exponential { mean_s } => draws::exponential(s, mean_s),
        DelayDist::Gamma { k, theta_s } => gamma(s, k, theta_s),
    };
    (x + d.offset_s).round()
}

impl PilotModel {
    /// A pilot with streams keyed by `key` (seed, encounter, aircraft). The initial and
    /// coordination delays are drawn here (t = 0). With [`Trigger::Visual`] the initial,
    /// coordination and execution delays are zero.
    pub fn new(cfg: PilotConfig, key: PilotKey) -> Self {
        let visual = cfg.trigger == Trigger::Visual;
        let mut s_init = key.stream(draws::INITIAL_DELAY);
        let mut s_coord = key.stream(draws::COORDINATION_DELAY);
        let delays = if visual {
            DrawnDelays { initial_s: 0.0, coordination_s: 0.0 }
        } else {
            DrawnDelays {
                initial_s: draw_delay(cfg.params.initial_delay, &mut s_init),
                coordination_s: draw_delay(cfg.params.coordination_delay, &mut s_coord),
            }
        };
        let (exec_min_s, exec_mean_s) =
            if visual { (0.0, 0.0) } else { (cfg.params.exec_min_s, cfg.params.exec_mean_s) };
        PilotModel {
            key,
            delays,
            exec_min_s,
            exec_mean_s,
            s_exec: key.stream(draws::EXECUTION),
            s_update: key.stream(draws::UPDATE),
            s_turn: key.stream(draws::TURN),
            s_vert: key.stream(draws::VERTICAL),
            s_choose: key.stream(draws::CHOOSE),
            c_upd: 0,
            upd_edge: false,
            c_exec: 0,
            exec_edge: false,
            man_mem: false,
            c1: 0,
            c2: 0,
            m_run: 1000.0,
            sel: PilotOutput::default(),
            t_dec_s: 0.0,
            decided: false,
            turn_mem: TurnMemory::default(),
            out: PilotOutput::default(),
            decisions: 0,
            cfg,
        }
    }

    /// The configuration.
    pub fn config(&self) -> &PilotConfig {
        &self.cfg
    }

    /// The delays drawn at t = 0.
    pub fn delays(&self) -> DrawnDelays {
        self.delays
    }

    /// The held block outputs.
    pub fn output(&self) -> PilotOutput {
        self.out
    }

    /// Number of decisions made so far.
    pub fn decisions(&self) -> u32 {
        self.decisions
    }

    /// Time of the latest decision, s (`None` before the first).
    pub fn last_decision_s(&self) -> Option<f64> {
        self.decided.then_some(self.t_dec_s)
    }

    /// One 1 Hz tick (§3.2 steps 1–6) with G = `inp.guidance`. Returns the held outputs after
    /// the tick.
    pub fn tick(&mut self, inp: &PilotInput) -> PilotOutput {
        self.tick_with(inp, &mut GivenGuidance(inp.guidance))
    }

    /// [`PilotModel::tick`] reading G from `src` instead of `inp.guidance` (not read), and
    /// only where the tick's outcome depends on it: the heading-recovery test of the update
    /// level only when the update gate's effect differs between the alert's level and level 5,
    /// and the whole G only for a decision. Bit-identical to [`PilotModel::tick`] with that G.
    pub fn tick_with(&mut self, inp: &PilotInput, src: &mut dyn GuidanceSource) -> PilotOutput {
        self.tick_impl(inp, src, false)
    }

    /// The tick; `eager` asks for the heading-recovery test whenever the enabler is on (the
    /// reference behaviour the lazy path is tested against).
    pub(super) fn tick_impl(&mut self, inp: &PilotInput, src: &mut dyn GuidanceSource, eager: bool) -> PilotOutput {
        if !inp.valid {
            return self.out;
        }
        let det = self.cfg.params.deterministic;
        let t = inp.t_s;
        let level = inp.daa_alert_level.saturating_add(1).min(5);
        let trigger = match self.cfg.trigger {
            Trigger::DaaAlert { trigger_level } => level >= trigger_level,
            Trigger::Visual => inp.visual_trigger_s.is_some_and(|ts| t >= ts),
        };
        // 1.–2. Update level and update gate (the gate uses the decision time held at the
        // previous tick). The level is 5 when G has a heading-recovery cell (enabler on); G is
        // only asked when that changes what the gate does: the counter and edge (read by the
        // deterministic gate) or, once a maneuver is selected, whether it fires.
        let e = t - self.t_dec_s;
        let u = if det { 0.0 } else { uniform(&mut self.s_update) };
        let gate_l = self.update_gate(level as usize, e, u);
        let gate = if !self.cfg.enable_horz_man || level == 5 {
            gate_l
        } else {
            let gate_5 = self.update_gate(5, e, u);
            let effect = |g: (u32, bool, bool)| (g.0, g.1, g.2 && self.sel.maneuver_flag);
            let ask = eager || effect(gate_l) != effect(gate_5);
            if ask && src.has_heading_recovery() { gate_5 } else { gate_l }
        };
        let fire;
        (self.c_upd, self.upd_edge, fire) = gate;
        // 3. Enable.
        let enabled = if self.sel.maneuver_flag { fire } else { true };
        // 4. Maneuver sub-block.
        if enabled {
            let flag = self.man_mem || trigger;
            self.c1 = if flag { self.c1 + 1 } else { 0 };
            let done1 = f64::from(self.c1) > if self.man_mem { 0.0 } else { self.delays.initial_s };
            let warn_now = flag && level >= 4;
            self.m_run = self.m_run.min(if warn_now { 0.0 } else { self.delays.coordination_s });
            self.c2 = if done1 { self.c2 + 1 } else { 0 };
            let done2 = f64::from(self.c2) > if self.man_mem { 0.0 } else { self.m_run };
            if done2 {
                let g = src.guidance().enabled(self.cfg.enable_horz_man, self.cfg.enable_vert_man);
                self.decide(&g, &inp.own, t);
            }
            self.man_mem = self.sel.maneuver_flag;
        }
        // 5. Execution gate (uses the current held decision time).
        let e2 = t - self.t_dec_s;
        let no_decision = if self.cfg.quirks.t_dec_zero_blocks_release { self.t_dec_s == 0.0 } else { !self.decided };
        let blocked2 = e2 < self.exec_min_s || no_decision;
        self.c_exec = if blocked2 { 0 } else { self.c_exec + 1 };
        let release = if self.cfg.trigger == Trigger::Visual {
            // Zero execution delay: every decision is released at its own tick. (The R6.1
            // rising-edge gate with min = mean = 0 would release only the first decision.)
            !blocked2
        } else if det {
            let cur = f64::from(self.c_exec) > self.exec_mean_s;
            let rising = cur && !self.exec_edge;
            self.exec_edge = cur;
            !blocked2 && rising
        } else {
            let u = uniform(&mut self.s_exec);
            !blocked2 && u < per_tick_probability(self.exec_mean_s)
        };
        if release {
            self.out = self.sel;
        }
        self.out
    }

    /// The update gate at update level `u_level` (§3.2 step 2) for the time since the held
    /// decision `e` and the stochastic draw `u`: (counter, edge, fire) after the tick.
    fn update_gate(&self, u_level: usize, e: f64, u: f64) -> (u32, bool, bool) {
        let min_u = self.cfg.params.min_update_s[u_level];
        let mean_u = self.cfg.params.mean_update_s[u_level];
        if self.cfg.params.deterministic {
            let blocked = e <= min_u;
            let c_upd = if blocked { 0 } else { self.c_upd + 1 };
            let cur = f64::from(c_upd) > mean_u;
            let rising = cur && !self.upd_edge;
            (c_upd, cur, !blocked && rising)
        } else {
            let blocked = e < min_u;
            (self.c_upd, self.upd_edge, !blocked && u < per_tick_probability(mean_u))
        }
    }

    /// One decision (§3.3–3.6): both candidates, then the plane choice into the held selection.
    fn decide(&mut self, g: &Guidance, own: &OwnState, t: f64) {
        if self.cfg.quirks.reseed_each_decision {
            self.s_turn = self.key.stream(draws::TURN);
            self.s_vert = self.key.stream(draws::VERTICAL);
        }
        let turn = decide_turn(&self.cfg, g, own, t, &mut self.s_turn, &mut self.turn_mem);
        let alt = decide_altitude(&self.cfg, g, own, t, &mut self.s_vert, self.sel.altitude.as_ref());
        let wc_v = if self.cfg.enable_vert_man { alt.wc_level } else { CODE_NEAR };
        let u3 = uniform(&mut self.s_choose);
        if choose_turn(turn.wc_level, wc_v, u3, self.cfg.prob_turn()) {
            self.sel.turn = Some(turn);
        } else {
            self.sel.altitude = Some(alt);
        }
        self.sel.maneuver_flag = true;
        self.t_dec_s = t;
        self.decided = true;
        self.decisions += 1;
    }
}
