//! `seebeseen tables check FILE...`: validate area tables and print a one-line summary each.

use std::path::PathBuf;

use anyhow::Context;
use seebeseen::tables::{AreaPack, degas_csv};

/// The subcommands of `seebeseen tables`.
#[derive(Debug, clap::Subcommand)]
pub enum Args {
    /// Validate DEGAS-format CSV tables or an areas.bin pack (spec V7) and summarise them:
    /// front (0,0), side (90,0), top mean and antipodal deviation, all in ft².
    Check {
        /// Table files (`*.csv`) or packs (`*.bin`).
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
}

/// Runs `seebeseen tables`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let Args::Check { files } = args;
    let mut warnings = 0;
    for path in files {
        let bytes = std::fs::read(&path).with_context(|| format!("cannot read {}", path.display()))?;
        let tables: Vec<(String, seebeseen::tables::AreaTable)> = if bytes.starts_with(&seebeseen::tables::PACK_MAGIC) {
            let pack = AreaPack::from_bytes(&bytes).with_context(|| format!("{}", path.display()))?;
            pack.tables.into_iter().map(|(k, (t, _))| (k, t)).collect()
        } else {
            let text = String::from_utf8(bytes).with_context(|| format!("{}: not UTF-8 text", path.display()))?;
            let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            vec![(name, degas_csv::parse(&text, &path)?)]
        };
        for (name, t) in tables {
            let g = t.grid();
            let dev = t.antipodal_deviation();
            println!(
                "{name}: {} deg grid, front_ft2 {:.1}, side_ft2 {:.1}, top_mean_ft2 {:.1}, antipodal_deviation {:.3}%",
                g.step_deg(),
                t.at(0, g.n_el() / 2),
                t.at(g.n_az() / 4, g.n_el() / 2),
                t.top_mean_ft2(),
                100.0 * dev
            );
            if dev > 0.01 {
                warnings += 1;
                eprintln!("seebeseen: warning: {name}: antipodal deviation {:.2}% exceeds 1% (spec V7)", 100.0 * dev);
            }
        }
    }
    if warnings > 0 {
        eprintln!("seebeseen: {warnings} table(s) with warnings");
    }
    Ok(())
}
