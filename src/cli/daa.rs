//! `seebeseen daa …`: DAIDALUS v2.0.1-compatible evaluation of pairwise states.
//!
//! * `daa eval --conf FILE --input vectors.jsonl --out out.jsonl`: one JSON line per input line
//!   (`id` + the reference's per-configuration result fields), fresh evaluation per state.
//! * `daa alerting --conf FILE SCENARIO.daa`: the DaidalusAlerting CSV of a scenario.

use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use seebeseen::daa::{Evaluation, TrafficState, UserState, alerting, conf_file, daa_file, report};
use seebeseen::io::AtomicFile;
use serde_json::Value;

/// The subcommands of `seebeseen daa`.
#[derive(Debug, clap::Subcommand)]
pub enum Args {
    /// Evaluate every state of a JSON-lines file (fields `id`, `own`, `intruder` with
    /// `sx_nmi sy_nmi sz_ft vx_kt vy_kt vz_fpm`) and write one result object per line.
    Eval {
        /// DAIDALUS `.conf` file (absent keys take the v2.0.1 defaults).
        #[arg(long)]
        conf: PathBuf,
        /// Input JSON lines (layout of the reference `vectors.jsonl`).
        #[arg(long)]
        input: PathBuf,
        /// Output JSON lines (written atomically).
        #[arg(long)]
        out: PathBuf,
    },
    /// Run a `.daa` scenario in time order (hysteresis, persistence, M-of-N act across steps)
    /// and write the DaidalusAlerting CSV (6 decimals) to `--out` or stdout.
    Alerting {
        /// DAIDALUS `.conf` file.
        #[arg(long)]
        conf: PathBuf,
        /// Output CSV (default: stdout).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Scenario file (`.daa`).
        scenario: PathBuf,
    },
}

/// Runs `seebeseen daa`.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args {
        Args::Eval { conf, input, out } => eval(&conf, &input, &out),
        Args::Alerting { conf, out, scenario } => {
            let cfg = conf_file::read(&conf)?;
            let rows = daa_file::read(&scenario)?;
            let csv = alerting::alerting_csv(&cfg, &rows);
            match out {
                Some(p) => seebeseen::io::atomic_write(&p, csv.as_bytes())
                    .with_context(|| format!("cannot write {}", p.display())),
                None => Ok(std::io::stdout().write_all(csv.as_bytes())?),
            }
        }
    }
}

fn state(v: &Value, what: &str) -> Result<UserState, String> {
    let obj = v.get(what).ok_or_else(|| format!("field {what}: missing"))?;
    let f = |k: &str| -> Result<f64, String> {
        obj.get(k)
            .and_then(Value::as_f64)
            .ok_or_else(|| format!("field {what}.{k}: missing or not a number (expected a finite number)"))
    };
    let u = UserState {
        sx_nmi: f("sx_nmi")?,
        sy_nmi: f("sy_nmi")?,
        sz_ft: f("sz_ft")?,
        vx_kt: f("vx_kt")?,
        vy_kt: f("vy_kt")?,
        vz_fpm: f("vz_fpm")?,
    };
    u.validate().map_err(|e| format!("{what}: {e}"))?;
    Ok(u)
}

fn eval(conf: &Path, input: &Path, out: &Path) -> anyhow::Result<()> {
    let cfg = conf_file::read(conf)?;
    if cfg.alerters.is_empty() {
        bail!("{}: no alerters defined (expected an `alerters = …` key with its levels)", conf.display());
    }
    let file = std::fs::File::open(input).with_context(|| format!("cannot read {}", input.display()))?;
    let mut file_out = AtomicFile::create(out).with_context(|| format!("cannot create {}", out.display()))?;
    let mut w = std::io::BufWriter::new(&mut file_out);
    for (i, line) in std::io::BufReader::new(file).lines().enumerate() {
        let line = line.with_context(|| format!("{}: line {}", input.display(), i + 1))?;
        if line.trim().is_empty() {
            continue;
        }
        let at = || format!("{}: line {}", input.display(), i + 1);
        let v: Value = serde_json::from_str(&line).with_context(at)?;
        let (own, intr) = match (state(&v, "own"), state(&v, "intruder")) {
            (Ok(o), Ok(n)) => (o, n),
            (Err(e), _) | (_, Err(e)) => bail!("{}: {e}", at()),
        };
        let e = Evaluation::new(&cfg, 1, TrafficState::from_user(&own), TrafficState::from_user(&intr))?;
        let mut obj = serde_json::Map::new();
        obj.insert("id".into(), v.get("id").cloned().unwrap_or(Value::from(i)));
        if let Value::Object(m) = report::result_object(&e) {
            obj.extend(m);
        }
        serde_json::to_writer(&mut w, &Value::Object(obj))?;
        w.write_all(b"\n")?;
    }
    w.flush()?;
    drop(w);
    file_out.commit().with_context(|| format!("cannot write {}", out.display()))?;
    Ok(())
}
