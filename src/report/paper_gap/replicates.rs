//! Bootstrap replicates of every configuration's RR: per encounter set ONE resample of its
//! encounters (1000 replicates, stream seeded by the manifest seed and the set name), shared by
//! all its configurations ([`crate::metrics::shared_replicates`]). A difference between two
//! configurations of a set, or a mean of such differences over cells, evaluated replicate by
//! replicate, is then a paired bootstrap; across sets the resamples are independent.
//!
//! The encounters of a set are the union of the ids in its per-encounter files (each file
//! normally holds all of them; a failed run is missing from its configuration only). Only the
//! NMAC columns are read ([`read_nmac_outcomes`]), the files of a set in parallel.

use rayon::prelude::*;

use super::super::results::{NmacOutcomes, ResultsDir, ResultsError, read_nmac_outcomes};
use super::levels::{ENCOUNTER_SET, Space};
use crate::metrics::{BootstrapConfig, IndexedOutcome, shared_replicates};
use crate::study::bootstrap_seed;

/// Resamples per set (avoidance.md §5.4: B ≥ 1000).
pub const RESAMPLES: usize = 1000;

/// The bootstrap configuration of every interval of the section (95 %).
pub fn bootstrap() -> BootstrapConfig {
    BootstrapConfig { resamples: RESAMPLES, ..Default::default() }
}

/// Seed of set `set`'s resamples.
pub fn set_seed(seed: u64, set: &str) -> u64 {
    bootstrap_seed(seed, &format!("paper-gap/{set}"))
}

/// Replicated RR per configuration (`None`: its per-encounter file is missing or bad), and
/// the notes on those.
pub struct Replicates {
    /// `[configuration][replicate]`, NaN where the resample has no nominal NMAC.
    pub per_config: Vec<Option<Vec<f64>>>,
    /// Why some configurations have none.
    pub notes: Vec<String>,
    /// Configurations whose per-encounter file was read.
    pub files_read: usize,
}

/// Reads the per-encounter files and replicates every configuration's RR.
pub fn replicate(results: &ResultsDir, space: &Space<'_>) -> Replicates {
    let seed = results.manifest.seed.parse::<u64>().unwrap_or(0);
    let n = space.rows.len();
    let set_col = space.col(ENCOUNTER_SET);
    let mut out = Replicates { per_config: vec![None; n], notes: Vec::new(), files_read: 0 };
    for set in space.levels(set_col) {
        let members: Vec<usize> = (0..n).filter(|&i| space.value(i, set_col) == set).collect();
        let read: Vec<Result<NmacOutcomes, ResultsError>> = members
            .par_iter()
            .map(|&i| {
                let id = &space.rows[i].config_id;
                read_nmac_outcomes(&results.encounters_path(id))
            })
            .collect();
        let mut ok: Vec<(usize, NmacOutcomes)> = Vec::new();
        for (&i, r) in members.iter().zip(read) {
            match r {
                Ok(o) => ok.push((i, o)),
                Err(e) => out.notes.push(format!("no interval for {}: {e}", space.rows[i].config_id)),
            }
        }
        out.files_read += ok.len();
        let universe = universe(ok.iter().map(|(_, o)| &o.ids));
        let indexed: Vec<Vec<IndexedOutcome>> = ok
            .iter()
            .map(|(_, o)| {
                o.events
                    .iter()
                    .filter_map(|e| {
                        let index = universe.binary_search(&e.encounter_id).ok()?;
                        Some(IndexedOutcome { index, weight: e.weight, mitigated: e.mitigated, nominal: e.nominal })
                    })
                    .collect()
            })
            .collect();
        let slices: Vec<&[IndexedOutcome]> = indexed.iter().map(Vec::as_slice).collect();
        let cfg = BootstrapConfig { seed: set_seed(seed, &set), ..bootstrap() };
        let reps = shared_replicates(universe.len(), &slices, &cfg);
        for ((i, _), r) in ok.iter().zip(reps) {
            out.per_config[*i] = Some(r);
        }
    }
    out
}

/// The sorted distinct ids of several files (usually all equal: the first list is checked
/// against the others before any union is built).
fn universe<'a>(lists: impl Iterator<Item = &'a Vec<u64>>) -> Vec<u64> {
    let lists: Vec<&Vec<u64>> = lists.collect();
    let Some(first) = lists.first() else { return Vec::new() };
    let mut all: Vec<u64> = if lists.iter().all(|l| l == first) {
        first.to_vec()
    } else {
        lists.iter().flat_map(|l| l.iter().copied()).collect()
    };
    all.sort_unstable();
    all.dedup();
    all
}
