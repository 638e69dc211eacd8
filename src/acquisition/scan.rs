//! Direction of view (DOV): where in the field of view the pilot is looking (spec
//! `visual-acquisition.md` §4.2 item 7, §4.3; the study arXiv:2307.05502).
//!
//! A [`ScanPattern`] is a set of bearing partitions (left-seat frame, degrees) with dwell
//! weights; weights are normalised to time fractions f_i = w_i / Σw. The right seat uses the
//! mirrored pattern (bearing → −bearing). [`ScanMode`] says how the fractions enter the
//! hazard:
//! * `Expected` — λ × f_i of the partition holding the target (the mean of `Gaze`; spec §4.2
//!   item 7 reading (ii) in expectation);
//! * `Gaze` — a stochastic gaze dwelling `dwell_s` in one partition at a time, each chosen
//!   independently with probability f_i; λ applies only while the gaze is on the target's
//!   partition (reading (ii));
//! * `MeanPreserving` — λ × w_i / w̄, w̄ the bearing-width-weighted mean weight over the seat's
//!   field of view (reading (i)): the scan redistributes search over bearings without changing
//!   its average, so the uniform pattern equals no pattern. `Expected` instead divides the
//!   whole-FOV rate among the partitions (a uniform four-partition scan quarters it);
//! * `MaxNormalised` — λ × w_i / max w: the most-watched partitions keep the whole-FOV rate and
//!   the others get their weight's share of it (the study's side sectors 3.5/5.75 = 0.609). The
//!   uniform pattern again equals no pattern. It is the only reading of the three in which the
//!   weighted pattern never raises the rate anywhere, so it is the one that can make weighted
//!   dwell *raise* RR over uniform (the sign of the study's Figure 6).
//!
//! A target in the FOV but outside every partition gets no hazard. The study states the
//! partitions and weights but not which reading it used, nor what happens in the part of its
//! Right partition (60..90°) beyond its 80° FOV edge; here partitions are used as stated (gaze
//! time spent at 80..90° sees nothing, because the FOV test fails there).

use rand::Rng;

use super::AcquisitionError;
use crate::math::Real;
use crate::rng::Stream;

/// One bearing partition, left-seat body frame.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Partition {
    /// Lower bearing, deg in [−180, 180].
    pub from_deg: Real,
    /// Upper bearing, deg, > `from_deg`, ≤ 180.
    pub to_deg: Real,
    /// Dwell weight ≥ 0 (relative).
    pub weight: Real,
}

/// Validated partitions with their time fractions.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanPattern {
    partitions: Vec<Partition>,
    fractions: Vec<Real>,
    cumulative: Vec<Real>,
}

/// The study's partitions: Left −120..−60, Left-Center −60..0, Right-Center 0..60, Right
/// 60..90 with weights 3.5, 5.75, 5.75, 3.5 (Σ 18.5).
pub const STUDY_PARTITIONS: [Partition; 4] = [
    Partition { from_deg: -120.0, to_deg: -60.0, weight: 3.5 },
    Partition { from_deg: -60.0, to_deg: 0.0, weight: 5.75 },
    Partition { from_deg: 0.0, to_deg: 60.0, weight: 5.75 },
    Partition { from_deg: 60.0, to_deg: 90.0, weight: 3.5 },
];

impl ScanPattern {
    /// Partitions sorted by bearing and non-overlapping (they may leave gaps); weights finite,
    /// ≥ 0, not all 0. A bearing on a shared boundary belongs to the lower partition.
    pub fn new(partitions: Vec<Partition>) -> Result<Self, AcquisitionError> {
        let bad = |index: usize, reason: &'static str| AcquisitionError::BadPartition { index, reason };
        if partitions.is_empty() {
            return Err(bad(0, "no partitions (use scan pattern `none` for the whole field of view)"));
        }
        for (k, p) in partitions.iter().enumerate() {
            if !(p.from_deg >= -180.0 && p.to_deg <= 180.0 && p.from_deg < p.to_deg) {
                return Err(bad(k, "bearings must satisfy −180 ≤ from_deg < to_deg ≤ 180"));
            }
            if !(p.weight.is_finite() && p.weight >= 0.0) {
                return Err(bad(k, "weight must be finite and ≥ 0"));
            }
            if k > 0 && p.from_deg < partitions[k - 1].to_deg {
                return Err(bad(k, "partitions must be sorted by bearing and must not overlap"));
            }
        }
        let total: Real = partitions.iter().map(|p| p.weight).sum();
        if total <= 0.0 {
            return Err(bad(0, "all weights are 0"));
        }
        Ok(Self::from_valid(partitions))
    }

