//! Pre-flight screens of a pairing trial (spec `encounters.md` §3.1–3.2, §3.7 item 4): cheap
//! tests on the two sampled control scripts that reject trials the full 10 Hz flight would
//! reject anyway, before anything is flown.
//!
//! * **Speed track (exact).** Under [`PointMass::em_core`] the speed evolves independently of
//!   every other state: `v ← clamp(v + dt·v̇_cmd, v_min, v_max − 1e-6)` (§1.8). It is reproduced
//!   here with the integrator's own arithmetic, so a speed that leaves the whole-encounter limits
//!   at any sample is detected bit-exactly from the script alone.
//! * **VMD bound (conservative).** The nominal VMD at tCPA is tested against the VMD bins only
//!   after both aircraft have flown 1800 steps, and about 78 % of the trials that get there
//!   fail it (fixed-wing set). The height at tCPA is predicted as the integral of the commanded
//!   vertical rate, `h_pred = h(0) + dt·Σ_{n=1..n_cpa} ḣ_cmd(t_n)`. The integrator tracks the
//!   command with a lag: a step Δ of the commanded rate is flown by pitching at ≤ q_max, which
//!   costs about `Δ²/(2·v·q_max)` ft of height, plus one step of delay `dt·|Δ|`. Summing these
//!   over the script's command changes gives a per-aircraft lag budget `B`. A trial is rejected
//!   as `vmd` when `h_pred,int − h_pred,own` lies outside the VMD bins by more than
//!   `VMD_SCREEN_FACTOR·(B_own + B_int) + VMD_SCREEN_SLACK_FT`. This bound is not a proof (bank
//!   and speed effects on the pitch channel are not modelled); it was checked on the real fwse
//!   model: over about 70,000 aircraft flown to tCPA the actual error never exceeded 0.89·(B + 10 ft)
//!   (largest error 119 ft), i.e. the factor 3 leaves a margin of more than 3×. Aircraft that
//!   fly slower than [`VMD_SCREEN_MIN_SPEED_FTPS`] (60 kt) before tCPA are never screened:
//!   near the integrator's speed floor the error exceeds the budget (up to 6× measured). The screen can
//!   be switched off (`vmd_screen = "off"`), and `tests/em_pairing.rs` checks that on and off
//!   give identical encounters.
//!
//! A screened trial would have been rejected by the flight (at the latest at tCPA), so the
//! accepted encounters and their trial counts are unchanged; only the counted rejection
//! reason can differ (e.g. `filter` instead of `vmd` when both would fail).

use super::filter::AircraftFilter;
use super::sample::AircraftSample;
use super::weight::Bins;
#[cfg(doc)]
use crate::dynamics::ScriptCursor;
use crate::dynamics::{DT_S, PointMass};
use crate::math::Real;
use crate::units::encounter::KT_PER_FTPS;

/// Safety factor on the summed lag budgets of the VMD screen.
pub const VMD_SCREEN_FACTOR: Real = 3.0;

/// Constant slack of the VMD screen, ft.
pub const VMD_SCREEN_SLACK_FT: Real = 100.0;

/// Lowest speed at which the VMD screen's bound is used, ft/s (60 kt): an aircraft slower
/// than this at any sample up to tCPA gets an infinite lag budget (never screened). Near
/// the integrator's 1.7 ft/s floor the pitch channel cannot follow the command and the
/// prediction error exceeds the budget several times.
pub const VMD_SCREEN_MIN_SPEED_FTPS: Real = 60.0 * crate::units::encounter::FTPS_PER_KT;

/// Whether the conservative VMD screen runs before the flight.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum VmdScreen {
    /// Reject trials whose predicted VMD misses the bins by more than the lag bound.
    #[default]
    Bounded,
    /// Fly every trial to tCPA before testing the VMD.
    Off,
}

/// What the screens learned about one aircraft's script.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScriptScreen {
    /// The speed stays inside the speed limits at every sample 0..=n_end.
    pub speed_ok: bool,
    /// Predicted height at tCPA, ft.
    pub h_cpa_pred_ft: Real,
    /// Lag budget B of the prediction, ft.
    pub lag_budget_ft: Real,
}

