//! Encounter generation: MIT LL encounter models, importance-sampled pairing, encounter files.
//!
//! Data flow (spec `encounters.md`):
//! 1. [`EncounterModel::read`] parses an em-model-manned-bayes text model (§1.1).
//! 2. [`BayesSampler`] draws one aircraft: initial network with presets G = 1, A = 4 and prior 0
//!    (§1.3), the 1 s dynamic network ([`DbnSemantics::Markov`] by default,
//!    [`DbnSemantics::HeadCompat`] for v1.4+ behaviour, §1.4), within-bin resampling (§1.5),
//!    dediscretisation (§1.6) and conversion to initial conditions + a 1 Hz control script (§1.7).
//!    [`SyntheticModel`] is the built-in, file-free alternative (labelled synthetic);
//!    [`DroneModel`] the built-in drone trajectory model (`model = "drone"`).
//! 3. [`generate_one`] pairs two aircraft (§3): both flown with [`crate::dynamics::PointMass::em_core`]
//!    at 10 Hz, VMD acceptance, flux-weighted heading, HMD proposal, CPA placement and rigid
//!    transform, weight `w = vrelnorm·hmd_weight·vmd_weight` ([`EllipticArgument::Exact`] by
//!    default, [`EllipticArgument::Compat`] for the tool's E(m = k)), then the checks: R(0) ≥ the
//!    configured minimum (3.5 nmi, enforced explicitly — the tool never enforces it, §3.7 item 2),
//!    HMD/VMD mismatch, filters, TCA (seconds semantics; [`TcaCheck::IndexCompat`] for the tool's).
//! 4. [`Generator`] runs ids in parallel; streams are keyed by (seed, id, purpose, trial).
//!    [`Shard`] (0-based `I/N`) selects a contiguous id range; shared with `study`.
//! 5. [`write_jsonl`] / [`read_encounter_file`] store and load encounter files; [`read_scripted`]
//!    reads DEGAS scripted encounters.
//! 6. [`fetch_models`] downloads the model files at a pinned commit (sha256-verified);
//!    the study's two model files are also embedded in the binary ([`EMBEDDED_MODELS`]), the
//!    last place a configured model is looked for.
mod aircraft;
mod bayes;
mod config;
mod drone;
mod embedded;
mod fetch;
mod filter;
mod format;
mod generate;
mod model_file;
mod pairing;
mod resolve;
mod sample;
mod screen;
mod shard;
mod stats;
mod synthetic;
mod weight;

pub use aircraft::AircraftModel;
pub use bayes::{BayesSampler, DbnSemantics, ZeroColumnPolicy, quantize_alt_500_ft};
pub use config::{AircraftConfig, ConfigError, EncounterConfig, SYNTHETIC};
pub use drone::{DRONE, DRONE_PROVENANCE, DroneError, DroneModel, hover_speed_ftps};
pub use embedded::{EMBEDDED_MODELS, embedded_label, embedded_model};
pub use fetch::{
    FetchError, FetchStatus, MODEL_ASSETS, MODEL_COMMIT, MODEL_REPO, ModelAsset, default_base_url, fetch_models,
};
pub use filter::{AircraftFilter, FilterMode};
pub use format::*;
pub use generate::Generator;
pub use model_file::{CountTable, EncounterModel, ModelFileError, Network};
pub use pairing::{
    PURPOSE_INT, PURPOSE_OWN, PURPOSE_PAIR, PairingConfig, PairingError, Rejections, TcaCheck, Workspace, generate_one,
};
pub use sample::{AircraftSample, SampleError, u01_open};
pub use screen::{
    ScriptScreen, VMD_SCREEN_FACTOR, VMD_SCREEN_MIN_SPEED_FTPS, VMD_SCREEN_SLACK_FT, VmdScreen, screen_script,
    vmd_surely_outside,
};
pub use shard::{SHARD_EXPECTED, Shard, ShardError};
pub use stats::{Histogram, Stats};
pub use synthetic::SyntheticModel;
pub use weight::{Bins, EllipticArgument, elliptic_e, hmd_weight, vrelnorm_ftps};
