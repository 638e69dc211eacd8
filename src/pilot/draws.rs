//! Random draws of the pilot model (avoidance.md §3.7): one stream per (seed, encounter,
//! aircraft, purpose) via [`crate::rng`], and the variate generators R6.1 uses
//! (uniform, exponential, Marsaglia–Tsang gamma, normal).
//!
//! Bit-exact replication of MATLAB/Simulink streams is out of reach (§3.7); the distributions
//! are the same and are validated statistically (tests at the bottom).

use crate::rng::{self, Purpose, Stream};
use rand::Rng;

/// Initial-delay stream (drawn once at t = 0).
pub const INITIAL_DELAY: Purpose = Purpose("pilot/initial-delay");
/// Coordination-delay stream (drawn once at t = 0).
pub const COORDINATION_DELAY: Purpose = Purpose("pilot/coordination-delay");
/// Execution-gate uniforms (one per tick).
pub const EXECUTION: Purpose = Purpose("pilot/execution");
/// Update-gate uniforms (one per tick).
pub const UPDATE: Purpose = Purpose("pilot/update");
/// Horizontal choice and magnitude (per decision).
pub const TURN: Purpose = Purpose("pilot/turn");
/// Vertical choice and magnitude (per decision).
pub const VERTICAL: Purpose = Purpose("pilot/vertical");
/// Plane choice (one per decision).
pub const CHOOSE: Purpose = Purpose("pilot/choose");

/// The key of one pilot's streams: run seed, encounter id and aircraft index (0 = ownship,
/// 1 = intruder). Each purpose gets `rng::substream(seed, encounter_id, purpose, aircraft)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PilotKey {
    /// Run seed.
    pub seed: u64,
    /// Encounter id.
    pub encounter_id: u64,
    /// Aircraft index (0 = ownship, 1 = intruder).
    pub aircraft: u64,
}

impl PilotKey {
    /// The stream for one purpose.
    pub fn stream(&self, purpose: Purpose) -> Stream {
        rng::substream(self.seed, self.encounter_id, purpose, self.aircraft)
    }
}

/// Uniform on [0, 1).
pub fn uniform(s: &mut Stream) -> f64 {
    s.random::<f64>()
}

/// Standard normal (Marsaglia polar method; exact in distribution).
pub fn normal(s: &mut Stream) -> f64 {
    loop {
        let x = 2.0 * uniform(s) - 1.0;
        let y = 2.0 * uniform(s) - 1.0;
        let q = x * x + y * y;
        if q > 0.0 && q < 1.0 {
            return x * (-2.0 * q.ln() / q).sqrt();
        }
    }
}

/// Exponential with mean `mean` (0 when mean ≤ 0): −mean·ln(1 − u).
pub fn exponential(s: &mut Stream, mean: f64) -> f64 {
    if mean <= 0.0 {
        return 0.0;
    }
    -mean * (1.0 - uniform(s)).ln()
}

/// Gamma(k, θ) by Marsaglia–Tsang (2000) with one normal and one uniform per try, as R6.1
/// draws it (§3.4). Returns 0 when k < 1 (the R6.1 convention, used by deterministic mode).
pub fn gamma(s: &mut Stream, k: f64, theta: f64) -> f64 {
    if k < 1.0 {
        return 0.0;
    }
    let d = k - 1.0 / 3.0;
    let c = 1.0 / (9.0 * d).sqrt();
    loop {
        let x = normal(s);
        let v = 1.0 + c * x;
        if v <= 0.0 {
            continue;
        }
        let v3 = v * v * v;
        let u = uniform(s);
        if u.ln() < 0.5 * x * x + d - d * v3 + d * v3.ln() {
            return d * v3 * theta;
        }
    }
}

/// Per-tick probability of an event with mean waiting time `mean_s` ticks (1 s):
/// p = 1 − exp(−1/mean), p = 1 when mean = 0 (§3.2 steps 2 and 5).
pub fn per_tick_probability(mean_s: f64) -> f64 {
    if mean_s <= 0.0 { 1.0 } else { 1.0 - (-1.0 / mean_s).exp() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key() -> PilotKey {
        PilotKey { seed: 42, encounter_id: 7, aircraft: 0 }
    }

    fn mean_var(x: &[f64]) -> (f64, f64) {
        let n = x.len() as f64;
        let m = x.iter().sum::<f64>() / n;
        (m, x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1.0))
    }

    #[test]
    fn gamma_matches_its_moments() {
        // Gamma(5.5, 2): mean 11, var 22. n = 200 000 → se(mean) ≈ 0.0105, se(var) ≈ 0.11.
        let mut s = key().stream(COORDINATION_DELAY);
        let x: Vec<f64> = (0..200_000).map(|_| gamma(&mut s, 5.5, 2.0)).collect();
        let (m, v) = mean_var(&x);
        assert!((m - 11.0).abs() < 0.05, "mean {m}");
        assert!((v - 22.0).abs() < 0.6, "var {v}");
        assert_eq!(gamma(&mut s, 0.0, 5.0), 0.0);
    }

    #[test]
    fn exponential_and_normal_match_their_moments() {
        let mut s = key().stream(INITIAL_DELAY);
        let x: Vec<f64> = (0..200_000).map(|_| exponential(&mut s, 5.0)).collect();
        let (m, v) = mean_var(&x);
        assert!((m - 5.0).abs() < 0.04, "mean {m}");
        assert!((v - 25.0).abs() < 0.8, "var {v}");
        let z: Vec<f64> = (0..200_000).map(|_| normal(&mut s)).collect();
        let (m, v) = mean_var(&z);
        assert!(m.abs() < 0.01 && (v - 1.0).abs() < 0.015, "normal {m} {v}");
    }

    #[test]
    fn per_tick_probabilities_of_the_spec() {
        // avoidance.md §7.3: update p = 0.080 / 0.154 / 0.283 for means 12 / 6 / 3.
        assert!((per_tick_probability(12.0) - 0.0800).abs() < 5e-4);
        assert!((per_tick_probability(6.0) - 0.1535).abs() < 5e-4);
        assert!((per_tick_probability(3.0) - 0.2835).abs() < 5e-4);
        assert_eq!(per_tick_probability(0.0), 1.0);
    }

    #[test]
    fn streams_differ_by_aircraft_and_purpose() {
        let a = uniform(&mut key().stream(TURN));
        let b = uniform(&mut PilotKey { aircraft: 1, ..key() }.stream(TURN));
        let c = uniform(&mut key().stream(VERTICAL));
        assert!(a != b && a != c);
        assert_eq!(a, uniform(&mut key().stream(TURN)));
    }
}
