//! What the fixed-wing part builders ([`super::gear`], [`super::nacelle`], [`super::tail`],
//! [`super::special`]) read of a layout: the catalogue entry, the family rules and the
//! fuselage and wing that [`super::fixed`] has sized. Kept apart so the builders and the
//! assembly both depend on it, not on each other.

use super::catalog::Entry;
use super::fuselage::Fuselage;
use super::layout::{Family, Rules};
use super::wing::Planform;

/// Everything the part builders need to know about a fixed-wing layout.
pub(super) struct Ctx<'a> {
    /// Catalogue entry.
    pub e: &'a Entry,
    /// Family.
    pub fam: Family,
    /// Proportion rules.
    pub r: Rules,
    /// Overall length, ft.
    pub len: f64,
    /// Wing span, ft.
    pub span: f64,
    /// Wing area, ft².
    pub area: f64,
    /// Fuselage (or flying-wing centre body).
    pub fus: Fuselage,
    /// Wing planform.
    pub wing: Planform,
    /// MAC quarter-point x, ft.
    pub x_ac: f64,
    /// Mean aerodynamic chord, ft.
    pub mac: f64,
    /// Ground line z, ft (set after the parts below the fuselage are known).
    pub z_ground: f64,
}