/// Screens one aircraft: exact speed track against `speed_filter` (`None` = not checked) over
/// samples 0..=`n_end`, and the height prediction with its lag budget at sample `n_cpa`.
pub fn screen_script(
    ac: &AircraftSample,
    speed_filter: Option<&AircraftFilter>,
    n_cpa: usize,
    n_end: usize,
) -> ScriptScreen {
    let limits = PointMass::em_core().limits;
    let (v_min, v_max) = (limits.v_min_ftps, limits.v_max_ftps - 1e-6);
    let [lo, hi] = speed_filter.map_or([None, None], |f| f.speed_kt);
    let within = |v: Real| {
        let kt = v * KT_PER_FTPS;
        lo.is_none_or(|l| kt >= l) && hi.is_none_or(|h| kt <= h)
    };
    let check_speed = lo.is_some() || hi.is_some();
    let last = if check_speed { n_end.max(n_cpa) } else { n_cpa };
    let rows = ac.script.rows();
    let mut v = ac.initial.v_ftps;
    let mut v_low = v;
    let mut h = ac.initial.h_ft;
    let mut lag = 0.0;
    let mut dh_prev = rows[0].dh_ftps;
    if check_speed && !within(v) {
        return ScriptScreen { speed_ok: false, h_cpa_pred_ft: h, lag_budget_ft: lag };
    }
    // Row k drives steps first_step(k) .. first_step(k + 1) (the cursor's zero-order hold).
    let mut n0 = 1;
    for (k, r) in rows.iter().enumerate() {
        let n1 = rows.get(k + 1).map_or(last + 1, |next| first_step(next.t_s).clamp(n0, last + 1));
        if n1 <= n0 {
            continue;
        }
        if n0 <= n_cpa {
            let jump = (r.dh_ftps - dh_prev).abs();
            if jump > 0.0 {
                lag += jump * jump / (2.0 * v.max(v_min) * limits.q_max_radps) + DT_S * jump;
                dh_prev = r.dh_ftps;
            }
            h += DT_S * r.dh_ftps * (n1.min(n_cpa + 1) - n0) as Real;
        }
        if r.dv_ftps2 != 0.0 {
            // The integrator's exact arithmetic; v is monotone within a row, so the limits
            // hold at every step of the row iff they hold at its last step.
            for _ in n0..n1 {
                v = (v + DT_S * r.dv_ftps2).clamp(v_min, v_max);
            }
            v_low = v_low.min(v);
            if check_speed && !within(v) {
                return ScriptScreen { speed_ok: false, h_cpa_pred_ft: h, lag_budget_ft: lag };
            }
        }
        n0 = n1;
        if n0 > last {
            break;
        }
    }
    if v_low < VMD_SCREEN_MIN_SPEED_FTPS {
        lag = Real::INFINITY;
    }
    ScriptScreen { speed_ok: true, h_cpa_pred_ft: h, lag_budget_ft: lag }
}

/// First step n ≥ 1 whose time `0.1·n` reaches `t_s` under the cursor's comparison
/// `t_s ≤ 0.1·n + 1e-9` ([`ScriptCursor`]).
fn first_step(t_s: Real) -> usize {
    let mut n = ((t_s - 1e-9) / DT_S).ceil().max(1.0) as usize;
    while n > 1 && t_s <= (n - 1) as Real * DT_S + 1e-9 {
        n -= 1;
    }
    while t_s > n as Real * DT_S + 1e-9 {
        n += 1;
    }
    n
}

