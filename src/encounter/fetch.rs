//! Download of the MIT LL encounter-model files (spec `encounters.md` §0, §5) from the public
//! GitHub repository `Airspace-Encounter-Models/em-model-manned-bayes` at a pinned commit,
//! verified against pinned sha256 values, written atomically (`seebeseen models fetch`).
//!
//! The three OpenSky 1200-code v1.2 models (fixed-wing single-engine and rotorcraft for the
//! study's two sets, fixed-wing multi-engine as the third class) are fetched together with the
//! repository's BSD-2-Clause licence and the `model/README.md` distribution statement, which
//! must travel with the files. A file already present with the pinned hash is not downloaded
//! again; a present file with another hash is replaced.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::time::Duration;

use crate::io::{atomic_write, sha256_hex};

/// GitHub repository of the models.
pub const MODEL_REPO: &str = "Airspace-Encounter-Models/em-model-manned-bayes";

/// Pinned commit (repository HEAD of 2023-12-01; the model files last changed in 8bb3572).
pub const MODEL_COMMIT: &str = "55bcfd688e5abe7c0288db6fa5cda91edb308cb2";

/// Largest accepted response, bytes (the largest file is 596,767 bytes).
const MAX_BYTES: u64 = 8 << 20;

/// One file to fetch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelAsset {
    /// Path inside the repository (appended to the base URL).
    pub repo_path: &'static str,
    /// File name written into the target directory.
    pub file_name: &'static str,
    /// Pinned sha256 (lower-case hex).
    pub sha256: &'static str,
    /// Size at the pinned commit, bytes.
    pub bytes: u64,
}

/// The files `models fetch` downloads (sha256 and sizes from spec §0 / the reference copy).
pub const MODEL_ASSETS: [ModelAsset; 5] = [
    ModelAsset {
        repo_path: "model/uncor_1200only_fwse_v1p2.txt",
        file_name: "uncor_1200only_fwse_v1p2.txt",
        sha256: "a40e47d0cd0735055017f572036bba4fa30cc44b54a5eda256416d891b465786",
        bytes: 596_767,
    },
    ModelAsset {
        repo_path: "model/uncor_1200only_rotorcraft_v1p2.txt",
        file_name: "uncor_1200only_rotorcraft_v1p2.txt",
        sha256: "8556f14eab7117592439d4ed8c6e9551def98ef57aa62f1155772a447b75b34c",
        bytes: 554_804,
    },
    ModelAsset {
        repo_path: "model/uncor_1200only_fwme_v1p2.txt",
        file_name: "uncor_1200only_fwme_v1p2.txt",
        sha256: "2ba522ede4a10aa7b007b9ee8fbb6c4da2325578881c662e3f7b76c0cb30c3cf",
        bytes: 552_080,
    },
    ModelAsset {
        repo_path: "LICENSE",
        file_name: "LICENSE",
        sha256: "a338eb86b8cea5cd14a9b41cbe8db0fc0bf752b8d196e0e08df6b85e3ee60d82",
        bytes: 1_352,
    },
    ModelAsset {
        repo_path: "model/README.md",
        file_name: "README.md",
        sha256: "c0bb19869cad85426d73168ec319eb82519639966b49321bcc8fdce74d68e3fb",
        bytes: 2_559,
    },
];

/// The default base URL: raw files of [`MODEL_REPO`] at [`MODEL_COMMIT`].
pub fn default_base_url() -> String {
    format!("https://raw.githubusercontent.com/{MODEL_REPO}/{MODEL_COMMIT}")
}

/// What happened to one file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FetchStatus {
    /// Already present with the pinned hash; not downloaded.
    Present,
    /// Downloaded, verified and written.
    Downloaded,
    /// A file with another hash was present and has been replaced by the verified download.
    Replaced,
}

