//! `seebeseen encounters generate|stats`: importance-sampled encounter sets (docs/encounters.md).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, bail};
use seebeseen::encounter::{EncounterConfig, Shard, Stats, read_encounter_file, write_jsonl};

/// The subcommands of `seebeseen encounters`.
#[derive(Debug, clap::Subcommand)]
pub enum Args {
    /// Generate an encounter set (JSON Lines) from a TOML config, or from the built-in
    /// synthetic model when no --config is given.
    Generate {
        /// Encounter-set config (e.g. configs/encounters/fixed-wing.toml). Default: the built-in
        /// synthetic set (study geometry, synthetic aircraft; labelled synthetic).
        #[arg(long)]
        config: Option<PathBuf>,
        /// Model files or directories holding them (matched by the config's file names).
        #[arg(long = "model", value_name = "PATH")]
        models: Vec<PathBuf>,
        /// Number of encounters in the whole set (ids 1..=N).
        #[arg(long)]
        count: u64,
        /// Run seed; encounter id k depends only on (seed, k, config).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Output file (.jsonl), written atomically.
        #[arg(long)]
        out: PathBuf,
        /// Generate only shard I of N (0-based, 0 ≤ I < N, as for `seebeseen sweep`): the contiguous
        /// ids ⌊I·count/N⌋+1 ..= ⌊(I+1)·count/N⌋, e.g. 1/4.
        #[arg(long, value_name = "I/N")]
        shard: Option<String>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Print statistics of an encounter file: weighted HMD/VMD histograms, speeds, altitudes,
    /// acceptance.
    Stats {
        /// Encounter file (.jsonl).
        file: PathBuf,
        /// Also write one PNG bar chart per histogram into this directory
        /// (`<quantity>.png`; bar height = weight fraction, grey line = flat density).
        #[arg(long, value_name = "DIR")]
        png: Option<PathBuf>,
    },
}

/// Runs `seebeseen encounters`.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args {
        Args::Generate { config, models, count, seed, out, shard, threads } => {
            if count == 0 {
                bail!("--count 0: expected at least 1 encounter");
            }
            let shard = shard.as_deref().map(super::sweep::parse_shard).transpose()?;
            let (cfg, cfg_path) = match &config {
                Some(p) => (EncounterConfig::read(p)?, p.clone()),
                None => (EncounterConfig::builtin_synthetic(), PathBuf::from("<builtin synthetic>")),
            };
            let dir = config.as_ref().and_then(|p| p.parent()).map(|d| d.to_path_buf());
            let generator = cfg.resolve(&cfg_path, &models, dir.as_deref())?;
            if generator.is_synthetic() {
                eprintln!(
                    "seebeseen: note: SYNTHETIC encounter set (built-in aircraft model, not an MIT LL encounter model)"
                );
            }
            let mut embedded: Vec<String> = generator
                .header(seed, count, shard)
                .models
                .into_iter()
                .filter(|m| m.embedded)
                .map(|m| m.file)
                .collect();
            embedded.dedup();
            for file in embedded {
                eprintln!("seebeseen: note: model {file}: the copy embedded in this build (no such file on disk)");
            }
            let ids = Shard::ids_of(shard, count);
            let n = ids.clone().count() as u64;
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads.unwrap_or(0)).build()?;
            let bar = indicatif::ProgressBar::new(n);
            if let Ok(style) =
                indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} encounters, {per_sec}, eta {eta}")
            {
                bar.set_style(style);
            }
            let start = Instant::now();
            let (records, rejections) = pool.install(|| generator.generate(seed, ids.clone(), &|| bar.inc(1)))?;
            bar.finish_and_clear();
            let secs = start.elapsed().as_secs_f64();
            let header = generator.header(seed, count, shard);
            let mut file = seebeseen::io::AtomicFile::create(&out)?;
            write_jsonl(&mut file, &header, &records).with_context(|| format!("writing {}", out.display()))?;
            file.commit()?;
            let trials: u64 = records.iter().map(|r| r.trials).sum();
            println!(
                "{}: {} encounters (ids {}..={}) of set {:?} in {:.1} s ({:.0} encounters/s), {} trials, rejections {:?}",
                out.display(),
                records.len(),
                ids.start(),
                ids.end(),
                header.set_name,
                secs,
                records.len() as f64 / secs,
                trials,
                rejections
            );
            Ok(())
        }
        Args::Stats { file, png } => {
            let (header, records) = read_encounter_file(&file)?;
            if records.is_empty() {
                bail!("{}: no encounters", file.display());
            }
            let stats = Stats::new(&header, &records);
            print!("{stats}");
            if let Some(dir) = png {
                std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
                for h in &stats.histograms {
                    let path = dir.join(format!("{}.png", h.name));
                    write_png(h, &path)?;
                    println!("wrote {}", path.display());
                }
            }
            Ok(())
        }
    }
}

/// A plain bar chart of the weight fraction per bin (no text: the numbers are in the text output).
fn write_png(h: &seebeseen::encounter::Histogram, path: &std::path::Path) -> anyhow::Result<()> {
    let (w, ht, margin) = (640u32, 320u32, 20u32);
    let mut img = image::RgbImage::from_pixel(w, ht, image::Rgb([255, 255, 255]));
    let total: f64 = h.weighted.iter().sum();
    let n = h.weighted.len().max(1) as u32;
    let fracs: Vec<f64> = h.weighted.iter().map(|x| if total > 0.0 { x / total } else { 0.0 }).collect();
    let max = fracs.iter().cloned().fold(1.0 / n as f64, f64::max) * 1.1;
    let plot_w = w - 2 * margin;
    let plot_h = ht - 2 * margin;
    let y_of = |f: f64| ht - margin - ((f / max) * plot_h as f64).round().min(plot_h as f64) as u32;
    for (i, f) in fracs.iter().enumerate() {
        let x0 = margin + i as u32 * plot_w / n + 1;
        let x1 = margin + (i as u32 + 1) * plot_w / n - 1;
        for x in x0..x1 {
            for y in y_of(*f)..(ht - margin) {
                img.put_pixel(x, y, image::Rgb([70, 110, 170]));
            }
        }
    }
    let flat = y_of(1.0 / n as f64);
    for x in margin..(w - margin) {
        img.put_pixel(x, flat, image::Rgb([150, 150, 150]));
        img.put_pixel(x, ht - margin, image::Rgb([0, 0, 0]));
    }
    let mut bytes = Vec::new();
    image::DynamicImage::ImageRgb8(img)
        .write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)
        .with_context(|| format!("encoding {}", path.display()))?;
    seebeseen::io::atomic_write(path, &bytes).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}