/// True when the VMD screen proves (within its bound) that the nominal VMD at tCPA,
/// intruder − ownship, falls outside the VMD bins.
pub fn vmd_surely_outside(vmd: &Bins, own: &ScriptScreen, int: &ScriptScreen) -> bool {
    let rel = int.h_cpa_pred_ft - own.h_cpa_pred_ft;
    let margin = VMD_SCREEN_FACTOR * (own.lag_budget_ft + int.lag_budget_ft) + VMD_SCREEN_SLACK_FT;
    let e = vmd.edges();
    rel + margin < e[0] || rel - margin >= e[e.len() - 1]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{AircraftState, ControlScript, ScriptRow, Vertical, fly};

    fn aircraft(v: Real, rows: Vec<ScriptRow>) -> AircraftSample {
        AircraftSample {
            initial: AircraftState { v_ftps: v, h_ft: 1000.0, ..AircraftState::default() },
            a_ftpss: 0.0,
            script: ControlScript::new(rows).unwrap(),
        }
    }

    fn row(t_s: Real, dh: Real, dpsi: Real, dv: Real) -> ScriptRow {
        ScriptRow { t_s, dh_ftps: dh, dpsi_radps: dpsi, dv_ftps2: dv }
    }

    #[test]
    fn speed_track_is_bit_exact_and_detects_the_first_violation() {
        let ac =
            aircraft(110.0, vec![row(0.0, 0.0, 0.02, 0.37), row(13.0, 5.0, -0.03, -0.61), row(41.0, -8.0, 0.0, 1.13)]);
        let mut track = Vec::new();
        fly(&PointMass::em_core(), &ac.initial, &ac.script, 600, &mut track);
        let kt: Vec<Real> = track.iter().map(|s| s.v_ftps * KT_PER_FTPS).collect();
        let lo = kt.iter().cloned().fold(Real::INFINITY, Real::min);
        let hi = kt.iter().cloned().fold(Real::NEG_INFINITY, Real::max);
        let filter = |l: Real, h: Real| AircraftFilter { alt_ft: [None, None], speed_kt: [Some(l), Some(h)] };
        // Limits exactly at the flown extremes pass; a hair inside them fails.
        assert!(screen_script(&ac, Some(&filter(lo, hi)), 300, 600).speed_ok);
        assert!(!screen_script(&ac, Some(&filter(lo, hi - 1e-9)), 300, 600).speed_ok);
        assert!(!screen_script(&ac, Some(&filter(lo + 1e-9, hi)), 300, 600).speed_ok);
        assert!(screen_script(&ac, None, 300, 600).speed_ok);
    }

    #[test]
    fn height_prediction_is_exact_for_level_flight_and_close_for_climbs() {
        let slow = aircraft(90.0, vec![row(0.0, 0.0, 0.0, 0.0)]);
        assert_eq!(screen_script(&slow, None, 1800, 2200).lag_budget_ft, Real::INFINITY);
        let level = aircraft(150.0, vec![row(0.0, 0.0, 0.0, 0.0)]);
        let s = screen_script(&level, None, 1800, 2200);
        assert_eq!((s.h_cpa_pred_ft, s.lag_budget_ft), (1000.0, 0.0));
        let climb =
            aircraft(150.0, vec![row(0.0, 0.0, 0.0, 0.0), row(10.0, 20.0, 0.0, 0.0), row(60.0, -10.0, 0.0, 0.0)]);
        let s = screen_script(&climb, None, 1800, 2200);
        assert!((s.h_cpa_pred_ft - (1000.0 + 20.0 * 50.0 - 10.0 * 120.1)).abs() < 1e-6);
        let mut track = Vec::new();
        fly(&PointMass::em_core(), &climb.initial, &climb.script, 1800, &mut track);
        let err = (track[1800].h_ft - s.h_cpa_pred_ft).abs();
        assert!(err > 1.0 && err <= s.lag_budget_ft, "error {err} ft, budget {} ft", s.lag_budget_ft);
    }

    #[test]
    fn first_step_matches_the_cursor() {
        for t in [0.0, 0.05, 0.1, 0.3, 1.0, 2.0, 2.95, 3.0, 17.0, 179.0, 180.0, 219.0, 0.7 * 3.0] {
            let s = ControlScript::new(vec![row(0.0, 0.0, 0.0, 0.0), row(t, 1.0, 0.0, 0.0)]).unwrap();
            let n = (1..3000).find(|&n| s.command_at(n as Real * DT_S).vertical == Vertical::RateFtps(1.0));
            assert_eq!(Some(first_step(t)), n, "t = {t}");
        }
    }

    proptest::proptest! {
        /// The row-wise speed track and height sum equal the step-by-step ones.
        #[test]
        fn screen_matches_a_step_by_step_flight(
            v in 80.0f64..300.0, dv in proptest::collection::vec(-2.0f64..2.0, 1..8),
            dh in proptest::collection::vec(-30.0f64..30.0, 8), gap in 1u32..40,
        ) {
            let rows: Vec<ScriptRow> = dv.iter().enumerate()
                .map(|(i, &a)| row((i as u32 * gap) as Real, dh[i], 0.01, if i % 3 == 1 { 0.0 } else { a }))
                .collect();
            let ac = aircraft(v, rows);
            let mut track = Vec::new();
            fly(&PointMass::em_core(), &ac.initial, &ac.script, 2200, &mut track);
            let kt: Vec<Real> = track.iter().map(|s| s.v_ftps * KT_PER_FTPS).collect();
            let lo = kt.iter().cloned().fold(Real::INFINITY, Real::min);
            let hi = kt.iter().cloned().fold(Real::NEG_INFINITY, Real::max);
            let f = AircraftFilter { alt_ft: [None, None], speed_kt: [Some(lo), Some(hi)] };
            proptest::prop_assert!(screen_script(&ac, Some(&f), 1800, 2200).speed_ok);
            let tight = AircraftFilter { alt_ft: [None, None], speed_kt: [Some(lo), Some(hi - 1e-9)] };
            proptest::prop_assert!(!screen_script(&ac, Some(&tight), 1800, 2200).speed_ok);
            let mut h = ac.initial.h_ft;
            for n in 1..=1800 {
                if let Vertical::RateFtps(d) = ac.script.command_at(n as Real * DT_S).vertical { h += DT_S * d; }
            }
            proptest::prop_assert!((screen_script(&ac, None, 1800, 2200).h_cpa_pred_ft - h).abs() < 1e-6);
        }
    }

    #[test]
    fn vmd_screen_rejects_only_far_outside_the_bins() {
        let vmd = Bins::new(&[-450.0, -100.0, 100.0, 450.0], &[1.0, 1.0, 1.0]).unwrap();
        let at = |h: Real, b: Real| ScriptScreen { speed_ok: true, h_cpa_pred_ft: h, lag_budget_ft: b };
        assert!(!vmd_surely_outside(&vmd, &at(1000.0, 0.0), &at(1400.0, 0.0)));
        assert!(!vmd_surely_outside(&vmd, &at(1000.0, 0.0), &at(1549.0, 0.0)));
        assert!(vmd_surely_outside(&vmd, &at(1000.0, 0.0), &at(1551.0, 0.0)));
        assert!(!vmd_surely_outside(&vmd, &at(1000.0, 10.0), &at(1551.0, 10.0)));
        assert!(!vmd_surely_outside(&vmd, &at(1000.0, 10.0), &at(400.0, 10.0)));
        assert!(vmd_surely_outside(&vmd, &at(1000.0, 10.0), &at(200.0, 10.0)));
    }
}
