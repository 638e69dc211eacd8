//! Bootstrap replicates of many risk ratios flown on ONE encounter set, all from the same
//! resamples of its encounters. Every configuration of a study set flies the same encounters
//! (common random numbers), so a difference or an average of differences between any of them
//! is bootstrapped by evaluating each configuration on the same resample: the replicate of
//! RR_a − RR_b, or of the mean of several such differences, is then paired over encounters.
//! Configurations of two sets use two independent resamples (different seeds), so a difference
//! across sets is an independent two-sample bootstrap. The report's "Against the paper"
//! section is built on this ([`shared_replicates`], [`replicate_interval`]).
//!
//! Cost: only encounters with a nominal or mitigated NMAC in some configuration enter Σw·M or
//! Σw·N, so a resample of n encounters is drawn as the picks that land on those k encounters
//! (geometric gaps, as in [`super::ratio_difference`]): O(k) per resample, and O(events of the
//! configuration) per configuration and resample.

use super::difference::Resampler;
use super::risk_ratio::{BootstrapConfig, ConfidenceInterval, bc_interval};

/// One encounter of one configuration that carries an event: its position in the set
/// (0-based, `< n`), its importance weight (finite, ≥ 0) and its NMAC indicators.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IndexedOutcome {
    /// Position of the encounter in the set, 0..n (the same encounter has the same index in
    /// every configuration of the set).
    pub index: usize,
    /// Importance weight w_i.
    pub weight: f64,
    /// NMAC in the mitigated run (M_i).
    pub mitigated: bool,
    /// NMAC in the nominal run (N_i).
    pub nominal: bool,
}

/// The replicated ratios Σw·M / Σw·N of every configuration in `configs` (their event rows;
/// rows without M or N may be passed and are ignored) over `cfg.resamples` resamples of the
/// set's `n` encounters with replacement, one resample shared by all configurations. Result:
/// `[configuration][replicate]`, `NaN` where Σw·N = 0 in that resample. Replicate b draws from
/// the [`super::DIFFERENCE`] stream `(cfg.seed, 0, b)`; rows with `index ≥ n` are ignored.
pub fn shared_replicates(n: usize, configs: &[&[IndexedOutcome]], cfg: &BootstrapConfig) -> Vec<Vec<f64>> {
    let relevant = |o: &&IndexedOutcome| (o.mitigated || o.nominal) && o.index < n;
    let mut events: Vec<usize> = configs.iter().flat_map(|c| c.iter().filter(relevant).map(|o| o.index)).collect();
    events.sort_unstable();
    events.dedup();
    // Per configuration: (slot, w·M, w·N) of its event encounters, in slot order.
    let entries: Vec<Vec<(usize, f64, f64)>> = configs
        .iter()
        .map(|c| {
            let mut e: Vec<(usize, f64, f64)> = c
                .iter()
                .filter(relevant)
                .filter_map(|o| {
                    let slot = events.binary_search(&o.index).ok()?;
                    let w = o.weight;
                    Some((slot, if o.mitigated { w } else { 0.0 }, if o.nominal { w } else { 0.0 }))
                })
                .collect();
            e.sort_by_key(|x| x.0);
            e
        })
        .collect();
    let resampler = Resampler::slots(n, events.len());
    let mut counts = vec![0u32; events.len()];
    let mut picks = Vec::new();
    let mut out: Vec<Vec<f64>> = configs.iter().map(|_| Vec::with_capacity(cfg.resamples)).collect();
    for b in 0..cfg.resamples {
        resampler.draw(&mut picks, cfg.seed, 0, b);
        for &s in &picks {
            counts[s] += 1;
        }
        for (e, o) in entries.iter().zip(out.iter_mut()) {
            let (mut m, mut wn) = (0.0, 0.0);
            for &(slot, wm, wnom) in e {
                let k = f64::from(counts[slot]);
                m += k * wm;
                wn += k * wnom;
            }
            o.push(if wn > 0.0 { m / wn } else { f64::NAN });
        }
        for &s in &picks {
            counts[s] = 0;
        }
    }
    out
}

