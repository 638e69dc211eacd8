//! # seebeseen-tools — offline geometry: aircraft meshes → projected-area tables
//!
//! | module | job |
//! |---|---|
//! | [`airframe`] | `models/catalog.toml` → parametric closed mesh per type → `models/<icao>.obj`; consistency checks |
//! | [`mesh`] | triangle mesh in the body frame (ft): load OBJ/STL, units and axes, validation |
//!
//! The runtime crate `seebeseen` never depends on this crate; this crate depends on
//! `seebeseen::tables` for the table formats.

pub mod airframe;
pub mod mesh;
