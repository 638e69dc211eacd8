//! `seebeseen models fetch`: download the MIT LL encounter-model files at the pinned commit,
//! verified by sha256 (docs/encounters.md, "Model files").

use std::path::PathBuf;

use seebeseen::encounter::{FetchStatus, MODEL_COMMIT, MODEL_REPO, default_base_url, fetch_models};

/// The subcommands of `seebeseen models`.
#[derive(Debug, clap::Subcommand)]
pub enum Args {
    /// Download the three OpenSky 1200-code v1.2 models (fwse, rotorcraft, fwme), the
    /// BSD-2-Clause LICENSE and the model README from GitHub at the pinned commit; files
    /// already present with the pinned sha256 are skipped.
    Fetch {
        /// Target directory (created if missing). `encounters generate` also searches
        /// models/encounter by default.
        #[arg(long, default_value = "models/encounter")]
        dir: PathBuf,
        /// Mirror to download from instead of GitHub: files are fetched as
        /// `URL/model/<file>` and `URL/LICENSE` and must still match the pinned sha256.
        #[arg(long, value_name = "URL")]
        base_url: Option<String>,
    },
}

/// Runs `seebeseen models …`.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args {
        Args::Fetch { dir, base_url } => {
            let base = base_url.unwrap_or_else(default_base_url);
            println!("fetching from {base} ({MODEL_REPO} at {MODEL_COMMIT}) into {}", dir.display());
            let mut report = |a: &seebeseen::encounter::ModelAsset, s: FetchStatus| {
                let what = match s {
                    FetchStatus::Present => "present, sha256 ok",
                    FetchStatus::Downloaded => "downloaded, sha256 ok",
                    FetchStatus::Replaced => "replaced (old file had another sha256), sha256 ok",
                };
                println!("  {:<40} {what}", a.file_name);
            };
            let done = fetch_models(&dir, &base, &mut report)?;
            println!(
                "{} files ready in {} (BSD-2-Clause: keep LICENSE and README.md with the models)",
                done.len(),
                dir.display()
            );
            Ok(())
        }
    }
}
