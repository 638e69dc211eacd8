//! Summary statistics of an encounter set (`seebeseen encounters stats`): weighted HMD/VMD
//! histograms, speed and altitude distributions, acceptance statistics.

use std::fmt;

use super::format::{EncounterRecord, FileHeader};
use crate::math::Real;
use crate::units::encounter::KT_PER_FTPS;

/// A fixed-edge histogram with weighted and unweighted counts.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// Quantity name with unit.
    pub name: String,
    /// Bin edges.
    pub edges: Vec<Real>,
    /// Σ weights per bin.
    pub weighted: Vec<Real>,
    /// Counts per bin.
    pub counts: Vec<u64>,
}

impl Histogram {
    /// Histogram of `(value, weight)` pairs over `n` equal bins on [lo, hi).
    pub fn new(name: &str, lo: Real, hi: Real, n: usize, data: impl Iterator<Item = (Real, Real)>) -> Self {
        let edges: Vec<Real> = (0..=n).map(|i| lo + (hi - lo) * i as Real / n as Real).collect();
        let mut weighted = vec![0.0; n];
        let mut counts = vec![0; n];
        for (x, w) in data {
            if x >= lo && x < hi {
                let i = (((x - lo) / (hi - lo)) * n as Real) as usize;
                let i = i.min(n - 1);
                weighted[i] += w;
                counts[i] += 1;
            }
        }
        Self { name: name.into(), edges, weighted, counts }
    }

    /// Weighted density per bin (Σw in bin / Σw / width).
    pub fn weighted_density(&self) -> Vec<Real> {
        let total: Real = self.weighted.iter().sum();
        self.weighted.iter().zip(self.edges.windows(2)).map(|(w, e)| w / total / (e[1] - e[0])).collect()
    }
}

/// Statistics of a set.
#[derive(Debug, Clone)]
pub struct Stats {
    /// Set label (with "(synthetic)" when synthetic).
    pub label: String,
    /// Number of encounters.
    pub count: usize,
    /// Σ trials.
    pub trials: u64,
    /// Σ w, min w, max w.
    pub weights: (Real, Real, Real),
    /// Weighted fraction of nominal NMACs.
    pub p_nmac: Real,
    /// Minimum R(0), ft.
    pub min_r0_ft: Real,
    /// Histograms (sampled HMD, sampled VMD, speeds, altitudes).
    pub histograms: Vec<Histogram>,
    /// Quantiles (1, 50, 99 %) of initial speeds (kt) and heights (ft) per role.
    pub quantiles: Vec<(String, [Real; 3])>,
}

fn quantiles(mut v: Vec<Real>) -> [Real; 3] {
    v.sort_by(|a, b| a.total_cmp(b));
    if v.is_empty() {
        return [Real::NAN; 3];
    }
    let q = |p: Real| v[((v.len() - 1) as Real * p).round() as usize];
    [q(0.01), q(0.5), q(0.99)]
}

impl Stats {
    /// Computes the statistics of `records`.
    pub fn new(header: &FileHeader, records: &[EncounterRecord]) -> Self {
        let mut label = header.set_name.clone();
        if header.synthetic && !label.contains("synthetic") {
            label.push_str(" (synthetic)");
        }
        let w = |r: &EncounterRecord| r.weight;
        let total_w: Real = records.iter().map(w).sum();
        let min_w = records.iter().map(w).fold(Real::INFINITY, Real::min);
        let max_w = records.iter().map(w).fold(Real::NEG_INFINITY, Real::max);
        let p_nmac = records.iter().filter(|r| r.outcome.nmac).map(w).sum::<Real>() / total_w;
        let hmd_lim = records.iter().map(|r| r.hmd_sampled_ft.abs()).fold(0.0, Real::max).max(1.0);
        let vmd_lim = records.iter().map(|r| r.vmd_sampled_ft.abs()).fold(0.0, Real::max).max(1.0);
        let mut histograms = vec![
            Histogram::new(
                "hmd_sampled_ft",
                -hmd_lim,
                hmd_lim * (1.0 + 1e-12),
                16,
                records.iter().map(|r| (r.hmd_sampled_ft, r.weight)),
            ),
            Histogram::new(
                "vmd_sampled_ft",
                -vmd_lim,
                vmd_lim * (1.0 + 1e-12),
                18,
                records.iter().map(|r| (r.vmd_sampled_ft, r.weight)),
            ),
        ];
        let mut qs = Vec::new();
        for (k, role) in ["ownship", "intruder"].iter().enumerate() {
            let kt: Vec<Real> = records.iter().map(|r| r.aircraft[k].v_ftps * KT_PER_FTPS).collect();
            let h: Vec<Real> = records.iter().map(|r| r.aircraft[k].h_ft).collect();
            histograms.push(Histogram::new(
                &format!("{role}_initial_speed_kt"),
                0.0,
                300.0,
                12,
                kt.iter().map(|&x| (x, 1.0)),
            ));
            histograms.push(Histogram::new(
                &format!("{role}_initial_alt_ft"),
                0.0,
                5000.0,
                10,
                h.iter().map(|&x| (x, 1.0)),
            ));
            qs.push((format!("{role}_initial_speed_kt"), quantiles(kt)));
            qs.push((format!("{role}_initial_alt_ft"), quantiles(h)));
        }
        Self {
            label,
            count: records.len(),
            trials: records.iter().map(|r| r.trials).sum(),
            weights: (total_w, min_w, max_w),
            p_nmac,
            min_r0_ft: records.iter().map(|r| r.outcome.r0_ft).fold(Real::INFINITY, Real::min),
            histograms,
            quantiles: qs,
        }
    }
}

impl fmt::Display for Stats {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "set: {}", self.label)?;
        writeln!(f, "encounters: {}", self.count)?;
        let rate = self.count as Real / self.trials.max(1) as Real;
        writeln!(f, "trials: {} ({:.2} per accepted encounter, acceptance {:.4})", self.trials, 1.0 / rate, rate)?;
        writeln!(f, "weight: sum {:.6e}, min {:.6}, max {:.6}", self.weights.0, self.weights.1, self.weights.2)?;
        writeln!(f, "weighted P(nominal NMAC): {:.6e}", self.p_nmac)?;
        writeln!(
            f,
            "min R(0): {:.1} ft ({:.4} nmi)",
            self.min_r0_ft,
            self.min_r0_ft / crate::units::encounter::FT_PER_NMI
        )?;
        for (name, q) in &self.quantiles {
            writeln!(f, "{name} quantiles 1/50/99 %: {:.1} / {:.1} / {:.1}", q[0], q[1], q[2])?;
        }
        for h in &self.histograms {
            writeln!(f, "histogram {} (bin_lo, bin_hi, count, weight_fraction, weighted_density):", h.name)?;
            let total: Real = h.weighted.iter().sum();
            let dens = h.weighted_density();
            for (i, d) in dens.iter().enumerate() {
                let (lo, hi) = (h.edges[i], h.edges[i + 1]);
                writeln!(f, "  {lo:>10.1} {hi:>10.1} {:>8} {:>8.4} {d:>12.4e}", h.counts[i], h.weighted[i] / total)?;
            }
        }
        Ok(())
    }
}
