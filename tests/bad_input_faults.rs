//! Fault tolerance of outputs (docs/hardening.md, "Fault tolerance"): a full disk, a read-only file
//! system and a permission-denied directory give one clear `seebeseen: …` error naming the output
//! path, exit code 2, leave the previous output byte-identical and leave no temporary files behind.
//! Uses a tiny tmpfs (`mount -t tmpfs -o size=…`) and `setpriv` to drop to `nobody`; where the
//! sandbox does not allow that (not root, no mount), the test prints why and returns.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A tmpfs of `size` mounted on a fresh directory; unmounted on drop.
struct Tmpfs {
    dir: tempfile::TempDir,
}

impl Tmpfs {
    fn mount(size: &str) -> Result<Self, String> {
        let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
        let out = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size},mode=0755"), "tmpfs"])
            .arg(dir.path())
            .output()
            .map_err(|e| format!("cannot run mount: {e}"))?;
        if !out.status.success() {
            return Err(format!("mount -t tmpfs failed: {}", String::from_utf8_lossy(&out.stderr).trim()));
        }
        Ok(Self { dir })
    }

    fn path(&self) -> &Path {
        self.dir.path()
    }

    fn remount_ro(&self) {
        let ok = Command::new("mount").args(["-o", "remount,ro"]).arg(self.path()).status().unwrap().success();
        assert!(ok, "remount ro failed");
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(self.dir.path()).status();
    }
}

fn seebeseen(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seebeseen")).args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// Files in `dir` other than `keep` (leftover temporaries).
fn others(dir: &Path, keep: &[&str]) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| !keep.iter().any(|k| p.file_name().is_some_and(|n| n == *k)))
        .collect()
}

fn generate(out: &Path) -> (i32, String) {
    seebeseen(&[
        "encounters",
        "generate",
        "--count",
        "60",
        "--seed",
        "2",
        "--threads",
        "1",
        "--out",
        out.to_str().unwrap(),
    ])
}

#[test]
fn disk_full_keeps_the_previous_output() {
    let fs = match Tmpfs::mount("48k") {
        Ok(fs) => fs,
        Err(why) => return println!("skipped: {why} (needs root and mount)"),
    };
    let out = fs.path().join("set.jsonl");
    let previous = b"previous output\n";
    std::fs::write(&out, previous).unwrap();
    let (code, err) = generate(&out);
    assert_eq!(code, 2, "{err}");
    let want = format!("{}: No space left on device", out.display());
    assert!(err.contains("seebeseen: ") && err.contains(&want) && !err.contains(".tmp."), "{err}");
    assert_eq!(std::fs::read(&out).unwrap(), previous);
    assert!(others(fs.path(), &["set.jsonl"]).is_empty(), "{:?}", others(fs.path(), &["set.jsonl"]));
}

#[test]
fn read_only_file_system_keeps_the_previous_output() {
    let fs = match Tmpfs::mount("1m") {
        Ok(fs) => fs,
        Err(why) => return println!("skipped: {why} (needs root and mount)"),
    };
    let out = fs.path().join("set.jsonl");
    std::fs::write(&out, b"previous\n").unwrap();
    fs.remount_ro();
    let (code, err) = generate(&out);
    assert_eq!(code, 2, "{err}");
    let want = format!("seebeseen: {}: Read-only file system", out.display());
    assert!(err.contains(&want), "{err}");
    assert_eq!(std::fs::read(&out).unwrap(), b"previous\n");
}

