//! # seebeseen-tools — offline geometry: aircraft meshes → projected-area tables
//!
//! | module | job |
//! |---|---|
//! | [`airframe`] | `models/catalog.toml` → parametric closed mesh per type → `models/<icao>.obj`; consistency checks |
//! | [`mesh`] | triangle mesh in the body frame (ft): load OBJ/STL, units and axes, validation |
//! | [`project`] | view direction → orthographic silhouette area (`exact` polygon union, `raster`) |
//! | [`build`] | grid × meshes → tables (rayon), `render`, `compare`, `validate` |
//!
//! The runtime crate `seebeseen` never depends on this crate; this crate depends on
//! `seebeseen::tables` for the table formats.
#![cfg_attr(not(test), deny(clippy::unwrap_used))]

pub mod airframe;
pub mod build;
pub mod mesh;
pub mod project;
