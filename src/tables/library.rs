//! The airframe library: ICAO type designator → projected-area table, at run time.
//!
//! Sources:
//! * a packed `areas.bin` ([`AirframeLibrary::from_pack_bytes`]; the built-in pack is
//!   embedded in the binary, [`AirframeLibrary::builtin`]);
//! * a directory of DEGAS-format CSV tables, one `<designator>.csv` per type
//!   ([`AirframeLibrary::from_dir`], `--area-tables DIR`), e.g. the DEGAS `target_area/` folder;
//! * the DEGAS tables themselves, embedded in the binary from `area_tables/degas/`
//!   ([`AirframeLibrary::builtin_degas`], area source `degas`). Their CSV texts are parsed on
//!   the first lookup of each type, so a run pays only for the types it uses.
//!
//! Libraries stack: [`AirframeLibrary::layered_over`] puts a user's tables over a built-in set,
//! so a type of the user's set overrides the type of the same name and every other type comes
//! from the set below. Each table remembers its origin ([`AirframeLibrary::origin`]: the CSV
//! file, the pack, or [`BUILTIN_ORIGIN`] / [`DEGAS_BUILTIN_ORIGIN`]) for the provenance of
//! `summary.json` and the study manifest.
//!
//! Every table passes the V7 checks when it is loaded, an embedded DEGAS table on its first
//! lookup (`visual-acquisition.md` §5 V7: layout, az = 360 equal to az = 0, finite positive
//! values; enforced by [`AreaTable::new`]). The antipodal
//! symmetry deviation is computed for each table and reported as a [`TableWarning`] above 1 %
//! (the worst DEGAS table is 0.97 %); it never rejects a table.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use super::{AreaPack, AreaTable, TableError, degas_csv};
use crate::io::Located;

// `DEGAS_TABLES`: (designator, file name, CSV text) of `area_tables/degas/`, from build.rs.
include!(concat!(env!("OUT_DIR"), "/degas_tables.rs"));

/// Label of the embedded DEGAS tables (messages, manifests).
pub const DEGAS_BUILTIN_LABEL: &str = "<embedded area_tables/degas>";

/// Origin of a table of the built-in pack (`area_tables/areas.bin`), in provenance records.
pub const BUILTIN_ORIGIN: &str = "builtin:seebeseen";

/// Origin of a built-in DEGAS table (`area_tables/degas/`), in provenance records.
pub const DEGAS_BUILTIN_ORIGIN: &str = "builtin:degas";

/// Joins the labels of a library and the one it is layered over (messages, manifests).
const LAYERED_OVER: &str = " layered over ";

/// Antipodal deviation above which a loaded table is reported (spec V7: 1 %).
pub const ANTIPODAL_WARN_FRACTION: f64 = 0.01;

/// A non-fatal finding about a loaded table.
#[derive(Debug, Clone, PartialEq)]
pub struct TableWarning {
    /// Type designator.
    pub icao: String,
    /// Where the table came from (file or pack label).
    pub source: String,
    /// Mean antipodal deviation |A(az, el) − A(az+180, −el)| / max, as a fraction.
    pub antipodal_deviation: f64,
}

impl fmt::Display for TableWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: table {}: antipodal deviation {:.2}% exceeds {:.0}% (spec V7; orthographic silhouettes give 0)",
            self.source,
            self.icao,
            100.0 * self.antipodal_deviation,
            100.0 * ANTIPODAL_WARN_FRACTION
        )
    }
}

