//! The point-mass equations `F(y, u)` and the Euler step (spec `avoidance.md` §4,
//! `encounters.md` §1.8). Both upstream integrators share every equation except the speed
//! limit, selected by [`SpeedLimitMode`].

use super::state::{AircraftState, Command, StateRates, Vertical};
use crate::math::Real;
use crate::math::fast_trig::sin_cos;
use crate::units::G_FTPS2;

/// Integration step, s (both upstream integrators run at 10 Hz).
pub const DT_S: Real = 0.1;

/// How the speed limits `[v_min, v_max]` act.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpeedLimitMode {
    /// DEGAS `BasicAircraftDynamics`: `v̇ = clamp(clamp(v̇_cmd, dv_min, dv_max), 10(v_min − v), 10(v_max − v))`.
    RateClamp,
    /// em-core `run_dynamics_fast`: `v̇ = v̇_cmd`, then `v ← clamp(v, v_min, v_max − 1e-6)` after each step.
    StateClamp,
}

/// Dynamics limits (DEGAS `dynamicsConstraints` defaults = the limits the pairing tool passes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Minimum speed, ft/s (default 1.7).
    pub v_min_ftps: Real,
    /// Maximum speed, ft/s (default 1116).
    pub v_max_ftps: Real,
    /// Longitudinal acceleration limit (symmetric), ft/s² (default 1e6).
    pub dv_max_ftps2: Real,
    /// Vertical-rate command limit (symmetric), ft/s (default 1e4).
    pub dh_max_ftps: Real,
    /// Pitch-rate limit q_max, rad/s (default 3°/s).
    pub q_max_radps: Real,
    /// Yaw-rate limit r_max, rad/s (default 1e6).
    pub r_max_radps: Real,
    /// Bank limit φ_max, rad (default 75°).
    pub phi_max_rad: Real,
    /// Roll-rate limit p_max, rad/s (default 0.524).
    pub p_max_radps: Real,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            v_min_ftps: 1.7,
            v_max_ftps: 1116.0,
            dv_max_ftps2: 1e6,
            dh_max_ftps: 1e4,
            q_max_radps: 3.0 * std::f64::consts::PI / 180.0,
            r_max_radps: 1e6,
            phi_max_rad: 75.0 * std::f64::consts::PI / 180.0,
            p_max_radps: 0.524,
        }
    }
}

/// The point-mass integrator: limits plus the speed-limit variant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    /// Limits.
    pub limits: Limits,
    /// Speed-limit variant.
    pub speed_mode: SpeedLimitMode,
}

/// 1 / [`DT_S`], 1/s.
const INV_DT: Real = 10.0;

/// Roll-rate loop gain of both upstream models, 1/s.
const ROLL_GAIN: Real = 20.0;

impl PointMass {
    /// DEGAS `BasicAircraftDynamics` with default limits (closed loop, `avoidance.md` §4).
    pub fn degas_basic() -> Self {
        Self { limits: Limits::default(), speed_mode: SpeedLimitMode::RateClamp }
    }

    /// em-core `run_dynamics_fast` with the pairing tool's limits (`encounters.md` §1.8).
    pub fn em_core() -> Self {
        Self { limits: Limits::default(), speed_mode: SpeedLimitMode::StateClamp }
    }

    /// State derivative `F(y, u)` (`avoidance.md` §4 items 1–7), with `V = max(1, v)`.
    pub fn rates(&self, s: &AircraftState, c: &Command) -> StateRates {
        let [f] = self.rates_lanes([s], [c], [&mut TrigMemo::default()]);
        f
    }

