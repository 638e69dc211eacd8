//! `areagen`: build, render, compare and validate projected-area tables from aircraft meshes.

use clap::{Parser, Subcommand};

mod models_cmd;

/// areagen: aircraft meshes → projected-area tables (ft² on an az/el grid, DEGAS layout).
#[derive(Debug, Parser)]
#[command(name = "areagen", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Print the view convention used by every table.
    Convention,
    /// Regenerate models/<icao>.obj from models/catalog.toml (or --check them).
    Models(models_cmd::ModelsArgs),
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Convention => println!("{}", seebeseen::tables::VIEW_CONVENTION),
        Command::Models(args) => {
            if let Err(e) = models_cmd::run(&args) {
                eprintln!("areagen: {e:#}");
                return std::process::ExitCode::from(2);
            }
        }
    }
    std::process::ExitCode::SUCCESS
}
