//! Fuselage lofted from superellipse cross-sections along x.
//!
//! Section at x (ft, negative aft of the nose): centre height `zc`, half-width `hw`, half-height
//! `hh`. Nose: elliptic growth over `nose_ft`; constant section; tail cone over `tail_ft`
//! shrinking to `end_ratio` of the maximum with the centre rising so that the top line stays
//! nearly level (`upsweep` = share of the shrink taken by the bottom line).

use super::shapes::{loft, superellipse_ring};
use crate::mesh::Mesh;

/// Parametric fuselage shape.
#[derive(Debug, Clone, Copy)]
pub struct Fuselage {
    /// Front end x, ft (0, or behind the spinner).
    pub x_front_ft: f64,
    /// Rear end x, ft (−length).
    pub x_rear_ft: f64,
    /// Maximum width, ft.
    pub width_ft: f64,
    /// Maximum height, ft.
    pub height_ft: f64,
    /// Nose length, ft.
    pub nose_ft: f64,
    /// Tail-cone length, ft.
    pub tail_ft: f64,
    /// Front section size as a fraction of the maximum (0 = pointed).
    pub front_ratio: f64,
    /// End section size as a fraction of the maximum.
    pub end_ratio: f64,
    /// Share of the tail-cone shrink taken by the bottom line (1 = level top line).
    pub upsweep: f64,
    /// Nose droop: centre of the front section below the axis, fraction of the half-height.
    pub nose_droop: f64,
    /// Superellipse exponent of the sections.
    pub exponent: f64,
}

/// One cross-section: centre z, half-width, half-height (ft).
#[derive(Debug, Clone, Copy)]
pub struct SectionYz {
    /// Centre z, ft (z down).
    pub zc_ft: f64,
    /// Half-width, ft.
    pub hw_ft: f64,
    /// Half-height, ft.
    pub hh_ft: f64,
}

impl SectionYz {
    /// Top of the section (z of the upper line), ft.
    pub fn top_z(&self) -> f64 {
        self.zc_ft - self.hh_ft
    }
    /// Bottom of the section, ft.
    pub fn bottom_z(&self) -> f64 {
        self.zc_ft + self.hh_ft
    }
}

impl Fuselage {
    /// Section at `x_ft` (clamped to the fuselage).
    pub fn section(&self, x_ft: f64) -> SectionYz {
        let x = x_ft.max(self.x_rear_ft).min(self.x_front_ft);
        let from_front = self.x_front_ft - x;
        let to_rear = x - self.x_rear_ft;
        let (hw0, hh0) = (self.width_ft / 2.0, self.height_ft / 2.0);
        if from_front < self.nose_ft {
            let s = from_front / self.nose_ft;
            let f = self.front_ratio + (1.0 - self.front_ratio) * (1.0 - (1.0 - s).powi(2)).sqrt();
            let zc = self.nose_droop * hh0 * (1.0 - f);
            return SectionYz { zc_ft: zc, hw_ft: hw0 * f, hh_ft: hh0 * f };
        }
        if to_rear < self.tail_ft {
            let s = 1.0 - to_rear / self.tail_ft;
            let f = 1.0 - (1.0 - self.end_ratio) * s.powf(1.4);
            let zc = -(hh0 - hh0 * f) * (2.0 * self.upsweep - 1.0);
            return SectionYz { zc_ft: zc, hw_ft: hw0 * f, hh_ft: hh0 * f };
        }
        SectionYz { zc_ft: 0.0, hw_ft: hw0, hh_ft: hh0 }
    }

    /// Closed mesh: `n_around` points per section.
    pub fn mesh(&self, n_around: usize) -> Mesh {
        let mut xs = Vec::new();
        let n_nose = 9;
        for i in 0..n_nose {
            let s = i as f64 / n_nose as f64;
            xs.push(self.x_front_ft - self.nose_ft * (1.0 - (s * std::f64::consts::FRAC_PI_2).cos()));
        }
        let mid_start = self.x_front_ft - self.nose_ft;
        let mid_end = self.x_rear_ft + self.tail_ft;
        if mid_start > mid_end {
            xs.push(mid_start);
            xs.push(0.5 * (mid_start + mid_end));
        }
        let n_tail = 10;
        for i in 0..=n_tail {
            xs.push(mid_end - self.tail_ft * i as f64 / n_tail as f64);
        }
        xs.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
        let pointed = self.front_ratio <= 0.0;
        let first = if pointed { 1 } else { 0 };
        let rings: Vec<_> = xs[first..]
            .iter()
            .map(|&x| {
                let s = self.section(x);
                superellipse_ring(x, (0.0, s.zc_ft), s.hw_ft, s.hh_ft, self.exponent, n_around)
            })
            .collect();
        let apex = pointed.then(|| {
            let s = self.section(self.x_front_ft);
            nalgebra::Point3::new(self.x_front_ft, 0.0, s.zc_ft)
        });
        loft(&rings, apex, None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_and_extent() {
        let f = Fuselage {
            x_front_ft: 0.0,
            x_rear_ft: -30.0,
            width_ft: 4.0,
            height_ft: 5.0,
            nose_ft: 5.0,
            tail_ft: 15.0,
            front_ratio: 0.0,
            end_ratio: 0.1,
            upsweep: 1.0,
            nose_droop: 0.0,
            exponent: 2.0,
        };
        let mid = f.section(-10.0);
        assert_eq!((mid.hw_ft, mid.hh_ft), (2.0, 2.5));
        let end = f.section(-30.0);
        assert!((end.hw_ft - 0.2).abs() < 1e-12);
        // Level top line with full upsweep.
        assert!((end.top_z() - mid.top_z()).abs() < 1e-12);
        let (lo, hi) = f.mesh(16).bounds_ft().unwrap();
        assert!((hi.x - 0.0).abs() < 1e-12 && (lo.x + 30.0).abs() < 1e-12);
        assert!((hi.y - 2.0).abs() < 1e-9 && (hi.z - 2.5).abs() < 1e-9);
    }
}
