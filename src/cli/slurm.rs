//! `seebeseen slurm submit`: a sweep as a Slurm job array plus a dependent merge job
//! (docs/cluster.md). Array task `I` of `N` runs `seebeseen sweep EXPERIMENT --out DIR --shard
//! $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --no-report` (0-based); the merge
//! job (`--dependency=afterok:<array id>`) runs `seebeseen merge DIR`, which checks that all N
//! shards are present and writes the report. `--dry-run` prints both scripts and submits
//! nothing; otherwise both are written to `DIR/slurm/` and submitted with `sbatch --parsable`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, bail};

/// The subcommands of `seebeseen slurm`.
#[derive(Debug, clap::Subcommand)]
pub enum Args {
    /// Write and submit an `sbatch --array` sweep plus a dependent merge job.
    Submit(SubmitArgs),
}

/// Options of `seebeseen slurm submit`.
#[derive(Debug, Clone, clap::Args)]
pub struct SubmitArgs {
    /// Experiment file (TOML) passed to `seebeseen sweep`.
    experiment: PathBuf,
    /// Number of array tasks (shards), 1..=10000.
    #[arg(long)]
    tasks: u32,
    /// Results directory shared by all tasks (must be on a file system every node sees).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Slurm partition (`sbatch --partition`).
    #[arg(long)]
    partition: Option<String>,
    /// Wall-time limit per task (`sbatch --time`, e.g. 01:00:00).
    #[arg(long)]
    time: Option<String>,
    /// Memory per task (`sbatch --mem`, e.g. 4G).
    #[arg(long)]
    mem: Option<String>,
    /// CPUs per task (`--cpus-per-task`); each task runs the sweep with that many threads.
    #[arg(long, default_value_t = 1)]
    cpus_per_task: u32,
    /// The seebeseen executable the jobs run (default: this executable).
    #[arg(long, value_name = "PATH")]
    exe: Option<PathBuf>,
    /// The sbatch command.
    #[arg(long, value_name = "PATH", default_value = "sbatch")]
    sbatch: PathBuf,
    /// Print both scripts and submit nothing.
    #[arg(long)]
    dry_run: bool,
}

/// Largest array accepted (Slurm's default `MaxArraySize` is 1001; sites raise it).
const MAX_TASKS: u32 = 10_000;

/// Runs `seebeseen slurm`.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args {
        Args::Submit(a) => submit(&a),
    }
}

/// Single-quotes `s` for a POSIX shell.
fn sh_quote(s: &str) -> String {
    if !s.is_empty() && s.bytes().all(|b| b.is_ascii_alphanumeric() || b"/._-+=:,@%".contains(&b)) {
        return s.to_string();
    }
    format!("'{}'", s.replace('\'', r"'\''"))
}

fn path_str(p: &Path, flag: &str) -> anyhow::Result<String> {
    p.to_str().map(str::to_string).with_context(|| format!("{flag} {}: path is not valid UTF-8", p.display()))
}

/// Rejects option values that would break an `#SBATCH` line.
fn check_option(flag: &str, v: &Option<String>) -> anyhow::Result<()> {
    if let Some(v) = v
        && (v.is_empty() || v.chars().any(|c| c.is_whitespace() || c.is_control() || c == '#'))
    {
        bail!("{flag} {v:?}: expected one word without spaces or `#` (e.g. 01:00:00, 4G, batch)");
    }
    Ok(())
}

/// The two job scripts, with absolute paths (`exe`, `experiment`, `out`).
#[derive(Debug, Clone, PartialEq)]
pub struct Scripts {
    /// The array job.
    pub sweep: String,
    /// The merge job (submitted with `--dependency=afterok:<array id>`).
    pub merge: String,
}

fn header(s: &mut String, a: &SubmitArgs, name: &str, log: &str) {
    let _ = writeln!(s, "#!/bin/bash");
    let _ = writeln!(s, "#SBATCH --job-name={name}");
    let _ = writeln!(s, "#SBATCH --output={log}");
    if let Some(p) = &a.partition {
        let _ = writeln!(s, "#SBATCH --partition={p}");
    }
    if let Some(t) = &a.time {
        let _ = writeln!(s, "#SBATCH --time={t}");
    }
    if let Some(m) = &a.mem {
        let _ = writeln!(s, "#SBATCH --mem={m}");
    }
}

