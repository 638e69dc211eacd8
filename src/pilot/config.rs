//! Pilot-model parameters (avoidance.md §3.1), quirk switches (§3.9) and trigger modes.

/// A pilot reaction delay before rounding: `round(X + offset_s)` with X drawn from `dist`
/// (avoidance.md §3.1, initial and coordination delays). Seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DelayParams {
    /// The random part (zero-mean parameters give X = 0).
    pub dist: DelayDist,
    /// Constant added before rounding, s.
    pub offset_s: f64,
}

/// Distribution of the random part of a [`DelayParams`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DelayDist {
    /// Exponential with this mean, s (mean 0 → X = 0).
    Exponential {
        /// Mean, s (≥ 0).
        mean_s: f64,
    },
    /// Gamma(k, θ) drawn by Marsaglia–Tsang; k < 1 gives X = 0 (the R6.1 convention, §3.4).
    Gamma {
        /// Shape k (dimensionless).
        k: f64,
        /// Scale θ, s.
        theta_s: f64,
    },
}

/// A magnitude draw beyond the minimum suggestion: `X + offset` with X ~ Gamma(k, θ)
/// (Marsaglia–Tsang; X = 0 if k < 1). Units are those of the plane: degrees for turns,
/// feet for altitude changes (avoidance.md §3.4–3.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GammaOffset {
    /// Shape k.
    pub k: f64,
    /// Scale θ (deg or ft).
    pub theta: f64,
    /// Offset (deg or ft), may be negative.
    pub offset: f64,
}

/// The R6.1 parameter set (avoidance.md §3.1 table). Build with [`PilotParams::stochastic`] or
/// [`PilotParams::deterministic`].
#[derive(Debug, Clone, PartialEq)]
pub struct PilotParams {
    /// `true` = `deterministicMode`: `≤` update blocking and rising-edge gates (§3.2).
    pub deterministic: bool,
    /// Initial delay (stochastic round(Exp(5)); deterministic 5 s).
    pub initial_delay: DelayParams,
    /// Coordination (ATC) delay (stochastic round(Gamma(5.5, 2)); deterministic 11 s).
    pub coordination_delay: DelayParams,
    /// Execution delay minimum, s (stochastic 0; deterministic 3).
    pub exec_min_s: f64,
    /// Execution delay mean, s (stochastic 3 → per-tick release p = 1 − e^{−1/3}; deterministic 0).
    pub exec_mean_s: f64,
    /// Minimum update time by update level U = 0..5, s.
    pub min_update_s: [f64; 6],
    /// Mean update time by update level U = 0..5, s.
    pub mean_update_s: [f64; 6],
    /// Probability of following the minimum deviation (0.8 / 1).
    pub prob_follow_min_dev: f64,
    /// Probability of a left turn when no side is preferred (0.6 / 1).
    pub prob_left_turn: f64,
    /// Probability of a descent when no vertical side is preferred (0.5 / 0).
    pub prob_descend: f64,
    /// Turns whose magnitudes differ by more than this always take the minimum, deg (40).
    pub max_relative_hdg_deg: f64,
    /// `probTurn[row by |vmax|: ≤0, ≤1000 fpm, >1000][col by |ωmax|: ≤0, ≤2 °/s, >2]`.
    pub prob_turn: [[f64; 3]; 3],
    /// Turn magnitude when complying with the minimum, deg ((6.21, 9.67, −30) / (0, 0, 30)).
    pub turn_complies: GammaOffset,
    /// Turn magnitude when not complying, deg, **documented** value ((5.47, 8.25, −30) / (0, 0, 15)).
    /// With [`PilotQuirks::turn_k_opposite_as_run`] the shape k of `turn_complies` is used (§3.9).
    pub turn_opposite: GammaOffset,
    /// Altitude change magnitude, ft ((9.73, 207.98, −1500) / (0, 0, 500)).
    pub altitude: GammaOffset,
}

impl PilotParams {
    /// The stochastic (default) column of avoidance.md §3.1.
    pub fn stochastic() -> Self {
        PilotParams {
            deterministic: false,
            initial_delay: DelayParams { dist: DelayDist::Exponential { mean_s: 5.0 }, offset_s: 0.0 },
            coordination_delay: DelayParams { dist: DelayDist::Gamma { k: 5.5, theta_s: 2.0 }, offset_s: 0.0 },
            exec_min_s: 0.0,
            exec_mean_s: 3.0,
            min_update_s: [12.0, 12.0, 9.0, 6.0, 6.0, 0.0],
            mean_update_s: [12.0, 12.0, 6.0, 3.0, 3.0, 3.0],
            prob_follow_min_dev: 0.8,
            prob_left_turn: 0.6,
            prob_descend: 0.5,
            max_relative_hdg_deg: 40.0,
            prob_turn: [[0.5, 1.0, 1.0], [0.0, 0.5, 0.65], [0.0, 0.5, 0.4]],
            turn_complies: GammaOffset { k: 6.21, theta: 9.67, offset: -30.0 },
            turn_opposite: GammaOffset { k: 5.47, theta: 8.25, offset: -30.0 },
            altitude: GammaOffset { k: 9.73, theta: 207.98, offset: -1500.0 },
        }
    }

