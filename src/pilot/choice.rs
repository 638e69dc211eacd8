//! One pilot decision (avoidance.md §3.4–3.6): horizontal and vertical candidates from the
//! minimum suggestions, magnitudes beyond them, and the choice of plane.

use super::config::{GammaOffset, PilotConfig};
use super::draws::{gamma, uniform};
use super::guidance::{CODE_NEAR, Guidance};
use super::own_state::OwnState;
use crate::rng::Stream;
use crate::units::DEG_PER_RAD;

/// A heading maneuver (the "Hrz Maneuver" bus, type 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurnManeuver {
    /// Decision time, s.
    pub t_s: f64,
    /// Desired heading, deg, `rem(ψ_cand, 360)` (sign-preserving, in (−360, 360)), multiple of 5.
    pub desired_heading_deg: f64,
    /// Own heading at the decision, deg (unwrapped ψ·180/π).
    pub reference_heading_deg: f64,
    /// Band code of the chosen cell (0 free … 4 NEAR).
    pub wc_level: i32,
}

/// An altitude maneuver (the "Vrt Maneuver" bus, type 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AltitudeManeuver {
    /// Decision time, s.
    pub t_s: f64,
    /// Desired altitude, ft (rounded to 100 ft; ≥ 500 ft when own h > 500 ft).
    pub desired_alt_ft: f64,
    /// Own altitude at the decision, ft.
    pub reference_alt_ft: f64,
    /// Band code of the chosen pair.
    pub wc_level: i32,
}

/// `chooseMinimumManeuver` (§3.4): pick index 0 or 1 of candidates `m` with levels `w`, given
/// the two uniforms. Returns (index, complies). `p_dir` is the probability of index 0.
pub fn choose_minimum(m: [f64; 2], w: [i32; 2], p_min: f64, p_dir: f64, max_diff: f64, u: [f64; 2]) -> (usize, bool) {
    let (a0, a1) = (m[0].abs(), m[1].abs());
    let prefer_min = u[0] < p_min || (a1 - a0).abs() > max_diff;
    let pick = if (w[0] < 2 && w[1] < 2) || w[0] == w[1] {
        if a0 == a1 {
            None
        } else if prefer_min {
            Some((if a0 < a1 { 0 } else { 1 }, true))
        } else {
            Some((if a0 > a1 { 0 } else { 1 }, false))
        }
    } else {
        Some((if w[0] < w[1] { 0 } else { 1 }, true))
    };
    pick.unwrap_or((if u[1] < p_dir { 0 } else { 1 }, true))
}

/// Δ' = Δ + sgn(Δ)·(X + offset) with X ~ Gamma(k, θ) already drawn; no reversal: Δ' = Δ when
/// the sign would change, and Δ' = 0 when Δ = 0 (§3.4).
fn extend(delta: f64, x: f64, g: GammaOffset) -> f64 {
    if delta == 0.0 {
        return 0.0;
    }
    let d = delta + delta.signum() * (x + g.offset);
    if d == 0.0 || d.signum() != delta.signum() { delta } else { d }
}

/// Decision-block memory of the horizontal choice (§3.4 "reuse the previous ψ_cand").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurnMemory {
    /// Previous chosen level (starts at 4).
    pub prev_wc: i32,
    /// Previous candidate heading, deg (starts at 0).
    pub prev_psi_cand_deg: f64,
}

impl Default for TurnMemory {
    fn default() -> Self {
        TurnMemory { prev_wc: CODE_NEAR, prev_psi_cand_deg: 0.0 }
    }
}

/// The horizontal candidate of one decision (§3.4). Draws u1, u2, then the gamma variate.
pub fn decide_turn(
    cfg: &PilotConfig,
    g: &Guidance,
    own: &OwnState,
    t_s: f64,
    s: &mut Stream,
    mem: &mut TurnMemory,
) -> TurnManeuver {
    let p = &cfg.params;
    let [(l_deg, l_wc), (r_deg, r_wc)] = g.min_turns();
    let u = [uniform(s), uniform(s)];
    let (idx, complies) = choose_minimum(
        [l_deg, r_deg],
        [l_wc, r_wc],
        p.prob_follow_min_dev,
        p.prob_left_turn,
        p.max_relative_hdg_deg,
        u,
    );
    let (delta, wc) = if idx == 0 { (l_deg, l_wc) } else { (r_deg, r_wc) };
    let mag = cfg.turn_magnitude(complies);
    let x = gamma(s, mag.k, mag.theta);
    let delta = extend(delta, x, mag);
    let psi_deg = own.psi_rad * DEG_PER_RAD;
    let mut cand = ((psi_deg + delta) / 5.0).round() * 5.0;
    if wc == CODE_NEAR && mem.prev_wc < CODE_NEAR {
        cand = mem.prev_psi_cand_deg;
    }
    mem.prev_wc = wc;
    mem.prev_psi_cand_deg = cand;
    TurnManeuver { t_s, desired_heading_deg: cand % 360.0, reference_heading_deg: psi_deg, wc_level: wc }
}

