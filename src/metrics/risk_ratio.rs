//! Weighted risk ratio over paired mitigated / nominal runs (avoidance.md §5.4, DEGAS
//! `computeMetric`): RR = Σw·M / Σw·N = unresolved + induced, analytic σ, bias-corrected
//! percentile bootstrap CI paired over encounters, checks. The LoWC ratio is the same
//! computation on LoWC indicators.

use super::normal::{normal_cdf, normal_quantile};
use crate::rng::{self, Purpose};
use rand::Rng;

/// Bootstrap stream purpose; replicate b uses `rng::substream(seed, 0, BOOTSTRAP, b)`.
pub const BOOTSTRAP: Purpose = Purpose("metrics/bootstrap");

/// One encounter's event indicators in both runs (NMAC, or LoWC for the LoWC ratio).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairedOutcome {
    /// Importance weight w_i (unnormalised, finite, ≥ 0).
    pub weight: f64,
    /// Event in the mitigated run (M_i).
    pub mitigated: bool,
    /// Event in the nominal run of the same encounter (N_i).
    pub nominal: bool,
}

/// The point estimate and its split.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RatioEstimate {
    /// Encounters used.
    pub encounters: usize,
    /// Σw.
    pub sum_weight: f64,
    /// ΣM, ΣN, Σ(M∧N), Σ(M∧¬N) (unweighted counts).
    pub count_mitigated: usize,
    /// ΣN.
    pub count_nominal: usize,
    /// Σ(M∧N).
    pub count_both: usize,
    /// Σ(M∧¬N).
    pub count_induced: usize,
    /// P_mit = Σw·M / Σw.
    pub p_mitigated: f64,
    /// P_nom = Σw·N / Σw.
    pub p_nominal: f64,
    /// RR = P_mit / P_nom.
    pub ratio: f64,
    /// Σw·(M∧N) / Σw·N.
    pub unresolved: f64,
    /// Σw·(M∧¬N) / Σw·N.
    pub induced: f64,
    /// Analytic σ = √(Σ(w_i(M_i − P_mit))²) / Σw / P_nom.
    pub sigma: f64,
    /// ΣM / ΣN.
    pub unweighted_ratio: f64,
}

/// Why a ratio cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RiskRatioError {
    /// No encounters.
    #[error("no encounters to compute a ratio over")]
    Empty,
    /// Σw·N = 0 (§5.4: error if ΣN = 0).
    #[error("no nominal events (Σw·N = 0 over {encounters} encounters): the ratio is undefined")]
    NoNominalEvents {
        /// Encounters used.
        encounters: usize,
    },
    /// A weight that is negative or not finite.
    #[error("encounter {index}: weight {weight} is not a finite number ≥ 0")]
    BadWeight {
        /// 0-based position in the input.
        index: usize,
        /// Offending weight.
        weight: f64,
    },
}

/// A soft problem with the estimate (§5.4 checks).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RiskRatioWarning {
    /// RR ≥ 1: mitigation does not reduce risk.
    RatioAtLeastOne {
        /// The ratio.
        ratio: f64,
    },
    /// CI half-width > 0.5·RR: too few events for a precise ratio.
    WideInterval {
        /// (hi − lo)/2.
        half_width: f64,
        /// The ratio.
        ratio: f64,
    },
}

impl std::fmt::Display for RiskRatioWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RiskRatioWarning::RatioAtLeastOne { ratio } => write!(f, "risk ratio {ratio:.6} ≥ 1"),
            RiskRatioWarning::WideInterval { half_width, ratio } => {
                write!(f, "confidence half-width {half_width:.6} exceeds half the risk ratio {ratio:.6}")
            }
        }
    }
}

/// Weighted sums Σw·M and Σw·N of a selection.
pub(super) fn sums(pairs: &[PairedOutcome], pick: impl Iterator<Item = usize>) -> (f64, f64) {
    let (mut m, mut n) = (0.0, 0.0);
    for i in pick {
        let p = &pairs[i];
        if p.mitigated {
            m += p.weight;
        }
        if p.nominal {
            n += p.weight;
        }
    }
    (m, n)
}

