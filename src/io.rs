//! Input/output helpers shared by every format: located errors and atomic writes.
//!
//! * [`Location`] names where bad input is: file, line (1-based) and field. Each format's
//!   error enum is wrapped in [`Located`], which renders as
//!   `area_tables/c172.csv: line 17: field a_ft: negative area -3.2 (expected ≥ 0 ft²)`.
//!
//! One rule for every error type of the crate: an error whose message embeds its cause (as
//! `Located` embeds its kind, or `"{}: {error}"` an I/O error) does not also return that cause
//! from [`std::error::Error::source`]. The command line prints the whole chain once
//! (`seebeseen: {e:#}`), so a cause that was both would be printed twice. A variant that only
//! forwards another error is `#[error(transparent)]`.
//! * [`atomic_write`] and [`AtomicFile`] never leave a half-written output: data go to a
//!   temporary file in the target's directory, are flushed and synced, then renamed over the
//!   target. A crash leaves either the old file or the new one.

use std::fmt;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Where in an input a problem was found.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Location {
    /// File (or a label such as `<embedded areas.bin>`).
    pub path: PathBuf,
    /// 1-based line number, when the format is line-oriented.
    pub line: Option<usize>,
    /// Field, key, column or section name.
    pub field: Option<String>,
}

impl Location {
    /// A location naming only a file.
    pub fn file(path: impl Into<PathBuf>) -> Self {
        Self { path: path.into(), line: None, field: None }
    }

    /// The same location at a 1-based line.
    pub fn at_line(mut self, line: usize) -> Self {
        self.line = Some(line);
        self
    }

    /// The same location with a field name.
    pub fn with_field(mut self, field: impl Into<String>) -> Self {
        self.field = Some(field.into());
        self
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.path.display())?;
        if let Some(line) = self.line {
            write!(f, ": line {line}")?;
        }
        if let Some(field) = &self.field {
            write!(f, ": field {field}")?;
        }
        Ok(())
    }
}

/// An error of kind `E` at a [`Location`]. The message embeds `kind`, so `kind` is not the
/// [`source`](std::error::Error::source) (module documentation).
#[derive(Debug, thiserror::Error)]
#[error("{location}: {kind}")]
pub struct Located<E: std::error::Error + 'static> {
    /// Where.
    pub location: Location,
    /// What.
    pub kind: E,
}

impl<E: std::error::Error + 'static> Located<E> {
    /// Wraps `kind` at `location`.
    pub fn new(location: Location, kind: E) -> Self {
        Self { location, kind }
    }
}

/// Writes `bytes` to `path` atomically (temporary file in the same directory, fsync, rename).
pub fn atomic_write(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut f = AtomicFile::create(path)?;
    f.write_all(bytes)?;
    f.commit()
}

/// A file that appears at its path only when [`AtomicFile::commit`] succeeds.
///
/// Dropping it without committing removes the temporary file and leaves any previous file at
/// the path untouched.
#[derive(Debug)]
pub struct AtomicFile {
    target: PathBuf,
    tmp: PathBuf,
    file: Option<io::BufWriter<fs::File>>,
}

impl AtomicFile {
    /// Opens a temporary file beside `target`. The directory must exist.
    pub fn create(target: &Path) -> io::Result<Self> {
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let name = target
            .file_name()
            .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "output path has no file name"))?;
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(".tmp.{}.{}", std::process::id(), unique_suffix()));
        let tmp = dir.join(tmp_name);
        // Errors name the target the user asked for, not the hidden temporary file.
        let file = fs::File::create(&tmp).map_err(|e| with_path(e, target))?;
        Ok(Self { target: target.to_path_buf(), tmp, file: Some(io::BufWriter::new(file)) })
    }

    /// Flushes, syncs and renames the temporary file over the target. On failure (disk full,
    /// I/O error) the temporary file is removed and any previous file at the target is kept.
    pub fn commit(mut self) -> io::Result<()> {
        let file = self.file.take().ok_or_else(|| io::Error::other("AtomicFile already committed"))?;
        let result = file
            .into_inner()
            .map_err(|e| e.into_error())
            .and_then(|f| f.sync_all())
            .and_then(|()| fs::rename(&self.tmp, &self.target));
        if result.is_err() {
            let _ = fs::remove_file(&self.tmp);
        }
        result.map_err(|e| with_path(e, &self.target))
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match &mut self.file {
            Some(f) => f.write(buf),
            None => Err(io::Error::other("AtomicFile already committed")),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.file {
            Some(f) => f.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = fs::remove_file(&self.tmp);
        }
    }
}

fn unique_suffix() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    COUNTER.fetch_add(1, Ordering::Relaxed)
}

/// Adds the path to an I/O error message (std's errors do not carry it).
pub fn with_path(e: io::Error, path: &Path) -> io::Error {
    io::Error::new(e.kind(), format!("{}: {e}", path.display()))
}

/// Lower-case hex SHA-256 of `bytes` (mesh and encounter-file provenance).
pub fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::Digest;
    let digest = sha2::Sha256::digest(bytes);
    let mut s = String::with_capacity(64);
    for b in digest {
        s.push_str(&format!("{b:02x}"));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The kind is in the message, so it is not the source too (it would print twice).
    #[test]
    fn located_embeds_its_kind_and_has_no_source() {
        let e = Located::new(Location::file("f.txt").at_line(3), io::Error::other("boom"));
        assert_eq!(e.to_string(), "f.txt: line 3: boom");
        assert!(std::error::Error::source(&e).is_none());
    }

    #[test]
    fn location_renders_all_parts() {
        let l = Location::file("area_tables/c172.csv").at_line(17).with_field("a_ft");
        assert_eq!(l.to_string(), "area_tables/c172.csv: line 17: field a_ft");
    }

    #[test]
    fn atomic_write_replaces_and_uncommitted_leaves_old() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.txt");
        atomic_write(&p, b"one").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"one");
        {
            let mut f = AtomicFile::create(&p).unwrap();
            f.write_all(b"two, never committed").unwrap();
        }
        assert_eq!(fs::read(&p).unwrap(), b"one");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1, "temporary file left behind");
        atomic_write(&p, b"three").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"three");
    }

    #[test]
    fn failed_commit_removes_the_temporary_and_names_the_target() {
        let dir = tempfile::tempdir().unwrap();
        // The rename fails: the target is a non-empty directory.
        let target = dir.path().join("out");
        fs::create_dir(&target).unwrap();
        fs::write(target.join("keep"), b"x").unwrap();
        let e = atomic_write(&target, b"data").unwrap_err().to_string();
        assert!(e.starts_with(&format!("{}: ", target.display())), "{e}");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1, "temporary file left behind");
        let e = AtomicFile::create(&dir.path().join("missing/out.txt")).unwrap_err().to_string();
        assert!(e.starts_with(&format!("{}: ", dir.path().join("missing/out.txt").display())), "{e}");
    }

    #[test]
    fn sha256_of_empty() {
        assert_eq!(sha256_hex(b""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    }
}