/// The vertical candidate of one decision (§3.5). Draws u1, u2, then the gamma variate; the
/// previous vertical output `prev` is reused unchanged while it is still at or outside the band.
pub fn decide_altitude(
    cfg: &PilotConfig,
    g: &Guidance,
    own: &OwnState,
    t_s: f64,
    s: &mut Stream,
    prev: Option<&AltitudeManeuver>,
) -> AltitudeManeuver {
    let p = &cfg.params;
    let h = own.h_ft;
    let [(down, wc_d), (up, wc_u)] = g.altitude_targets(h, cfg.quirks.descend_accept_low_altitude);
    let u = [uniform(s), uniform(s)];
    let (idx, _complies) =
        choose_minimum([down - h, up - h], [wc_d, wc_u], p.prob_follow_min_dev, p.prob_descend, 1e6, u);
    let x = gamma(s, p.altitude.k, p.altitude.theta);
    if let Some(prev) = prev {
        if prev.desired_alt_ft <= down || prev.desired_alt_ft >= up {
            return *prev;
        }
    }
    let (target, wc) = if idx == 0 { (down, wc_d) } else { (up, wc_u) };
    let delta = extend(target - h, x, p.altitude);
    let mut alt = h + delta;
    if !(own.dh_ftps == 0.0 && delta == 0.0) {
        alt = (alt / 100.0).round() * 100.0;
    }
    if h > 500.0 {
        alt = alt.max(500.0);
    }
    AltitudeManeuver { t_s, desired_alt_ft: alt, reference_alt_ft: h, wc_level: wc }
}

/// Plane choice (§3.6): turn iff (preferTurn ∧ wcH ≤ wcV) ∨ (¬preferTurn ∧ wcH < wcV), with
/// preferTurn = u3 < P(prefer turn).
pub fn choose_turn(wc_h: i32, wc_v: i32, u3: f64, prob_turn: f64) -> bool {
    let prefer_turn = u3 < prob_turn;
    (prefer_turn && wc_h <= wc_v) || (!prefer_turn && wc_h < wc_v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn choose_minimum_rules() {
        // Equal levels, different magnitudes: the smaller when preferring the minimum.
        assert_eq!(choose_minimum([-30.0, 21.0], [0, 0], 1.0, 1.0, 40.0, [0.5, 0.5]), (1, true));
        // Not preferring the minimum: the larger, not complying.
        assert_eq!(choose_minimum([-30.0, 21.0], [0, 0], 0.0, 1.0, 40.0, [0.5, 0.5]), (0, false));
        // …unless the magnitudes differ by more than max_diff.
        assert_eq!(choose_minimum([-80.0, 21.0], [0, 0], 0.0, 1.0, 40.0, [0.5, 0.5]), (1, true));
        // Different levels (not both < 2): the lower level.
        assert_eq!(choose_minimum([-5.0, 60.0], [3, 0], 1.0, 1.0, 40.0, [0.5, 0.5]), (1, true));
        // Both < 2 with different levels counts as equal.
        assert_eq!(choose_minimum([-5.0, 60.0], [1, 0], 1.0, 1.0, 40.0, [0.5, 0.5]), (0, true));
        // Ties go by the direction draw.
        assert_eq!(choose_minimum([-20.0, 20.0], [0, 0], 1.0, 0.6, 40.0, [0.5, 0.59]), (0, true));
        assert_eq!(choose_minimum([-20.0, 20.0], [0, 0], 1.0, 0.6, 40.0, [0.5, 0.61]), (1, true));
    }

    #[test]
    fn extension_never_reverses() {
        let g = GammaOffset { k: 6.21, theta: 9.67, offset: -30.0 };
        assert_eq!(extend(10.0, 5.0, g), 10.0); // 10 − 25 < 0 → keep 10
        assert_eq!(extend(-10.0, 50.0, g), -30.0);
        assert_eq!(extend(0.0, 50.0, g), 0.0);
        assert_eq!(extend(20.0, 10.0, g), 20.0); // exactly 0 → keep
    }

    #[test]
    fn plane_choice_table() {
        assert!(choose_turn(4, 4, 0.1, 0.65));
        assert!(!choose_turn(4, 4, 0.9, 0.65));
        assert!(choose_turn(3, 4, 0.9, 0.65));
        assert!(!choose_turn(4, 3, 0.1, 0.65));
    }
}