    /// The deterministic column of avoidance.md §3.1. `no_buffer` = `noBufferMode` (used by the
    /// DEGAS integration test): the magnitude offsets (30°, 15°, 500 ft) become 0, so the pilot
    /// flies exactly the minimum suggestion (rounded to 5° / 100 ft).
    pub fn deterministic(no_buffer: bool) -> Self {
        let off = |x: f64| if no_buffer { 0.0 } else { x };
        PilotParams {
            deterministic: true,
            initial_delay: DelayParams { dist: DelayDist::Exponential { mean_s: 0.0 }, offset_s: 5.0 },
            coordination_delay: DelayParams { dist: DelayDist::Gamma { k: 0.0, theta_s: 0.0 }, offset_s: 11.0 },
            exec_min_s: 3.0,
            exec_mean_s: 0.0,
            min_update_s: [12.0, 12.0, 9.0, 6.0, 6.0, 3.0],
            mean_update_s: [12.0, 12.0, 6.0, 3.0, 3.0, 0.0],
            prob_follow_min_dev: 1.0,
            prob_left_turn: 1.0,
            prob_descend: 0.0,
            max_relative_hdg_deg: 40.0,
            prob_turn: [[1.0; 3]; 3],
            turn_complies: GammaOffset { k: 0.0, theta: 0.0, offset: off(30.0) },
            turn_opposite: GammaOffset { k: 0.0, theta: 0.0, offset: off(15.0) },
            altitude: GammaOffset { k: 0.0, theta: 0.0, offset: off(500.0) },
        }
    }
}

/// Upstream R6.1 / DEGAS behaviours that we consider bugs (avoidance.md §3.2, §3.7, §3.9).
/// All `false` by default (the corrected behaviour); [`PilotQuirks::degas`] turns all on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PilotQuirks {
    /// The constructor bug: the non-complying turn uses shape k = 6.21 (`turnK`) instead of the
    /// documented 5.47, i.e. mean extra +21.23° instead of +15.13° (§3.9).
    pub turn_k_opposite_as_run: bool,
    /// One-sided heading wrap in the formatter: e = desired − ψ gets +2π only when |e| > π,
    /// so some large left turns are flown the wrong way (§3.8–3.9). Off: e wrapped to (−π, π].
    pub one_sided_heading_wrap: bool,
    /// Descend target scan accepts every pair at or below 500 ft regardless of its level, and
    /// pairs with an altitude cell of 0 (no band) take part (§3.3, §3.9). Off: pairs with
    /// altitude cell 0 are skipped and acceptance is by level only.
    pub descend_accept_low_altitude: bool,
    /// MATLAB re-seeding: every decision restarts the turn and vertical streams, so preferMin,
    /// preferDir and the magnitude draws repeat at every decision of an encounter (§3.7).
    pub reseed_each_decision: bool,
    /// A decision made at exactly t = 0 is never released (the execution gate tests t_dec == 0
    /// as "no decision yet", §3.2 step 5). Off: an explicit "decision made" flag is used.
    pub t_dec_zero_blocks_release: bool,
}

impl PilotQuirks {
    /// Every quirk on: the behaviour of the DEGAS reference.
    pub fn degas() -> Self {
        PilotQuirks {
            turn_k_opposite_as_run: true,
            one_sided_heading_wrap: true,
            descend_accept_low_altitude: true,
            reseed_each_decision: true,
            t_dec_zero_blocks_release: true,
        }
    }
}

/// What starts the pilot's response (docs/pilot-and-metrics.md, "Modes, triggers and streams").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trigger {
    /// DEGAS reference: trigger = (L ≥ `trigger_level`) with L = filtered DAIDALUS level + 1
    /// (pilot convention, default level 2 = any non-preventive filtered alert), followed by the
    /// model's own initial, coordination and execution delays (§3.1–3.2).
    DaaAlert {
        /// Pilot-convention level that triggers (DEGAS `triggerLevel`, default 2).
        trigger_level: u8,
    },
    /// The study: trigger = (t ≥ external trigger time), where the caller sets the trigger time
    /// to acquisition time + response delay. The model's own initial, coordination and execution
    /// delays are forced to 0, so the response latency is counted once (in the caller's delay):
    /// the first decision and its release happen at the first tick with t ≥ trigger time, and
    /// every later decision (update gate unchanged) is released at its own tick. The closed
    /// loop's 1 s slow→fast rate transition comes on top, which the closed loop subtracts
    /// from the trigger time by default (`sim::DelayReference`).
    Visual,
}

