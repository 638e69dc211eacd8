//! The built-in **drone** trajectory model (`model = "drone"`, `[role.drone]`; docs/encounters.md
//! "Drone model"): a small uncrewed aircraft in low-altitude transit. No model file; the set is
//! labelled by role (`drone/mit-ll`, study `sets.rs`), never as an MIT LL encounter model.

use rand::Rng;

use super::filter::AircraftFilter;
use super::sample::{AircraftSample, SampleError, u01_open};
use crate::dynamics::Limits;
use crate::math::Real;
use crate::rng::Stream;
use crate::units::{G_FTPS2, RAD_PER_DEG, S_PER_MIN, encounter::FTPS_PER_KT, encounter::KT_PER_FTPS};

/// The model name that selects the drone model.
pub const DRONE: &str = "drone";

/// Provenance `file` of a drone role in the encounter-file header.
pub const DRONE_PROVENANCE: &str = "builtin-drone";

/// Hover speed, ft/s: the point-mass speed floor `v_min` (1.7 ft/s ≈ 1.0 kt). The dynamics
/// cannot fly slower, so a hovering drone drifts at this speed along its heading.
pub fn hover_speed_ftps() -> Real {
    Limits::default().v_min_ftps
}

/// The drone trajectory model. Draws, in this order, from the role's trial stream:
///
/// 1. hover with probability `hover_fraction` (U < p): speed [`hover_speed_ftps`], level, no
///    turns, script `[[0, 0, 0, 0]]`;
/// 2. otherwise the transit speed `V ~ U(speed_kt)`, constant for the whole encounter (no
///    acceleration);
/// 3. the initial height `h₀ ~ U(alt_ft)`, ft AGL (the initial-state filter is applied here,
///    before the script is drawn);
/// 4. turns: after each straight stretch of `k` whole seconds, `P(k) = (1 − p)^k·p` with
///    `p = p_turn_per_s` (a turn starts in each straight second with probability p), a turn
///    of rate `±U(turn_rate_deg_s)` (sign ±1 equally likely) for `U{turn_duration_s}` whole
///    seconds;
/// 5. climbs and descents, independent of the turns: after each level stretch (geometric
///    with `p_climb_per_s`, as the turns), a vertical rate `U(vs_fpm)` for
///    `U{climb_duration_s}` seconds, up or down with probability ½. The commanded height
///    `h₀ + Σ ḣ·Δt` stays inside `alt_ft`: when the drawn direction would leave the band the
///    other one is taken if it has more room, and the duration is cut to the room
///    (`⌊room·60 / vs⌋` s); a climb with no room for one second is dropped (the drone stays
///    level that second).
///
/// Rows are written at the whole seconds where the command changes.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DroneModel {
    /// Transit speed range, kt (default [20, 60]); 1 kt < lo ≤ hi.
    pub speed_kt: [Real; 2],
    /// Initial height band, ft AGL (default [250, 1150]); commanded climbs stay inside it.
    pub alt_ft: [Real; 2],
    /// Probability of hovering for the whole encounter, [0, 1] (default 0).
    pub hover_fraction: Real,
    /// Probability per straight second that a turn starts, [0, 1] (default 0.02: a turn
    /// every ~50 s).
    pub p_turn_per_s: Real,
    /// Turn-rate magnitude range, deg/s (default [3, 12]).
    pub turn_rate_deg_s: [Real; 2],
    /// Turn duration range, whole seconds (default [5, 30]).
    pub turn_duration_s: [u32; 2],
    /// Probability per level second that a climb or descent starts, [0, 1] (default 0.01).
    pub p_climb_per_s: Real,
    /// Vertical-rate magnitude range, ft/min (default [100, 500]); below the minimum speed.
    pub vs_fpm: [Real; 2],
    /// Climb or descent duration range, whole seconds (default [10, 60]).
    pub climb_duration_s: [u32; 2],
}

impl Default for DroneModel {
    fn default() -> Self {
        Self {
            speed_kt: [20.0, 60.0],
            alt_ft: [250.0, 1150.0],
            hover_fraction: 0.0,
            p_turn_per_s: 0.02,
            turn_rate_deg_s: [3.0, 12.0],
            turn_duration_s: [5, 30],
            p_climb_per_s: 0.01,
            vs_fpm: [100.0, 500.0],
            climb_duration_s: [10, 60],
        }
    }
}