/// Why a library could not be loaded or a type not found.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LibraryError {
    /// The designator is not in the library (nor in any library it is layered over).
    #[error("unknown aircraft type {name:?} in {source_label}{}", suggestion_text(.suggestions))]
    UnknownType {
        /// The designator asked for.
        name: String,
        /// Where the library came from; a layered library names every layer, top first
        /// (`DIR layered over <embedded areas.bin>`).
        source_label: String,
        /// Close matches (edit distance ≤ 2 or common prefix), best first.
        suggestions: Vec<String>,
    },
    /// A directory or file could not be read.
    #[error("{path}: {error}")]
    Io {
        /// The path.
        path: PathBuf,
        /// The I/O error (in the message, not the `source()`).
        error: std::io::Error,
    },
    /// A file is neither an area pack nor a DEGAS-format table.
    #[error("{path}: {reason}")]
    NotATable {
        /// The path.
        path: PathBuf,
        /// What it is not.
        reason: &'static str,
    },
    /// A CSV table is malformed (located: file, line, field).
    #[error(transparent)]
    Table(#[from] Located<TableError>),
    /// A pack is malformed.
    #[error("{source_label}: {kind}")]
    Pack {
        /// Pack label (path or `<embedded areas.bin>`).
        source_label: String,
        /// What is wrong.
        kind: TableError,
    },
    /// The directory holds no `<designator>.csv` table.
    #[error("{0}: no area tables found (expected files named <icao>.csv in the DEGAS format)")]
    Empty(PathBuf),
    /// This build has no embedded pack.
    #[error(
        "this build has no built-in area tables (area_tables/areas.bin was missing at build time); use only your own tables: --area-tables DIR --area-tables-only (a directory of DEGAS-format CSVs), or over = \"none\" in an [[area_source]]"
    )]
    NoBuiltin,
    /// This build has no embedded DEGAS tables.
    #[error(
        "this build has no built-in DEGAS area tables (area_tables/degas/ was missing at build time); pass --area-tables DIR (the DEGAS target_area folder)"
    )]
    NoBuiltinDegas,
}

fn suggestion_text(s: &[String]) -> String {
    if s.is_empty() {
        " (no close match; designators are ICAO codes such as c172, b738, p28a)".to_string()
    } else {
        format!(" (did you mean {}?)", s.join(", "))
    }
}

/// One table of a library and where it came from.
#[derive(Debug, Clone)]
struct Slot {
    entry: Entry,
    /// The CSV file, the pack label or `builtin:…` ([`AirframeLibrary::origin`]).
    origin: String,
}

impl Slot {
    /// The table, if it is in memory ([`Entry::table`]).
    fn table(&self) -> Option<&AreaTable> {
        self.entry.table()
    }
}

/// One table of a library: in memory, or an embedded CSV text parsed on first use.
#[derive(Debug, Clone)]
enum Entry {
    Loaded(AreaTable),
    Embedded { file: &'static str, text: &'static str, parsed: OnceLock<AreaTable> },
}

impl Entry {
    /// The table, if it is in memory (loaded, or embedded and already looked up).
    fn table(&self) -> Option<&AreaTable> {
        match self {
            Entry::Loaded(t) => Some(t),
            Entry::Embedded { parsed, .. } => parsed.get(),
        }
    }
}

/// Projected-area tables keyed by lower-case ICAO designator.
#[derive(Debug, Clone)]
pub struct AirframeLibrary {
    source_label: String,
    tables: BTreeMap<String, Slot>,
}

impl AirframeLibrary {
    /// A library from tables already in memory (e.g. built by a test or a tool); every
    /// table's origin is `source_label`.
    pub fn from_tables(source_label: impl Into<String>, tables: BTreeMap<String, AreaTable>) -> Self {
        let source_label = source_label.into();
        let origin = source_label.clone();
        Self::from_origins(source_label, tables.into_iter().map(|(k, t)| (k, (t, origin.clone()))).collect())
    }

    /// A library from tables with their origins (file path, pack label, `builtin:…`).
    fn from_origins(source_label: String, tables: BTreeMap<String, (AreaTable, String)>) -> Self {
        let tables = tables.into_iter().map(|(k, (t, origin))| (k, Slot { entry: Entry::Loaded(t), origin })).collect();
        Self { source_label, tables }
    }

    /// This library over `base`: a type of `self` overrides the type of the same name in
    /// `base`, every other type is looked up in `base`. The label names both, top first
    /// (`out layered over <embedded areas.bin>`), so an unknown type says where it was sought;
    /// [`AirframeLibrary::origin`] says which layer each type came from. Layers stack:
    /// `a.layered_over(b.layered_over(c))`.
    pub fn layered_over(self, base: AirframeLibrary) -> AirframeLibrary {
        let mut tables = base.tables;
        tables.extend(self.tables);
        AirframeLibrary { source_label: format!("{}{LAYERED_OVER}{}", self.source_label, base.source_label), tables }
    }