/// Builds the scripts for already-absolute `exe`, `experiment` and `out` paths.
pub fn scripts(a: &SubmitArgs, exe: &str, experiment: &str, out: &str) -> Scripts {
    let slurm_dir = format!("{out}/slurm");
    let mut sweep = String::new();
    header(&mut sweep, a, "seebeseen-sweep", &sh_quote(&format!("{slurm_dir}/sweep-%A_%a.out")));
    let _ = writeln!(sweep, "#SBATCH --array=0-{}", a.tasks - 1);
    let _ = writeln!(sweep, "#SBATCH --cpus-per-task={}", a.cpus_per_task);
    let _ = writeln!(sweep, "#SBATCH --ntasks=1");
    let _ = writeln!(sweep, "set -euo pipefail");
    let _ = writeln!(
        sweep,
        "exec {} sweep {} --out {} --shard \"$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT\" --threads {} --no-report",
        sh_quote(exe),
        sh_quote(experiment),
        sh_quote(out),
        a.cpus_per_task
    );
    let mut merge = String::new();
    header(&mut merge, a, "seebeseen-merge", &sh_quote(&format!("{slurm_dir}/merge-%j.out")));
    let _ = writeln!(merge, "#SBATCH --ntasks=1");
    let _ = writeln!(merge, "set -euo pipefail");
    let _ = writeln!(merge, "exec {} merge {}", sh_quote(exe), sh_quote(out));
    Scripts { sweep, merge }
}

/// The job id from `sbatch --parsable` output (`<id>` or `<id>;<cluster>`).
pub fn parse_job_id(stdout: &str) -> Option<u64> {
    stdout.lines().rev().find(|l| !l.trim().is_empty())?.split(';').next()?.trim().parse().ok()
}

fn absolute(p: &Path) -> anyhow::Result<PathBuf> {
    std::path::absolute(p).with_context(|| format!("{}: cannot make the path absolute", p.display()))
}

