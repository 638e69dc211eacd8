//! Checkpoint chunks: the per-(configuration, encounter) rows of a block of encounter ids of one
//! set, written atomically as one text file, so an interrupted run resumes without redoing
//! finished chunks. Chunk boundaries are multiples of `chunk_encounters` clipped to the shard's
//! id range; the final files are assembled from the rows alone, so merged shards equal an
//! unsharded run byte for byte.
//!
//! File `chunks/<set short>-<lo>-<hi>.txt`:
//! ```text
//! seebeseen-study-chunk 1
//! experiment_sha256 <hex>
//! set <short> ids <lo> <hi>
//! config <config_id> <n rows>
//! <encounters/<config_id>.csv row> …
//! failures <n>
//! <config_id>,<encounter_id>,<reason> …
//! end
//! ```

use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};

use super::StudyError;
use crate::io::Location;

/// First line of a chunk file.
pub const CHUNK_MAGIC: &str = "seebeseen-study-chunk 1";

/// The chunks of a shard's id range: cut at multiples of `chunk`.
pub fn chunk_ranges(ids: RangeInclusive<u64>, chunk: u64) -> Vec<(u64, u64)> {
    let (mut lo, hi) = (*ids.start(), *ids.end());
    let mut out = Vec::new();
    while lo <= hi && hi > 0 {
        let end = ((lo - 1) / chunk + 1).saturating_mul(chunk).min(hi);
        out.push((lo, end));
        lo = end + 1;
    }
    out
}

/// Path of a chunk file under `dir`.
pub fn chunk_path(dir: &Path, short: &str, lo: u64, hi: u64) -> PathBuf {
    dir.join("chunks").join(format!("{short}-{lo}-{hi}.txt"))
}

/// A failed (configuration id, encounter id, reason).
pub type Failure = (String, u64, String);

/// One chunk's content.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Chunk {
    /// Per configuration of the set (in plan order): (config id, rows).
    pub rows: Vec<(String, Vec<String>)>,
    /// (config id, encounter id, reason).
    pub failures: Vec<Failure>,
}

impl Chunk {
    /// The file text.
    pub fn to_text(&self, hash: &str, short: &str, lo: u64, hi: u64) -> String {
        let mut s = format!("{CHUNK_MAGIC}\nexperiment_sha256 {hash}\nset {short} ids {lo} {hi}\n");
        for (id, rows) in &self.rows {
            s.push_str(&format!("config {id} {}\n", rows.len()));
            for r in rows {
                s.push_str(r);
                s.push('\n');
            }
        }
        s.push_str(&format!("failures {}\n", self.failures.len()));
        for (c, e, r) in &self.failures {
            s.push_str(&format!("{c},{e},{}\n", r.replace(['\n', '\r'], " ")));
        }
        s.push_str("end\n");
        s
    }

    /// Parses a chunk file; `Ok(None)` when it is incomplete or malformed (it is then
    /// recomputed), an error when it belongs to another experiment.
    pub fn read(
        path: &Path,
        hash: &str,
        short: &str,
        lo: u64,
        hi: u64,
        configs: &[&str],
    ) -> Result<Option<Self>, StudyError> {
        let Ok(text) = std::fs::read_to_string(path) else { return Ok(None) };
        let mut lines = text.lines();
        if lines.next() != Some(CHUNK_MAGIC) {
            return Ok(None);
        }
        match lines.next().and_then(|l| l.strip_prefix("experiment_sha256 ")) {
            Some(h) if h == hash => {}
            Some(h) => {
                return Err(StudyError::Invalid {
                    location: Location::file(path).at_line(2),
                    message: format!(
                        "checkpoint of another experiment (sha256 {h}; this run is {hash}): use another --out or remove it"
                    ),
                });
            }
            None => return Ok(None),
        }
        if lines.next() != Some(format!("set {short} ids {lo} {hi}").as_str()) {
            return Ok(None);
        }
        let mut chunk = Chunk::default();
        for want in configs {
            let Some(head) = lines.next().and_then(|l| l.strip_prefix("config ")) else { return Ok(None) };
            let Some((id, n)) = head.split_once(' ') else { return Ok(None) };
            let Ok(n) = n.parse::<usize>() else { return Ok(None) };
            if id != *want || n as u64 > hi - lo + 1 {
                return Ok(None);
            }
            let mut rows = Vec::with_capacity(n);
            for _ in 0..n {
                let Some(r) = lines.next() else { return Ok(None) };
                rows.push(r.to_string());
            }
            chunk.rows.push((id.to_string(), rows));
        }
        let Some(n) = lines.next().and_then(|l| l.strip_prefix("failures ")).and_then(|n| n.parse::<usize>().ok())
        else {
            return Ok(None);
        };
        for _ in 0..n {
            let Some(l) = lines.next() else { return Ok(None) };
            let mut it = l.splitn(3, ',');
            let (Some(c), Some(e), Some(r)) = (it.next(), it.next().and_then(|e| e.parse().ok()), it.next()) else {
                return Ok(None);
            };
            chunk.failures.push((c.to_string(), e, r.to_string()));
        }
        if lines.next() != Some("end") || lines.next().is_some() {
            return Ok(None);
        }
        Ok(Some(chunk))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunks_cut_at_multiples_and_cover_the_range() {
        assert_eq!(chunk_ranges(1..=2500, 1000), vec![(1, 1000), (1001, 2000), (2001, 2500)]);
        assert_eq!(chunk_ranges(334..=666, 100), vec![(334, 400), (401, 500), (501, 600), (601, 666)]);
        assert_eq!(chunk_ranges(RangeInclusive::new(5, 4), 100), vec![]);
    }

    #[test]
    fn chunk_text_round_trips_and_truncation_is_detected() {
        let c = Chunk {
            rows: vec![("a".into(), vec!["1,2".into(), "3,4".into()]), ("b".into(), vec![])],
            failures: vec![("b".into(), 2, "encounter 2: bad, really".into())],
        };
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("c.txt");
        let text = c.to_text("h", "fw", 1, 2);
        std::fs::write(&p, &text).unwrap();
        assert_eq!(Chunk::read(&p, "h", "fw", 1, 2, &["a", "b"]).unwrap(), Some(c));
        std::fs::write(&p, &text[..text.len() - 4]).unwrap();
        assert_eq!(Chunk::read(&p, "h", "fw", 1, 2, &["a", "b"]).unwrap(), None);
        std::fs::write(&p, &text).unwrap();
        let e = Chunk::read(&p, "other", "fw", 1, 2, &["a", "b"]).unwrap_err().to_string();
        assert!(e.contains("line 2: checkpoint of another experiment (sha256 h; this run is other)"), "{e}");
    }
}
