//! Alerting (avoidance.md §6.2): the raw alert level is the most severe level whose detector,
//! over [0, lookahead], gives a conflict before that level's alerting time.
//!
//! This is the fresh-object (no hysteresis) semantics of the reference vectors and of DEGAS;
//! M-of-N and hold filtering live in [`super::alert_filter`].

use super::config::{Alerter, Config};
use super::detector::ConflictData;
use super::state::TrafficState;

/// Loss interval of level `level` (1-based) of `alerter` over [0, lookahead]
/// (`violationOfAlertThresholds`); [`ConflictData::EMPTY`] when there is no conflict.
pub fn level_conflict(
    cfg: &Config,
    alerter: &Alerter,
    level: usize,
    own: &TrafficState,
    intr: &TrafficState,
) -> ConflictData {
    let Some(l) = level.checked_sub(1).and_then(|i| alerter.levels.get(i)) else {
        return ConflictData::EMPTY;
    };
    let (s, v) = own.relative_to(intr);
    let cd = l.detector.conflict_detection(s, v, 0.0, cfg.lookahead_time);
    if cd.conflict() { cd } else { ConflictData::EMPTY }
}

/// Raw alert level 0 (none) … n (most severe level of `alerter`).
pub fn alert_level(cfg: &Config, alerter: &Alerter, own: &TrafficState, intr: &TrafficState) -> usize {
    let (s, v) = own.relative_to(intr);
    for (i, l) in alerter.levels.iter().enumerate().rev() {
        let t_alert = l.alerting_time_s.min(cfg.lookahead_time);
        if l.detector.conflict_detection(s, v, 0.0, cfg.lookahead_time).conflict_before(t_alert) {
            return i + 1;
        }
    }
    0
}
