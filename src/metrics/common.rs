//! DEGAS CommonMetrics (avoidance.md §5.1): segment minimum separations per 10 Hz step,
//! latched NMAC, TCA/HMD/VMD at the horizontal CPA, running minima.

/// One aircraft's true state at a 10 Hz step (local frame, ft; velocities ft/s). Velocities are
/// only used by the well-clear metric (§5.2): DEGAS uses the state-rate bus (backward difference).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrackSample {
    /// Time, s.
    pub t_s: f64,
    /// North, ft.
    pub n_ft: f64,
    /// East, ft.
    pub e_ft: f64,
    /// Altitude (up), ft.
    pub h_ft: f64,
    /// North velocity, ft/s.
    pub vn_ftps: f64,
    /// East velocity, ft/s.
    pub ve_ftps: f64,
    /// Vertical velocity (up), ft/s.
    pub vh_ftps: f64,
}

/// NMAC thresholds (§5.1, §5.5): horizontal < 500 ft and vertical < 100 ft.
pub const NMAC_HORIZONTAL_FT: f64 = 500.0;
/// NMAC vertical threshold, ft.
pub const NMAC_VERTICAL_FT: f64 = 100.0;

/// `CalcMinDist(r0, r1)`: min over s ∈ [0, 1] of |r0 + s(r1 − r0)| (§5.1), in the units of r.
/// With d = r1 − r0, a = d·d, b = d·r0, c = r0·r0: a = 0 → √c (√(c + 2b) if b < 0); else
/// s* = clamp(−b/a, 0, 1) and √max(0, a s*² + 2b s* + c).
pub fn segment_min_distance<const N: usize>(r0: [f64; N], r1: [f64; N]) -> f64 {
    let mut a = 0.0;
    let mut b = 0.0;
    let mut c = 0.0;
    for i in 0..N {
        let d = r1[i] - r0[i];
        a += d * d;
        b += d * r0[i];
        c += r0[i] * r0[i];
    }
    let v2 = if a == 0.0 {
        if b >= 0.0 { c } else { c + 2.0 * b }
    } else {
        let s = (-b / a).clamp(0.0, 1.0);
        (a * s * s + 2.0 * b * s + c).max(0.0)
    };
    v2.sqrt()
}

/// The outcome of one run (fields of DEGAS `CommonMetrics`, §5.1 and `outcome.json`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CommonMetrics {
    /// Latched NMAC: some step with hsep < 500 ft and vsep < 100 ft (minima may be at different
    /// instants within the step).
    pub nmac: bool,
    /// Time of closest approach (TCA update rule of §5.1), s.
    pub tca_s: f64,
    /// Horizontal miss distance at TCA, ft.
    pub hmd_ft: f64,
    /// Vertical miss distance at TCA, ft.
    pub vmd_ft: f64,
    /// Time of the minimum horizontal separation, s.
    pub tca_mhd_s: f64,
    /// Horizontal separation at that instant, ft.
    pub hmd_mhd_ft: f64,
    /// Vertical separation at that instant, ft.
    pub vmd_mhd_ft: f64,
    /// Minimum horizontal separation over the run, ft.
    pub min_hsep_ft: f64,
    /// Minimum vertical separation over the run, ft.
    pub min_vsep_ft: f64,
    /// Minimum 3-D separation over the run, ft.
    pub min_slant_ft: f64,
    /// Last time, s.
    pub tend_s: f64,
}

/// Incremental CommonMetrics: call [`CommonMetricsTracker::step`] at every 10 Hz step in order
/// (including t = 0), then [`CommonMetricsTracker::finish`].
#[derive(Debug, Clone)]
pub struct CommonMetricsTracker {
    prev: Option<[f64; 3]>,
    was_inside: bool,
    m: CommonMetrics,
}

impl Default for CommonMetricsTracker {
    fn default() -> Self {
        Self::new()
    }
}

