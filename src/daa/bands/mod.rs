//! Kinematic bands (avoidance.md §6.3): for each maneuver family, the conflict-free values
//! per conflict region, the region colouring, recovery bands, resolutions and the preferred
//! direction.
//!
//! [`core`] holds the family-independent search (first-loss truncation, per-direction search,
//! integer runs); each family file supplies the maneuvering trajectory; [`colour`] turns none
//! sets into coloured intervals; [`recovery`] the bisection search.

pub mod altitude;
pub mod colour;
pub mod core;
pub mod horizontal_direction;
pub mod horizontal_speed;
pub mod recovery;
pub mod vertical_speed;

use super::config::{AlertLevel, Alerter, Config};
use super::detector::Detector;
use super::region::Region;
use super::state::TrafficState;
use super::vect::Vect3;

pub use self::core::Query;

/// Conflict-free index runs (inclusive), ascending.
pub type Runs = Vec<(i64, i64)>;
/// Conflict-free real intervals (SI), ascending.
pub type NoneSet = Vec<(f64, f64)>;
/// Per-region none sets, most severe first (`None` = no contributing aircraft).
pub type RegionSets = Vec<(Region, Option<NoneSet>)>;

pub use colour::Band;
pub use recovery::RecoveryInfo;

/// A maneuver family reduced to integer indices (§6.3): the caller asks for the integer runs
/// of conflict-free indices and converts them to real intervals.
pub trait Family: Sized {
    /// Smallest and largest index (left/down negative).
    fn index_range(&self) -> (i64, i64);
    /// Conflict-free index runs against `intr` for detector `det` over [b, t] and optional
    /// recovery detector `rec` over [0, b].
    fn none_runs(&self, q: &Query) -> Vec<(i64, i64)>;
    /// True when the conflict-free values contain a non-degenerate interval (default: from
    /// the full runs).
    fn any_free_interval(&self, q: &Query) -> bool {
        !none_set(self, &self.none_runs(q)).is_empty()
    }
    /// True when no maneuver of the family can conflict (a cheap sound filter; default none).
    fn certainly_free(&self, _q: &Query) -> bool {
        false
    }
    /// True when some index is conflict-free (may stop early).
    fn any_free(&self, q: &Query) -> bool {
        !self.none_runs(q).is_empty()
    }
    /// True when every index is conflict-free (may stop early).
    fn all_free(&self, q: &Query) -> bool {
        let (lo, hi) = self.index_range();
        self.none_runs(q) == [(lo, hi)]
    }
    /// `None` when every index is conflict-free ([`Family::all_free`]), else the runs
    /// ([`Family::none_runs`]). Families whose full runs are as cheap as the early-exit test
    /// override it to search once.
    fn runs_unless_all_free(&self, q: &Query) -> Option<Vec<(i64, i64)>> {
        if self.all_free(q) { None } else { Some(self.none_runs(q)) }
    }
    /// Real interval(s) of an index run, in SI, within [`Family::domain`].
    fn to_real(&self, lo: i64, hi: i64) -> Vec<(f64, f64)>;
    /// Value domain (SI): [0, 2π] for direction, [min, max] otherwise.
    fn domain(&self) -> (f64, f64);
    /// Current value (SI).
    fn own_val(&self) -> f64;
    /// True for the circular direction family.
    fn circular(&self) -> bool;
    /// Whether recovery bands are enabled for the family.
    fn recovery_enabled(&self, cfg: &Config) -> bool;
}

/// Bands of one family with their derived quantities (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyBands {
    /// Coloured intervals covering the domain, ascending.
    pub bands: Vec<Band>,
    /// Recovery information (`time_s` NaN when no recovery bands were computed).
    pub recovery: RecoveryInfo,
    /// Resolution above / to the right (SI; NaN none computed, ±∞ none exists).
    pub resolution_up: f64,
    /// Resolution below / to the left.
    pub resolution_down: f64,
    /// Preferred direction up / right.
    pub preferred_up: bool,
}

fn none_set<F: Family>(f: &F, runs: &[(i64, i64)]) -> NoneSet {
    // Degenerate (single-value) intervals are dropped, as DAIDALUS's interval sets do.
    let mut v: Vec<(f64, f64)> = runs.iter().flat_map(|&(a, b)| f.to_real(a, b)).filter(|(a, b)| a < b).collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// The band query of one alert level (`s`, `v`: the relative position and velocity), and
/// whether its detector is in conflict before the level's alerting time: then the query
/// covers the whole look-ahead, else only the alerting time.
fn level_query<'q>(
    cfg: &Config,
    level: &'q AlertLevel,
    s: Vect3,
    v: Vect3,
    intr: &'q TrafficState,
) -> (Query<'q>, bool) {
    let t_alert = level.alerting_time_s.min(cfg.lookahead_time);
    let det = &level.detector;
    let is_conflict = det.conflict_detection(s, v, 0.0, cfg.lookahead_time).conflict_before(t_alert);
    let t = if is_conflict { cfg.lookahead_time } else { t_alert };
    (Query { det, rec: None, b: 0.0, t, intr }, is_conflict)
}