/// The point estimate of §5.4.
pub fn risk_ratio(pairs: &[PairedOutcome]) -> Result<RatioEstimate, RiskRatioError> {
    if pairs.is_empty() {
        return Err(RiskRatioError::Empty);
    }
    if let Some((index, p)) = pairs.iter().enumerate().find(|(_, p)| !(p.weight.is_finite() && p.weight >= 0.0)) {
        return Err(RiskRatioError::BadWeight { index, weight: p.weight });
    }
    let sw: f64 = pairs.iter().map(|p| p.weight).sum();
    let (wm, wn) = sums(pairs, 0..pairs.len());
    if wn == 0.0 {
        return Err(RiskRatioError::NoNominalEvents { encounters: pairs.len() });
    }
    let w_both: f64 = pairs.iter().filter(|p| p.mitigated && p.nominal).map(|p| p.weight).sum();
    let w_ind: f64 = pairs.iter().filter(|p| p.mitigated && !p.nominal).map(|p| p.weight).sum();
    let p_mit = wm / sw;
    let p_nom = wn / sw;
    let ss: f64 = pairs
        .iter()
        .map(|p| {
            let x = p.weight * (f64::from(u8::from(p.mitigated)) - p_mit);
            x * x
        })
        .sum();
    let count = |f: fn(&PairedOutcome) -> bool| pairs.iter().filter(|p| f(p)).count();
    let cm = count(|p| p.mitigated);
    let cn = count(|p| p.nominal);
    Ok(RatioEstimate {
        encounters: pairs.len(),
        sum_weight: sw,
        count_mitigated: cm,
        count_nominal: cn,
        count_both: count(|p| p.mitigated && p.nominal),
        count_induced: count(|p| p.mitigated && !p.nominal),
        p_mitigated: p_mit,
        p_nominal: p_nom,
        ratio: p_mit / p_nom,
        unresolved: w_both / wn,
        induced: w_ind / wn,
        sigma: ss.sqrt() / sw / p_nom,
        unweighted_ratio: cm as f64 / cn as f64,
    })
}

/// Bootstrap settings (§5.4: B ≥ 1000).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BootstrapConfig {
    /// Resamples B (default 1000).
    pub resamples: usize,
    /// Two-sided confidence level (default 0.95).
    pub level: f64,
    /// Run seed for the resampling streams.
    pub seed: u64,
}

impl Default for BootstrapConfig {
    fn default() -> Self {
        BootstrapConfig { resamples: 1000, level: 0.95, seed: 0 }
    }
}

/// A bootstrap confidence interval of a ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConfidenceInterval {
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
    /// Confidence level.
    pub level: f64,
    /// Resamples with Σw·N > 0 that were used.
    pub resamples_used: usize,
    /// Resamples dropped because Σw·N = 0 in them.
    pub resamples_dropped: usize,
    /// Bias correction z0 = Φ⁻¹(#{θ* < θ̂}/B + #{θ* = θ̂}/(2B)).
    pub z0: f64,
}

/// MATLAB `prctile` on sorted data: position n·p + 0.5 (1-based), linear interpolation, clamped.
fn percentile(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    let pos = (n as f64 * p + 0.5).clamp(1.0, n as f64);
    let i = pos.floor() as usize;
    let f = pos - i as f64;
    if i >= n { sorted[n - 1] } else { sorted[i - 1] + f * (sorted[i] - sorted[i - 1]) }
}

/// Bias-corrected percentile bootstrap (MATLAB `bootci(…, 'cper')` semantics) of Σw·M / Σw·N,
/// resampling encounters with replacement so M_i and N_i stay paired. Replicate b draws its
/// indices from `rng::substream(seed, 0, BOOTSTRAP, b)`: independent of threads.
pub fn bootstrap_ci(pairs: &[PairedOutcome], cfg: &BootstrapConfig) -> Result<ConfidenceInterval, RiskRatioError> {
    let est = risk_ratio(pairs)?;
    let n = pairs.len();
    let mut stats = Vec::with_capacity(cfg.resamples);
    let mut picks = vec![0usize; n];
    for b in 0..cfg.resamples {
        let mut s = rng::substream(cfg.seed, 0, BOOTSTRAP, b as u64);
        for p in picks.iter_mut() {
            *p = s.random_range(0..n);
        }
        let (wm, wn) = sums(pairs, picks.iter().copied());
        if wn > 0.0 {
            stats.push(wm / wn);
        }
    }
    bc_interval(stats, est.ratio, cfg).ok_or(RiskRatioError::NoNominalEvents { encounters: n })
}

/// Bootstrap intervals of the ratio and of its two parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplitIntervals {
    /// RR = Σw·M / Σw·N.
    pub ratio: ConfidenceInterval,
    /// Unresolved part Σw·(M∧N) / Σw·N.
    pub unresolved: ConfidenceInterval,
    /// Induced part Σw·(M∧¬N) / Σw·N.
    pub induced: ConfidenceInterval,
}