/// A validation problem: the key inside `[role.drone]` and the message.
pub type DroneError = (&'static str, String);

fn finite_range(r: [Real; 2]) -> bool {
    r[0].is_finite() && r[1].is_finite() && r[0] <= r[1]
}

impl DroneModel {
    /// Checks every key; the error names the key (`speed_kt`, …) and what was expected.
    pub fn validate(&self) -> Result<(), DroneError> {
        let lim = Limits::default();
        let (v_lo, v_hi) = (lim.v_min_ftps * KT_PER_FTPS, (lim.v_max_ftps - 1e-6) * KT_PER_FTPS);
        let s = self.speed_kt;
        if !finite_range(s) || s[0] <= v_lo || s[1] >= v_hi {
            return Err((
                "speed_kt",
                format!("{s:?} (expected finite kt with {v_lo:.3} < lo ≤ hi < {v_hi:.0}: the point-mass speed limits)"),
            ));
        }
        if !finite_range(self.alt_ft) || self.alt_ft[0] < 0.0 {
            return Err(("alt_ft", format!("{:?} (expected finite ft AGL with 0 ≤ lo ≤ hi)", self.alt_ft)));
        }
        for (k, p) in [
            ("hover_fraction", self.hover_fraction),
            ("p_turn_per_s", self.p_turn_per_s),
            ("p_climb_per_s", self.p_climb_per_s),
        ] {
            if !(0.0..=1.0).contains(&p) {
                return Err((k, format!("{p} (expected a probability in [0, 1])")));
            }
        }
        if !finite_range(self.turn_rate_deg_s) || self.turn_rate_deg_s[0] < 0.0 {
            return Err((
                "turn_rate_deg_s",
                format!("{:?} (expected finite deg/s with 0 ≤ lo ≤ hi)", self.turn_rate_deg_s),
            ));
        }
        if !finite_range(self.vs_fpm) || self.vs_fpm[0] < 0.0 || self.vs_fpm[1] / S_PER_MIN >= s[0] * FTPS_PER_KT {
            return Err((
                "vs_fpm",
                format!(
                    "{:?} (expected finite ft/min with 0 ≤ lo ≤ hi < {:.0}, the minimum speed speed_kt[0])",
                    self.vs_fpm,
                    s[0] * FTPS_PER_KT * S_PER_MIN
                ),
            ));
        }
        for (k, d) in [("turn_duration_s", self.turn_duration_s), ("climb_duration_s", self.climb_duration_s)] {
            if !(1 <= d[0] && d[0] <= d[1] && d[1] <= 3600) {
                return Err((k, format!("{d:?} (expected whole seconds with 1 ≤ lo ≤ hi ≤ 3600)")));
            }
        }
        Ok(())
    }

    /// Checks that some drone can pass the role's filter (speed and initial height); the error
    /// names the drone key whose whole range the filter excludes.
    pub fn check_filter(&self, f: &AircraftFilter) -> Result<(), DroneError> {
        let overlaps = |r: [Real; 2], lim: [Option<Real>; 2]| {
            lim[0].is_none_or(|lo| r[1] >= lo) && lim[1].is_none_or(|hi| r[0] <= hi)
        };
        let hover_kt = hover_speed_ftps() * KT_PER_FTPS;
        let hover_ok = self.hover_fraction > 0.0 && overlaps([hover_kt; 2], f.speed_kt);
        let transit_ok = self.hover_fraction < 1.0 && overlaps(self.speed_kt, f.speed_kt);
        if !(hover_ok || transit_ok) {
            return Err((
                "speed_kt",
                format!(
                    "{:?} (hover_fraction {}) lies outside the role's speed filter [{}, {}] kt: no drone can pass",
                    self.speed_kt,
                    self.hover_fraction,
                    show(f.speed_kt[0]),
                    show(f.speed_kt[1])
                ),
            ));
        }
        if !overlaps(self.alt_ft, f.alt_ft) {
            return Err((
                "alt_ft",
                format!(
                    "{:?} lies outside the role's altitude filter [{}, {}] ft: no drone can pass",
                    self.alt_ft,
                    show(f.alt_ft[0]),
                    show(f.alt_ft[1])
                ),
            ));
        }
        Ok(())
    }

    /// One drone for `duration_s` seconds.
    pub fn sample(&self, rng: &mut Stream, duration_s: u32) -> Result<AircraftSample, SampleError> {
        self.sample_if(rng, duration_s, &|_, _| true)?
            .ok_or_else(|| SampleError::Model("drone: the accept-all filter rejected a drone".into()))
    }

    /// One drone, or `Ok(None)` when its initial height (ft) and speed (ft/s) fail `accept`
    /// (checked before the script is drawn).
    pub fn sample_if(
        &self,
        rng: &mut Stream,
        duration_s: u32,
        accept: &dyn Fn(Real, Real) -> bool,
    ) -> Result<Option<AircraftSample>, SampleError> {
        let hover = rng.random::<Real>() < self.hover_fraction;
        let v_ftps = if hover { hover_speed_ftps() } else { FTPS_PER_KT * uniform(rng, self.speed_kt) };
        let h_ft = uniform(rng, self.alt_ft);
        if !accept(h_ft, v_ftps) {
            return Ok(None);
        }
        if hover {
            return AircraftSample::new(v_ftps, h_ft, 0.0, 0.0, 0.0, vec![[0.0; 4]]).map(Some);
        }
        let n = duration_s as usize;
        let mut turn_radps = vec![0.0; n];
        let mut t = geometric_s(rng, self.p_turn_per_s);
        while t < n {
            let rate = sign(rng) * uniform(rng, self.turn_rate_deg_s) * RAD_PER_DEG;
            let end = (t + uniform_s(rng, self.turn_duration_s)).min(n);
            turn_radps[t..end].fill(rate);
            t = end.saturating_add(geometric_s(rng, self.p_turn_per_s));
        }
        let mut dh_ftps = vec![0.0; n];
        let mut h_plan_ft = h_ft;
        let mut t = geometric_s(rng, self.p_climb_per_s);
        while t < n {
            let rate_ftps = uniform(rng, self.vs_fpm) / S_PER_MIN;
            let want_s = uniform_s(rng, self.climb_duration_s);
            let up = rng.random::<Real>() < 0.5;
            let (room_up, room_down) = (self.alt_ft[1] - h_plan_ft, h_plan_ft - self.alt_ft[0]);
            let (mut up, mut room) = (up, if up { room_up } else { room_down });
            let other = if up { room_down } else { room_up };
            if room < rate_ftps * want_s as Real && other > room {
                (up, room) = (!up, other);
            }
            let fit_s =
                if rate_ftps > 0.0 { (room.max(0.0) / rate_ftps).floor().min(want_s as Real) as usize } else { want_s };
            let end = (t + fit_s).min(n);
            if end == t {
                // No room for one second of climb: level for that second.
                t = (t + 1).saturating_add(geometric_s(rng, self.p_climb_per_s));
                continue;
            }
            let dh = if up { rate_ftps } else { -rate_ftps };
            dh_ftps[t..end].fill(dh);
            h_plan_ft += dh * (end - t) as Real;
            t = end.saturating_add(geometric_s(rng, self.p_climb_per_s));
        }
        let mut rows: Vec<[Real; 4]> = Vec::new();
        for k in 0..n.max(1) {
            let (dh, turn) = (dh_ftps.get(k).copied().unwrap_or(0.0), turn_radps.get(k).copied().unwrap_or(0.0));
            if rows.last().is_none_or(|r| r[1] != dh || r[2] != turn) {
                rows.push([k as Real, dh, turn, 0.0]);
            }
        }
        let pitch = (rows[0][1] / v_ftps).asin();
        let bank = (v_ftps * rows[0][2] / G_FTPS2).atan();
        AircraftSample::new(v_ftps, h_ft, pitch, bank, 0.0, rows).map(Some)
    }
}

fn show(x: Option<Real>) -> String {
    x.map_or("-".into(), |v| v.to_string())
}

/// `lo + U·(hi − lo)`, U ∈ [0, 1).
fn uniform(rng: &mut Stream, r: [Real; 2]) -> Real {
    r[0] + rng.random::<Real>() * (r[1] - r[0])
}

/// A whole number of seconds, uniform on `lo..=hi`.
fn uniform_s(rng: &mut Stream, r: [u32; 2]) -> usize {
    rng.random_range(r[0]..=r[1]) as usize
}

/// ±1 with probability ½ each.
fn sign(rng: &mut Stream) -> Real {
    if rng.random::<bool>() { 1.0 } else { -1.0 }
}

/// Whole seconds before an event of probability `p` per second: `⌊ln U / ln(1 − p)⌋`
/// (geometric, `P(k) = (1 − p)^k·p`); never for p = 0, at once for p = 1. Capped at one hour
/// (longer than any encounter).
fn geometric_s(rng: &mut Stream, p: Real) -> usize {
    const NEVER: usize = 3601;
    if p <= 0.0 {
        return NEVER;
    }
    if p >= 1.0 {
        return 0;
    }
    let k = (u01_open(rng).ln() / (-p).ln_1p()).floor();
    k.min(NEVER as Real) as usize
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Purpose, stream};

    #[test]
    fn drones_stay_in_their_ranges() {
        let m = DroneModel { hover_fraction: 0.2, ..DroneModel::default() };
        m.validate().unwrap();
        let mut rng = stream(3, 1, Purpose("test/drone"));
        let mut hovers = 0;
        for _ in 0..2000 {
            let s = m.sample(&mut rng, 220).unwrap();
            let kt = s.initial.v_ftps / FTPS_PER_KT;
            let rows = s.script.rows();
            assert_eq!(rows[0].t_s, 0.0);
            if kt < 2.0 {
                hovers += 1;
                assert_eq!(rows.len(), 1);
                assert_eq!((rows[0].dh_ftps, rows[0].dpsi_radps), (0.0, 0.0));
                continue;
            }
            assert!((20.0..=60.0).contains(&kt) && (250.0..=1150.0).contains(&s.initial.h_ft));
            // The commanded height stays in the band (integral of the 1 Hz zero-order hold).
            let mut h = s.initial.h_ft;
            for (k, r) in rows.iter().enumerate() {
                let next = rows.get(k + 1).map_or(220.0, |n| n.t_s);
                h += r.dh_ftps * (next - r.t_s);
                assert!((250.0 - 1e-6..=1150.0 + 1e-6).contains(&h), "{h}");
                let vs = r.dh_ftps.abs() * 60.0;
                assert!(vs == 0.0 || (100.0..=500.0).contains(&vs));
                let turn = r.dpsi_radps.abs() / RAD_PER_DEG;
                assert!(turn == 0.0 || (3.0 - 1e-9..=12.0 + 1e-9).contains(&turn));
                assert!(r.dv_ftps2 == 0.0 && r.t_s < 220.0 && r.t_s.fract() == 0.0);
            }
        }
        // 2000 draws at p = 0.2: σ ≈ 18.
        assert!((330..=470).contains(&hovers), "{hovers}");
    }

    #[test]
    fn turn_starts_are_geometric() {
        // Mean straight stretch of a geometric wait with p = 0.02: (1 − p)/p = 49 s.
        let mut rng = stream(5, 2, Purpose("test/drone-geometric"));
        let n = 40_000;
        let mean = (0..n).map(|_| geometric_s(&mut rng, 0.02) as Real).sum::<Real>() / n as Real;
        // σ of one wait ≈ 49.5 s, of the mean ≈ 0.25 s.
        assert!((mean - 49.0).abs() < 1.0, "{mean}");
        assert_eq!(geometric_s(&mut rng, 0.0), 3601);
        assert_eq!(geometric_s(&mut rng, 1.0), 0);
    }

    #[test]
    fn validation_names_the_key() {
        let bad = |m: DroneModel| m.validate().unwrap_err().0;
        assert_eq!(bad(DroneModel { speed_kt: [60.0, 20.0], ..Default::default() }), "speed_kt");
        assert_eq!(bad(DroneModel { speed_kt: [0.5, 20.0], ..Default::default() }), "speed_kt");
        assert_eq!(bad(DroneModel { alt_ft: [Real::NAN, 20.0], ..Default::default() }), "alt_ft");
        assert_eq!(bad(DroneModel { p_turn_per_s: -0.1, ..Default::default() }), "p_turn_per_s");
        assert_eq!(bad(DroneModel { hover_fraction: Real::NAN, ..Default::default() }), "hover_fraction");
        assert_eq!(bad(DroneModel { turn_rate_deg_s: [1.0, Real::INFINITY], ..Default::default() }), "turn_rate_deg_s");
        assert_eq!(bad(DroneModel { vs_fpm: [100.0, 2100.0], ..Default::default() }), "vs_fpm");
        assert_eq!(bad(DroneModel { climb_duration_s: [0, 10], ..Default::default() }), "climb_duration_s");
        let f = AircraftFilter { alt_ft: [Some(200.0), Some(1200.0)], speed_kt: [Some(60.5), None] };
        assert_eq!(DroneModel::default().check_filter(&f).unwrap_err().0, "speed_kt");
    }
}
