//! The packed binary of all tables, `area_tables/areas.bin`.
//!
//! Layout: 8 magic bytes [`PACK_MAGIC`], a little-endian `u32` format version
//! ([`PACK_FORMAT_VERSION`]), then the bincode-2 (standard configuration) encoding of the pack.
//! Readers reject other magics and versions with a clear error, and bound the payload size so
//! corrupt input cannot trigger huge allocations.

use std::collections::BTreeMap;

use super::{AreaTable, AzElGrid, TableError};

/// Magic bytes at the start of `areas.bin`.
pub const PACK_MAGIC: [u8; 8] = *b"SBSAREA\n";
/// Format version written and read by this build.
pub const PACK_FORMAT_VERSION: u32 = 1;
/// Largest accepted payload: 177 types on a 1° grid is 92 MB; allow some headroom.
const MAX_PAYLOAD_BYTES: usize = 256 << 20;

/// The view convention, stored in every pack and printed by the tools.
pub const VIEW_CONVENTION: &str = "viewer direction in the target body frame (x nose, y right wing, z down); \
az_deg = atan2(b_y, b_x) in [0, 360), clockwise from the nose toward the right wing; \
el_deg = atan2(-b_z, hypot(b_x, b_y)), positive when the viewer is above the wing plane (sees the top); \
a_ft2 = orthographic silhouette area in square feet";

/// One table with its provenance.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PackedTable {
    /// Lower-case ICAO type designator (`c172`).
    pub icao: String,
    /// SHA-256 (hex) of the source mesh file the table was computed from.
    pub source_mesh_sha256: String,
    /// Projection method (`exact` or `raster:<settings>`).
    pub method: String,
    /// Areas, el-major, ft².
    pub a_ft2: Vec<f64>,
}

#[derive(serde::Serialize, serde::Deserialize)]
struct Payload {
    tool: String,
    grid_step_deg: u32,
    area_unit: String,
    convention: String,
    tables: Vec<PackedTable>,
}

/// All tables of one grid, keyed by type designator.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaPack {
    /// Name and version of the tool that wrote the pack (`areagen 0.1.0`).
    pub tool: String,
    /// The common grid.
    pub grid: AzElGrid,
    /// Tables with provenance, sorted by designator.
    pub tables: BTreeMap<String, (AreaTable, PackedTable)>,
}

impl AreaPack {
    /// An empty pack.
    pub fn new(tool: impl Into<String>, grid: AzElGrid) -> Self {
        Self { tool: tool.into(), grid, tables: BTreeMap::new() }
    }

    /// Adds a table; the designator must be new and the grid must match the pack's.
    pub fn insert(&mut self, entry: PackedTable) -> Result<(), TableError> {
        check_designator(&entry.icao)?;
        let table = AreaTable::new(self.grid, entry.a_ft2.clone())?;
        if self.tables.contains_key(&entry.icao) {
            return Err(TableError::DuplicateType(entry.icao));
        }
        self.tables.insert(entry.icao.clone(), (table, entry));
        Ok(())
    }

    /// The table of a type.
    pub fn get(&self, icao: &str) -> Option<&AreaTable> {
        self.tables.get(icao).map(|(t, _)| t)
    }

    /// Encodes the pack (deterministic: tables in designator order).
    pub fn to_bytes(&self) -> Vec<u8> {
        let payload = Payload {
            tool: self.tool.clone(),
            grid_step_deg: self.grid.step_deg(),
            area_unit: "ft2".into(),
            convention: VIEW_CONVENTION.into(),
            tables: self.tables.values().map(|(_, p)| p.clone()).collect(),
        };
        let mut out = Vec::with_capacity(16 + self.tables.len() * self.grid.len() * 8);
        out.extend_from_slice(&PACK_MAGIC);
        out.extend_from_slice(&PACK_FORMAT_VERSION.to_le_bytes());
        // Encoding into a Vec cannot fail for these plain types.
        if let Ok(body) = bincode::serde::encode_to_vec(&payload, bincode::config::standard()) {
            out.extend_from_slice(&body);
        }
        out
    }

    /// Decodes and validates a pack.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, TableError> {
        if bytes.len() < 12 || bytes[..8] != PACK_MAGIC {
            return Err(TableError::BadMagic);
        }
        let version = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
        if version != PACK_FORMAT_VERSION {
            return Err(TableError::UnsupportedVersion { found: version, supported: PACK_FORMAT_VERSION });
        }
        let config = bincode::config::standard().with_limit::<MAX_PAYLOAD_BYTES>();
        let (payload, used): (Payload, usize) =
            bincode::serde::decode_from_slice(&bytes[12..], config).map_err(|e| TableError::Decode(e.to_string()))?;
        if used != bytes.len() - 12 {
            return Err(TableError::Decode(format!("{} trailing bytes after the payload", bytes.len() - 12 - used)));
        }
        if payload.area_unit != "ft2" {
            return Err(TableError::Decode(format!("area unit {:?} (expected \"ft2\")", payload.area_unit)));
        }
        let grid = AzElGrid::new(payload.grid_step_deg)?;
        let mut pack = Self::new(payload.tool, grid);
        for t in payload.tables {
            pack.insert(t)?;
        }
        Ok(pack)
    }
}

fn check_designator(icao: &str) -> Result<(), TableError> {
    let ok = !icao.is_empty() && icao.len() <= 8 && icao.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit());
    if ok { Ok(()) } else { Err(TableError::BadDesignator(icao.to_string())) }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pack() -> AreaPack {
        let g = AzElGrid::default();
        let mut p = AreaPack::new("areagen test", g);
        for (k, name) in ["c172", "b738"].iter().enumerate() {
            p.insert(PackedTable {
                icao: name.to_string(),
                source_mesh_sha256: "ab".repeat(32),
                method: "exact".into(),
                a_ft2: vec![10.0 + k as f64; g.len()],
            })
            .unwrap();
        }
        p
    }

    #[test]
    fn round_trip_and_deterministic() {
        let p = pack();
        let b = p.to_bytes();
        assert_eq!(AreaPack::from_bytes(&b).unwrap(), p);
        assert_eq!(pack().to_bytes(), b);
        assert_eq!(p.get("c172").unwrap().at(0, 0), 10.0);
    }

    #[test]
    fn rejects_bad_input() {
        let mut b = pack().to_bytes();
        assert_eq!(AreaPack::from_bytes(b"hello"), Err(TableError::BadMagic));
        b[8] = 9;
        assert_eq!(
            AreaPack::from_bytes(&b).unwrap_err().to_string(),
            "area pack format version 9 is not supported (this build reads version 1); regenerate it with `areagen build`"
        );
        let b = pack().to_bytes();
        assert!(matches!(AreaPack::from_bytes(&b[..b.len() - 7]), Err(TableError::Decode(_))));
        let mut p = pack();
        let dup = p.tables["c172"].1.clone();
        assert_eq!(p.insert(dup), Err(TableError::DuplicateType("c172".into())));
        let mut bad = p.tables["c172"].1.clone();
        bad.icao = "C172".into();
        assert!(matches!(p.insert(bad), Err(TableError::BadDesignator(_))));
    }
}
