//! Propellers: a spinner cone and individual blades (never a disc).
//!
//! Blade k of n lies at angle φ_k = 45° + phase + k·360°/n from the upward direction in the
//! propeller plane (x = const), chord 0.08·D at the root to 0.05·D at the tip, pitched 25° to
//! the plane, t/c = 0.12. Spinner: length 0.2·D, base radius 0.12·D.

use super::catalog::Entry;
use super::layout::propeller_blades;
use super::shapes::{P3, V3, blade, revolve};
use crate::mesh::Mesh;

/// Spinner with its apex at `tip`; `forward` = +1 for a tractor (base aft of the tip), −1 for a
/// pusher (base forward of the tip). `d_ft` is the propeller diameter.
pub fn spinner(tip: P3, forward: f64, d_ft: f64) -> Mesh {
    let (len, r) = (0.2 * d_ft, 0.12 * d_ft);
    revolve(
        tip,
        V3::new(-forward, 0.0, 0.0),
        &[(0.0, 0.0), (0.35 * len, 0.75 * r), (0.75 * len, 0.97 * r), (len, r)],
        12,
    )
}

/// Blade count for the type.
pub fn blade_count(e: &Entry) -> usize {
    propeller_blades(e)
}

/// Blades of a propeller whose hub centre is `hub` (disc normal along x): diameter `d_ft`,
/// `n` blades, `handed` = ±1 mirrors the blade angles (left/right engines), `phase_deg` turns
/// the whole propeller.
pub fn blades(hub: P3, d_ft: f64, n: usize, handed: f64, phase_deg: f64) -> Vec<Mesh> {
    let r_tip = 0.5 * d_ft;
    let r_root = 0.12 * d_ft;
    let pitch = 25f64.to_radians();
    (0..n)
        .map(|k| {
            let phi = (45.0 + phase_deg + 360.0 * k as f64 / n as f64).to_radians() * handed;
            let radial = V3::new(0.0, phi.sin(), -phi.cos());
            let tangential = V3::x().cross(&radial);
            let chord_dir = tangential * pitch.cos() + V3::x() * pitch.sin();
            blade(hub, radial, chord_dir, (r_root * 0.8, r_tip), (0.08 * d_ft, 0.05 * d_ft), 0.12)
        })
        .collect()
}

/// Blades of a proprotor or rotor in an arbitrary plane: `radial0` is the direction of the first
/// blade, `normal` the disc axis; chords `c_root_ft`/`c_tip_ft`, thickness ratio 0.1.
pub fn rotor_blades(hub: P3, normal: V3, radial0: V3, r_ft: (f64, f64), chords_ft: (f64, f64), n: usize) -> Vec<Mesh> {
    let axis = normal.normalize();
    let r0 = (radial0 - axis * radial0.dot(&axis)).normalize();
    let r1 = axis.cross(&r0);
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            let radial = r0 * a.cos() + r1 * a.sin();
            let chord_dir = axis.cross(&radial) * 0.99 + axis * 0.14;
            blade(hub, radial, chord_dir, r_ft, chords_ft, 0.1)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blade_tips_reach_the_radius() {
        let bl = blades(P3::new(-1.0, 0.0, 0.0), 6.0, 2, 1.0, 0.0);
        assert_eq!(bl.len(), 2);
        for b in &bl {
            let r = b.vertices_ft.iter().map(|p| (p.y * p.y + p.z * p.z).sqrt()).fold(0.0, f64::max);
            assert!((r - 3.0).abs() < 0.05, "{r}");
        }
        let rb = rotor_blades(P3::origin(), V3::z(), V3::x(), (0.5, 10.0), (1.0, 1.0), 3);
        let xmax = rb[0].vertices_ft.iter().map(|p| p.x).fold(f64::MIN, f64::max);
        assert!((xmax - 10.0).abs() < 1e-9);
    }
}
