//! The built-in synthetic aircraft model (no files needed; every result is labelled
//! synthetic, docs/encounters.md "Built-in synthetic model").

use rand::Rng;

use super::sample::{AircraftSample, SampleError, u01_open};
use crate::math::Real;
use crate::rng::Stream;
use crate::units::{G_FTPS2, RAD_PER_DEG, S_PER_MIN, encounter::FTPS_PER_KT};

/// The built-in **synthetic** aircraft model (no files needed; results labelled synthetic).
///
/// Distributions (all independent): initial speed uniform on [`speed_kt`]; height uniform on
/// [`alt_ft`]; the script is a sequence of segments whose lengths are 1 + ⌊Exp(mean
/// `mean_segment_s`)⌋ s; in each segment the turn rate is 0 with probability
/// `p_straight`, else uniform on ±`max_turn_deg_s`; the vertical rate is 0 with
/// probability `p_level`, else uniform on ±`max_vs_fpm`; the acceleration is 0.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SyntheticModel {
    /// Speed range, kt (default [70, 180]).
    pub speed_kt: [Real; 2],
    /// Initial height range, ft AGL (default [500, 3500]).
    pub alt_ft: [Real; 2],
    /// Mean segment length, s (default 20).
    pub mean_segment_s: Real,
    /// Probability of a straight segment (default 0.5).
    pub p_straight: Real,
    /// Maximum turn rate, deg/s (default 3).
    pub max_turn_deg_s: Real,
    /// Probability of a level segment (default 0.6).
    pub p_level: Real,
    /// Maximum vertical rate, ft/min (default 1000).
    pub max_vs_fpm: Real,
}

impl Default for SyntheticModel {
    fn default() -> Self {
        Self {
            speed_kt: [70.0, 180.0],
            alt_ft: [500.0, 3500.0],
            mean_segment_s: 20.0,
            p_straight: 0.5,
            max_turn_deg_s: 3.0,
            p_level: 0.6,
            max_vs_fpm: 1000.0,
        }
    }
}

impl SyntheticModel {
    /// Checks ranges; returns a message naming the bad key.
    pub fn validate(&self) -> Result<(), String> {
        let ok_range = |r: [Real; 2]| r[0].is_finite() && r[1].is_finite() && r[0] <= r[1];
        if !ok_range(self.speed_kt) || self.speed_kt[0] <= 0.0 {
            return Err(format!("speed_kt {:?} (expected 0 < lo ≤ hi)", self.speed_kt));
        }
        if !ok_range(self.alt_ft) || self.alt_ft[0] < 0.0 {
            return Err(format!("alt_ft {:?} (expected 0 ≤ lo ≤ hi)", self.alt_ft));
        }
        for (k, p) in [("p_straight", self.p_straight), ("p_level", self.p_level)] {
            if !(0.0..=1.0).contains(&p) {
                return Err(format!("{k} {p} (expected a probability in [0, 1])"));
            }
        }
        if !(self.mean_segment_s > 0.0 && self.max_turn_deg_s >= 0.0 && self.max_vs_fpm >= 0.0) {
            return Err("mean_segment_s > 0, max_turn_deg_s ≥ 0 and max_vs_fpm ≥ 0 expected".into());
        }
        if self.max_vs_fpm / S_PER_MIN >= self.speed_kt[0] * FTPS_PER_KT {
            return Err("max_vs_fpm must be below the minimum speed".into());
        }
        Ok(())
    }

    /// One aircraft for `duration_s` seconds.
    pub fn sample(&self, rng: &mut Stream, duration_s: u32) -> Result<AircraftSample, SampleError> {
        let v_ftps = FTPS_PER_KT * (self.speed_kt[0] + rng.random::<Real>() * (self.speed_kt[1] - self.speed_kt[0]));
        let h_ft = self.alt_ft[0] + rng.random::<Real>() * (self.alt_ft[1] - self.alt_ft[0]);
        let mut rows = Vec::new();
        let mut t = 0u32;
        while t < duration_s {
            let turn = if rng.random::<Real>() < self.p_straight {
                0.0
            } else {
                (2.0 * rng.random::<Real>() - 1.0) * self.max_turn_deg_s
            };
            let vs = if rng.random::<Real>() < self.p_level {
                0.0
            } else {
                (2.0 * rng.random::<Real>() - 1.0) * self.max_vs_fpm
            };
            rows.push([t as Real, vs / S_PER_MIN, turn * RAD_PER_DEG, 0.0]);
            let len = 1.0 + (-self.mean_segment_s * u01_open(rng).ln()).floor();
            t = t.saturating_add(len.min(1e6) as u32);
        }
        let pitch = (rows[0][1] / v_ftps).asin();
        let bank = (v_ftps * rows[0][2] / G_FTPS2).atan();
        AircraftSample::new(v_ftps, h_ft, pitch, bank, 0.0, rows)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Purpose, stream};

    #[test]
    fn synthetic_samples_respect_their_ranges() {
        let m = SyntheticModel::default();
        m.validate().unwrap();
        let mut rng = stream(3, 1, Purpose("test/synthetic"));
        for _ in 0..200 {
            let s = m.sample(&mut rng, 220).unwrap();
            let kt = s.initial.v_ftps / FTPS_PER_KT;
            assert!((70.0..=180.0).contains(&kt) && (500.0..=3500.0).contains(&s.initial.h_ft));
            assert_eq!(s.script.rows()[0].t_s, 0.0);
            assert!(s.script.rows().iter().all(|r| r.t_s < 220.0 && r.dpsi_radps.abs() <= 3f64.to_radians() + 1e-12));
        }
    }
}