/// [`bootstrap_ci`] of RR, unresolved and induced from ONE set of resamples: equal bit for bit
/// to `bootstrap_ci` of `pairs`, of the pairs with M replaced by M∧N, and of those with M∧¬N,
/// at a third of the random draws and one pass over the picks per replicate.
pub fn bootstrap_split_ci(pairs: &[PairedOutcome], cfg: &BootstrapConfig) -> Result<SplitIntervals, RiskRatioError> {
    let part = |m: fn(&PairedOutcome) -> bool| -> Vec<PairedOutcome> {
        pairs.iter().map(|p| PairedOutcome { mitigated: m(p), ..*p }).collect()
    };
    let theta = [
        risk_ratio(pairs)?.ratio,
        risk_ratio(&part(|p| p.mitigated && p.nominal))?.ratio,
        risk_ratio(&part(|p| p.mitigated && !p.nominal))?.ratio,
    ];
    let n = pairs.len();
    let mut replicates: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(cfg.resamples));
    for b in 0..cfg.resamples {
        let mut s = rng::substream(cfg.seed, 0, BOOTSTRAP, b as u64);
        // Same draws and the same additions in the same order as `sums`; adding +0 instead of
        // skipping changes nothing because every sum is ≥ +0 (weights are finite and ≥ 0).
        let (mut m, mut both, mut induced, mut wn) = (0.0, 0.0, 0.0, 0.0);
        for _ in 0..n {
            let p = &pairs[s.random_range(0..n)];
            let w = p.weight;
            m += if p.mitigated { w } else { 0.0 };
            both += if p.mitigated && p.nominal { w } else { 0.0 };
            induced += if p.mitigated && !p.nominal { w } else { 0.0 };
            wn += if p.nominal { w } else { 0.0 };
        }
        if wn > 0.0 {
            for (r, x) in replicates.iter_mut().zip([m, both, induced]) {
                r.push(x / wn);
            }
        }
    }
    let [r, u, i] = replicates;
    let ci = |stats, t| bc_interval(stats, t, cfg).ok_or(RiskRatioError::NoNominalEvents { encounters: n });
    Ok(SplitIntervals { ratio: ci(r, theta[0])?, unresolved: ci(u, theta[1])?, induced: ci(i, theta[2])? })
}

/// The bias-corrected percentile interval of the replicates `stats` (those with a defined
/// statistic; `cfg.resamples − stats.len()` were dropped) around the estimate `theta`
/// (MATLAB `bootci(…, 'cper')`). `None` when no replicate is defined.
pub(super) fn bc_interval(mut stats: Vec<f64>, theta: f64, cfg: &BootstrapConfig) -> Option<ConfidenceInterval> {
    let used = stats.len();
    let dropped = cfg.resamples.saturating_sub(used);
    if used == 0 {
        return None;
    }
    stats.sort_by(f64::total_cmp);
    let below = stats.iter().filter(|&&x| x < theta).count() as f64;
    let equal = stats.iter().filter(|&&x| x == theta).count() as f64;
    let z0 = normal_quantile(below / used as f64 + equal / (2.0 * used as f64));
    let alpha = 1.0 - cfg.level;
    let z_lo = normal_quantile(alpha / 2.0);
    let z_hi = normal_quantile(1.0 - alpha / 2.0);
    let (p_lo, p_hi) = if z0.is_finite() {
        (normal_cdf(2.0 * z0 + z_lo), normal_cdf(2.0 * z0 + z_hi))
    } else {
        (alpha / 2.0, 1.0 - alpha / 2.0)
    };
    Some(ConfidenceInterval {
        lo: percentile(&stats, p_lo),
        hi: percentile(&stats, p_hi),
        level: cfg.level,
        resamples_used: used,
        resamples_dropped: dropped,
        z0,
    })
}

/// Estimate, interval and the §5.4 warnings.
#[derive(Debug, Clone, PartialEq)]
pub struct RiskRatioReport {
    /// Point estimate and split.
    pub estimate: RatioEstimate,
    /// Bootstrap interval.
    pub ci: ConfidenceInterval,
    /// Warnings (RR ≥ 1; CI half-width > 0.5·RR).
    pub warnings: Vec<RiskRatioWarning>,
}