    /// The DEGAS projected-area tables (MIT LL `degas-surveillance-jwandrews`, `target_area/`,
    /// X11 licence), embedded byte for byte from `area_tables/degas/` (see `build.rs`): the
    /// study paper's own area source, built-in area source `degas`. Nothing is parsed here;
    /// each type's CSV is parsed and V7-checked on its first [`AirframeLibrary::get`].
    pub fn builtin_degas() -> Result<Self, LibraryError> {
        if DEGAS_TABLES.is_empty() {
            return Err(LibraryError::NoBuiltinDegas);
        }
        let tables = DEGAS_TABLES
            .iter()
            .map(|&(icao, file, text)| {
                let entry = Entry::Embedded { file, text, parsed: OnceLock::new() };
                (icao.to_string(), Slot { entry, origin: DEGAS_BUILTIN_ORIGIN.to_string() })
            })
            .collect();
        Ok(Self { source_label: DEGAS_BUILTIN_LABEL.to_string(), tables })
    }

    /// The tables embedded in this build (`area_tables/areas.bin`, included at compile time
    /// when the file exists; see `build.rs`). Decoded and V7-checked on each call. Each
    /// table's origin is [`BUILTIN_ORIGIN`].
    pub fn builtin() -> Result<Self, LibraryError> {
        #[cfg(seebeseen_builtin_tables)]
        {
            static PACK: &[u8] = include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/area_tables/areas.bin"));
            let mut lib = Self::from_pack_bytes(PACK, "<embedded areas.bin>")?;
            for slot in lib.tables.values_mut() {
                slot.origin = BUILTIN_ORIGIN.to_string();
            }
            Ok(lib)
        }
        #[cfg(not(seebeseen_builtin_tables))]
        {
            Err(LibraryError::NoBuiltin)
        }
    }

    /// Decodes a packed `areas.bin` (format and version checked, every table V7-checked).
    pub fn from_pack_bytes(bytes: &[u8], source_label: impl Into<String>) -> Result<Self, LibraryError> {
        let source_label = source_label.into();
        let pack = AreaPack::from_bytes(bytes)
            .map_err(|kind| LibraryError::Pack { source_label: source_label.clone(), kind })?;
        let tables = pack.tables.into_iter().map(|(k, (t, _))| (k, t)).collect();
        Ok(Self::from_tables(source_label, tables))
    }