impl CommonMetricsTracker {
    /// A tracker before the first step.
    pub fn new() -> Self {
        let inf = f64::INFINITY;
        CommonMetricsTracker {
            prev: None,
            was_inside: false,
            m: CommonMetrics {
                nmac: false,
                tca_s: f64::NAN,
                hmd_ft: inf,
                vmd_ft: inf,
                tca_mhd_s: f64::NAN,
                hmd_mhd_ft: inf,
                vmd_mhd_ft: inf,
                min_hsep_ft: inf,
                min_vsep_ft: inf,
                min_slant_ft: inf,
                tend_s: f64::NAN,
            },
        }
    }

    /// One step with both aircraft at the same time `own.t_s`. Returns (hsep, vsep, slant) of the
    /// segment from the previous step to this one (at the first step: the current separations).
    pub fn step(&mut self, own: &TrackSample, int: &TrackSample) -> (f64, f64, f64) {
        let r1 = [int.n_ft - own.n_ft, int.e_ft - own.e_ft, int.h_ft - own.h_ft];
        let first = self.prev.is_none();
        let r0 = self.prev.unwrap_or(r1);
        let hsep = segment_min_distance([r0[0], r0[1]], [r1[0], r1[1]]);
        let vsep = segment_min_distance([r0[2]], [r1[2]]);
        let slant = segment_min_distance(r0, r1);
        let m = &mut self.m;
        let t = own.t_s;
        m.nmac |= hsep < NMAC_HORIZONTAL_FT && vsep < NMAC_VERTICAL_FT;
        let inside = hsep < NMAC_HORIZONTAL_FT;
        let rising = inside && !self.was_inside;
        let is_ca = first || rising || if inside { vsep < m.vmd_ft } else { hsep <= m.min_hsep_ft };
        if is_ca {
            m.tca_s = t;
            m.hmd_ft = hsep;
            m.vmd_ft = vsep;
        }
        // `≤`: the latest of equal minima (the nominal oracle has a tie at 150.0 / 150.1 s).
        if hsep <= m.min_hsep_ft {
            m.tca_mhd_s = t;
            m.hmd_mhd_ft = hsep;
            m.vmd_mhd_ft = vsep;
        }
        m.min_hsep_ft = m.min_hsep_ft.min(hsep);
        m.min_vsep_ft = m.min_vsep_ft.min(vsep);
        m.min_slant_ft = m.min_slant_ft.min(slant);
        m.tend_s = t;
        self.was_inside = inside;
        self.prev = Some(r1);
        (hsep, vsep, slant)
    }

    /// The metrics so far (fields are NaN/∞ before the first step).
    pub fn finish(&self) -> CommonMetrics {
        self.m
    }
}