/// [`risk_ratio`] + [`bootstrap_ci`] + checks.
pub fn evaluate(pairs: &[PairedOutcome], cfg: &BootstrapConfig) -> Result<RiskRatioReport, RiskRatioError> {
    let estimate = risk_ratio(pairs)?;
    let ci = bootstrap_ci(pairs, cfg)?;
    let mut warnings = Vec::new();
    if estimate.ratio >= 1.0 {
        warnings.push(RiskRatioWarning::RatioAtLeastOne { ratio: estimate.ratio });
    }
    let half_width = (ci.hi - ci.lo) / 2.0;
    if half_width > 0.5 * estimate.ratio {
        warnings.push(RiskRatioWarning::WideInterval { half_width, ratio: estimate.ratio });
    }
    Ok(RiskRatioReport { estimate, ci, warnings })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair(weight: f64, mitigated: bool, nominal: bool) -> PairedOutcome {
        PairedOutcome { weight, mitigated, nominal }
    }

    #[test]
    fn split_adds_up_and_weights_matter() {
        let p = [pair(1.0, true, true), pair(3.0, false, true), pair(2.0, true, false), pair(4.0, false, false)];
        let e = risk_ratio(&p).unwrap();
        // Σw·M = 3, Σw·N = 4 → RR 0.75; unresolved 1/4, induced 2/4.
        assert!((e.ratio - 0.75).abs() < 1e-15);
        assert_eq!((e.unresolved, e.induced), (0.25, 0.5));
        assert_eq!(e.unweighted_ratio, 1.0);
        // σ: P_mit = 0.3; Σ(w(M − 0.3))² = 0.49 + 0.81 + 1.96 + 1.44 = 4.7; /10 /0.4.
        assert!((e.sigma - 4.7f64.sqrt() / 10.0 / 0.4).abs() < 1e-15);
    }

    #[test]
    fn errors_and_warnings() {
        assert_eq!(risk_ratio(&[]), Err(RiskRatioError::Empty));
        assert_eq!(risk_ratio(&[pair(1.0, true, false)]), Err(RiskRatioError::NoNominalEvents { encounters: 1 }));
        assert!(matches!(risk_ratio(&[pair(f64::NAN, true, true)]), Err(RiskRatioError::BadWeight { index: 0, .. })));
        let p = [
            pair(1.0, true, true),
            pair(1.0, true, false),
            pair(1.0, true, false),
            pair(1.0, false, false),
            pair(1.0, false, false),
        ];
        let r = evaluate(&p, &BootstrapConfig { resamples: 200, ..Default::default() }).unwrap();
        assert!(r.warnings.iter().any(|w| matches!(w, RiskRatioWarning::RatioAtLeastOne { .. })));
        assert!(r.warnings.iter().any(|w| matches!(w, RiskRatioWarning::WideInterval { .. })));
        assert!(r.ci.resamples_dropped > 0, "resamples without a nominal event are dropped and counted");
    }

    #[test]
    fn percentile_matches_matlab_prctile() {
        let x = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(percentile(&x, 0.5), 2.5);
        assert_eq!(percentile(&x, 0.0), 1.0);
        assert_eq!(percentile(&x, 1.0), 4.0);
        assert_eq!(percentile(&x, 0.25), 1.5);
    }

    #[test]
    fn split_intervals_equal_separate_bootstraps() {
        // 300 encounters, weights 0.5..2.0, a mix of unresolved, induced and resolved events.
        let p: Vec<PairedOutcome> =
            (0..300).map(|i| pair(0.5 + (i % 7) as f64 * 0.25, i % 5 == 0 || i % 11 == 0, i % 3 == 0)).collect();
        let part = |m: fn(&PairedOutcome) -> bool| -> Vec<PairedOutcome> {
            p.iter().map(|q| pair(q.weight, m(q), q.nominal)).collect()
        };
        let (un, ind) = (part(|q| q.mitigated && q.nominal), part(|q| q.mitigated && !q.nominal));
        let cfg = BootstrapConfig { resamples: 400, seed: 7, ..Default::default() };
        let split = bootstrap_split_ci(&p, &cfg).unwrap();
        assert_eq!(split.ratio, bootstrap_ci(&p, &cfg).unwrap());
        assert_eq!(split.unresolved, bootstrap_ci(&un, &cfg).unwrap());
        assert_eq!(split.induced, bootstrap_ci(&ind, &cfg).unwrap());
        assert!(split.unresolved.hi < split.ratio.hi && split.induced.hi < split.ratio.hi, "{split:?}");
        let none: Vec<PairedOutcome> = p.iter().map(|q| pair(q.weight, q.mitigated, false)).collect();
        assert!(matches!(bootstrap_split_ci(&none, &cfg), Err(RiskRatioError::NoNominalEvents { .. })));
    }
}
