//! One pairwise evaluation (ownship + one intruder) with a fresh state, as the reference
//! vectors and DEGAS do (avoidance.md §2.2): alert level, per-level conflicts and the bands of
//! the four families. Nothing is kept between evaluations.

use super::alerter;
use super::bands::{self, FamilyBands};
use super::bands::{altitude::Altitude, horizontal_direction::HorizontalDirection};
use super::bands::{horizontal_speed::HorizontalSpeed, vertical_speed::VerticalSpeed};
use super::config::{Alerter, Config};
use super::detector::ConflictData;
use super::state::TrafficState;

/// A configured pair evaluation.
#[derive(Debug, Clone)]
pub struct Evaluation<'a> {
    cfg: &'a Config,
    alerter: &'a Alerter,
    own: TrafficState,
    intr: TrafficState,
}

/// The configuration has no alerter with the requested index.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("configuration has no alerter {0} (it defines {1})")]
pub struct NoAlerter(pub usize, pub usize);

impl<'a> Evaluation<'a> {
    /// Sets up an evaluation of `own` against `intr` with alerter `alerter_index` (1-based).
    pub fn new(
        cfg: &'a Config,
        alerter_index: usize,
        own: TrafficState,
        intr: TrafficState,
    ) -> Result<Self, NoAlerter> {
        let alerter = cfg.alerter(alerter_index).ok_or(NoAlerter(alerter_index, cfg.alerters.len()))?;
        Ok(Self { cfg, alerter, own, intr })
    }

    /// Raw alert level (0 none … 3 warning for three-level alerters).
    pub fn alert_level(&self) -> usize {
        alerter::alert_level(self.cfg, self.alerter, &self.own, &self.intr)
    }

    /// Loss interval of each alert level's detector over [0, lookahead], levels 1…n.
    pub fn level_conflicts(&self) -> Vec<ConflictData> {
        (1..=self.alerter.levels.len())
            .map(|l| alerter::level_conflict(self.cfg, self.alerter, l, &self.own, &self.intr))
            .collect()
    }

    /// Horizontal direction bands (rad, compass).
    pub fn hdir_bands(&self) -> FamilyBands {
        bands::compute(&HorizontalDirection::new(self.cfg, &self.own), self.cfg, self.alerter, &self.own, &self.intr)
    }

    /// Whether [`Evaluation::hdir_bands`] computes recovery bands
    /// ([`bands::computes_recovery`]): when not, they hold no recovery region. Much cheaper
    /// than the bands (early exits).
    pub fn hdir_computes_recovery(&self) -> bool {
        let f = HorizontalDirection::new(self.cfg, &self.own);
        bands::computes_recovery(&f, self.cfg, self.alerter, &self.own, &self.intr)
    }

    /// Horizontal speed bands (m/s).
    pub fn hs_bands(&self) -> FamilyBands {
        bands::compute(&HorizontalSpeed::new(self.cfg, &self.own), self.cfg, self.alerter, &self.own, &self.intr)
    }

    /// Vertical speed bands (m/s).
    pub fn vs_bands(&self) -> FamilyBands {
        bands::compute(&VerticalSpeed::new(self.cfg, &self.own), self.cfg, self.alerter, &self.own, &self.intr)
    }

    /// Altitude bands (m).
    pub fn alt_bands(&self) -> FamilyBands {
        bands::compute(&Altitude::new(self.cfg, &self.own), self.cfg, self.alerter, &self.own, &self.intr)
    }

    /// The ownship state.
    pub fn ownship(&self) -> &TrafficState {
        &self.own
    }
}
