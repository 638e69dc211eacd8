//! `areagen models`: regenerate `models/<icao>.obj` from `models/catalog.toml`, or `--check`.

use std::path::PathBuf;

use anyhow::{Context, bail};
use seebeseen_tools::airframe::{catalog, regen};

/// Arguments of `areagen models`.
#[derive(Debug, clap::Args)]
pub struct ModelsArgs {
    /// Types to regenerate (icao designators, e.g. c172 b738); all when none are given.
    pub types: Vec<String>,
    /// Catalogue file.
    #[arg(long, default_value = "models/catalog.toml")]
    pub catalog: PathBuf,
    /// Output folder of the OBJ files.
    #[arg(long, default_value = "models")]
    pub out: PathBuf,
    /// Write nothing; fail when a mesh file differs from the generator output or a mesh
    /// deviates from its catalogue entry (box > 2 %, wing planform > 5 %).
    #[arg(long)]
    pub check: bool,
    /// Overwrite user meshes (files not written by the generator) too.
    #[arg(long)]
    pub force: bool,
    /// Print the measured consistency of every selected type.
    #[arg(long)]
    pub verbose: bool,
}

/// Runs the subcommand.
pub fn run(args: &ModelsArgs) -> anyhow::Result<()> {
    let cat = catalog::read(&args.catalog).map_err(|e| anyhow::anyhow!("{e}"))?;
    let outcome = regen::regenerate(&cat, &args.out, &args.types, args.check, args.force).context("areagen models")?;
    let mut worst = [0f64; 4];
    for c in &outcome.consistency {
        for (w, d) in worst.iter_mut().zip(c.deviations()) {
            if d.abs() > w.abs() {
                *w = d;
            }
        }
        if args.verbose {
            let p = c.planform_ft2.map_or("-".to_string(), |(m, e)| format!("{m:.1}/{e:.1}"));
            let rotors = c.multirotor_ft.map_or(String::new(), |[w, d]| {
                format!("  wheelbase {:.4}/{:.4}  rotor {:.4}/{:.4} ft", w.0, w.1, d.0, d.1)
            });
            println!(
                "{:5} span {:8.2}/{:8.2}  length {:8.2}/{:8.2}  height {:7.2}/{:7.2}  wing {p} ft2{rotors}",
                c.icao, c.span_ft.0, c.span_ft.1, c.length_ft.0, c.length_ft.1, c.height_ft.0, c.height_ft.1
            );
        }
    }
    println!(
        "{} types: {} written, {} unchanged, {} stale, {} user meshes kept; worst deviation span {:+.2}%, length {:+.2}%, height {:+.2}%, wing planform {:+.2}%",
        outcome.consistency.len(),
        outcome.written.len(),
        outcome.unchanged.len(),
        outcome.stale.len(),
        outcome.foreign.len(),
        100.0 * worst[0],
        100.0 * worst[1],
        100.0 * worst[2],
        100.0 * worst[3]
    );
    let bad = outcome.inconsistent();
    if !bad.is_empty() {
        let names: Vec<&str> = bad.iter().map(|c| c.icao.as_str()).collect();
        bail!("{} types deviate from the catalogue beyond tolerance: {}", bad.len(), names.join(", "));
    }
    if !outcome.stale.is_empty() {
        let names: Vec<String> = outcome.stale.iter().map(|p| p.display().to_string()).collect();
        bail!(
            "{} mesh files differ from the generator output (run `areagen models`): {}",
            names.len(),
            names.join(", ")
        );
    }
    Ok(())
}
