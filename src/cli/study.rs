//! `seebeseen study [--quick] [--model-dir DIR] [--area-tables DIR] [--encounters-per-set N]
//! --out DIR [--threads T] [--shard I/N]`: the embedded `configs/study.toml` (64 configurations)
//! run as `seebeseen sweep`, then the report (docs/study.md).

use std::path::{Path, PathBuf};

use anyhow::bail;
use seebeseen::study::experiment::BUILTIN_AREA_SOURCE;
use seebeseen::study::{AreaSourceSpec, Experiment, GeneratorKind, QUICK_ENCOUNTERS_PER_SET, STUDY_TOML};

/// Arguments of `seebeseen study`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The quick preset: the same grid with 200 encounters per set (a first look in ≤ 2 min).
    #[arg(long)]
    quick: bool,
    /// MIT LL em-model-manned-bayes model directory: both sets use the real encounter models.
    #[arg(long, value_name = "DIR")]
    model_dir: Option<PathBuf>,
    /// A second area-table source (DEGAS-format directory, CSV or areas.bin): every
    /// configuration is run with the built-in tables and with these (area_source column).
    #[arg(long, value_name = "DIR")]
    area_tables: Option<PathBuf>,
    /// Encounters per set (default 10000; 200 with --quick).
    #[arg(long, value_name = "N")]
    encounters_per_set: Option<u64>,
    /// DAIDALUS configuration file (default: built in).
    #[arg(long, value_name = "FILE.conf")]
    daa_config: Option<PathBuf>,
    /// Results directory.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Worker threads (0 = all cores).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Shard I/N (0-based), as for `seebeseen sweep`.
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// Do not write the report.
    #[arg(long)]
    no_report: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

fn absolute(p: &Path) -> anyhow::Result<String> {
    Ok(std::path::absolute(p)?.to_string_lossy().into_owned())
}

/// The embedded experiment with the command-line overrides applied.
fn experiment(args: &Args) -> anyhow::Result<Experiment> {
    let embedded = Path::new("<embedded configs/study.toml>");
    let mut exp = Experiment::parse(STUDY_TOML, embedded)?;
    let count = match (args.encounters_per_set, args.quick) {
        (Some(0), _) => bail!("--encounters-per-set 0: expected at least 1 encounter per set"),
        (Some(n), _) => Some(n),
        (None, true) => Some(QUICK_ENCOUNTERS_PER_SET),
        (None, false) => None,
    };
    for s in &mut exp.encounter_sets {
        if let Some(n) = count {
            s.count = n;
        }
        if let Some(d) = &args.model_dir {
            s.generator = GeneratorKind::MitLl;
            s.model_dir = Some(absolute(d)?);
        }
    }
    if let Some(d) = &args.daa_config {
        exp.daa_config = Some(absolute(d)?);
    }
    if let Some(t) = &args.area_tables {
        let name = if t.to_string_lossy().contains("degas") { "degas" } else { "custom" };
        exp.area_sources.push(AreaSourceSpec { name: name.into(), path: absolute(t)? });
        exp.fixed.area_source = None;
        exp.axes.area_source = Some(vec![BUILTIN_AREA_SOURCE.into(), name.into()]);
    }
    exp.validate(STUDY_TOML, embedded)?;
    Ok(exp)
}

/// Runs `seebeseen study`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let exp = experiment(&args)?;
    let shard = super::sweep::shard_or_slurm(args.shard.as_deref())?;
    // Relative paths of the embedded experiment resolve against the working directory.
    super::sweep::execute(&exp, Path::new("./study.toml"), &args.out, shard, args.threads, args.no_report, args.quiet)
}
