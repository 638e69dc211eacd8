//! The encounter-major runner: per set and chunk, every encounter is generated from (seed, id)
//! (so a shard generates only its own ids), flown ONCE nominal, then once mitigated per
//! configuration of its set; rayon over encounters (results independent of the thread count).
//! Chunks are written atomically and reused on a rerun; an unsharded run then assembles the
//! results directory, a sharded run stops after its chunks (`seebeseen merge` assembles).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::Instant;

use rayon::prelude::*;

use super::StudyError;
use super::chunks::{Chunk, Failure, chunk_path, chunk_ranges};
use super::experiment::Experiment;
use super::grid::{Configuration, expand};
use super::results::{Plan, SetPlan, encounter_row, write_results};
use super::rows::to_line;
use super::scenario::{AreaSources, ResolvedSet, Scenario, daa_config, resolve_set};
use crate::encounter::{Shard, Workspace};
use crate::io::{Location, atomic_write, sha256_hex, with_path};
use crate::metrics::WellClearThresholds;
use crate::sim::{SimConfig, SimEncounter};
use crate::sweep::{run_mitigated, run_nominal};

/// One encounter's rows (or failure reasons), one per configuration of its set.
type EncounterResults = Vec<Result<String, String>>;

/// A chunk still to compute: encounters lo..=hi of set `set`, rows for configurations `configs`.
#[derive(Debug)]
struct PendingChunk {
    set: usize,
    configs: Vec<usize>,
    lo: u64,
    hi: u64,
    path: PathBuf,
}

/// An experiment with every file loaded and every check passed: ready to run.
#[derive(Debug)]
pub struct Prepared {
    /// The experiment.
    pub experiment: Experiment,
    /// Normalised TOML (`experiment.toml`).
    pub toml: String,
    /// The plan (hash, sets, sources, grid).
    pub plan: Plan,
    sets: Vec<ResolvedSet>,
    sims: Vec<SimConfig>,
    nominal: SimConfig,
}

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

