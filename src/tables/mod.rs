//! Projected-area tables: the azimuth/elevation grid, the DEGAS CSV format and the packed
//! `areas.bin` (spec `visual-acquisition.md` §3.1, V7).
//!
//! * [`AzElGrid`] — the view grid: az 0..360 inclusive × el −90..90, el-major, step dividing
//!   90° (default 15°: 25 × 13 = 325 rows, exactly the DEGAS layout).
//! * [`AreaTable`] — one aircraft type's silhouette areas in ft² on a grid, validated on
//!   construction (finite, positive, az = 360 equal to az = 0).
//! * [`degas_csv`] — read/write `az_deg,el_deg,a_ft` files (header name kept for DEGAS
//!   interchange; the unit is ft²).
//! * [`AreaPack`] — all tables with grid, units, per-table mesh hash and tool version, in a
//!   versioned binary; unknown versions are rejected.
//! * [`AirframeLibrary`] — designator → table at run time, from a pack (built in) or a
//!   directory of DEGAS CSVs; V7 checks on load, antipodal deviation as a warning. A user's
//!   set layers over a built-in one ([`AirframeLibrary::layered_over`]: same-named types
//!   overridden, the rest kept), and each table records its origin for provenance.
//!
//! View convention (table metadata and README): the viewer direction is expressed in the
//! target's body frame (x nose, y right wing, z down); az = atan2(b_y, b_x) in [0, 360),
//! clockwise from the nose toward the right wing; el > 0 when the viewer is above the wing
//! plane (sees the top).
//!
//! ```
//! use seebeseen::tables::{AreaTable, AzElGrid, degas_csv};
//! let grid = AzElGrid::new(15).unwrap();
//! let table = AreaTable::new(grid, vec![100.0; grid.len()]).unwrap();
//! let text = degas_csv::to_string(&table);
//! assert!(text.starts_with("az_deg,el_deg,a_ft\n0.00000000,-90.00000000,100.000\n"));
//! let back = degas_csv::parse(&text, std::path::Path::new("t.csv")).unwrap();
//! assert_eq!(back, table);
//! ```

pub mod degas_csv;
mod error;
mod grid;
mod library;
mod pack;
mod table;

pub use error::TableError;
pub use grid::AzElGrid;
pub use library::{
    ANTIPODAL_WARN_FRACTION, AirframeLibrary, BUILTIN_ORIGIN, DEGAS_BUILTIN_ORIGIN, LibraryError, TableWarning,
};
pub use pack::{AreaPack, PACK_FORMAT_VERSION, PACK_MAGIC, PackedTable, VIEW_CONVENTION};
pub use table::{AreaTable, quantize_area_ft2};
