//! `seebeseen merge DIR [--no-report]`: combines DIR/shard-I-of-N/ into DIR (docs/study.md).

use std::path::PathBuf;

/// Arguments of `seebeseen merge`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The --out directory of the sharded `seebeseen sweep` runs.
    #[arg(value_name = "DIR")]
    dir: PathBuf,
    /// Do not write the report.
    #[arg(long)]
    no_report: bool,
}

/// Runs `seebeseen merge`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let m = seebeseen::study::merge(&args.dir)?;
    eprintln!(
        "seebeseen: merged {} shards: {} configurations, {} failure rows → {}",
        m.shards,
        m.configurations,
        m.failures,
        args.dir.display()
    );
    if !args.no_report {
        super::sweep::report(&args.dir)?;
    }
    Ok(())
}