/// Complete pilot configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct PilotConfig {
    /// Parameter table (mode).
    pub params: PilotParams,
    /// Quirk switches (default all off).
    pub quirks: PilotQuirks,
    /// Trigger mode.
    pub trigger: Trigger,
    /// `enableVertMan` (default false): false sets the six altitude levels to 4 before use, and
    /// vertical commands then hold the nominal vertical rate (§2.4, §3.6, §3.8).
    pub enable_vert_man: bool,
    /// `enableHorzMan` (default true): false sets all 271 heading cells to 4 (§2.4).
    pub enable_horz_man: bool,
    /// Commanded turn rate at full deflection, °/s (3).
    pub max_turn_rate_degps: f64,
    /// Heading error at which the turn rate saturates, deg (8).
    pub turn_settle_deg: f64,
    /// Commanded vertical rate at full deflection, ft/min (500).
    pub max_vertical_rate_fpm: f64,
    /// Altitude error at which the vertical rate saturates, ft (50).
    pub climb_settle_ft: f64,
}

impl PilotConfig {
    /// DEGAS defaults for a mode, `daa-alert` trigger (level 2), quirks off.
    pub fn new(params: PilotParams) -> Self {
        PilotConfig {
            params,
            quirks: PilotQuirks::default(),
            trigger: Trigger::DaaAlert { trigger_level: 2 },
            enable_vert_man: false,
            enable_horz_man: true,
            max_turn_rate_degps: 3.0,
            turn_settle_deg: 8.0,
            max_vertical_rate_fpm: 500.0,
            climb_settle_ft: 50.0,
        }
    }

    /// The DEGAS integration-test configuration: deterministic, `noBufferMode`, `daa-alert`.
    pub fn degas_integration_test() -> Self {
        PilotConfig::new(PilotParams::deterministic(true))
    }

    /// The same configuration with the `visual` trigger.
    pub fn with_trigger(mut self, trigger: Trigger) -> Self {
        self.trigger = trigger;
        self
    }

    /// The same configuration with these quirk switches.
    pub fn with_quirks(mut self, quirks: PilotQuirks) -> Self {
        self.quirks = quirks;
        self
    }

    /// P(prefer turn) = probTurn at (|vmax| ft/min, |ωmax| °/s), flat lookup over the breakpoints
    /// [−1, 1e-6, 1000+1e-6] fpm and [−1, 1e-6, 2+1e-6] °/s (§3.1). DEGAS defaults give 0.65.
    pub fn prob_turn(&self) -> f64 {
        let bin = |x: f64, top: f64| {
            if x >= top + 1e-6 {
                2
            } else if x >= 1e-6 {
                1
            } else {
                0
            }
        };
        let row = bin(self.max_vertical_rate_fpm.abs(), 1000.0);
        let col = bin(self.max_turn_rate_degps.abs(), 2.0);
        self.params.prob_turn[row][col]
    }

    /// The turn magnitude parameters for a (non-)complying turn, with the §3.9 quirk applied.
    pub fn turn_magnitude(&self, complies: bool) -> GammaOffset {
        if complies {
            self.params.turn_complies
        } else if self.quirks.turn_k_opposite_as_run {
            GammaOffset { k: self.params.turn_complies.k, ..self.params.turn_opposite }
        } else {
            self.params.turn_opposite
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prob_turn_with_degas_rates_is_0_65() {
        let c = PilotConfig::new(PilotParams::stochastic());
        assert_eq!(c.prob_turn(), 0.65);
        assert_eq!(PilotConfig::degas_integration_test().prob_turn(), 1.0);
    }

    #[test]
    fn opposite_turn_mean_extra_documented_vs_as_run() {
        // §3.1: mean extra +15.13° documented, +21.23° as run.
        let c = PilotConfig::new(PilotParams::stochastic());
        let m = |g: GammaOffset| g.k * g.theta + g.offset;
        assert!((m(c.turn_magnitude(false)) - 15.1275).abs() < 1e-9);
        let q = c.clone().with_quirks(PilotQuirks::degas());
        assert!((m(q.turn_magnitude(false)) - 21.2325).abs() < 1e-9);
        assert!((m(c.turn_magnitude(true)) - 30.0507).abs() < 1e-9);
    }
}
