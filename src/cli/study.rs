//! `seebeseen study [--quick] [--synthetic | --model-dir DIR] [--area-source NAME,...]
//! [--area-tables DIR [--area-tables-only]] [--encounters-per-set N] --out DIR [--threads T]
//! [--shard I/N]`: the
//! embedded `configs/study.toml` (64 configurations; both sets from the MIT LL models embedded
//! in the binary) run as `seebeseen sweep`, then the report (docs/study.md).

use std::path::{Path, PathBuf};

use anyhow::bail;
use seebeseen::study::experiment::{AreaBase, BUILTIN_AREA_SOURCE, DEGAS_AREA_SOURCE};
use seebeseen::study::{AreaSourceSpec, Experiment, GeneratorKind, QUICK_ENCOUNTERS_PER_SET, STUDY_TOML};

/// Arguments of `seebeseen study`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The quick preset: the same grid with 200 encounters per set (a first look in ≤ 2 min).
    #[arg(long)]
    quick: bool,
    /// Both sets from the built-in synthetic aircraft model on the study's geometry (labelled
    /// synthetic) instead of the MIT LL encounter models.
    #[arg(long, conflicts_with = "model_dir")]
    synthetic: bool,
    /// Read the MIT LL em-model-manned-bayes model files from DIR instead of the copies
    /// embedded in the binary (the sha256 pins are checked either way).
    #[arg(long, value_name = "DIR")]
    model_dir: Option<PathBuf>,
    /// Area-table sources to run, comma-separated: `seebeseen` (ours) and `degas` (the DEGAS
    /// tables), both built in. Two or more become an axis (area_source column). Default: seebeseen.
    #[arg(long, value_name = "NAME,...", value_delimiter = ',', value_parser = ["seebeseen", "degas"])]
    area_source: Vec<String>,
    /// One more area-table source (DEGAS-format directory, CSV or areas.bin), run beside the
    /// --area-source ones; named `degas` when the path contains "degas" (a whole DEGAS table
    /// set replacing the built-in one), else `custom`, layered over the built-in seebeseen
    /// tables (its types override ours, every other type is ours; manifest `airframe_tables`
    /// says which).
    #[arg(long, value_name = "DIR")]
    area_tables: Option<PathBuf>,
    /// Use only the --area-tables tables for its source, not layered over a built-in set.
    #[arg(long, requires = "area_tables")]
    area_tables_only: bool,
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
    if let Some(d) = &args.model_dir {
        if !d.exists() {
            bail!("--model-dir {}: no such directory (expected the em-model-manned-bayes model folder)", d.display());
        }
    }
    for s in &mut exp.encounter_sets {
        if let Some(n) = count {
            s.count = n;
        }
        if args.synthetic {
            s.generator = GeneratorKind::Synthetic;
            s.model_dir = None;
        }
        if let Some(d) = &args.model_dir {
            s.generator = GeneratorKind::MitLl;
            s.model_dir = Some(absolute(d)?);
        }
    }
    if let Some(d) = &args.daa_config {
        exp.daa_config = Some(absolute(d)?);
    }
    let mut sources: Vec<String> = args.area_source.clone();
    if let Some(t) = &args.area_tables {
        let name = if t.to_string_lossy().contains("degas") { DEGAS_AREA_SOURCE } else { "custom" };
        let over = args.area_tables_only.then_some(AreaBase::PathOnly);
        exp.area_sources.push(AreaSourceSpec { name: name.into(), path: absolute(t)?, over });
        if sources.is_empty() {
            sources.push(BUILTIN_AREA_SOURCE.into());
        }
        sources.push(name.into());
    }
    let mut unique: Vec<String> = Vec::new();
    for s in sources {
        if !unique.contains(&s) {
            unique.push(s);
        }
    }
    let mut sources = unique;
    match sources.len() {
        0 => {}
        1 => exp.fixed.area_source = sources.pop(),
        _ => {
            exp.fixed.area_source = None;
            exp.axes.area_source = Some(sources);
        }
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
