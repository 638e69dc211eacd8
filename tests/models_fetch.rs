//! `seebeseen models fetch` against a loopback HTTP server (no test touches the internet):
//! success and re-run, sha256 mismatch, HTTP 404, files already present. The served bytes are
//! the reference copies of the model files (read in place).

use std::collections::HashMap;
use std::io::{BufRead, BufReader, Write};
use std::net::TcpListener;
use std::path::Path;
use std::process::Command;
use std::sync::{Arc, Mutex};

use crate::util::reference;
use seebeseen::encounter::{FetchError, FetchStatus, MODEL_ASSETS, fetch_models};

/// A loopback server: `routes` maps request paths to bodies (missing paths get 404); every
/// requested path is recorded. Returns the base URL and the request log.
fn serve(routes: HashMap<String, Vec<u8>>) -> (String, Arc<Mutex<Vec<String>>>) {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let base = format!("http://{}", listener.local_addr().unwrap());
    let log = Arc::new(Mutex::new(Vec::new()));
    let seen = Arc::clone(&log);
    std::thread::spawn(move || {
        for stream in listener.incoming() {
            let Ok(mut stream) = stream else { continue };
            let mut reader = BufReader::new(stream.try_clone().unwrap());
            let mut request = String::new();
            if reader.read_line(&mut request).is_err() {
                continue;
            }
            let mut line = String::new();
            while reader.read_line(&mut line).is_ok_and(|n| n > 2) {
                line.clear();
            }
            let path = request.split_whitespace().nth(1).unwrap_or("").to_string();
            seen.lock().unwrap().push(path.clone());
            let (status, body) = match routes.get(&path) {
                Some(b) => ("200 OK", b.clone()),
                None => ("404 Not Found", b"no such file".to_vec()),
            };
            let head = format!("HTTP/1.1 {status}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n", body.len());
            let _ = stream.write_all(head.as_bytes()).and_then(|_| stream.write_all(&body));
        }
    });
    (base, log)
}

/// The reference bytes of every asset, keyed by URL path (`/model/...`, `/LICENSE`).
fn reference_routes() -> Option<HashMap<String, Vec<u8>>> {
    let dir = reference::path("em-model-manned-bayes")?;
    Some(
        MODEL_ASSETS
            .iter()
            .map(|a| (format!("/{}", a.repo_path), std::fs::read(dir.join(a.repo_path)).unwrap()))
            .collect(),
    )
}

fn fetch(dir: &Path, base: &str) -> Result<Vec<FetchStatus>, FetchError> {
    fetch_models(dir, base, &mut |_, _| {}).map(|v| v.into_iter().map(|(_, s)| s).collect())
}

#[test]
fn fetch_downloads_verifies_and_skips_on_rerun() {
    let Some(routes) = reference_routes() else { return };
    let (base, log) = serve(routes.clone());
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("models");
    let exe = env!("CARGO_BIN_EXE_seebeseen");
    let out =
        Command::new(exe).args(["models", "fetch", "--dir"]).arg(&dir).args(["--base-url", &base]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.matches("downloaded, sha256 ok").count(), MODEL_ASSETS.len(), "{text}");
    for a in &MODEL_ASSETS {
        let bytes = std::fs::read(dir.join(a.file_name)).unwrap();
        assert_eq!(seebeseen::io::sha256_hex(&bytes), a.sha256);
        assert_eq!(bytes.len() as u64, a.bytes, "{}", a.file_name);
    }
    assert_eq!(log.lock().unwrap().len(), MODEL_ASSETS.len());
    // Second run: everything present, nothing requested.
    assert_eq!(fetch(&dir, &base).unwrap(), vec![FetchStatus::Present; MODEL_ASSETS.len()]);
    assert_eq!(log.lock().unwrap().len(), MODEL_ASSETS.len());
    // No temporary files are left next to the outputs.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), MODEL_ASSETS.len());
}

#[test]
fn fetch_rejects_a_hash_mismatch_and_writes_nothing() {
    let Some(mut routes) = reference_routes() else { return };
    let fwse = &MODEL_ASSETS[0];
    let body = routes.get_mut(&format!("/{}", fwse.repo_path)).unwrap();
    body[100] ^= 1;
    let actual = seebeseen::io::sha256_hex(body);
    let (base, _) = serve(routes);
    let tmp = tempfile::tempdir().unwrap();
    let err = fetch(tmp.path(), &base).unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, FetchError::Checksum { .. }), "{msg}");
    assert!(msg.contains(fwse.sha256) && msg.contains(&actual) && msg.contains("596767 bytes"), "{msg}");
    assert!(!tmp.path().join(fwse.file_name).exists());
    assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 0, "nothing written");
}

#[test]
fn fetch_reports_http_404_with_url_and_exit_code_2() {
    let Some(mut routes) = reference_routes() else { return };
    let rotor = &MODEL_ASSETS[1];
    routes.remove(&format!("/{}", rotor.repo_path));
    let (base, _) = serve(routes);
    let tmp = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_seebeseen"))
        .args(["models", "fetch", "--dir"])
        .arg(tmp.path())
        .args(["--base-url", &base])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.starts_with("seebeseen: GET ") && err.contains("HTTP 404") && err.contains(rotor.repo_path), "{err}");
    // The file before the failing one was written; the failing one was not.
    assert!(tmp.path().join(MODEL_ASSETS[0].file_name).is_file());
    assert!(!tmp.path().join(rotor.file_name).exists());
}

#[test]
fn fetch_skips_files_already_present_and_replaces_wrong_ones() {
    let Some(routes) = reference_routes() else { return };
    let (base, log) = serve(routes.clone());
    let tmp = tempfile::tempdir().unwrap();
    let (good, bad) = (&MODEL_ASSETS[0], &MODEL_ASSETS[2]);
    std::fs::write(tmp.path().join(good.file_name), &routes[&format!("/{}", good.repo_path)]).unwrap();
    std::fs::write(tmp.path().join(bad.file_name), b"stale").unwrap();
    let status = fetch(tmp.path(), &base).unwrap();
    assert_eq!(status[0], FetchStatus::Present);
    assert_eq!(status[2], FetchStatus::Replaced);
    assert_eq!(status.iter().filter(|s| **s == FetchStatus::Downloaded).count(), MODEL_ASSETS.len() - 2);
    let requested = log.lock().unwrap().clone();
    assert!(!requested.contains(&format!("/{}", good.repo_path)), "{requested:?}");
    assert_eq!(requested.len(), MODEL_ASSETS.len() - 1);
    let replaced = std::fs::read(tmp.path().join(bad.file_name)).unwrap();
    assert_eq!(seebeseen::io::sha256_hex(&replaced), bad.sha256);
}
