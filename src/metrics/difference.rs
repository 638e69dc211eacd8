//! The difference of two risk ratios, RR_a − RR_b, with a bootstrap interval (the study's
//! Figures 6 and 7). Two configurations flown on the **same** encounters (weighted vs uniform
//! scan of one set) are resampled jointly, so the shared nominal runs and the correlation of
//! the two mitigated outcomes are kept; two **independent** sets (fixed-wing vs rotary-wing)
//! are resampled independently. The interval is the bias-corrected percentile interval of
//! [`super::bootstrap_ci`] applied to the replicated differences.

use rand::Rng;

use super::risk_ratio::{BootstrapConfig, ConfidenceInterval, PairedOutcome, RiskRatioError, bc_interval, sums};
use crate::rng::{self, Purpose};

/// Bootstrap stream purpose of the differences; replicate b of side s (0 = a, 1 = b; 0 for both
/// when paired) uses `rng::substream(seed, s, DIFFERENCE, b)` (see `Resampler`).
pub const DIFFERENCE: Purpose = Purpose("metrics/difference");

/// How the two ratios of a difference relate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pairing {
    /// Both ratios come from the same encounters, aligned by index (`a[i]` and `b[i]` are one
    /// encounter; equal weights and nominal indicators are expected): resampled jointly.
    SameEncounters,
    /// The ratios come from independent encounter sets: each resampled on its own.
    Independent,
}

/// RR_a − RR_b with its interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RatioDifference {
    /// RR_a − RR_b (point estimates).
    pub value: f64,
    /// Bias-corrected percentile bootstrap interval of the difference.
    pub ci: ConfidenceInterval,
}

/// Why a difference cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DifferenceError {
    /// One of the ratios is undefined.
    #[error("{side}: {error}")]
    Ratio {
        /// `"first"` or `"second"`.
        side: &'static str,
        /// Why (in the message, not the `source()`).
        error: RiskRatioError,
    },
    /// `SameEncounters` with inputs of different lengths.
    #[error("paired difference over {a} and {b} encounters: the same encounters are expected")]
    Unpaired {
        /// Length of the first input.
        a: usize,
        /// Length of the second input.
        b: usize,
    },
    /// No replicate had nominal events on both sides.
    #[error("no bootstrap replicate has nominal events on both sides")]
    NoReplicate,
}

/// Σw·M / Σw·N of a resample (`None` when Σw·N = 0).
fn ratio_of(pairs: &[PairedOutcome], picks: &[usize]) -> Option<f64> {
    let (m, n) = sums(pairs, picks.iter().copied());
    (n > 0.0).then(|| m / n)
}

/// Draws bootstrap resamples of n encounters, keeping only the picks that fall on encounters
/// carrying an event (the others add nothing to Σw·M or Σw·N). Each of the n uniform picks
/// lands on one of the k event encounters with probability q = k/n, so the misses before each
/// hit are Geometric(q) (drawn by inversion, ⌊ln U / ln(1 − q)⌋) and each hit is uniform over
/// the k: the same distribution as n index draws at O(k) instead of O(n) cost (the study's sets
/// have ~1 % NMAC encounters).
pub(super) struct Resampler {
    n: u64,
    events: Vec<usize>,
}

impl Resampler {
    /// The encounters of `sides` (index-aligned when several) with M or N on any side.
    fn of(sides: &[&[PairedOutcome]]) -> Self {
        let n = sides.first().map_or(0, |s| s.len());
        let events = (0..n).filter(|&i| sides.iter().any(|s| s[i].mitigated || s[i].nominal)).collect();
        Resampler { n: n as u64, events }
    }

    /// `k` event encounters among `n` (k ≤ n), drawn as their slots 0..k: [`Resampler::draw`]
    /// then yields slot numbers, the same draws as for any k event indices.
    pub(super) fn slots(n: usize, k: usize) -> Self {
        Resampler { n: n as u64, events: (0..k.min(n)).collect() }
    }

