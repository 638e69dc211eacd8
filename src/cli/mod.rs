//! Command-line front end. Each subcommand lives in its own file and uses only the public
//! library API; errors are printed once as `seebeseen: <chain>` with exit code 2.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod acquire;
mod daa;
mod encounters;
mod run;
mod tables;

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
    Tables(tables::Args),
    /// Generate importance-sampled encounter sets and summarise encounter files.
    Encounters(encounters::Args),
    /// DAIDALUS v2.0.1-compatible alerting and bands (eval vectors, alerting scenarios).
    Daa(daa::Args),
    /// Closed-loop nominal + mitigated runs over an encounter file: per-encounter CSV, risk ratios.
    Run(run::Args),
}

/// Runs the command line and maps errors to exit code 2.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Acquire(args) => acquire::run(args),
        Command::Tables(args) => tables::run(args),
        Command::Encounters(args) => encounters::run(args),
        Command::Daa(args) => daa::run(args),
        Command::Run(args) => run::run(args),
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