/// Whether [`compute`] would compute recovery bands for `f` (so whether the bands can hold a
/// recovery region at all), without computing the bands: the first region (most severe
/// first) without a conflict-free interval must be at least as severe as the corrective one.
/// Exact: each region's test is `compute`'s (same query), with early exits — the search
/// stops at the first free pair of indices ([`Family::any_free_interval`]) and at the first
/// region less severe than the corrective one.
pub fn computes_recovery<F: Family>(
    f: &F,
    cfg: &Config,
    alerter: &Alerter,
    own: &TrafficState,
    intr: &TrafficState,
) -> bool {
    if !f.recovery_enabled(cfg) || !alerter.levels.iter().any(|l| l.region == cfg.corrective_region) {
        return false;
    }
    let (s, v) = own.relative_to(intr);
    for region in [Region::Near, Region::Mid, Region::Far] {
        if region < cfg.corrective_region {
            return false;
        }
        let Some(level) = alerter.levels.iter().find(|l| l.region == region) else { continue };
        let (q, is_conflict) = level_query(cfg, level, s, v, intr);
        // `compute`: the none set is empty iff no conflict-free interval (a certainly free
        // family, or an all-free one, has one).
        let saturated = (is_conflict || !f.certainly_free(&q)) && !f.any_free_interval(&q);
        if saturated {
            return true;
        }
    }
    false
}

/// Computes the bands of one family for one intruder (§6.3) with `alerter`.
pub fn compute<F: Family>(
    f: &F,
    cfg: &Config,
    alerter: &Alerter,
    own: &TrafficState,
    intr: &TrafficState,
) -> FamilyBands {
    let (s, v) = own.relative_to(intr);
    let mut regions: RegionSets = Vec::new();
    let mut recovery = RecoveryInfo::NONE;
    let mut rec_set: Option<NoneSet> = None;
    let mut saturated: Option<Region> = None;
    let mut memo: Option<(Detector, f64, Option<Runs>)> = None;
    for region in [Region::Near, Region::Mid, Region::Far] {
        let Some(level) = alerter.levels.iter().find(|l| l.region == region) else { continue };
        let (q, is_conflict) = level_query(cfg, level, s, v, intr);
        let (det, t_q) = (q.det, q.t);
        // Levels often share a detector (DEGAS: MID and NEAR): reuse an identical query.
        let runs = match &memo {
            Some((d, t, r)) if d == det && *t == t_q => r.clone(),
            _ => {
                let r = if is_conflict {
                    Some(f.none_runs(&q))
                } else if f.certainly_free(&q) {
                    None
                } else {
                    f.runs_unless_all_free(&q)
                };
                memo = Some((*det, t_q, r.clone()));
                r
            }
        };
        let set = runs.map(|r| none_set(f, &r));
        let empty = set.as_ref().is_some_and(|s| s.is_empty());
        regions.push((region, set));
        if empty {
            saturated = Some(region);
            if region >= cfg.corrective_region && f.recovery_enabled(cfg) {
                if let Some(corr) = alerter.levels.iter().find(|l| l.region == cfg.corrective_region) {
                    let (info, runs) = recovery::compute(f, cfg, &corr.detector, intr);
                    recovery = info;
                    rec_set = runs.map(|r| none_set(f, &r));
                }
            }
            break;
        }
    }
    let bands = colour::colour(f.domain(), &regions, saturated, rec_set.as_deref());
    let (resolution_up, resolution_down, preferred_up) =
        colour::resolutions(&bands, f.own_val(), f.circular(), f.domain());
    FamilyBands { bands, recovery, resolution_up, resolution_down, preferred_up }
}

/// Test setup shared by the band-search tests: the study's noncoop configuration, its
/// corrective (MID) detector and its first recovery cylinder.
#[cfg(test)]
pub(crate) fn noncoop_recovery_setup() -> (Config, Detector, Detector) {
    let cfg = Config::builtin_noncoop();
    let det = cfg.alerter(1).expect("alerter 1").levels[1].detector;
    let rec = Detector::Cylinder { d_m: cfg.min_horizontal_recovery, h_m: cfg.min_vertical_recovery };
    (cfg, det, rec)
}
