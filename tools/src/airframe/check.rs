//! Catalogue ↔ mesh consistency: bounding box against span, length and height, top-view wing
//! planform against the reference wing area, rotor-tip radius against the rotor diameter.
//! Multirotors: the box without the rotor blades (the manufacturers' "without propellers"
//! dimensions), plus the diagonal wheelbase between hubs and the rotor diameter from the tips.
//!
//! Measured on the airframe with the gear extended ([`GearState::Extended`]), because the
//! catalogue height is a ground height. Wing planform = ½·Σ|A_xy| over the wing triangles (the
//! wing is a closed surface crossed twice by every vertical line through its planform, so this
//! equals its top-view projected area).

use super::{Airframe, Entry, GearState, Role, generate};

/// Measured and expected dimensions of one type.
#[derive(Debug, Clone, PartialEq)]
pub struct Consistency {
    /// Type designator.
    pub icao: String,
    /// (measured, expected) bounding-box width, ft (rotorcraft: main-rotor diameter from the
    /// blade tips).
    pub span_ft: (f64, f64),
    /// (measured, expected) bounding-box length, ft.
    pub length_ft: (f64, f64),
    /// (measured, expected) bounding-box height, ft.
    pub height_ft: (f64, f64),
    /// (measured, expected) wing planform, ft², when the catalogue has a wing area.
    pub planform_ft2: Option<(f64, f64)>,
    /// Multirotor: (measured, expected) diagonal wheelbase (largest hub-to-hub distance in the
    /// rotor plane) and rotor diameter (from the blade tips), ft.
    pub multirotor_ft: Option<[(f64, f64); 2]>,
}

fn rel((m, e): (f64, f64)) -> f64 {
    if e > 0.0 { (m - e) / e } else { f64::INFINITY }
}

impl Consistency {
    /// Relative deviations (span, length, height, planform).
    pub fn deviations(&self) -> [f64; 4] {
        [rel(self.span_ft), rel(self.length_ft), rel(self.height_ft), self.planform_ft2.map_or(0.0, rel)]
    }
    /// Worst absolute deviation of the bounding box (span, length, height) and, for a
    /// multirotor, of its wheelbase and rotor diameter.
    pub fn worst_box(&self) -> f64 {
        let rotors = self.multirotor_ft.iter().flatten().map(|&p| rel(p));
        self.deviations()[..3].iter().copied().chain(rotors).fold(0.0, |a, d| a.max(d.abs()))
    }
}

/// Top-view area of the parts with `role`, ft² (½·Σ|A_xy|).
pub fn planform_ft2(af: &Airframe, role: Role) -> f64 {
    af.parts
        .iter()
        .filter(|p| p.role == role)
        .flat_map(|p| {
            p.mesh.triangles.iter().map(|t| {
                let [a, b, c] = t.map(|i| p.mesh.vertices_ft[i as usize]);
                0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)).abs()
            })
        })
        .sum::<f64>()
        * 0.5
}

/// Largest distance in the xy plane of a main-rotor vertex from its nearest hub, ft.
fn rotor_radius_ft(af: &Airframe) -> f64 {
    af.parts
        .iter()
        .filter(|p| p.role == Role::MainRotor)
        .flat_map(|p| p.mesh.vertices_ft.iter())
        .map(|v| {
            af.rotor_hubs_ft
                .iter()
                .map(|h| {
                    let (dx, dy, dz) = (v.x - h.x, v.y - h.y, v.z - h.z);
                    (dx * dx + dy * dy + dz * dz).sqrt()
                })
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

/// Largest distance between two hubs in the xy plane, ft (the diagonal wheelbase).
fn wheelbase_ft(af: &Airframe) -> f64 {
    let h = &af.rotor_hubs_ft;
    h.iter().flat_map(|a| h.iter().map(move |b| (a.x - b.x).hypot(a.y - b.y))).fold(0.0, f64::max)
}

/// Generates the entry's airframe with the gear extended and measures it.
pub fn measure(e: &Entry) -> Consistency {
    let af = generate(e, GearState::Extended);
    // A multirotor's box is published without propellers.
    let mut boxed = crate::mesh::Mesh::default();
    for p in af.parts.iter().filter(|p| !(e.is_multirotor() && p.role == Role::MainRotor)) {
        boxed.append(&p.mesh);
    }
    let (lo, hi) =
        boxed.bounds_ft().map_or(((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)), |(l, h)| ((l.x, l.y, l.z), (h.x, h.y, h.z)));
    let span = if e.is_rotorcraft() { 2.0 * rotor_radius_ft(&af) } else { hi.1 - lo.1 };
    let height_expected = e.overall_height_ft.as_ref().map_or(e.height_ft.value, |h| h.value);
    Consistency {
        icao: e.icao.clone(),
        span_ft: (span, e.expected_span_ft()),
        length_ft: (hi.0 - lo.0, e.length_ft.value),
        height_ft: (hi.2 - lo.2, height_expected),
        planform_ft2: e.wing_area_ft2.as_ref().map(|a| (planform_ft2(&af, Role::Wing), a.value)),
        multirotor_ft: e.is_multirotor().then(|| {
            let expected = |v: &Option<super::Sourced<f64>>| v.as_ref().map_or(0.0, |s| s.value);
            [
                (wheelbase_ft(&af), expected(&e.diagonal_wheelbase_ft)),
                (2.0 * rotor_radius_ft(&af), expected(&e.rotor_diameter_ft)),
            ]
        }),
    }
}
