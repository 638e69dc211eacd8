//! Helpers shared by the integration tests.

pub mod import_graph;
pub mod reference;
