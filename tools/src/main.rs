//! `areagen`: build, render, compare and validate projected-area tables from aircraft meshes.

use clap::{Parser, Subcommand};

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
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Convention => println!("{}", seebeseen::tables::VIEW_CONVENTION),
    }
    std::process::ExitCode::SUCCESS
}