/// The bias-corrected percentile interval (MATLAB `bootci(…, 'cper')`, as
/// [`super::bootstrap_ci`]) of a statistic with estimate `theta` from its replicates; the
/// non-finite replicates are dropped (counted in [`ConfidenceInterval::resamples_dropped`]
/// against `cfg.resamples`). `None` when no replicate is finite.
pub fn replicate_interval(replicates: &[f64], theta: f64, cfg: &BootstrapConfig) -> Option<ConfidenceInterval> {
    let stats: Vec<f64> = replicates.iter().copied().filter(|x| x.is_finite()).collect();
    bc_interval(stats, theta, cfg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::{PairedOutcome, Pairing, ratio_difference};

    fn outcome(index: usize, weight: f64, mitigated: bool, nominal: bool) -> IndexedOutcome {
        IndexedOutcome { index, weight, mitigated, nominal }
    }

    /// 300 encounters; configuration `shift` resolves the nominal NMACs i < 60 with i % 4 ≥ shift.
    fn config(shift: usize) -> Vec<IndexedOutcome> {
        (0..300).map(|i| outcome(i, 1.0 + (i % 3) as f64, i < 60 && i % 4 < shift, i < 60)).collect()
    }

    fn paired(c: &[IndexedOutcome]) -> Vec<PairedOutcome> {
        c.iter().map(|o| PairedOutcome { weight: o.weight, mitigated: o.mitigated, nominal: o.nominal }).collect()
    }

    #[test]
    fn one_shared_resample_equals_the_paired_difference_bootstrap() {
        // The same stream as `ratio_difference(SameEncounters)`: the replicated differences, and
        // so the interval, agree to rounding (sums of k·w instead of w added k times).
        let (a, b) = (config(3), config(1));
        let cfg = BootstrapConfig { resamples: 500, seed: 17, ..Default::default() };
        let reps = shared_replicates(300, &[&a, &b], &cfg);
        let theta = crate::metrics::risk_ratio(&paired(&a)).unwrap().ratio
            - crate::metrics::risk_ratio(&paired(&b)).unwrap().ratio;
        let diffs: Vec<f64> = reps[0].iter().zip(&reps[1]).map(|(x, y)| x - y).collect();
        let ours = replicate_interval(&diffs, theta, &cfg).unwrap();
        let theirs = ratio_difference(&paired(&a), &paired(&b), Pairing::SameEncounters, &cfg).unwrap();
        assert!((theirs.value - theta).abs() < 1e-15);
        assert!(
            (ours.lo - theirs.ci.lo).abs() < 1e-12 && (ours.hi - theirs.ci.hi).abs() < 1e-12,
            "{ours:?} {theirs:?}"
        );
        assert_eq!(ours.resamples_used, theirs.ci.resamples_used);
    }

    #[test]
    fn replicates_are_ratios_of_the_resampled_sums() {
        // Two encounters with events out of 4: every replicate is one of the ratios their
        // multiplicities allow, NaN when the nominal one is not drawn.
        let c = [outcome(0, 2.0, true, true), outcome(3, 1.0, false, true), outcome(1, 5.0, false, false)];
        let cfg = BootstrapConfig { resamples: 400, seed: 1, ..Default::default() };
        let reps = shared_replicates(4, &[&c], &cfg);
        assert_eq!(reps[0].len(), 400);
        let mut nan = 0;
        for r in &reps[0] {
            if r.is_nan() {
                nan += 1;
                continue;
            }
            // (2·i) / (2·i + j) for multiplicities i, j of encounters 0 and 3.
            let ok = (0..=4).any(|i: i32| {
                (0..=4 - i).any(|j| i + j > 0 && ((2 * i) as f64 / (2 * i + j) as f64 - r).abs() < 1e-12)
            });
            assert!(ok, "{r}");
        }
        // P(neither of 2 given encounters among 4 draws of 4) = (1/2)^4.
        assert!((nan as f64 / 400.0 - 0.0625).abs() < 0.04, "{nan}");
        assert!(replicate_interval(&[f64::NAN], 0.5, &cfg).is_none());
    }
}