fn sbatch(a: &SubmitArgs, script: &Path, extra: &[String]) -> anyhow::Result<u64> {
    let out = Command::new(&a.sbatch).arg("--parsable").args(extra).arg(script).output().map_err(|e| {
        if e.kind() == std::io::ErrorKind::NotFound {
            anyhow::anyhow!(
                "{}: command not found (is this a Slurm login node? pass --sbatch PATH, or --dry-run to print the scripts)",
                a.sbatch.display()
            )
        } else {
            anyhow::anyhow!("{}: cannot run: {e}", a.sbatch.display())
        }
    })?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        bail!(
            "{} {}: sbatch failed ({}): {}",
            a.sbatch.display(),
            script.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    parse_job_id(&stdout)
        .with_context(|| format!("{}: sbatch printed {:?} (expected a job id)", script.display(), stdout.trim()))
}

fn submit(a: &SubmitArgs) -> anyhow::Result<()> {
    if a.tasks == 0 || a.tasks > MAX_TASKS {
        bail!("--tasks {}: expected 1..={MAX_TASKS} array tasks", a.tasks);
    }
    if a.cpus_per_task == 0 {
        bail!("--cpus-per-task 0: expected at least 1");
    }
    check_option("--partition", &a.partition)?;
    check_option("--time", &a.time)?;
    check_option("--mem", &a.mem)?;
    if !a.experiment.is_file() {
        bail!("{}: experiment file not found", a.experiment.display());
    }
    let exe = match &a.exe {
        Some(p) => absolute(p)?,
        None => std::env::current_exe().context("cannot locate the seebeseen executable; pass --exe PATH")?,
    };
    let experiment = absolute(&a.experiment)?;
    let out = absolute(&a.out)?;
    let s = scripts(a, &path_str(&exe, "--exe")?, &path_str(&experiment, "EXPERIMENT")?, &path_str(&out, "--out")?);
    if a.dry_run {
        println!("# ---- array job: sbatch --parsable {}/slurm/sweep.sbatch", out.display());
        print!("{}", s.sweep);
        println!(
            "# ---- merge job: sbatch --parsable --dependency=afterok:<array job id> {}/slurm/merge.sbatch",
            out.display()
        );
        print!("{}", s.merge);
        return Ok(());
    }
    let dir = out.join("slurm");
    std::fs::create_dir_all(&dir).with_context(|| format!("{}: cannot create the directory", dir.display()))?;
    let sweep_path = dir.join("sweep.sbatch");
    let merge_path = dir.join("merge.sbatch");
    for (p, text) in [(&sweep_path, &s.sweep), (&merge_path, &s.merge)] {
        seebeseen::io::atomic_write(p, text.as_bytes()).with_context(|| format!("{}: cannot write", p.display()))?;
    }
    let array = sbatch(a, &sweep_path, &[])?;
    let merge = sbatch(a, &merge_path, &[format!("--dependency=afterok:{array}"), "--kill-on-invalid-dep=yes".into()])?;
    println!("submitted array job {array} ({} tasks) and merge job {merge} (after all tasks succeed)", a.tasks);
    println!("results: {}  logs: {}", out.display(), dir.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(tasks: u32) -> SubmitArgs {
        SubmitArgs {
            experiment: "exp.toml".into(),
            tasks,
            out: "/data/run".into(),
            partition: Some("short".into()),
            time: Some("00:30:00".into()),
            mem: Some("2G".into()),
            cpus_per_task: 2,
            exe: None,
            sbatch: "sbatch".into(),
            dry_run: true,
        }
    }

    #[test]
    fn array_script_runs_one_zero_based_shard_per_task() {
        let s = scripts(&args(4), "/opt/bin/seebeseen", "/data/my exp.toml", "/data/run");
        assert_eq!(
            s.sweep,
            "#!/bin/bash\n#SBATCH --job-name=seebeseen-sweep\n#SBATCH --output=/data/run/slurm/sweep-%A_%a.out\n\
             #SBATCH --partition=short\n#SBATCH --time=00:30:00\n#SBATCH --mem=2G\n#SBATCH --array=0-3\n\
             #SBATCH --cpus-per-task=2\n#SBATCH --ntasks=1\nset -euo pipefail\n\
             exec /opt/bin/seebeseen sweep '/data/my exp.toml' --out /data/run --shard \
             \"$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT\" --threads 2 --no-report\n"
        );
        assert_eq!(
            s.merge,
            "#!/bin/bash\n#SBATCH --job-name=seebeseen-merge\n#SBATCH --output=/data/run/slurm/merge-%j.out\n\
             #SBATCH --partition=short\n#SBATCH --time=00:30:00\n#SBATCH --mem=2G\n#SBATCH --ntasks=1\n\
             set -euo pipefail\nexec /opt/bin/seebeseen merge /data/run\n"
        );
        let one = scripts(&SubmitArgs { partition: None, time: None, mem: None, ..args(1) }, "s", "e", "o");
        assert!(one.sweep.contains("#SBATCH --array=0-0\n") && !one.sweep.contains("--partition"), "{}", one.sweep);
    }

    #[test]
    fn quoting_and_job_ids() {
        assert_eq!(sh_quote("/a/b-c_d.toml"), "/a/b-c_d.toml");
        assert_eq!(sh_quote("it's here"), r"'it'\''s here'");
        assert_eq!(sh_quote("$HOME"), "'$HOME'");
        assert_eq!(parse_job_id("1234\n"), Some(1234));
        assert_eq!(parse_job_id("77;cluster\n"), Some(77));
        assert_eq!(parse_job_id("Submitted batch job 5\n"), None);
    }

    #[test]
    fn bad_options_are_rejected_before_anything_is_written() {
        let e = submit(&SubmitArgs { tasks: 0, ..args(1) }).unwrap_err().to_string();
        assert_eq!(e, "--tasks 0: expected 1..=10000 array tasks");
        let e = submit(&SubmitArgs { time: Some("1 h".into()), ..args(2) }).unwrap_err().to_string();
        assert_eq!(e, "--time \"1 h\": expected one word without spaces or `#` (e.g. 01:00:00, 4G, batch)");
        let e = submit(&args(2)).unwrap_err().to_string();
        assert_eq!(e, "exp.toml: experiment file not found");
    }

    #[test]
    fn missing_sbatch_is_a_clear_error() {
        let d = tempfile::tempdir().unwrap();
        let exp = d.path().join("exp.toml");
        std::fs::write(&exp, "").unwrap();
        let a = SubmitArgs {
            experiment: exp,
            out: d.path().join("out"),
            sbatch: "/nonexistent/sbatch".into(),
            dry_run: false,
            ..args(2)
        };
        let e = submit(&a).unwrap_err().to_string();
        assert!(e.starts_with("/nonexistent/sbatch: command not found (is this a Slurm login node?"), "{e}");
        assert!(d.path().join("out/slurm/sweep.sbatch").is_file());
    }
}
