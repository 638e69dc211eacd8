//! `seebeseen sweep EXPERIMENT.toml --out DIR [--shard I/N] [--threads T] [--no-report] [--quiet]
//! [--encounters-per-set N]`:
//! runs (or resumes) an experiment into a results directory (docs/study.md, "Results directory";
//! sharding: docs/cluster.md, "The contract").

use std::path::{Path, PathBuf};

use anyhow::Context;
use seebeseen::encounter::Shard;
use seebeseen::study::{Experiment, prepare};

/// Arguments of `seebeseen sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Experiment file (TOML, docs/study.md), e.g. configs/study.toml.
    #[arg(value_name = "EXPERIMENT.toml")]
    experiment: PathBuf,
    /// Results directory (created; rerunning the same command resumes).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Run only shard I of N (0-based, 0 ≤ I < N) into DIR/shard-I-of-N; default from
    /// SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT when both are set. Combine with `seebeseen merge DIR`.
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// Worker threads (0 = all cores). Results do not depend on it.
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Do not write the report after an unsharded run.
    #[arg(long)]
    no_report: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Encounters per set, replacing every set's `count` (a first look at a large experiment).
    #[arg(long, value_name = "N")]
    encounters_per_set: Option<u64>,
}

/// Parses `--shard I/N` (0-based, [`Shard::parse`]); shared by `sweep`, `study` and
/// `encounters generate`, so all three give the same message.
pub fn parse_shard(s: &str) -> anyhow::Result<Shard> {
    Shard::parse(s).map_err(|e| anyhow::anyhow!("--shard {e}"))
}

/// `--shard`, else the Slurm array variables when both are set.
pub fn shard_or_slurm(arg: Option<&str>) -> anyhow::Result<Option<Shard>> {
    if let Some(s) = arg {
        return parse_shard(s).map(Some);
    }
    match (std::env::var("SLURM_ARRAY_TASK_ID"), std::env::var("SLURM_ARRAY_TASK_COUNT")) {
        (Ok(i), Ok(n)) => {
            parse_shard(&format!("{i}/{n}")).map(Some).context("from SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT")
        }
        _ => Ok(None),
    }
}

/// Writes the report of a finished results directory (`seebeseen report DIR`).
pub fn report(dir: &Path) -> anyhow::Result<()> {
    let files =
        seebeseen::report::write_report(dir).with_context(|| format!("writing the report of {}", dir.display()))?;
    for note in &files.notes {
        eprintln!("seebeseen: note: {note}");
    }
    eprintln!("seebeseen: report {} ({} figures)", files.html.display(), files.figures.len());
    Ok(())
}

/// Runs a validated experiment (shared by `sweep` and `study`).
pub fn execute(
    exp: &Experiment,
    exp_path: &Path,
    out: &Path,
    shard: Option<Shard>,
    threads: usize,
    no_report: bool,
    quiet: bool,
) -> anyhow::Result<()> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
    let prepared = prepare(exp, exp_path)?;
    let total = prepared.encounters(shard);
    let bar = if quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(total) };
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{bar:40} {pos}/{len} encounters × configurations of their set, {per_sec}, eta {eta}",
    ) {
        bar.set_style(style);
    }
    let stats = pool.install(|| prepared.run(out, shard, &|n| bar.inc(n)))?;
    bar.finish_and_clear();
    eprintln!(
        "seebeseen: {} configurations, {} encounters in {:.1} s ({} chunks computed, {} reused) → {}",
        prepared.configurations().len(),
        stats.encounters,
        stats.wall_s,
        stats.chunks_computed,
        stats.chunks_reused,
        stats.work_dir.display()
    );
    match shard {
        Some(s) => {
            eprintln!("seebeseen: shard done; after all {} shards run `seebeseen merge {}`", s.count(), out.display())
        }
        None if !no_report => report(out)?,
        None => {}
    }
    Ok(())
}

/// Runs `seebeseen sweep`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut exp = Experiment::read(&args.experiment)?;
    match args.encounters_per_set {
        Some(0) => anyhow::bail!("--encounters-per-set 0: expected at least 1 encounter per set"),
        Some(n) => exp.encounter_sets.iter_mut().for_each(|s| s.count = n),
        None => {}
    }
    let shard = shard_or_slurm(args.shard.as_deref())?;
    execute(&exp, &args.experiment, &args.out, shard, args.threads, args.no_report, args.quiet)
}
