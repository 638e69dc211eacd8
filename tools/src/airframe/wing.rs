//! Symmetric lifting surfaces (wing, horizontal tail, stub wings) from half-span stations.
//!
//! A trapezoidal wing of span b, area S, taper λ and quarter-chord sweep Λ has root chord
//! c_r = 2S / (b(1+λ)), tip chord λ·c_r and a leading edge that moves aft by
//! (b/2)·tan Λ + (c_r − c_t)/4 from root to tip. The surface is one closed loft from tip to tip
//! through the centreline, so its top view is the reference (gross) trapezoid.

use super::shapes::{P3, Section, V3, panel};
use crate::mesh::Mesh;

/// One station of a half planform (y ≥ 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// Spanwise position, ft (projected: the top-view y).
    pub y_ft: f64,
    /// Leading-edge x, ft.
    pub x_le_ft: f64,
    /// Chord, ft.
    pub chord_ft: f64,
    /// Height of the chord line, ft (z down).
    pub z_ft: f64,
    /// Thickness ratio.
    pub t_c: f64,
}

/// A symmetric planform: stations from the centreline (y = 0) to the tip.
#[derive(Debug, Clone, PartialEq)]
pub struct Planform {
    /// Half-span stations, increasing y, first at y = 0.
    pub stations: Vec<Station>,
}

/// Geometry of a trapezoidal surface.
#[derive(Debug, Clone, Copy)]
pub struct Trapezoid {
    /// Tip-to-tip span, ft.
    pub span_ft: f64,
    /// Area tip to tip, ft².
    pub area_ft2: f64,
    /// Taper ratio c_t / c_r.
    pub taper: f64,
    /// Quarter-chord sweep, deg.
    pub sweep_c4_deg: f64,
    /// Dihedral, deg (tips up).
    pub dihedral_deg: f64,
    /// Thickness ratio at root and tip.
    pub t_c: (f64, f64),
}

impl Trapezoid {
    /// Root chord, ft.
    pub fn root_chord_ft(&self) -> f64 {
        2.0 * self.area_ft2 / (self.span_ft * (1.0 + self.taper))
    }
    /// Aft shift of the tip leading edge relative to the root, ft.
    pub fn le_shift_ft(&self) -> f64 {
        let cr = self.root_chord_ft();
        0.5 * self.span_ft * self.sweep_c4_deg.to_radians().tan() + 0.25 * cr * (1.0 - self.taper)
    }
    /// Mean aerodynamic chord, ft, and its spanwise position, ft.
    pub fn mac_ft(&self) -> (f64, f64) {
        let (cr, l) = (self.root_chord_ft(), self.taper);
        (2.0 / 3.0 * cr * (1.0 + l + l * l) / (1.0 + l), self.span_ft / 6.0 * (1.0 + 2.0 * l) / (1.0 + l))
    }
    /// Root leading-edge x that puts the MAC quarter point at `x_ac_ft`.
    pub fn root_le_for_ac(&self, x_ac_ft: f64) -> f64 {
        let (mac, y_mac) = self.mac_ft();
        x_ac_ft + 0.25 * mac + self.le_shift_ft() * y_mac / (0.5 * self.span_ft)
    }
    /// Planform with the root leading edge at (`x_le_root`, 0, `z_root`).
    pub fn planform(&self, x_le_root_ft: f64, z_root_ft: f64) -> Planform {
        let half = 0.5 * self.span_ft;
        let cr = self.root_chord_ft();
        Planform {
            stations: vec![
                Station { y_ft: 0.0, x_le_ft: x_le_root_ft, chord_ft: cr, z_ft: z_root_ft, t_c: self.t_c.0 },
                Station {
                    y_ft: half,
                    x_le_ft: x_le_root_ft - self.le_shift_ft(),
                    chord_ft: cr * self.taper,
                    z_ft: z_root_ft - half * self.dihedral_deg.to_radians().tan(),
                    t_c: self.t_c.1,
                },
            ],
        }
    }
}

impl Planform {
    /// Top-view area tip to tip, ft² (trapezoid rule between stations, both sides).
    pub fn area_ft2(&self) -> f64 {
        self.stations.windows(2).map(|w| (w[1].y_ft - w[0].y_ft) * (w[0].chord_ft + w[1].chord_ft)).sum()
    }
    /// Station interpolated at |y| (clamped to the tip).
    pub fn at(&self, y_ft: f64) -> Station {
        let y = y_ft.abs();
        let s = &self.stations;
        for w in s.windows(2) {
            if y <= w[1].y_ft {
                let t = if w[1].y_ft > w[0].y_ft { (y - w[0].y_ft) / (w[1].y_ft - w[0].y_ft) } else { 0.0 };
                let lerp = |a: f64, b: f64| a + (b - a) * t;
                return Station {
                    y_ft: y,
                    x_le_ft: lerp(w[0].x_le_ft, w[1].x_le_ft),
                    chord_ft: lerp(w[0].chord_ft, w[1].chord_ft),
                    z_ft: lerp(w[0].z_ft, w[1].z_ft),
                    t_c: lerp(w[0].t_c, w[1].t_c),
                };
            }
        }
        s[s.len() - 1]
    }
    /// Multiplies every chord by `k` (keeps leading edges): area scales by `k`.
    pub fn scale_chords(&mut self, k: f64) {
        for s in &mut self.stations {
            s.chord_ft *= k;
        }
    }
    /// Closed surface tip to tip (thickness up = −z), `m` chordwise intervals per side.
    pub fn mesh(&self, m: usize) -> Mesh {
        let sec = |s: &Station, sign: f64| Section {
            le: P3::new(s.x_le_ft, sign * s.y_ft, s.z_ft),
            chord_ft: s.chord_ft,
            t_c: s.t_c,
        };
        let mut sections: Vec<Section> = self.stations.iter().rev().map(|s| sec(s, -1.0)).collect();
        sections.extend(self.stations.iter().skip(1).map(|s| sec(s, 1.0)));
        panel(&sections, -V3::x(), -V3::z(), m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_closed_forms() {
        let t = Trapezoid {
            span_ft: 36.0,
            area_ft2: 174.0,
            taper: 0.7,
            sweep_c4_deg: 0.0,
            dihedral_deg: 2.0,
            t_c: (0.15, 0.12),
        };
        let p = t.planform(-8.0, -2.0);
        assert!((p.area_ft2() - 174.0).abs() < 1e-9);
        // Zero quarter-chord sweep: the quarter-chord line is straight across.
        let (r, tip) = (p.stations[0], p.stations[1]);
        assert!(((r.x_le_ft - 0.25 * r.chord_ft) - (tip.x_le_ft - 0.25 * tip.chord_ft)).abs() < 1e-9);
        let (mac, y) = t.mac_ft();
        assert!((p.at(y).chord_ft - mac).abs() < 0.05 * mac);
        let (lo, hi) = p.mesh(8).bounds_ft().unwrap();
        assert!((hi.y - 18.0).abs() < 1e-9 && (lo.y + 18.0).abs() < 1e-9);
    }
}