    /// The study's weighted set ([`STUDY_PARTITIONS`]): fractions 0.189, 0.311, 0.311, 0.189.
    pub fn study_weighted() -> Self {
        Self::from_valid(STUDY_PARTITIONS.to_vec())
    }

    /// The study's partitions with equal weights (fractions 0.25 each).
    pub fn study_uniform() -> Self {
        Self::from_valid(STUDY_PARTITIONS.iter().map(|p| Partition { weight: 1.0, ..*p }).collect())
    }

    /// For built-in sets known to be valid.
    fn from_valid(partitions: Vec<Partition>) -> Self {
        let total: Real = partitions.iter().map(|p| p.weight).sum();
        let fractions: Vec<Real> = partitions.iter().map(|p| p.weight / total).collect();
        let cumulative = (1..=partitions.len()).map(|k| fractions[..k].iter().sum::<Real>()).collect();
        Self { partitions, fractions, cumulative }
    }

    /// The partitions.
    pub fn partitions(&self) -> &[Partition] {
        &self.partitions
    }

    /// Time fractions f_i = w_i/Σw (sum to 1).
    pub fn fractions(&self) -> &[Real] {
        &self.fractions
    }

    /// Width-weighted mean weight over the bearings [`from_deg`, `to_deg`] (left-seat frame):
    /// w̄ = Σ w_i·|P_i ∩ [from, to]| / (to − from), bearings outside every partition counting
    /// as weight 0. 0 when the interval is empty.
    pub fn mean_weight_over(&self, from_deg: Real, to_deg: Real) -> Real {
        if to_deg.partial_cmp(&from_deg) != Some(std::cmp::Ordering::Greater) {
            return 0.0;
        }
        let covered: Real =
            self.partitions.iter().map(|p| p.weight * (p.to_deg.min(to_deg) - p.from_deg.max(from_deg)).max(0.0)).sum();
        covered / (to_deg - from_deg)
    }

    /// Rate factors w_i / w̄ of [`ScanMode::MeanPreserving`] for a seat seeing bearings
    /// [`from_deg`, `to_deg`] (all 0 when the seat's view holds no weight).
    pub fn relative_weights(&self, from_deg: Real, to_deg: Real) -> Vec<Real> {
        let mean = self.mean_weight_over(from_deg, to_deg);
        self.partitions.iter().map(|p| if mean > 0.0 { p.weight / mean } else { 0.0 }).collect()
    }

    /// Rate factors w_i / max w of [`ScanMode::MaxNormalised`] (1 for the most-watched
    /// partitions).
    pub fn max_relative_weights(&self) -> Vec<Real> {
        let max = self.partitions.iter().map(|p| p.weight).fold(0.0, Real::max);
        self.partitions.iter().map(|p| p.weight / max).collect()
    }

    /// Index of the partition holding `bearing_deg` (left-seat frame), if any.
    #[inline]
    pub fn partition_of(&self, bearing_deg: Real) -> Option<usize> {
        self.partitions.iter().position(|p| bearing_deg >= p.from_deg && bearing_deg <= p.to_deg)
    }

    /// A partition drawn with probabilities f_i from one uniform `u` in [0, 1).
    #[inline]
    fn pick(&self, u: Real) -> usize {
        self.cumulative.iter().position(|&c| u < c).unwrap_or(self.partitions.len() - 1)
    }
}