/// Resolves files (encounter models, area tables, DAIDALUS config) and the grid; fails before
/// any work when something is missing. `exp_path` locates relative paths and names messages.
pub fn prepare(experiment: &Experiment, exp_path: &Path) -> Result<Prepared, StudyError> {
    let base = exp_path.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let toml = experiment.to_toml()?;
    let hash = sha256_hex(toml.as_bytes());
    let sets: Vec<ResolvedSet> =
        experiment.encounter_sets.iter().map(|s| resolve_set(s, exp_path, &base)).collect::<Result<_, _>>()?;
    let airframes: Vec<[String; 2]> = sets.iter().map(|s| s.airframes.clone()).collect();
    let configurations = expand(experiment, &airframes);
    let (daa, daa_label) = daa_config(experiment, &base)?;
    let mut areas = AreaSources::load(experiment, &configurations, &base)?;
    let mut sims = Vec::with_capacity(configurations.len());
    for c in &configurations {
        let own = areas.lookup(&c.area_source, &c.ownship)?;
        let int = areas.lookup(&c.area_source, &c.intruder)?;
        sims.push(
            Scenario::of(c, experiment.seed)
                .sim_config(daa.clone(), own, int)
                .map_err(|e| StudyError::Setup(format!("configuration {}: {e}", c.id)))?,
        );
    }
    // The nominal run does not depend on the configuration (docs/simulation.md, "Nominal sharing"):
    // fly it once per encounter with the shared dynamics and DAIDALUS configuration.
    let mut nominal = SimConfig::degas_integration_test(daa);
    nominal.seed = experiment.seed;
    let plan = Plan {
        experiment_sha256: hash,
        seed: experiment.seed,
        bootstrap_resamples: experiment.bootstrap_resamples,
        chunk_encounters: experiment.chunk_encounters,
        sets: experiment
            .encounter_sets
            .iter()
            .zip(&sets)
            .enumerate()
            .map(|(i, (spec, r))| SetPlan {
                name: spec.name.clone(),
                short: experiment.short(i).to_string(),
                source: r.source.to_string(),
                model_files: r.model_files.clone(),
                embedded_models: r.embedded_models.clone(),
                count: spec.count,
                config_sha256: r.config_sha256.clone(),
            })
            .collect(),
        area_sources: areas.labels(),
        daa_config: daa_label,
        configurations,
    };
    Ok(Prepared { experiment: experiment.clone(), toml, plan, sets, sims, nominal })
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

impl Prepared {
    /// Encounters this shard runs (all sets).
    pub fn encounters(&self, shard: Option<Shard>) -> u64 {
        self.plan.sets.iter().map(|s| Shard::ids_of(shard, s.count).count() as u64).sum()
    }

    /// The grid.
    pub fn configurations(&self) -> &[Configuration] {
        &self.plan.configurations
    }

    /// One encounter: rows (or failure reasons) for every configuration `ks` of set `s`.
    fn encounter(&self, s: usize, ks: &[usize], id: u64, ws: &mut Workspace) -> EncounterResults {
        let fail_all = |m: String| vec![Err(m); ks.len()];
        let rec = match self.sets[s].generator.one(self.plan.seed, id, ws) {
            Ok((r, _)) => r,
            Err(e) => return fail_all(format!("encounter generation: {e}")),
        };
        if !(rec.weight.is_finite() && rec.weight >= 0.0) {
            return fail_all(format!("weight {} (expected finite ≥ 0)", rec.weight));
        }
        let enc = match SimEncounter::from_record(&rec) {
            Ok(e) => e,
            Err(e) => return fail_all(e.to_string()),
        };
        let th = WellClearThresholds::DEFAULT;
        let nominal = match run_nominal(&self.nominal, &enc, th) {
            Ok(r) => r,
            Err(e) => return fail_all(format!("nominal run: {e}")),
        };
        ks.iter()
            .map(|&k| {
                run_mitigated(&self.sims[k], &enc, &nominal, th)
                    .map_err(|e| format!("mitigated run: {e}"))
                    .and_then(|m| to_line(&encounter_row(id, rec.weight, &nominal.outcome, &m)))
            })
            .collect()
    }

    /// The chunk file content from the per-encounter results `per` (ids lo..=hi in order).
    fn chunk_of(&self, ks: &[usize], lo: u64, per: Vec<EncounterResults>) -> Chunk {
        let mut chunk = Chunk {
            rows: ks.iter().map(|&k| (self.plan.configurations[k].id.clone(), Vec::new())).collect(),
            failures: Vec::new(),
        };
        for (id, results) in (lo..).zip(per) {
            for (j, r) in results.into_iter().enumerate() {
                match r {
                    Ok(row) => chunk.rows[j].1.push(row),
                    Err(m) => chunk.failures.push((chunk.rows[j].0.clone(), id, m)),
                }
            }
        }
        chunk
    }

    /// Computes the `pending` chunks and writes each file as soon as its last encounter is done.
    /// One worker per pool thread takes the next encounter id in (chunk, id) order from a shared
    /// counter, so no thread idles at a chunk boundary while another finishes the chunk's last
    /// encounters, and chunks still complete roughly in order (a killed run loses little).
    /// Results depend only on the encounter id, never on which worker ran it.
    fn compute_chunks(&self, pending: &[PendingChunk], progress: &(dyn Fn(u64) + Sync)) -> Result<(), StudyError> {
        let work: Vec<(usize, u64)> =
            pending.iter().enumerate().flat_map(|(c, p)| (p.lo..=p.hi).map(move |id| (c, id))).collect();
        // Per chunk: the results so far (by id − lo) and how many are still missing.
        let slots: Vec<Mutex<(Vec<Option<EncounterResults>>, usize)>> = pending
            .iter()
            .map(|p| {
                let n = (p.hi - p.lo + 1) as usize;
                Mutex::new((vec![None; n], n))
            })
            .collect();
        let next = AtomicUsize::new(0);
        let error: Mutex<Option<StudyError>> = Mutex::new(None);
        let worker = || {
            let mut ws = Workspace::default();
            loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some(&(c, id)) = work.get(k) else { break };
                let p = &pending[c];
                let r = self.encounter(p.set, &p.configs, id, &mut ws);
                progress(1);
                let mut slot = slots[c].lock().unwrap_or_else(PoisonError::into_inner);
                let (results, missing) = &mut *slot;
                results[(id - p.lo) as usize] = Some(r);
                *missing -= 1;
                if *missing > 0 {
                    continue;
                }
                let per: Vec<_> = std::mem::take(results).into_iter().flatten().collect();
                drop(slot);
                let text = self.chunk_of(&p.configs, p.lo, per).to_text(
                    &self.plan.experiment_sha256,
                    &self.plan.sets[p.set].short,
                    p.lo,
                    p.hi,
                );
                if let Err(e) = atomic_write(&p.path, text.as_bytes()) {
                    error.lock().unwrap_or_else(PoisonError::into_inner).get_or_insert(e.into());
                    next.store(work.len(), Ordering::Relaxed);
                }
            }
        };
        rayon::scope(|scope| {
            for _ in 0..rayon::current_num_threads() {
                scope.spawn(|_| worker());
            }
        });
        match error.into_inner().unwrap_or_else(PoisonError::into_inner) {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Runs (or resumes) this shard's chunks into [`work_dir`]; an unsharded run then writes the
    /// results files. `progress(n)` is called as encounters finish (reused chunks at once).
    pub fn run(
        &self,
        out: &Path,
        shard: Option<Shard>,
        progress: &(dyn Fn(u64) + Sync),
    ) -> Result<RunStats, StudyError> {
        let start = Instant::now();
        let started_utc = utc_now();
        let dir = work_dir(out, shard);
        if shard.is_some() {
            std::fs::create_dir_all(out).map_err(|e| with_path(e, out))?;
            if let Ok(old) = std::fs::read_to_string(out.join("experiment.toml")) {
                if old != self.toml {
                    return Err(StudyError::Invalid {
                        location: Location::file(out.join("experiment.toml")),
                        message: "this directory holds a different experiment: use another --out or remove it".into(),
                    });
                }
            }
        }
        claim_dir(&dir, &self.toml, &self.plan)?;
        let mut reused = 0;
        let mut pending = Vec::new();
        for (s, set) in self.plan.sets.iter().enumerate() {
            let configs = self.plan.configs_of(s);
            let ids: Vec<&str> = configs.iter().map(|&k| self.plan.configurations[k].id.as_str()).collect();
            for (lo, hi) in chunk_ranges(Shard::ids_of(shard, set.count), self.plan.chunk_encounters) {
                let path = chunk_path(&dir, &set.short, lo, hi);
                if Chunk::read(&path, &self.plan.experiment_sha256, &set.short, lo, hi, &ids)?.is_some() {
                    reused += 1;
                    progress(hi - lo + 1);
                } else {
                    pending.push(PendingChunk { set: s, configs: configs.clone(), lo, hi, path });
                }
            }
        }
        self.compute_chunks(&pending, progress)?;
        let computed = pending.len();
        if shard.is_none() {
            let (rows, failures) = assemble(&self.plan, &[(dir.clone(), None)])?;
            write_results(&dir, &self.plan, &rows, &failures, self.encounters(None))?;
        }
        let stats = RunStats {
            work_dir: dir,
            chunks_computed: computed,
            chunks_reused: reused,
            encounters: self.encounters(shard),
            wall_s: start.elapsed().as_secs_f64(),
            started_utc,
        };
        write_timing(&stats.work_dir, &stats, rayon::current_num_threads())?;
        Ok(stats)
    }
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
