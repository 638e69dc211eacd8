//! `seebeseen merge DIR`: combines `DIR/shard-I-of-N/` (all N present, one experiment) into the
//! results files of DIR, recomputing every ratio from the per-encounter rows, so the merged
//! files equal an unsharded run's byte for byte.

use std::path::{Path, PathBuf};

use super::StudyError;
use super::results::{Plan, write_results};
use super::workdir::{RunStats, assemble, utc_now, write_timing};
use crate::encounter::Shard;
use crate::io::{Location, atomic_write, with_path};

/// What a merge found.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeStats {
    /// Number of shards N.
    pub shards: u64,
    /// Configurations written.
    pub configurations: usize,
    /// Failure rows.
    pub failures: usize,
}

fn invalid(path: &Path, message: String) -> StudyError {
    StudyError::Invalid { location: Location::file(path), message }
}

/// Finds the shard directories `shard-I-of-N` of `dir`: (N, dirs by I).
fn shard_dirs(dir: &Path) -> Result<(u64, Vec<PathBuf>), StudyError> {
    let mut found: Vec<(u64, u64, PathBuf)> = Vec::new();
    for e in std::fs::read_dir(dir).map_err(|e| with_path(e, dir))? {
        let e = e.map_err(|e| with_path(e, dir))?;
        let name = e.file_name().to_string_lossy().into_owned();
        let Some(s) = Shard::from_dir_name(&name) else { continue };
        found.push((s.count(), s.index(), e.path()));
    }
    let Some(&(n, _, _)) = found.first() else {
        return Err(invalid(
            dir,
            "no shard-I-of-N directories (expected the --out of `seebeseen sweep --shard`)".into(),
        ));
    };
    if let Some((m, _, p)) = found.iter().find(|(m, _, _)| *m != n) {
        return Err(invalid(p, format!("shard count {m} differs from {n} of the other shards")));
    }
    let mut dirs = Vec::new();
    for i in 0..n {
        match found.iter().find(|(_, j, _)| *j == i) {
            Some((_, _, p)) => dirs.push(p.clone()),
            None => {
                let missing = Shard::new(i, n).map_or_else(|_| format!("shard-{i}-of-{n}"), Shard::dir_name);
                return Err(invalid(
                    &dir.join(missing),
                    format!("missing (expected all {n} shards 0..{}; run that shard first)", n - 1),
                ));
            }
        }
    }
    Ok((n, dirs))
}

/// Merges the shards of `dir` into `dir`.
pub fn merge(dir: &Path) -> Result<MergeStats, StudyError> {
    let start = std::time::Instant::now();
    let started_utc = utc_now();
    let (n, dirs) = shard_dirs(dir)?;
    let read = |p: PathBuf| std::fs::read_to_string(&p).map_err(|e| invalid(&p, format!("cannot read: {e}")));
    let toml = read(dirs[0].join("experiment.toml"))?;
    let plan_text = read(dirs[0].join("chunks/plan.json"))?;
    for d in &dirs[1..] {
        if read(d.join("experiment.toml"))? != toml {
            return Err(invalid(&d.join("experiment.toml"), format!("differs from {}", dirs[0].display())));
        }
        if read(d.join("chunks/plan.json"))? != plan_text {
            return Err(invalid(
                &d.join("chunks/plan.json"),
                format!("differs from {} (other model files or area tables?)", dirs[0].display()),
            ));
        }
    }
    let plan: Plan = serde_json::from_str(&plan_text)
        .map_err(|e| invalid(&dirs[0].join("chunks/plan.json"), format!("malformed: {e}")))?;
    let exp_file = dir.join("experiment.toml");
    if let Ok(old) = std::fs::read_to_string(&exp_file) {
        if old != toml {
            return Err(invalid(&exp_file, "holds a different experiment than the shards".into()));
        }
    }
    let shards: Vec<(PathBuf, Option<Shard>)> =
        dirs.iter().cloned().zip((0..n).map(|i| Shard::new(i, n).ok())).collect();
    let (rows, failures) = assemble(&plan, &shards)?;
    atomic_write(&exp_file, toml.as_bytes())?;
    let total: u64 = plan.sets.iter().map(|s| s.count).sum();
    let f = write_results(dir, &plan, &rows, &failures, total)?;
    let stats = RunStats {
        work_dir: dir.to_path_buf(),
        chunks_computed: 0,
        chunks_reused: 0,
        encounters: total,
        wall_s: start.elapsed().as_secs_f64(),
        started_utc,
    };
    write_timing(dir, &stats, rayon::current_num_threads())?;
    Ok(MergeStats { shards: n, configurations: plan.configurations.len(), failures: f })
}