/// How the pattern enters the hazard (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub enum ScanMode {
    /// Rate × time fraction of the target's partition (default).
    #[default]
    Expected,
    /// Stochastic gaze with a fixed dwell per fixation, s (> 0; default 2).
    Gaze {
        /// Dwell per fixation, s.
        dwell_s: Real,
    },
    /// Rate × w_i / w̄ (mean over the seat's field of view preserved; reading (i)).
    MeanPreserving,
    /// Rate × w_i / max w (the most-watched partitions keep the full rate).
    MaxNormalised,
}

/// The scan model of one observer: no pattern (whole FOV always watched) or a pattern with a
/// mode.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Scan {
    /// Whole field of view watched all the time (Andrews; default).
    #[default]
    None,
    /// A DOV pattern and how it enters the hazard.
    Pattern(ScanPattern, ScanMode),
}

impl Scan {
    /// The scan from config names: pattern `none` | `weighted` (the study's weights) |
    /// `uniform` (the study's partitions, equal weights), mode `expected` | `gaze` (with
    /// `dwell_s`, default 2 s in the study-style runs). Custom partitions: [`ScanPattern::new`].
    pub fn from_names(pattern: &str, mode: &str, dwell_s: Real) -> Result<Self, AcquisitionError> {
        let pattern = match pattern {
            "none" => return Ok(Scan::None),
            "weighted" => ScanPattern::study_weighted(),
            "uniform" => ScanPattern::study_uniform(),
            _ => {
                return Err(AcquisitionError::UnknownName {
                    field: "scan.pattern",
                    found: pattern.to_string(),
                    expected: "none, weighted or uniform",
                });
            }
        };
        let mode = match mode {
            "expected" => ScanMode::Expected,
            "gaze" => ScanMode::Gaze { dwell_s },
            "mean-preserving" => ScanMode::MeanPreserving,
            "max" => ScanMode::MaxNormalised,
            _ => {
                return Err(AcquisitionError::UnknownName {
                    field: "scan.mode",
                    found: mode.to_string(),
                    expected: "expected, gaze, mean-preserving or max",
                });
            }
        };
        let scan = Scan::Pattern(pattern, mode);
        scan.validate()?;
        Ok(scan)
    }

    /// Checks the gaze dwell.
    pub fn validate(&self) -> Result<(), AcquisitionError> {
        if let Scan::Pattern(_, ScanMode::Gaze { dwell_s }) = self {
            if !(dwell_s.is_finite() && *dwell_s > 0.0) {
                return Err(AcquisitionError::OutOfRange {
                    field: "scan.dwell_s",
                    value: *dwell_s,
                    expected: "a finite dwell > 0 s",
                });
            }
        }
        Ok(())
    }
}

/// Where one seat's gaze is: partition index and time left in the current fixation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GazeState {
    /// Partition being watched.
    pub partition: usize,
    /// Remaining dwell, s.
    pub remaining_s: Real,
}

impl GazeState {
    /// A stationary start: a partition drawn by weight and a residual dwell uniform on
    /// (0, dwell] (the residual life of a fixed-length renewal process).
    pub fn start(pattern: &ScanPattern, dwell_s: Real, rng: &mut Stream) -> Self {
        let partition = pattern.pick(rng.random());
        let remaining_s = dwell_s * (1.0 - rng.random::<Real>());
        Self { partition, remaining_s }
    }