/// CommonMetrics of two equally sampled tracks (same length and times).
pub fn common_metrics(own: &[TrackSample], int: &[TrackSample]) -> CommonMetrics {
    let mut t = CommonMetricsTracker::new();
    for (o, i) in own.iter().zip(int) {
        t.step(o, i);
    }
    t.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn segment_minimum_matches_dense_sampling(
            r0 in prop::array::uniform3(-1e4..1e4f64),
            r1 in prop::array::uniform3(-1e4..1e4f64),
        ) {
            let d = segment_min_distance(r0, r1);
            let n = 10_000;
            let brute = (0..=n)
                .map(|i| {
                    let s = f64::from(i) / f64::from(n);
                    (0..3).map(|k| (r0[k] + s * (r1[k] - r0[k])).powi(2)).sum::<f64>().sqrt()
                })
                .fold(f64::INFINITY, f64::min);
            let len = (0..3).map(|k| (r1[k] - r0[k]).powi(2)).sum::<f64>().sqrt();
            // The grid minimum is above the true one by at most |d|·Δs/2.
            prop_assert!(d <= brute + 1e-9);
            prop_assert!(d >= brute - len * 0.5 / f64::from(n) - 1e-9);
            prop_assert!((segment_min_distance(r1, r0) - d).abs() <= 1e-9 * (1.0 + d));
        }
    }

    fn at(t_s: f64, n_ft: f64, e_ft: f64, h_ft: f64) -> TrackSample {
        TrackSample { t_s, n_ft, e_ft, h_ft, ..Default::default() }
    }

    #[test]
    fn segment_minimum_closed_forms() {
        // Crossing the origin inside the segment.
        assert_eq!(segment_min_distance([-3.0, 4.0], [3.0, 4.0]), 4.0);
        // Minimum at an end point.
        assert_eq!(segment_min_distance([5.0, 0.0], [8.0, 0.0]), 5.0);
        // Degenerate segment.
        assert_eq!(segment_min_distance([3.0, 4.0], [3.0, 4.0]), 5.0);
        // 1-D sign change → 0.
        assert_eq!(segment_min_distance([-40.0], [60.0]), 0.0);
    }

    #[test]
    fn crossing_inside_one_step_is_an_nmac() {
        // Intruder passes 1000 ft → −1000 ft north of the ownship between two 10 Hz samples,
        // 50 ft above: both samples are 1000 ft apart, the segment minimum is 0.
        let own = [at(0.0, 0.0, 0.0, 1000.0), at(0.1, 0.0, 0.0, 1000.0)];
        let int = [at(0.0, 1000.0, 0.0, 1050.0), at(0.1, -1000.0, 0.0, 1050.0)];
        let m = common_metrics(&own, &int);
        assert!(m.nmac);
        assert_eq!(m.hmd_ft, 0.0);
        assert_eq!(m.tca_s, 0.1);
        assert_eq!(m.vmd_ft, 50.0);
    }

    #[test]
    fn nmac_by_segment_minimum_while_tca_values_are_not_nmac() {
        // Step 1: the horizontal separation dips to 400 ft at mid-step while the vertical one
        // crosses 0 at a quarter step (never both inside at one instant): NMAC by the segment
        // rule. Step 3 re-enters the 500 ft circle at 300 ft but 150 ft apart: TCA moves there,
        // so HMD/VMD at TCA (300, 150) is not an NMAC although `nmac` is latched.
        let own: Vec<TrackSample> = [0.0, 0.1, 0.2, 0.3].iter().map(|&t| at(t, 0.0, 0.0, 0.0)).collect();
        let int = vec![
            at(0.0, 2000.0, 400.0, 200.0),
            at(0.1, -2000.0, 400.0, -600.0),
            at(0.2, -2000.0, 300.0, 150.0),
            at(0.3, 2000.0, 300.0, 150.0),
        ];
        let m = common_metrics(&own, &int);
        assert!(m.nmac);
        assert_eq!((m.tca_s, m.hmd_ft, m.vmd_ft), (0.3, 300.0, 150.0));
        assert!(!(m.hmd_ft < 500.0 && m.vmd_ft < 100.0), "HMD/VMD at TCA are not an NMAC");
        assert_eq!(m.min_vsep_ft, 0.0);
    }

    #[test]
    fn tca_inside_the_circle_follows_the_vertical() {
        let own: Vec<TrackSample> = (0..3).map(|k| at(f64::from(k), 0.0, 0.0, 0.0)).collect();
        let int = vec![at(0.0, 450.0, 0.0, 300.0), at(1.0, 460.0, 0.0, 200.0), at(2.0, 470.0, 0.0, 250.0)];
        let m = common_metrics(&own, &int);
        // n=0: CA (first, inside). n=1: inside, vsep 200 < 300 → CA. n=2: 200 ≤ vsep → no.
        assert_eq!((m.tca_s, m.hmd_ft, m.vmd_ft), (1.0, 450.0, 200.0));
        assert!(!m.nmac);
        assert_eq!(m.tend_s, 2.0);
    }
}
