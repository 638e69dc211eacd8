//! The directory a run writes (DIR, or DIR/shard-I-of-N of a sharded run): claiming it for one
//! experiment (`experiment.toml` guard, `chunks/plan.json`), assembling its checkpoint chunks
//! into per-configuration rows, and `timing.json` (what a run did, [`RunStats`]).

use std::path::{Path, PathBuf};

use rayon::prelude::*;

use super::StudyError;
use super::chunks::{Chunk, Failure, chunk_path, chunk_ranges};
use super::results::Plan;
use crate::encounter::Shard;
use crate::io::{Location, atomic_write, sha256_hex, with_path};

/// What a run did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunStats {
    /// Directory written (DIR or DIR/shard-I-of-N).
    pub work_dir: PathBuf,
    /// Chunks computed in this invocation.
    pub chunks_computed: usize,
    /// Chunks reused from an earlier (interrupted) invocation.
    pub chunks_reused: usize,
    /// Encounters of this run (all sets, this shard).
    pub encounters: u64,
    /// Wall time, s.
    pub wall_s: f64,
    /// Start time, UTC.
    pub started_utc: String,
}

/// The work directory of a shard (`DIR/shard-I-of-N`) or DIR itself.
pub fn work_dir(out: &Path, shard: Option<Shard>) -> PathBuf {
    match shard {
        Some(s) => out.join(s.dir_name()),
        None => out.to_path_buf(),
    }
}

/// Creates `dir` or checks it holds this experiment (`experiment.toml` equal), then writes
/// `experiment.toml` and `chunks/plan.json`.
pub fn claim_dir(dir: &Path, toml: &str, plan: &Plan) -> Result<(), StudyError> {
    std::fs::create_dir_all(dir.join("chunks")).map_err(|e| with_path(e, dir))?;
    let exp_file = dir.join("experiment.toml");
    match std::fs::read_to_string(&exp_file) {
        Ok(old) if old == toml => {}
        Ok(old) => {
            return Err(StudyError::Invalid {
                location: Location::file(&exp_file),
                message: format!(
                    "this directory holds a different experiment (sha256 {}; this run is {}): use another --out or remove it",
                    sha256_hex(old.as_bytes()),
                    plan.experiment_sha256
                ),
            });
        }
        Err(_) => {
            let foreign = std::fs::read_dir(dir)
                .map_err(|e| with_path(e, dir))?
                .filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .find(|n| n != "chunks" && !n.starts_with("shard-") && !n.starts_with(".tmp"));
            if let Some(n) = foreign {
                return Err(StudyError::Invalid {
                    location: Location::file(dir),
                    message: format!(
                        "not empty (found `{n}`) and holds no experiment.toml: expected an empty directory or seebeseen results"
                    ),
                });
            }
            atomic_write(&exp_file, toml.as_bytes())?;
        }
    }
    // Temporary files of a killed run (never renamed over a checkpoint) are removed.
    let chunks = dir.join("chunks");
    for e in std::fs::read_dir(&chunks).map_err(|e| with_path(e, &chunks))?.filter_map(Result::ok) {
        let n = e.file_name().to_string_lossy().into_owned();
        if n.starts_with('.') && n.contains(".tmp.") {
            std::fs::remove_file(e.path()).map_err(|err| with_path(err, &e.path()))?;
        }
    }
    let plan_text = serde_json::to_string_pretty(plan).map_err(StudyError::Json)?;
    atomic_write(&dir.join("chunks/plan.json"), plan_text.as_bytes())?;
    Ok(())
}

/// Reads every chunk of the given (work dir, shard) pairs (`None`: the whole set) into
/// per-configuration rows (id order) and the failures (sorted by configuration, then encounter id).
pub fn assemble(
    plan: &Plan,
    shards: &[(PathBuf, Option<Shard>)],
) -> Result<(Vec<Vec<String>>, Vec<Failure>), StudyError> {
    let mut files = Vec::new();
    for (s, set) in plan.sets.iter().enumerate() {
        for (dir, shard) in shards {
            for (lo, hi) in chunk_ranges(Shard::ids_of(*shard, set.count), plan.chunk_encounters) {
                files.push((s, chunk_path(dir, &set.short, lo, hi), lo, hi));
            }
        }
    }
    // Parsing is independent per file; the rows are then concatenated in file order.
    let chunks: Vec<Chunk> = files
        .par_iter()
        .map(|(s, path, lo, hi)| {
            let ks = plan.configs_of(*s);
            let ids: Vec<&str> = ks.iter().map(|&k| plan.configurations[k].id.as_str()).collect();
            Chunk::read(path, &plan.experiment_sha256, &plan.sets[*s].short, *lo, *hi, &ids)?.ok_or_else(|| {
                StudyError::Invalid {
                    location: Location::file(path),
                    message: "checkpoint missing or incomplete: rerun the same command (it resumes)".into(),
                }
            })
        })
        .collect::<Result<_, _>>()?;
    let mut rows: Vec<Vec<String>> = vec![Vec::new(); plan.configurations.len()];
    let mut failures = Vec::new();
    for ((s, ..), chunk) in files.iter().zip(chunks) {
        for (k, (_, r)) in plan.configs_of(*s).into_iter().zip(chunk.rows) {
            rows[k].extend(r);
        }
        failures.extend(chunk.failures);
    }
    let order = |id: &str| plan.configurations.iter().position(|c| c.id == id).unwrap_or(usize::MAX);
    failures.sort_by_key(|(c, e, _)| (order(c), *e));
    Ok((rows, failures))
}

/// Current UTC time as `YYYY-MM-DDTHH:MM:SSZ`.
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // Civil from days (H. Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z", rem / 3600, rem % 3600 / 60, rem % 60)
}

/// `timing.json` (not deterministic).
pub fn write_timing(dir: &Path, stats: &RunStats, threads: usize) -> Result<(), StudyError> {
    let t = serde_json::json!({
        "wall_s": stats.wall_s,
        "threads": threads,
        "encounters": stats.encounters,
        "encounters_per_s": stats.encounters as f64 / stats.wall_s.max(1e-9),
        "started_utc": stats.started_utc,
        "chunks_computed": stats.chunks_computed,
        "chunks_reused": stats.chunks_reused,
    });
    let text = serde_json::to_string_pretty(&t).map_err(StudyError::Json)?;
    atomic_write(&dir.join("timing.json"), format!("{text}\n").as_bytes())?;
    Ok(())
}