    /// Advances the gaze by `dt_s` and returns the time, s, spent on partition `target`
    /// (None: the target is in no partition) during that interval.
    #[inline]
    pub fn advance(
        &mut self,
        pattern: &ScanPattern,
        dwell_s: Real,
        dt_s: Real,
        target: Option<usize>,
        rng: &mut Stream,
    ) -> Real {
        let mut left = dt_s;
        let mut on_target = 0.0;
        while left > 0.0 {
            let seg = self.remaining_s.min(left);
            if Some(self.partition) == target {
                on_target += seg;
            }
            left -= seg;
            self.remaining_s -= seg;
            if self.remaining_s <= 0.0 {
                self.partition = pattern.pick(rng.random());
                self.remaining_s = dwell_s;
            }
        }
        on_target
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn study_fractions() {
        let w = ScanPattern::study_weighted();
        let f = w.fractions();
        assert!((f[0] - 3.5 / 18.5).abs() < 1e-15 && (f[1] - 5.75 / 18.5).abs() < 1e-15);
        assert!((f.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!((f[0] - 0.189).abs() < 5e-4 && (f[1] - 0.311).abs() < 5e-4);
        assert_eq!(ScanPattern::study_uniform().fractions(), &[0.25; 4]);
        assert_eq!(w.partition_of(-90.0), Some(0));
        assert_eq!(w.partition_of(0.0), Some(1)); // shared boundary → lower partition
        assert_eq!(w.partition_of(85.0), Some(3));
        assert_eq!(w.partition_of(100.0), None);
        assert_eq!(w, ScanPattern::new(STUDY_PARTITIONS.to_vec()).unwrap());
    }

    #[test]
    fn gaze_time_fractions_match_weights() {
        let w = ScanPattern::study_weighted();
        let mut rng = crate::rng::stream(1, 2, crate::rng::Purpose("test/gaze"));
        let mut g = GazeState::start(&w, 2.0, &mut rng);
        let mut t = [0.0; 4];
        let steps = 400_000;
        for _ in 0..steps {
            // Dwell 2 s > dt: at most one switch per step; the rest goes to the new partition.
            let p = g.partition;
            let on = g.advance(&w, 2.0, 0.1, Some(p), &mut rng);
            t[p] += on;
            t[g.partition] += 0.1 - on;
        }
        let total = steps as f64 * 0.1;
        // 20,000 fixations: binomial σ of a fraction ≈ √(f(1−f)/20000) ≈ 0.003.
        for (k, f) in w.fractions().iter().enumerate() {
            assert!((t[k] / total - f).abs() < 0.012, "partition {k}: {} vs {f}", t[k] / total);
        }
    }

    #[test]
    fn bad_patterns() {
        let p = |a, b, w| Partition { from_deg: a, to_deg: b, weight: w };
        let e = |v| ScanPattern::new(v).unwrap_err().to_string();
        assert!(e(vec![]).contains("no partitions"));
        assert!(e(vec![p(0.0, -10.0, 1.0)]).contains("partition 0"));
        assert!(e(vec![p(-10.0, 10.0, 1.0), p(5.0, 20.0, 1.0)]).contains("partition 1: partitions must be sorted"));
        assert!(e(vec![p(-10.0, 10.0, 0.0)]).contains("all weights are 0"));
        assert!(e(vec![p(-10.0, 10.0, f64::NAN)]).contains("weight"));
        assert_eq!(Scan::from_names("none", "gaze", 2.0).unwrap(), Scan::None);
        assert_eq!(
            Scan::from_names("uniform", "gaze", 2.0).unwrap(),
            Scan::Pattern(ScanPattern::study_uniform(), ScanMode::Gaze { dwell_s: 2.0 })
        );
        assert_eq!(
            Scan::from_names("dov", "expected", 2.0).unwrap_err().to_string(),
            "scan.pattern: unknown value \"dov\" (expected none, weighted or uniform)"
        );
        assert!(Scan::from_names("weighted", "stare", 2.0).is_err());
        assert_eq!(ScanPattern::study_weighted().max_relative_weights(), vec![3.5 / 5.75, 1.0, 1.0, 3.5 / 5.75]);
        assert_eq!(ScanPattern::study_uniform().max_relative_weights(), vec![1.0; 4]);
        assert!(Scan::from_names("weighted", "gaze", -1.0).is_err());
        let bad = Scan::Pattern(ScanPattern::study_weighted(), ScanMode::Gaze { dwell_s: 0.0 });
        assert!(bad.validate().unwrap_err().to_string().starts_with("scan.dwell_s = 0"));
    }
}