    /// Loads every `<designator>.csv` in `dir` (DEGAS format). Files whose stem is not a
    /// designator (1–8 letters or digits, e.g. `3ds_encmdl.csv`) are ignored; stems are
    /// lower-cased. Any malformed table is an error naming its file, line and field. Each
    /// table's origin is its file (`dir/<designator>.csv`).
    pub fn from_dir(dir: &Path) -> Result<Self, LibraryError> {
        let io_err = |error: std::io::Error| LibraryError::Io { path: dir.to_path_buf(), error };
        let mut paths: Vec<(String, PathBuf)> = Vec::new();
        for entry in std::fs::read_dir(dir).map_err(io_err)? {
            let p = entry.map_err(io_err)?.path();
            let is_csv = p.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv"));
            let stem = p.file_stem().map(|s| s.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
            if is_csv && is_designator(&stem) && p.is_file() {
                paths.push((stem, p));
            }
        }
        if paths.is_empty() {
            return Err(LibraryError::Empty(dir.to_path_buf()));
        }
        paths.sort();
        let mut tables = BTreeMap::new();
        for (icao, p) in paths {
            let text = std::fs::read_to_string(&p).map_err(|error| LibraryError::Io { path: p.clone(), error })?;
            tables.insert(icao, (degas_csv::parse(&text, &p)?, p.display().to_string()));
        }
        Ok(Self::from_origins(dir.display().to_string(), tables))
    }

    /// A directory of CSVs ([`AirframeLibrary::from_dir`]), a packed `areas.bin` (recognised by
    /// its magic bytes) or a single `<designator>.csv`.
    pub fn from_path(path: &Path) -> Result<Self, LibraryError> {
        if path.is_dir() {
            return Self::from_dir(path);
        }
        let io_err = |error: std::io::Error| LibraryError::Io { path: path.to_path_buf(), error };
        let bytes = std::fs::read(path).map_err(io_err)?;
        let is_bin = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("bin"));
        if bytes.starts_with(&super::PACK_MAGIC) || is_bin {
            // A `.bin` without the magic is a corrupt or foreign pack, not a CSV table.
            return Self::from_pack_bytes(&bytes, path.display().to_string());
        }
        let stem = path.file_stem().map(|s| s.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
        if !is_designator(&stem) {
            return Err(LibraryError::NotATable {
                path: path.to_path_buf(),
                reason: "not a directory, an area pack or a <designator>.csv table",
            });
        }
        let text = String::from_utf8(bytes).map_err(|_| LibraryError::NotATable {
            path: path.to_path_buf(),
            reason: "not UTF-8 text (expected a DEGAS-format CSV table)",
        })?;
        let table = degas_csv::parse(&text, path)?;
        Ok(Self::from_tables(path.display().to_string(), BTreeMap::from([(stem, table)])))
    }

    /// The table of a type; the designator is matched case-insensitively. Unknown types give
    /// an error listing close matches. An embedded DEGAS table is parsed on its first lookup;
    /// a malformed one is an error naming `<embedded area_tables/degas/<file>>`, line and field.
    pub fn get(&self, icao: &str) -> Result<&AreaTable, LibraryError> {
        let key = icao.trim().to_ascii_lowercase();
        let slot = self.tables.get(&key).ok_or_else(|| LibraryError::UnknownType {
            name: icao.to_string(),
            source_label: self.source_label.clone(),
            suggestions: self.close_matches(&key),
        })?;
        match &slot.entry {
            Entry::Loaded(t) => Ok(t),
            Entry::Embedded { file, text, parsed } => {
                if let Some(t) = parsed.get() {
                    return Ok(t);
                }
                let label = PathBuf::from(format!("<embedded area_tables/degas/{file}>"));
                let table = degas_csv::parse(text, &label)?;
                Ok(parsed.get_or_init(|| table))
            }
        }
    }

    /// Where the table of a type comes from (matched case-insensitively; `None` when the type
    /// is not in the library): its CSV file (`out/glid.csv`), its pack (`tables/areas.bin`),
    /// [`BUILTIN_ORIGIN`] or [`DEGAS_BUILTIN_ORIGIN`].
    pub fn origin(&self, icao: &str) -> Option<&str> {
        self.tables.get(&icao.trim().to_ascii_lowercase()).map(|s| s.origin.as_str())
    }

    /// Designators in the library, sorted.
    pub fn designators(&self) -> impl Iterator<Item = &str> {
        self.tables.keys().map(String::as_str)
    }

    /// Number of types.
    pub fn len(&self) -> usize {
        self.tables.len()
    }

    /// True when the library holds no table.
    pub fn is_empty(&self) -> bool {
        self.tables.is_empty()
    }

    /// Where the tables came from (a layered library: every layer, top first).
    pub fn source_label(&self) -> &str {
        &self.source_label
    }

    /// Tables whose antipodal deviation exceeds [`ANTIPODAL_WARN_FRACTION`], by designator.
    /// Embedded DEGAS tables count only once they have been looked up.
    pub fn warnings(&self) -> Vec<TableWarning> {
        self.tables.iter().filter_map(|(k, s)| s.table().and_then(|t| warning_for(k, t, &s.origin))).collect()
    }

    /// Up to 5 designators within edit distance 2 of `key` or sharing its first 3 characters.
    fn close_matches(&self, key: &str) -> Vec<String> {
        let mut scored: Vec<(usize, &String)> = self
            .tables
            .keys()
            .filter_map(|k| {
                let d = edit_distance(key, k);
                let prefix = key.len() >= 3 && k.starts_with(&key[..3]);
                (d <= 2 || prefix).then_some((d, k))
            })
            .collect();
        scored.sort();
        scored.into_iter().take(5).map(|(_, k)| k.clone()).collect()
    }
}

fn warning_for(icao: &str, t: &AreaTable, source: &str) -> Option<TableWarning> {
    let dev = t.antipodal_deviation();
    (dev > ANTIPODAL_WARN_FRACTION).then(|| TableWarning {
        icao: icao.to_string(),
        source: source.to_string(),
        antipodal_deviation: dev,
    })
}

fn is_designator(s: &str) -> bool {
    !s.is_empty() && s.len() <= 8 && s.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit())
}