    /// [`PointMass::rates`] of `N` aircraft at once, each through its [`TrigMemo`]. The
    /// equations are written once, statement by statement across the lanes: each lane runs the
    /// same operations in the same order as a one-lane call (so the lanes are independent, bit
    /// for bit), and the dependency chains of two aircraft (divisions and square roots)
    /// overlap in the core instead of running one after the other.
    #[inline(always)]
    fn rates_lanes<const N: usize>(
        &self,
        s: [&AircraftState; N],
        c: [&Command; N],
        memo: [&mut TrigMemo; N],
    ) -> [StateRates; N] {
        let l = &self.limits;
        let g = G_FTPS2;
        let v = lane::<N>(|i| s[i].v_ftps);
        let vc = lane::<N>(|i| v[i].max(1.0));
        let dv_cmd = lane::<N>(|i| c[i].dv_ftps2);
        let v_dot = lane::<N>(|i| match self.speed_mode {
            SpeedLimitMode::RateClamp => clamp(
                clamp(dv_cmd[i], -l.dv_max_ftps2, l.dv_max_ftps2),
                10.0 * (l.v_min_ftps - v[i]),
                10.0 * (l.v_max_ftps - v[i]),
            ),
            SpeedLimitMode::StateClamp => dv_cmd[i],
        });
        let mut memo = memo;
        let trig: [_; N] = std::array::from_fn(|i| memo[i].trig(s[i]));
        let (sth, cth) = (lane::<N>(|i| trig[i].0.0), lane::<N>(|i| trig[i].0.1));
        let (sph, cph) = (lane::<N>(|i| trig[i].1.0), lane::<N>(|i| trig[i].1.1));
        let (sps, cps) = (lane::<N>(|i| trig[i].2.0), lane::<N>(|i| trig[i].2.1));
        // Reciprocals computed once (divisions dominate the step's cost).
        let inv_cth = lane::<N>(|i| 1.0 / cth[i]);
        let tth = lane::<N>(|i| sth[i] * inv_cth[i]);
        let inv_vc = lane::<N>(|i| 1.0 / vc[i]);
        let hd_now = lane::<N>(|i| v[i] * sth[i]);
        let hdd_cmd = lane::<N>(|i| match c[i].vertical {
            Vertical::AccelFtps2(a) => a,
            Vertical::RateFtps(dh) => (clamp(dh, -l.dh_max_ftps, l.dh_max_ftps) - hd_now[i]) * INV_DT,
            Vertical::Hold => (clamp(hd_now[i], -l.dh_max_ftps, l.dh_max_ftps) - hd_now[i]) * INV_DT,
        });
        // Bank limit from the vertical demand (item 3).
        let hdd_lim = lane::<N>(|i| hdd_cmd[i].min(vc[i] * l.q_max_radps * cph[i] * cth[i]));
        let d = lane::<N>(|i| {
            vc[i] * vc[i] * l.q_max_radps * l.q_max_radps - 4.0 * g * dv_cmd[i] * sth[i]
                + 4.0 * g * hdd_lim[i]
                + 4.0 * g * g * cth[i] * cth[i]
        });
        // φ_lim = 0.98·acos(c). acos is only evaluated when the cheap lower bound
        // acos(c) ≥ √(2(1 − c)) cannot show that the new bank stays inside the limit; the
        // result is bit-identical either way (the limit only matters when it binds).
        let cc = lane::<N>(|i| {
            if d[i] < 0.0 { Real::NAN } else { (-vc[i] * l.q_max_radps + d[i].sqrt()) * inv_cth[i] * (0.5 / g) }
        });
        let phi_max_of = |i: usize| {
            if d[i] < 0.0 {
                l.phi_max_rad
            } else if cc[i].abs() < 1.0 {
                l.phi_max_rad.min(0.98 * cc[i].acos())
            } else {
                0.0
            }
        };
        // Pitch and yaw rates (items 4–5).
        let q = lane::<N>(|i| {
            clamp(
                (hdd_cmd[i] * inv_cth[i] + g * cth[i] * sph[i] * sph[i] - dv_cmd[i] * tth[i]) * inv_vc[i] / cph[i],
                -l.q_max_radps,
                l.q_max_radps,
            )
        });
        let r = lane::<N>(|i| clamp(g * sph[i] * cth[i] * inv_vc[i], -l.r_max_radps, l.r_max_radps));
        let yaw = lane::<N>(|i| q[i] * sph[i] + r[i] * cph[i]);
        let psi_dot = lane::<N>(|i| yaw[i] * inv_cth[i]);
        // Roll rate (item 6).
        let mut p = lane::<N>(|i| clamp(ROLL_GAIN * (c[i].dpsi_radps - psi_dot[i]), -l.p_max_radps, l.p_max_radps));
        let phi_new = lane::<N>(|i| (s[i].phi_rad + DT_S * p[i]).abs());
        for i in 0..N {
            let surely_inside = d[i] < 0.0 && phi_new[i] <= l.phi_max_rad
                || cc[i].abs() < 1.0
                    && phi_new[i] <= l.phi_max_rad.min(0.98 * (1.0 - 1e-12) * (2.0 * (1.0 - cc[i])).sqrt());
            let phi_max = if surely_inside { l.phi_max_rad } else { phi_max_of(i) };
            if s[i].phi_rad + DT_S * p[i] > phi_max {
                p[i] = (phi_max - s[i].phi_rad) * INV_DT;
            } else if s[i].phi_rad + DT_S * p[i] < -phi_max {
                p[i] = (-phi_max - s[i].phi_rad) * INV_DT;
            }
        }
        std::array::from_fn(|i| StateRates {
            v_dot_ftps2: v_dot[i],
            n_dot_ftps: v[i] * cth[i] * cps[i],
            e_dot_ftps: v[i] * cth[i] * sps[i],
            h_dot_ftps: hd_now[i],
            psi_dot_radps: psi_dot[i],
            theta_dot_radps: q[i] * cph[i] - r[i] * sph[i],
            phi_dot_radps: p[i] + q[i] * sph[i] * tth[i] + r[i] * cph[i] * tth[i],
        })
    }

