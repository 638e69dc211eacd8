//! The encounter-major runner: per set and chunk, every encounter is generated from (seed, id)
//! (so a shard generates only its own ids), flown ONCE nominal, then once mitigated per
//! configuration of its set; rayon over encounters (results independent of the thread count).
//! Chunks are written atomically and reused on a rerun; an unsharded run then assembles the
//! results directory, a sharded run stops after its chunks (`seebeseen merge` assembles).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Instant;

use super::StudyError;
use super::chunks::{Chunk, chunk_path, chunk_ranges};
use super::experiment::Experiment;
use super::experiment::SetSpec;
use super::grid::{Configuration, expand};
use super::results::{Plan, SetPlan, encounter_row, write_results};
use super::rows::to_line;
use super::scenario::{Scenario, daa_config, drone_equipment};
use super::sets::{ResolvedSet, resolve_set};
use super::sources::AreaSources;
use super::workdir::{RunStats, assemble, claim_dir, utc_now, work_dir, write_timing};
use crate::encounter::{Shard, Workspace};
use crate::io::{Location, atomic_write, sha256_hex, with_path};
use crate::metrics::WellClearThresholds;
use crate::sim::{Role, SimConfig, SimEncounter};
use crate::sweep::{run_mitigated, run_nominal};

/// A set's roles: its `roles` key, else `daa` for an aircraft flying the drone model and
/// `pilot` for the others.
fn set_roles(spec: &SetSpec, resolved: &ResolvedSet) -> [Role; 2] {
    spec.roles.unwrap_or_else(|| [0, 1].map(|i| if resolved.flies_drone(i) { Role::Daa } else { Role::Pilot }))
}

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

/// Resolves files (encounter models, area tables, DAIDALUS config) and the grid; fails before
/// any work when something is missing. `exp_path` locates relative paths and names messages.
pub fn prepare(experiment: &Experiment, exp_path: &Path) -> Result<Prepared, StudyError> {
    let base = exp_path.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let toml = experiment.to_toml()?;
    let hash = sha256_hex(toml.as_bytes());
    let sets: Vec<ResolvedSet> =
        experiment.encounter_sets.iter().map(|s| resolve_set(s, exp_path, &base)).collect::<Result<_, _>>()?;
    let airframes: Vec<[String; 2]> = sets.iter().map(|s| s.airframes.clone()).collect();
    let roles: Vec<[Role; 2]> =
        experiment.encounter_sets.iter().zip(&sets).map(|(spec, r)| set_roles(spec, r)).collect();
    let configurations = expand(experiment, &airframes, &roles);
    let (daa, daa_label) = daa_config(experiment, &base)?;
    let (drone, drone_label) = drone_equipment(experiment, &base)?;
    let mut areas = AreaSources::load(experiment, &configurations, &base)?;
    let mut sims = Vec::with_capacity(configurations.len());
    for c in &configurations {
        let own = areas.lookup(&c.area_source, &c.ownship)?;
        let int = areas.lookup(&c.area_source, &c.intruder)?;
        sims.push(
            Scenario::of_with_drone(c, experiment.seed, &drone)
                .sim_config(daa.clone(), own, int)
                .map_err(|source| StudyError::Configuration { id: c.id.clone(), source })?,
        );
    }
    // The nominal run does not depend on the configuration (docs/simulation.md, "Nominal sharing"):
    // fly it once per encounter with the shared dynamics and DAIDALUS configuration.
    let mut nominal = SimConfig::degas_integration_test(daa);
    nominal.seed = experiment.seed;
    nominal.drone = Some(Arc::new(drone));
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
        airframe_tables: areas.origins(),
        daa_config: daa_label,
        drone_daa_config: configurations.iter().any(Configuration::has_daa).then_some(drone_label),
        configurations,
    };
    Ok(Prepared { experiment: experiment.clone(), toml, plan, sets, sims, nominal })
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
                run_mitigated(&self.sims[k], &enc, &nominal, th).map_err(|e| format!("mitigated run: {e}")).and_then(
                    |m| to_line(&encounter_row(id, rec.weight, &nominal.outcome, &m)).map_err(|e| format!("row: {e}")),
                )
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
