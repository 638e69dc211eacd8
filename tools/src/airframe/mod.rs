//! Parametric airframes: `models/catalog.toml` → one closed, plausible mesh per type →
//! `models/<icao>.obj`.
//!
//! | module | job |
//! |---|---|
//! | `catalog` | schema, parsing and validation of the catalogue (errors name file, line, entry, key) |
//! | `layout` | proportion rules by family (tail-area ratios, taper, thickness, wing station) |
//! | `shapes` | closed primitives: lofts, NACA panels, bodies of revolution, beams, blades |
//! | `fuselage` | superellipse-section fuselage loft |
//! | `wing` | symmetric lifting surfaces from half-span stations (wing, tailplane, stubs) |
//! | `tail` | fins, tailplanes and V tails per tail type |
//! | `nacelle` | jet pods, propeller nacelles, tip tanks, rotodome |
//! | `propeller` | spinner and blades |
//! | `gear` | wheels, struts, skids |
//! | `fixed` | fixed-wing assembly (and the height budget) |
//! | `rotor` | rotorcraft: cabin, boom, main and tail rotors, skids or wheels, tandem |
//! | `multirotor` | quadcopter UAS: body, arms, motor pods, rotor blades, legs or skids |
//! | `small_fixed` | small fixed-wing UAS: tailless swept wing, wingtip fins, pusher, no gear |
//! | `special` | flying wing (B-2) planform, tiltrotor proprotors |
//! | `obj` | deterministic OBJ writer |
//! | `regen` | `areagen models`: regenerate or check `models/*.obj` |
//! | `check` | catalogue ↔ mesh consistency (bounding box, wing planform) |
//!
//! Body frame, ft: x toward the nose, y toward the right wing, z down. Origin: the nose tip
//! (x = 0 is the front-most point of the aircraft, spinner or rotor disc excluded for
//! rotorcraft) on the fuselage axis (z = 0 is the axis of the maximum section). Every part is a
//! closed surface; parts may intersect (the silhouette is their union).
//!
//! Retractable gear is retracted in the default mesh (the in-flight silhouette); the
//! catalogue height is the ground height with the gear extended, which
//! [`GearState::Extended`] reproduces for the consistency check.

pub mod catalog;
pub mod check;
mod fixed;
mod fixed_ctx;
pub mod fuselage;
mod gear;
pub mod layout;
pub mod multirotor;
mod nacelle;
pub mod obj;
mod propeller;
pub mod regen;
mod rotor;
pub mod shapes;
pub mod small_fixed;
mod special;
mod tail;
pub mod wing;

#[cfg(test)]
mod tests;

pub use catalog::{Catalog, CatalogError, Entry, LocatedCatalogError, Sourced};
pub use check::{Consistency, measure};
pub use obj::write_obj;

use crate::mesh::Mesh;

/// What a part is (the planform check uses the wing parts).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Main wing (reference planform, tip to tip).
    Wing,
    /// Main-rotor blade, or a multirotor's rotor blade (tip radius check).
    MainRotor,
    /// Any other part.
    Other,
}

/// One closed part of an airframe.
#[derive(Debug, Clone)]
pub struct Part {
    /// Name written as the OBJ object name (`fuselage`, `wing`, `fin_left`, …).
    pub name: String,
    /// Role.
    pub role: Role,
    /// Closed surface, ft, body frame.
    pub mesh: Mesh,
}

/// A generated airframe.
#[derive(Debug, Clone, Default)]
pub struct Airframe {
    /// Type designator.
    pub icao: String,
    /// Parts in a fixed order.
    pub parts: Vec<Part>,
    /// Main-rotor hub centres (rotorcraft, tiltrotor), ft.
    pub rotor_hubs_ft: Vec<shapes::P3>,
}

impl Airframe {
    /// Adds a part.
    pub fn push(&mut self, name: impl Into<String>, role: Role, mesh: Mesh) {
        self.parts.push(Part { name: name.into(), role, mesh });
    }
    /// All parts merged into one mesh.
    pub fn mesh(&self) -> Mesh {
        let mut m = Mesh::default();
        for p in &self.parts {
            m.append(&p.mesh);
        }
        m
    }
}

/// Landing-gear state of the generated mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GearState {
    /// Retractable gear retracted (default: in-flight silhouette); fixed gear and skids shown.
    #[default]
    Flight,
    /// All gear extended (ground configuration of the catalogue heights).
    Extended,
}

/// Builds the airframe of one catalogue entry.
pub fn generate(entry: &Entry, gear: GearState) -> Airframe {
    if entry.is_rotorcraft() {
        rotor::build(entry, gear)
    } else if entry.is_multirotor() {
        multirotor::build(entry)
    } else if entry.is_small_fixed_wing() {
        small_fixed::build(entry)
    } else {
        fixed::build(entry, gear)
    }
}
