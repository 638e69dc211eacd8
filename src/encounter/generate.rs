//! Parallel, deterministic generation of an encounter set: encounter `id` is a function of
//! (seed, id, config) only, so any count, thread count or shard split gives identical records.

use rayon::prelude::*;

use super::aircraft::AircraftModel;
use super::format::{EncounterRecord, FORMAT_NAME, FORMAT_VERSION, FileHeader, ModelProvenance};
use super::pairing::{PairingConfig, PairingError, Rejections, Workspace, generate_one};
use super::shard::Shard;

/// A resolved encounter-set generator (see [`super::EncounterConfig::resolve`]).
#[derive(Debug, Clone)]
pub struct Generator {
    name: String,
    pairing: PairingConfig,
    models: [AircraftModel; 2],
    classes: [String; 2],
    provenance: Vec<ModelProvenance>,
    config_echo: serde_json::Value,
}

impl Generator {
    /// Assembles a generator (normally via `EncounterConfig::resolve`).
    pub fn new(
        name: String,
        pairing: PairingConfig,
        models: [AircraftModel; 2],
        classes: [String; 2],
        provenance: Vec<ModelProvenance>,
        config_echo: serde_json::Value,
    ) -> Self {
        Self { name, pairing, models, classes, provenance, config_echo }
    }

    /// The pairing parameters.
    pub fn pairing(&self) -> &PairingConfig {
        &self.pairing
    }

    /// True when any role uses the synthetic model.
    pub fn is_synthetic(&self) -> bool {
        self.models.iter().any(AircraftModel::is_synthetic)
    }

    /// True when aircraft `aircraft` (0 = ownship, 1 = intruder) flies the drone model.
    pub fn flies_drone(&self, aircraft: usize) -> bool {
        self.models.get(aircraft).is_some_and(AircraftModel::is_drone)
    }

    /// The models (ownship, intruder).
    pub fn models(&self) -> &[AircraftModel; 2] {
        &self.models
    }

    /// File header for a run (`shard`: the 0-based shard this file holds, if any).
    pub fn header(&self, seed: u64, count: u64, shard: Option<Shard>) -> FileHeader {
        FileHeader {
            format: FORMAT_NAME.into(),
            version: FORMAT_VERSION,
            synthetic: self.is_synthetic(),
            set_name: self.name.clone(),
            seed,
            count,
            shard,
            models: self.provenance.clone(),
            config: self.config_echo.clone(),
            generator: format!("seebeseen {}", env!("CARGO_PKG_VERSION")),
        }
    }

    /// Encounter `id` of run `seed`.
    pub fn one(&self, seed: u64, id: u64, ws: &mut Workspace) -> Result<(EncounterRecord, Rejections), PairingError> {
        let m = [&self.models[0], &self.models[1]];
        let c = [self.classes[0].as_str(), self.classes[1].as_str()];
        generate_one(&self.pairing, m, c, seed, id, ws).map(|a| (a.record, a.rejections))
    }

    /// Encounters `ids` in parallel (rayon's current pool), in id order; `progress` is called
    /// once per finished encounter. Stops at the first error.
    pub fn generate(
        &self,
        seed: u64,
        ids: std::ops::RangeInclusive<u64>,
        progress: &(dyn Fn() + Sync),
    ) -> Result<(Vec<EncounterRecord>, Rejections), PairingError> {
        let out: Vec<(EncounterRecord, Rejections)> = ids
            .into_par_iter()
            .map_init(Workspace::default, |ws, id| {
                let r = self.one(seed, id, ws);
                progress();
                r
            })
            .collect::<Result<_, _>>()?;
        let mut total = Rejections::default();
        let records = out
            .into_iter()
            .map(|(r, j)| {
                total.add(&j);
                r
            })
            .collect();
        Ok((records, total))
    }
}
