//! `seebeseen report DIR`: report.html, summary.md and figures/ for a study results directory
//! (docs/study.md, "Results directory"; `seebeseen::report::write_report`).

use std::path::PathBuf;

use anyhow::Context;

/// Arguments of `seebeseen report`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Results directory written by `seebeseen sweep` / `study` / `merge` (manifest.json,
    /// configurations.csv, encounters/, failures.csv); the report is written into it.
    #[arg(value_name = "DIR")]
    dir: PathBuf,
}

/// Runs `seebeseen report`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let files = seebeseen::report::write_report(&args.dir)
        .with_context(|| format!("writing the report of {}", args.dir.display()))?;
    for note in &files.notes {
        eprintln!("seebeseen: note: {note}");
    }
    println!("{}", files.html.display());
    println!("{}", files.summary.display());
    println!("{} figures in {}", files.figures.len(), args.dir.join("figures").display());
    Ok(())
}