    /// One explicit-Euler step of `DT_S`: `y ← y + dt·F(y, u)`; returns `F(y_old, u)`.
    /// Allocates nothing.
    pub fn step(&self, s: &mut AircraftState, c: &Command) -> StateRates {
        self.step_memo(s, c, &mut TrigMemo::default())
    }

    /// [`PointMass::step_memo`] of `N` aircraft at once, the rates written statement by
    /// statement across the lanes: each equals its own `step_memo` bit for bit, and the
    /// computations overlap. Always inlined: left to itself the compiler keeps it out of line
    /// for its two callers in the sim, which costs the sweep 6 % more instructions.
    #[inline(always)]
    pub fn step_memo_lanes<const N: usize>(
        &self,
        s: &mut [AircraftState; N],
        c: [&Command; N],
        memo: &mut [TrigMemo; N],
    ) -> [StateRates; N] {
        let f = self.rates_lanes(s.each_ref(), c, memo.each_mut());
        for (s, f) in s.iter_mut().zip(&f) {
            self.advance(s, f);
        }
        f
    }

    /// [`PointMass::step`] through a [`TrigMemo`], which reuses the sines and cosines of
    /// angles equal (bit for bit) to those of the previous step: most steps leave the pitch,
    /// and many the bank or heading, unchanged, and the trig is most of the cost. Keep one memo
    /// per aircraft along its track. Bit-identical.
    #[inline]
    pub fn step_memo(&self, s: &mut AircraftState, c: &Command, memo: &mut TrigMemo) -> StateRates {
        let [f] = self.step_memo_lanes(std::array::from_mut(s), [c], std::array::from_mut(memo));
        f
    }

    /// The Euler update `y ← y + dt·f` (and the state clamp of [`SpeedLimitMode::StateClamp`]).
    #[inline(always)]
    fn advance(&self, s: &mut AircraftState, f: &StateRates) {
        s.v_ftps += DT_S * f.v_dot_ftps2;
        s.n_ft += DT_S * f.n_dot_ftps;
        s.e_ft += DT_S * f.e_dot_ftps;
        s.h_ft += DT_S * f.h_dot_ftps;
        s.psi_rad += DT_S * f.psi_dot_radps;
        s.theta_rad += DT_S * f.theta_dot_radps;
        s.phi_rad += DT_S * f.phi_dot_radps;
        if self.speed_mode == SpeedLimitMode::StateClamp {
            s.v_ftps = clamp(s.v_ftps, self.limits.v_min_ftps, self.limits.v_max_ftps - 1e-6);
        }
    }
}

/// The sines and cosines of the last pitch, bank and heading one aircraft's rates used,
/// keyed by the angles' bits (a pure function's memo: reusing them is exact).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrigMemo {
    /// Per angle (θ, φ, ψ): its bits, sin, cos.
    last: [(u64, Real, Real); 3],
}

impl Default for TrigMemo {
    /// Every angle +0, whose (sin, cos) `sin_cos` gives exactly as (0, 1).
    fn default() -> Self {
        Self { last: [(0.0f64.to_bits(), 0.0, 1.0); 3] }
    }
}

