//! Grid × meshes → projected-area tables, and the checks around them (docs/area-tables.md).
//!
//! * [`tables`]: load meshes (`models/<icao>.obj`, or any user mesh), compute every view of
//!   an [`seebeseen::tables::AzElGrid`] in parallel (rayon over meshes × views), quantize with
//!   [`seebeseen::tables::quantize_area_ft2`], and write `area_tables/<icao>.csv` (DEGAS
//!   format) plus `area_tables/areas.bin` ([`seebeseen::tables::AreaPack`] with mesh SHA-256,
//!   method and tool version) atomically. Deterministic: the same meshes give the same bytes.
//! * [`render`]: silhouette PNGs (one view, or a six-view contact sheet).
//! * [`compare`]: our tables against any DEGAS-format table or directory: per-cell ratio
//!   statistics, principal views, correlation.
//! * [`validate`]: the Cessna 172 check against the study's Table I, the DEGAS table and the
//!   published planform.
//! * [`validate_uas`]: the small-UAS check: principal views against closed-form estimates
//!   from the catalogue dimensions.

pub mod compare;
pub mod render;
pub mod tables;
pub mod validate;
pub mod validate_uas;

/// Name and version written into every pack (`areagen 0.1.0`).
pub const TOOL_VERSION: &str = concat!("areagen ", env!("CARGO_PKG_VERSION"));