    /// Replicate `b` of stream `(seed, side)`: the picks (with repetition) that land on event
    /// encounters, in draw order.
    pub(super) fn draw(&self, picks: &mut Vec<usize>, seed: u64, side: u64, b: usize) {
        picks.clear();
        let k = self.events.len();
        if k == 0 {
            return;
        }
        let mut s = rng::substream(seed, side, DIFFERENCE, b as u64);
        let ln_miss = (-(k as f64) / self.n as f64).ln_1p();
        let mut at: u64 = 0;
        loop {
            let u: f64 = s.random();
            // Saturating casts: U = 0 gives +∞ misses (the resample ends); q = 1 gives 0.
            at = at.saturating_add((u.ln() / ln_miss).floor() as u64);
            if at >= self.n {
                break;
            }
            picks.push(self.events[s.random_range(0..k)]);
            at += 1;
        }
    }
}

/// RR(a) − RR(b) and its bootstrap interval (`cfg`: resamples, level, seed). Replicates in
/// which either side has no nominal event are dropped (counted in the interval).
pub fn ratio_difference(
    a: &[PairedOutcome],
    b: &[PairedOutcome],
    pairing: Pairing,
    cfg: &BootstrapConfig,
) -> Result<RatioDifference, DifferenceError> {
    if pairing == Pairing::SameEncounters && a.len() != b.len() {
        return Err(DifferenceError::Unpaired { a: a.len(), b: b.len() });
    }
    let ra = super::risk_ratio(a).map_err(|error| DifferenceError::Ratio { side: "first", error })?;
    let rb = super::risk_ratio(b).map_err(|error| DifferenceError::Ratio { side: "second", error })?;
    let value = ra.ratio - rb.ratio;
    let (mut pa, mut pb) = (Vec::new(), Vec::new());
    let mut stats = Vec::with_capacity(cfg.resamples);
    match pairing {
        Pairing::SameEncounters => {
            let joint = Resampler::of(&[a, b]);
            for r in 0..cfg.resamples {
                joint.draw(&mut pa, cfg.seed, 0, r);
                stats.extend(ratio_of(a, &pa).zip(ratio_of(b, &pa)).map(|(x, y)| x - y));
            }
        }
        Pairing::Independent => {
            let (sa, sb) = (Resampler::of(&[a]), Resampler::of(&[b]));
            for r in 0..cfg.resamples {
                sa.draw(&mut pa, cfg.seed, 0, r);
                sb.draw(&mut pb, cfg.seed, 1, r);
                stats.extend(ratio_of(a, &pa).zip(ratio_of(b, &pb)).map(|(x, y)| x - y));
            }
        }
    }
    let ci = bc_interval(stats, value, cfg).ok_or(DifferenceError::NoReplicate)?;
    Ok(RatioDifference { value, ci })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair(weight: f64, mitigated: bool, nominal: bool) -> PairedOutcome {
        PairedOutcome { weight, mitigated, nominal }
    }

    /// 200 encounters, 100 nominal NMACs; `resolved` of them resolved.
    fn set(resolved: usize) -> Vec<PairedOutcome> {
        (0..200).map(|i| pair(1.0, i < 100 && i >= resolved, i < 100)).collect()
    }

    #[test]
    fn point_value_is_the_difference_of_the_ratios() {
        let (a, b) = (set(30), set(60));
        let cfg = BootstrapConfig { resamples: 400, seed: 3, ..Default::default() };
        let d = ratio_difference(&a, &b, Pairing::SameEncounters, &cfg).unwrap();
        assert!((d.value - (0.70 - 0.40)).abs() < 1e-12, "{}", d.value);
        assert!(d.ci.lo < d.value && d.value < d.ci.hi, "{:?}", d.ci);
    }

    #[test]
    fn identical_configurations_give_a_zero_width_paired_interval() {
        // Same encounters, same outcomes: every joint replicate differs by exactly 0.
        let a = set(40);
        let cfg = BootstrapConfig { resamples: 300, seed: 9, ..Default::default() };
        let d = ratio_difference(&a, &a, Pairing::SameEncounters, &cfg).unwrap();
        assert_eq!((d.value, d.ci.lo, d.ci.hi), (0.0, 0.0, 0.0));
        // Resampled independently the same data has a spread around 0.
        let d = ratio_difference(&a, &a, Pairing::Independent, &cfg).unwrap();
        assert!(d.ci.lo < -0.05 && d.ci.hi > 0.05, "{:?}", d.ci);
    }

    #[test]
    fn pairing_narrows_the_interval_of_correlated_ratios() {
        // b resolves a superset of a's resolutions: the outcomes are strongly correlated.
        let (a, b) = (set(30), set(40));
        let cfg = BootstrapConfig { resamples: 1000, seed: 5, ..Default::default() };
        let paired = ratio_difference(&a, &b, Pairing::SameEncounters, &cfg).unwrap();
        let indep = ratio_difference(&a, &b, Pairing::Independent, &cfg).unwrap();
        let (wp, wi) = (paired.ci.hi - paired.ci.lo, indep.ci.hi - indep.ci.lo);
        assert!(wp < 0.5 * wi, "paired width {wp}, independent width {wi}");
        // Paired: the difference is 0.10 and every replicate is ≥ 0 (b ⊂ a per encounter).
        assert!(paired.ci.lo >= 0.0 && paired.ci.hi > 0.1, "{:?}", paired.ci);
    }

    #[test]
    fn analytic_width_of_independent_differences() {
        // Equal weights, mitigated NMACs a subset of the nominal ones: RR | N ~ Bin(N, RR)/N, so
        // σ(RR) ≈ √(RR(1 − RR)/N) = 0.05 per side at RR 0.5, N 100; for independent sets the
        // difference has width ≈ 2·1.96·√2·0.05 = 0.277.
        let (a, b) = (set(50), set(50));
        let cfg = BootstrapConfig { resamples: 4000, seed: 1, ..Default::default() };
        let d = ratio_difference(&a, &b, Pairing::Independent, &cfg).unwrap();
        let expected = 2.0 * 1.96 * (2.0 * 0.25 / 100.0f64).sqrt();
        let width = d.ci.hi - d.ci.lo;
        assert!((width / expected - 1.0).abs() < 0.12, "width {width}, binomial {expected}");
    }

    #[test]
    fn resampled_event_hits_are_binomial() {
        // n = 1000 encounters, k = 10 with events: hits ~ Binomial(1000, 0.01), mean 10, var 9.9.
        let p: Vec<PairedOutcome> = (0..1000).map(|i| pair(1.0, false, i % 100 == 7)).collect();
        let r = Resampler::of(&[&p]);
        let mut picks = Vec::new();
        let counts: Vec<f64> = (0..20_000)
            .map(|b| {
                r.draw(&mut picks, 11, 0, b);
                assert!(picks.iter().all(|&i| i % 100 == 7));
                picks.len() as f64
            })
            .collect();
        let mean = counts.iter().sum::<f64>() / counts.len() as f64;
        let var = counts.iter().map(|c| (c - mean).powi(2)).sum::<f64>() / (counts.len() - 1) as f64;
        // 4σ bounds: σ(mean) = √(9.9/20000) = 0.022; σ(var) ≈ var·√(2/20000) = 0.099.
        assert!((mean - 10.0).abs() < 0.09, "mean {mean}");
        assert!((var - 9.9).abs() < 0.4, "var {var}");
    }

    #[test]
    fn errors_name_the_side_and_the_mismatch() {
        let none = vec![pair(1.0, false, false); 10];
        let cfg = BootstrapConfig { resamples: 10, ..Default::default() };
        let e = ratio_difference(&set(1), &none, Pairing::Independent, &cfg).unwrap_err();
        assert!(e.to_string().starts_with("second: no nominal events"), "{e}");
        let e = ratio_difference(&set(1), &none, Pairing::SameEncounters, &cfg).unwrap_err();
        assert_eq!(e.to_string(), "paired difference over 200 and 10 encounters: the same encounters are expected");
    }
}