impl TrigMemo {
    /// (sin, cos) of θ, φ, ψ of `s`. Wings level or zero pitch are common and skip the
    /// trig: (0, 1), as `sin_cos(0)` gives exactly (also for −0).
    #[inline(always)]
    fn trig(&mut self, s: &AircraftState) -> ((Real, Real), (Real, Real), (Real, Real)) {
        let [th, ph, ps] = &mut self.last;
        (memo_sin_cos(th, s.theta_rad, true), memo_sin_cos(ph, s.phi_rad, true), memo_sin_cos(ps, s.psi_rad, false))
    }
}

/// (sin x, cos x) from the memo entry `e` when it holds `x`, else computed into it.
#[inline(always)]
fn memo_sin_cos(e: &mut (u64, Real, Real), x: Real, zero_shortcut: bool) -> (Real, Real) {
    if zero_shortcut && x == 0.0 {
        return (0.0, 1.0);
    }
    if e.0 != x.to_bits() {
        let (s, c) = sin_cos(x);
        *e = (x.to_bits(), s, c);
    }
    (e.1, e.2)
}

/// One value per lane.
#[inline(always)]
fn lane<const N: usize>(f: impl FnMut(usize) -> Real) -> [Real; N] {
    std::array::from_fn(f)
}

/// `f64::clamp` without its `lo ≤ hi` assertion: the same two selects (NaN stays NaN), so the
/// same result wherever `clamp` does not panic.
#[inline(always)]
fn clamp(x: Real, lo: Real, hi: Real) -> Real {
    let x = if x < lo { lo } else { x };
    if x > hi { hi } else { x }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn acos_lower_bound_holds() {
        for i in 0..=2000 {
            let c = -1.0 + i as f64 / 1000.0;
            assert!(c.acos() >= (2.0 * (1.0 - c)).sqrt() - 1e-15, "{c}");
        }
    }

    /// Rates through a memo equal fresh rates bit for bit, along a sequence in which each
    /// angle often repeats (the memo answers), changes, is zero or −0, or is large.
    #[test]
    fn memoised_trig_gives_the_same_rates() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let m = PointMass::degas_basic();
        let mut memo = TrigMemo::default();
        let mut s = AircraftState { v_ftps: 150.0, h_ft: 1000.0, ..Default::default() };
        let mut hits = 0;
        for k in 0..20_000 {
            let mut pick = |x: f64, scale: f64| match rng.random_range(0..10) {
                0..=5 => x,
                6 => 0.0,
                7 => -0.0,
                8 => rng.random_range(-2e5..2e5),
                _ => rng.random_range(-scale..scale),
            };
            let (th, ph, ps) = (pick(s.theta_rad, 0.5), pick(s.phi_rad, 1.3), pick(s.psi_rad, 40.0));
            hits += usize::from(th == s.theta_rad && ph == s.phi_rad && ps == s.psi_rad);
            s = AircraftState { theta_rad: th, phi_rad: ph, psi_rad: ps, v_ftps: rng.random_range(2.0..400.0), ..s };
            let c = Command::scripted(rng.random_range(-20.0..20.0), rng.random_range(-0.1..0.1), 0.0);
            let (want, [got]) = (m.rates(&s, &c), m.rates_lanes([&s], [&c], [&mut memo]));
            let bits = |f: &StateRates| {
                [
                    f.v_dot_ftps2,
                    f.n_dot_ftps,
                    f.e_dot_ftps,
                    f.h_dot_ftps,
                    f.psi_dot_radps,
                    f.theta_dot_radps,
                    f.phi_dot_radps,
                ]
                .map(f64::to_bits)
            };
            assert_eq!(bits(&got), bits(&want), "step {k}: {s:?}");
        }
        assert!(hits > 1000, "{hits}");
    }

    /// The two-aircraft step equals two one-aircraft steps bit for bit (states and rates),
    /// along random flights of both speed modes that cross the bank, speed and pitch limits,
    /// with every vertical command kind and repeated, zero and large angles.
    #[test]
    fn pair_step_equals_two_single_steps() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        for m in [PointMass::degas_basic(), PointMass::em_core()] {
            let mut pair = [
                AircraftState { v_ftps: 150.0, h_ft: 1000.0, ..Default::default() },
                AircraftState { v_ftps: 90.0, h_ft: 800.0, psi_rad: 2.0, ..Default::default() },
            ];
            let mut single = pair;
            let (mut pair_memo, mut single_memo) = ([TrigMemo::default(); 2], [TrigMemo::default(); 2]);
            for k in 0..20_000 {
                let mut command = || {
                    let vertical = match rng.random_range(0..4) {
                        0 => Vertical::Hold,
                        1 => Vertical::AccelFtps2(rng.random_range(-40.0..40.0)),
                        _ => Vertical::RateFtps(rng.random_range(-60.0..60.0)),
                    };
                    let turn = if rng.random_range(0..3) == 0 { 0.0 } else { rng.random_range(-0.6..0.6) };
                    Command { vertical, dv_ftps2: rng.random_range(-30.0..30.0), dpsi_radps: turn }
                };
                let c = [command(), command()];
                if k % 500 == 0 {
                    // Occasional large angles and speeds near the limits.
                    pair[1].psi_rad = rng.random_range(-2e5..2e5);
                    pair[0].v_ftps = rng.random_range(0.5..1200.0);
                    single = pair;
                }
                let got = m.step_memo_lanes(&mut pair, [&c[0], &c[1]], &mut pair_memo);
                for i in 0..2 {
                    let want = m.step_memo(&mut single[i], &c[i], &mut single_memo[i]);
                    assert_eq!(format!("{:?}", got[i]), format!("{want:?}"), "step {k} aircraft {i}");
                    let b = |s: &AircraftState| {
                        [s.v_ftps, s.n_ft, s.e_ft, s.h_ft, s.psi_rad, s.theta_rad, s.phi_rad].map(f64::to_bits)
                    };
                    assert_eq!(b(&pair[i]), b(&single[i]), "step {k} aircraft {i}");
                }
            }
        }
    }

    #[test]
    fn straight_level_flight_is_exact() {
        let m = PointMass::degas_basic();
        let mut s = AircraftState { v_ftps: 150.0, h_ft: 1000.0, psi_rad: 0.5, ..Default::default() };
        for _ in 0..100 {
            m.step(&mut s, &Command::scripted(0.0, 0.0, 0.0));
        }
        assert!((s.n_ft - 1500.0 * 0.5f64.cos()).abs() < 1e-9);
        assert!((s.e_ft - 1500.0 * 0.5f64.sin()).abs() < 1e-9);
        assert_eq!(s.h_ft, 1000.0);
    }

    #[test]
    fn steady_turn_reaches_coordinated_bank() {
        // 3°/s at 165 ft/s: coordinated bank atan(V·ω/g) = 15.0° (avoidance.md §4, last line).
        let m = PointMass::degas_basic();
        let w = 3f64.to_radians();
        let mut s = AircraftState { v_ftps: 165.0, h_ft: 1000.0, ..Default::default() };
        for _ in 0..300 {
            m.step(&mut s, &Command::scripted(0.0, w, 0.0));
        }
        let expected = (165.0 * w / G_FTPS2).atan();
        assert!((s.phi_rad - expected).abs() < 1e-3, "bank {} vs {}", s.phi_rad, expected);
        assert!((m.rates(&s, &Command::scripted(0.0, w, 0.0)).psi_dot_radps - w).abs() < 1e-4);
    }

    #[test]
    fn speed_limits_hold_in_both_modes() {
        for m in [PointMass::degas_basic(), PointMass::em_core()] {
            let mut s = AircraftState { v_ftps: 10.0, ..Default::default() };
            for _ in 0..100 {
                m.step(&mut s, &Command::scripted(0.0, 0.0, -50.0));
            }
            assert!((s.v_ftps - 1.7).abs() < 1e-9, "{:?}: {}", m.speed_mode, s.v_ftps);
        }
    }

    #[test]
    fn climb_rate_is_tracked_with_pitch_rate_limit() {
        let m = PointMass::em_core();
        let mut s = AircraftState { v_ftps: 150.0, ..Default::default() };
        let c = Command::scripted(10.0, 0.0, 0.0);
        let mut max_q: f64 = 0.0;
        for _ in 0..200 {
            let f = m.step(&mut s, &c);
            max_q = max_q.max(f.theta_dot_radps.abs());
        }
        assert!(max_q <= 3f64.to_radians() + 1e-12);
        assert!((s.vertical_speed_ftps() - 10.0).abs() < 1e-6);
    }
}
