//! The scans experiments and `seebeseen run --scan` name ([`ScanPreset`]): `none`, or a study
//! pattern (`uniform`, `weighted`) with an optional mode suffix (`-gaze`, `-mean-preserving`,
//! `-max`; none = expected value). `uniform-mean-preserving` and `uniform-max` are `none` in
//! effect and therefore not offered. Custom partitions: [`ScanPattern::new`].

use super::choice::named_choice;
use super::{Scan, ScanMode, ScanPattern};
use crate::math::Real;

/// A named scan (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ScanPreset {
    /// Whole field of view watched all the time (default; spec visual-acquisition.md §4.2
    /// item 7).
    #[default]
    None,
    /// The study's partitions, equal weights, expected-value mode.
    Uniform,
    /// The study's weights, expected-value mode.
    Weighted,
    /// The study's partitions, equal weights, stochastic gaze.
    UniformGaze,
    /// The study's weights, stochastic gaze.
    WeightedGaze,
    /// The study's weights, rate × w_i/w̄ (reading (i)).
    WeightedMeanPreserving,
    /// The study's weights, rate × w_i/max w.
    WeightedMax,
}

named_choice!(ScanPreset {
    None => "none",
    Uniform => "uniform",
    Weighted => "weighted",
    UniformGaze => "uniform-gaze",
    WeightedGaze => "weighted-gaze",
    WeightedMeanPreserving => "weighted-mean-preserving",
    WeightedMax => "weighted-max",
});

impl ScanPreset {
    /// Dwell per fixation of the gaze presets, s.
    pub const GAZE_DWELL_S: Real = 2.0;

    /// The scan model.
    pub fn scan(self) -> Scan {
        let (pattern, mode) = match self {
            ScanPreset::None => return Scan::None,
            ScanPreset::Uniform => (ScanPattern::study_uniform(), ScanMode::Expected),
            ScanPreset::Weighted => (ScanPattern::study_weighted(), ScanMode::Expected),
            ScanPreset::UniformGaze => (ScanPattern::study_uniform(), ScanMode::Gaze { dwell_s: Self::GAZE_DWELL_S }),
            ScanPreset::WeightedGaze => (ScanPattern::study_weighted(), ScanMode::Gaze { dwell_s: Self::GAZE_DWELL_S }),
            ScanPreset::WeightedMeanPreserving => (ScanPattern::study_weighted(), ScanMode::MeanPreserving),
            ScanPreset::WeightedMax => (ScanPattern::study_weighted(), ScanMode::MaxNormalised),
        };
        Scan::Pattern(pattern, mode)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_the_pattern_and_mode_names() {
        for (name, pattern, mode) in [
            ("uniform", "uniform", "expected"),
            ("weighted", "weighted", "expected"),
            ("uniform-gaze", "uniform", "gaze"),
            ("weighted-gaze", "weighted", "gaze"),
            ("weighted-mean-preserving", "weighted", "mean-preserving"),
            ("weighted-max", "weighted", "max"),
        ] {
            let p: ScanPreset = name.parse().unwrap();
            assert_eq!(p.to_string(), name);
            assert_eq!(p.scan(), Scan::from_names(pattern, mode, ScanPreset::GAZE_DWELL_S).unwrap(), "{name}");
        }
        assert_eq!(ScanPreset::None.scan(), Scan::None);
        assert_eq!(ScanPreset::NAMES.len(), 7);
        assert_eq!(
            "weighted-stare".parse::<ScanPreset>().unwrap_err().to_string(),
            "`weighted-stare` (expected one of none, uniform, weighted, uniform-gaze, weighted-gaze, \
             weighted-mean-preserving, weighted-max)"
        );
    }
}
