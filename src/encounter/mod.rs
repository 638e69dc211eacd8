//! Encounter generation: MIT LL encounter models, importance-sampled pairing, encounter files.
mod format;

pub use format::*;