/// Why a fetch failed.
#[derive(Debug, thiserror::Error)]
pub enum FetchError {
    /// The server answered with another status than 200.
    #[error("GET {url}: HTTP {status} {reason} (expected 200 OK)")]
    Http {
        /// Requested URL.
        url: String,
        /// HTTP status code.
        status: u16,
        /// Reason phrase.
        reason: String,
    },
    /// Connection, TLS or protocol failure.
    #[error("GET {url}: {message}")]
    Transport {
        /// Requested URL.
        url: String,
        /// Cause.
        message: String,
    },
    /// The body does not have the pinned hash.
    #[error("GET {url}: sha256 mismatch: expected {expected}, got {actual} ({bytes} bytes); nothing written to {path}")]
    Checksum {
        /// Requested URL.
        url: String,
        /// Pinned sha256.
        expected: &'static str,
        /// sha256 of the body.
        actual: String,
        /// Body length.
        bytes: usize,
        /// Target file.
        path: PathBuf,
    },
    /// The body exceeds [`MAX_BYTES`].
    #[error("GET {url}: response larger than {limit} bytes (expected a model file below that)")]
    TooLarge {
        /// Requested URL.
        url: String,
        /// Limit, bytes.
        limit: u64,
    },
    /// Reading or writing a local file failed.
    #[error("{}: {error}", path.display())]
    Io {
        /// Local path.
        path: PathBuf,
        /// Cause (in the message, not the `source()`).
        error: std::io::Error,
    },
}

/// Fetches every [`MODEL_ASSETS`] file into `dir` (created if missing) from `base_url`
/// (`{base_url}/{repo_path}`; [`default_base_url`] for GitHub). `report` is called once per
/// file as soon as it is done. Stops at the first error; files finished before stay.
pub fn fetch_models(
    dir: &Path,
    base_url: &str,
    report: &mut dyn FnMut(&ModelAsset, FetchStatus),
) -> Result<Vec<(PathBuf, FetchStatus)>, FetchError> {
    std::fs::create_dir_all(dir).map_err(|error| FetchError::Io { path: dir.to_path_buf(), error })?;
    let agent =
        ureq::AgentBuilder::new().timeout_connect(Duration::from_secs(30)).timeout(Duration::from_secs(300)).build();
    let base = base_url.trim_end_matches('/');
    let mut done = Vec::new();
    for asset in &MODEL_ASSETS {
        let path = dir.join(asset.file_name);
        let existing = match std::fs::read(&path) {
            Ok(bytes) => Some(sha256_hex(&bytes)),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
            Err(error) => return Err(FetchError::Io { path, error }),
        };
        if existing.as_deref() == Some(asset.sha256) {
            report(asset, FetchStatus::Present);
            done.push((path, FetchStatus::Present));
            continue;
        }
        let url = format!("{base}/{}", asset.repo_path);
        let body = get(&agent, &url)?;
        let actual = sha256_hex(&body);
        if actual != asset.sha256 {
            return Err(FetchError::Checksum { url, expected: asset.sha256, actual, bytes: body.len(), path });
        }
        atomic_write(&path, &body).map_err(|error| FetchError::Io { path: path.clone(), error })?;
        let status = if existing.is_some() { FetchStatus::Replaced } else { FetchStatus::Downloaded };
        report(asset, status);
        done.push((path, status));
    }
    Ok(done)
}

fn get(agent: &ureq::Agent, url: &str) -> Result<Vec<u8>, FetchError> {
    let response = match agent.get(url).call() {
        Ok(r) => r,
        Err(ureq::Error::Status(status, r)) => {
            return Err(FetchError::Http { url: url.into(), status, reason: r.status_text().to_string() });
        }
        Err(ureq::Error::Transport(t)) => {
            return Err(FetchError::Transport { url: url.into(), message: t.to_string() });
        }
    };
    let mut body = Vec::new();
    response
        .into_reader()
        .take(MAX_BYTES + 1)
        .read_to_end(&mut body)
        .map_err(|e| FetchError::Transport { url: url.into(), message: format!("reading the body: {e}") })?;
    if body.len() as u64 > MAX_BYTES {
        return Err(FetchError::TooLarge { url: url.into(), limit: MAX_BYTES });
    }
    Ok(body)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assets_are_pinned_consistently() {
        assert_eq!(MODEL_COMMIT.len(), 40);
        for a in &MODEL_ASSETS {
            assert_eq!(a.sha256.len(), 64);
            assert!(a.sha256.bytes().all(|c| c.is_ascii_hexdigit() && !c.is_ascii_uppercase()));
            assert!(a.repo_path.ends_with(a.file_name) && a.bytes > 0 && a.bytes < MAX_BYTES);
        }
        assert!(default_base_url().ends_with(MODEL_COMMIT));
    }
}
