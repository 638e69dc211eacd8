//! Command-line front end. Each subcommand lives in its own file and uses only the public
//! library API; errors are printed once as `seebeseen: <chain>` with exit code 2.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod acquire;
mod choice;
mod daa;
mod drone;
mod encounters;
mod merge;
mod models;
mod report;
mod run;
mod scenario;
mod slurm;
mod study;
mod sweep;
mod tables;
mod trace;

/// seebeseen: see-and-be-seen simulation (Andrews visual acquisition, encounters,
/// DAIDALUS-compatible avoidance, weighted NMAC risk ratios).
#[derive(Debug, Parser)]
#[command(name = "seebeseen", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// P(visual acquisition) on a straight head-on approach (exact Andrews hazard integral).
    Acquire(acquire::Args),
    /// Check and summarise projected-area tables (DEGAS CSV or areas.bin).
    #[command(subcommand)]
    Tables(tables::Args),
    /// Generate importance-sampled encounter sets and summarise encounter files.
    #[command(subcommand)]
    Encounters(encounters::Args),
    /// Download the MIT LL encounter-model files (pinned commit, sha256-verified).
    #[command(subcommand)]
    Models(models::Args),
    /// DAIDALUS v2.0.1-compatible alerting and bands (eval vectors, alerting scenarios).
    #[command(subcommand)]
    Daa(daa::Args),
    /// Closed-loop nominal + mitigated runs over an encounter file: per-encounter CSV, risk ratios.
    Run(run::Args),
    /// Run an experiment file (grid of configurations) into a results directory; resumable, shardable.
    Sweep(sweep::Args),
    /// Combine the shard directories of a sharded sweep into the results files.
    Merge(merge::Args),
    /// The study's whole experiment (64 configurations, embedded) and its report.
    Study(study::Args),
    /// The 10 Hz nominal and mitigated trajectories of one encounter as CSV (trace.csv).
    Trace(trace::Args),
    /// Figures (PNG + SVG), report.html and summary.md for a study results directory.
    Report(report::Args),
    /// Run a sweep on a Slurm cluster: an sbatch job array of shards plus a dependent merge job.
    #[command(subcommand)]
    Slurm(slurm::Args),
}

/// Runs the command line and maps errors to exit code 2.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Ok(v) = std::env::var(seebeseen::math::dispatch::ENV_VAR) {
        if let Err(e) = seebeseen::math::dispatch::Simd::check_env_value(&v) {
            eprintln!("seebeseen: {e}");
            return ExitCode::from(2);
        }
    }
    let result = match cli.command {
        Command::Acquire(args) => acquire::run(args),
        Command::Tables(args) => tables::run(args),
        Command::Encounters(args) => encounters::run(args),
        Command::Models(args) => models::run(args),
        Command::Daa(args) => daa::run(args),
        Command::Run(args) => run::run(args),
        Command::Sweep(args) => sweep::run(args),
        Command::Merge(args) => merge::run(args),
        Command::Study(args) => study::run(args),
        Command::Trace(args) => trace::run_trace(args),
        Command::Report(args) => report::run(args),
        Command::Slurm(args) => slurm::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // A closed pipe (e.g. `| head`) is not an error worth reporting.
            if let Some(io) = e.downcast_ref::<std::io::Error>() {
                if io.kind() == std::io::ErrorKind::BrokenPipe {
                    return ExitCode::SUCCESS;
                }
            }
            eprintln!("seebeseen: {e:#}");
            ExitCode::from(2)
        }
    }
}