/// Levenshtein distance on bytes (designators are ASCII).
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, &ca) in a.iter().enumerate() {
        cur[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::{AzElGrid, PackedTable};

    fn lib() -> AirframeLibrary {
        let g = AzElGrid::default();
        let mut m = BTreeMap::new();
        for (k, name) in ["c172", "c152", "b738", "p28a"].iter().enumerate() {
            m.insert(name.to_string(), AreaTable::new(g, vec![100.0 + k as f64; g.len()]).unwrap());
        }
        AirframeLibrary::from_tables("test", m)
    }

    #[test]
    fn lookup_is_case_insensitive_and_unknown_lists_close_matches() {
        let l = lib();
        assert_eq!(l.get("C172").unwrap().at(0, 0), 100.0);
        let e = l.get("c17").unwrap_err().to_string();
        assert_eq!(e, "unknown aircraft type \"c17\" in test (did you mean c172, c152?)");
        let e = l.get("zzzzzz").unwrap_err().to_string();
        assert!(e.contains("no close match"), "{e}");
        assert_eq!(l.designators().collect::<Vec<_>>(), ["b738", "c152", "c172", "p28a"]);
    }

    #[test]
    fn builtin_degas_tables_are_parsed_on_first_lookup() {
        let l = AirframeLibrary::builtin_degas().unwrap();
        assert_eq!(l.len(), 177);
        assert_eq!(l.source_label(), DEGAS_BUILTIN_LABEL);
        assert!(l.tables.values().all(|e| e.table().is_none()), "nothing parsed up front");
        let c172 = l.get("C172").unwrap();
        // DEGAS c172: front 110 ft², side 118 ft², top 430 ft² (the study's Table I).
        let g = c172.grid();
        assert_eq!((c172.at(0, 6), c172.at(6, 6), c172.at(0, 12)), (110.0, 118.0, 430.0));
        assert_eq!(g.len(), 325);
        let parsed: Vec<&String> = l.tables.iter().filter(|(_, e)| e.table().is_some()).map(|(k, _)| k).collect();
        assert_eq!(parsed, ["c172"]);
        assert!(std::ptr::eq(l.get("c172").unwrap(), c172), "parsed once");
        let e = l.get("c17x").unwrap_err().to_string();
        assert!(e.starts_with("unknown aircraft type \"c17x\" in <embedded area_tables/degas> (did you mean"), "{e}");
        assert!(l.warnings().is_empty(), "{:?}", l.warnings());
    }

    #[test]
    fn edit_distances() {
        assert_eq!(edit_distance("c172", "c172"), 0);
        assert_eq!(edit_distance("c172", "c152"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("b738", "b37"), 2);
    }

    #[test]
    fn pack_round_trip_and_warning_on_asymmetric_table() {
        let g = AzElGrid::default();
        let mut p = AreaPack::new("test", g);
        // Area grows with el: A(az, el) vs A(az+180, −el) differ strongly.
        let v: Vec<f64> = g.cells().map(|(_, el)| 200.0 + el).collect();
        p.insert(PackedTable {
            icao: "c172".into(),
            source_mesh_sha256: String::new(),
            method: "exact".into(),
            a_ft2: v,
        })
        .unwrap();
        let l = AirframeLibrary::from_pack_bytes(&p.to_bytes(), "<test pack>").unwrap();
        assert_eq!(l.len(), 1);
        assert_eq!(l.warnings().len(), 1);
        assert!(l.warnings()[0].to_string().starts_with("<test pack>: table c172: antipodal deviation"));
        let e = AirframeLibrary::from_pack_bytes(b"junk", "x.bin").unwrap_err().to_string();
        assert!(e.starts_with("x.bin: not a seebeseen area pack"), "{e}");
    }

    #[test]
    fn directory_errors_are_located() {
        let dir = tempfile::tempdir().unwrap();
        assert!(matches!(AirframeLibrary::from_dir(dir.path()), Err(LibraryError::Empty(_))));
        let g = AzElGrid::default();
        let good = degas_csv::to_string(&AreaTable::new(g, vec![50.0; g.len()]).unwrap());
        std::fs::write(dir.path().join("c172.csv"), &good).unwrap();
        std::fs::write(dir.path().join("3ds_encmdl.csv"), "3ds,encmdl\n").unwrap();
        let l = AirframeLibrary::from_dir(dir.path()).unwrap();
        assert_eq!(l.len(), 1);
        std::fs::write(dir.path().join("bad1.csv"), good.replacen("50.000", "-1", 3)).unwrap();
        let e = AirframeLibrary::from_dir(dir.path()).unwrap_err().to_string();
        assert!(e.contains("bad1.csv: line 2: field a_ft: non-positive area -1"), "{e}");
        // Single file and pack through from_path.
        let one = AirframeLibrary::from_path(&dir.path().join("c172.csv")).unwrap();
        assert_eq!(one.designators().collect::<Vec<_>>(), ["c172"]);
        let mut pack = AreaPack::new("test", g);
        pack.insert(PackedTable {
            icao: "b738".into(),
            source_mesh_sha256: String::new(),
            method: "exact".into(),
            a_ft2: vec![9.0; g.len()],
        })
        .unwrap();
        let bin = dir.path().join("areas.bin");
        std::fs::write(&bin, pack.to_bytes()).unwrap();
        assert_eq!(AirframeLibrary::from_path(&bin).unwrap().get("b738").unwrap().at(3, 3), 9.0);
        assert!(AirframeLibrary::from_path(&dir.path().join("3ds_encmdl.csv")).is_err());
    }

    #[test]
    fn a_layered_library_overrides_by_name_and_remembers_each_origin() {
        let g = AzElGrid::default();
        let t = |a: f64| AreaTable::new(g, vec![a; g.len()]).unwrap();
        let user =
            AirframeLibrary::from_tables("user", BTreeMap::from([("c172".into(), t(500.0)), ("glid".into(), t(42.0))]));
        let l = user.layered_over(lib());
        assert_eq!(l.len(), 5);
        assert_eq!((l.get("c172").unwrap().at(0, 0), l.get("GLID").unwrap().at(0, 0)), (500.0, 42.0));
        assert_eq!(l.get("b738").unwrap().at(0, 0), 102.0);
        assert_eq!(
            (l.origin("c172"), l.origin("glid"), l.origin("b738"), l.origin("zz")),
            (Some("user"), Some("user"), Some("test"), None)
        );
        assert_eq!(l.source_label(), "user layered over test");
        let e = l.get("c17z").unwrap_err().to_string();
        assert_eq!(e, "unknown aircraft type \"c17z\" in user layered over test (did you mean c172, c152?)");
        // Stacked: the top layer wins, the label names every layer.
        let top = AirframeLibrary::from_tables("top", BTreeMap::from([("b738".into(), t(7.0))]));
        let l = top.layered_over(l);
        assert_eq!((l.get("b738").unwrap().at(0, 0), l.get("c172").unwrap().at(0, 0)), (7.0, 500.0));
        assert_eq!(l.source_label(), "top layered over user layered over test");
    }

    #[test]
    fn origins_name_the_file_or_the_built_in_set() {
        let dir = tempfile::tempdir().unwrap();
        let g = AzElGrid::default();
        std::fs::write(
            dir.path().join("glid.csv"),
            degas_csv::to_string(&AreaTable::new(g, vec![5.0; g.len()]).unwrap()),
        )
        .unwrap();
        let user = AirframeLibrary::from_dir(dir.path()).unwrap();
        let file = dir.path().join("glid.csv").display().to_string();
        assert_eq!(user.origin("glid"), Some(file.as_str()));
        let l = user.layered_over(AirframeLibrary::builtin_degas().unwrap());
        assert_eq!((l.origin("glid"), l.origin("c172")), (Some(file.as_str()), Some(DEGAS_BUILTIN_ORIGIN)));
        assert_eq!(l.source_label(), format!("{} layered over {DEGAS_BUILTIN_LABEL}", dir.path().display()));
    }
}