#[test]
fn permission_denied_keeps_the_previous_output() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("locked");
    std::fs::create_dir(&dir).unwrap();
    let out = dir.join("set.jsonl");
    std::fs::write(&out, b"previous\n").unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(0o755)).unwrap();
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o555)).unwrap();
    // Root ignores permissions: run as `nobody` when we are root, else as ourselves.
    let exe = env!("CARGO_BIN_EXE_seebeseen");
    let args = ["encounters", "generate", "--count", "5", "--threads", "1", "--out", out.to_str().unwrap()];
    let is_root = Command::new("id").arg("-u").output().is_ok_and(|o| o.stdout.starts_with(b"0\n"));
    let output = if is_root {
        match Command::new("setpriv")
            .args(["--reuid=65534", "--regid=65534", "--clear-groups", exe])
            .args(args)
            .output()
        {
            Ok(o) => o,
            Err(e) => return println!("skipped: cannot run setpriv to drop root: {e}"),
        }
    } else {
        Command::new(exe).args(args).output().unwrap()
    };
    let err = String::from_utf8_lossy(&output.stderr);
    if err.contains("setpriv:") {
        return println!("skipped: setpriv cannot drop privileges here: {err}");
    }
    if err.contains("Permission denied") && !err.contains(&out.display().to_string()) && err.contains(exe) {
        return println!("skipped: `nobody` cannot execute {exe}: {err}");
    }
    assert_eq!(output.status.code(), Some(2), "{err}");
    assert!(err.contains(&format!("seebeseen: {}: Permission denied", out.display())), "{err}");
    assert_eq!(std::fs::read(&out).unwrap(), b"previous\n");
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn run_outputs_on_a_full_disk_keep_the_previous_results() {
    let tmp = tempfile::tempdir().unwrap();
    let enc = tmp.path().join("e.jsonl");
    let (code, err) =
        seebeseen(&["encounters", "generate", "--count", "3", "--threads", "1", "--out", enc.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let conf = tmp.path().join("x.conf");
    std::fs::write(
        &conf,
        "alerters = A\nA_alert_1_region = NEAR\nA_alert_1_alerting_time = 30 [s]\nA_alert_1_detector = det_1\n\
         A_det_1_WCV_DTHR = 1 [nmi]\nA_det_1_WCV_ZTHR = 450 [ft]\nA_det_1_WCV_TTHR = 35 [s]\nA_det_1_WCV_TCOA = 0 [s]\n\
         A_load_core_detection_det_1 = gov.nasa.larcfm.ACCoRD.WCV_TAUMOD\n",
    )
    .unwrap();
    let fs = match Tmpfs::mount("8k") {
        Ok(fs) => fs,
        Err(why) => return println!("skipped: {why} (needs root and mount)"),
    };
    let out = fs.path().join("run");
    std::fs::create_dir(&out).unwrap();
    let (code, err) = seebeseen(&[
        "run",
        "--encounters",
        enc.to_str().unwrap(),
        "--daa-config",
        conf.to_str().unwrap(),
        "--resamples",
        "10",
        "--threads",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    // Either it fits (then the files are complete) or the error is clear and nothing partial is left.
    if code == 0 {
        return println!("note: run outputs fit into 8 KiB; nothing to check");
    }
    assert_eq!(code, 2, "{err}");
    assert!(
        err.starts_with(&format!("seebeseen: {}/", out.display())) && err.contains("No space left on device"),
        "{err}"
    );
    let left: Vec<_> = others(&out, &[])
        .into_iter()
        .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().contains(".tmp.")))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
}

/// `seebeseen run` over `n` generated synthetic encounters into `out` (built-in DAIDALUS config).
fn run_outputs(tmp: &Path, n: u32, out: &Path) -> (i32, String) {
    let enc = tmp.join(format!("e{n}.jsonl"));
    if !enc.exists() {
        let (code, err) = seebeseen(&[
            "encounters",
            "generate",
            "--count",
            &n.to_string(),
            "--threads",
            "1",
            "--out",
            enc.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
    }
    seebeseen(&[
        "run",
        "--encounters",
        enc.to_str().unwrap(),
        "--resamples",
        "10",
        "--threads",
        "1",
        "--out",
        out.to_str().unwrap(),
    ])
}

const RUN_FILES: [&str; 3] = ["encounters.csv", "failures.csv", "summary.json"];

fn read_all(dir: &Path) -> Vec<Option<Vec<u8>>> {
    RUN_FILES.iter().map(|f| std::fs::read(dir.join(f)).ok()).collect()
}

fn temporaries(dir: &Path) -> Vec<PathBuf> {
    others(dir, &[])
        .into_iter()
        .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().contains(".tmp.")))
        .collect()
}

/// `seebeseen run` writes its three outputs all or nothing: when the second of them cannot be
/// written, the first is not replaced either (before, encounters.csv was already new).
#[test]
fn a_run_that_cannot_write_every_output_replaces_none() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("run");
    let (code, err) = run_outputs(tmp.path(), 3, &out);
    assert_eq!(code, 0, "{err}");
    let before = read_all(&out);
    // Something in the way of failures.csv; the new run (4 encounters) differs in every file.
    std::fs::remove_file(out.join("failures.csv")).unwrap();
    std::fs::create_dir(out.join("failures.csv")).unwrap();
    let (code, err) = run_outputs(tmp.path(), 4, &out);
    assert_eq!(code, 2, "{err}");
    assert_eq!(
        err.lines().next().unwrap(),
        format!("seebeseen: {}/failures.csv: is a directory (expected a file or nothing; remove it)", out.display())
    );
    let after = read_all(&out);
    assert_eq!((&after[0], &after[2]), (&before[0], &before[2]), "encounters.csv and summary.json unchanged");
    assert!(temporaries(&out).is_empty(), "temporary files left: {:?}", temporaries(&out));
    // Out of the way, the same run commits all three.
    std::fs::remove_dir(out.join("failures.csv")).unwrap();
    let (code, err) = run_outputs(tmp.path(), 4, &out);
    assert_eq!(code, 0, "{err}");
    let text = String::from_utf8(std::fs::read(out.join("encounters.csv")).unwrap()).unwrap();
    assert_eq!(text.lines().count(), 1 + 4);
    assert!(read_all(&out).iter().all(Option::is_some));
}

/// A disk that fills up while the new outputs are staged keeps all previous outputs: the tmpfs
/// holds the previous files plus all but one page of the new ones.
#[test]
fn a_run_on_a_disk_that_fills_while_staging_keeps_every_previous_output() {
    let tmp = tempfile::tempdir().unwrap();
    let (old, new) = (tmp.path().join("old"), tmp.path().join("new"));
    for (dir, n) in [(&old, 3), (&new, 4)] {
        let (code, err) = run_outputs(tmp.path(), n, dir);
        assert_eq!(code, 0, "{err}");
    }
    let pages =
        |dir: &Path| -> u64 { RUN_FILES.iter().map(|f| dir.join(f).metadata().unwrap().len().div_ceil(4096)).sum() };
    let size_kib = 4 * (pages(&old) + pages(&new) - 1);
    let fs = match Tmpfs::mount(&format!("{size_kib}k")) {
        Ok(fs) => fs,
        Err(why) => return println!("skipped: {why} (needs root and mount)"),
    };
    let out = fs.path().join("run");
    std::fs::create_dir(&out).unwrap();
    for f in RUN_FILES {
        std::fs::copy(old.join(f), out.join(f)).unwrap();
    }
    let before = read_all(&out);
    let (code, err) = run_outputs(tmp.path(), 4, &out);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.starts_with(&format!("seebeseen: {}/", out.display())) && err.contains("No space left on device"),
        "{err}"
    );
    assert_eq!(read_all(&out), before, "every previous output unchanged");
    assert!(temporaries(&out).is_empty(), "temporary files left: {:?}", temporaries(&out));
}
