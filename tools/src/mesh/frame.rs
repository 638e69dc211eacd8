//! Declared length unit, axis remapping and rescaling into the body frame (x nose, y right
//! wing, z down; ft).

use std::str::FromStr;

use nalgebra::Point3;
use seebeseen::units::FT_PER_M;

use super::{Mesh, MeshError};

/// Length unit of the numbers in a mesh file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LengthUnit {
    /// Metres.
    M,
    /// Feet (default).
    #[default]
    Ft,
    /// Centimetres.
    Cm,
    /// Inches.
    In,
}

impl LengthUnit {
    /// Feet per file unit (m: 1/0.3048, ft: 1, cm: 1/30.48, in: 1/12).
    pub fn ft_per_unit(self) -> f64 {
        match self {
            LengthUnit::M => FT_PER_M,
            LengthUnit::Ft => 1.0,
            LengthUnit::Cm => FT_PER_M / 100.0,
            LengthUnit::In => 1.0 / 12.0,
        }
    }

    /// Short name (`m`, `ft`, `cm`, `in`).
    pub fn name(self) -> &'static str {
        match self {
            LengthUnit::M => "m",
            LengthUnit::Ft => "ft",
            LengthUnit::Cm => "cm",
            LengthUnit::In => "in",
        }
    }
}

impl FromStr for LengthUnit {
    type Err = MeshError;
    fn from_str(s: &str) -> Result<Self, MeshError> {
        match s.trim() {
            "m" => Ok(LengthUnit::M),
            "ft" => Ok(LengthUnit::Ft),
            "cm" => Ok(LengthUnit::Cm),
            "in" => Ok(LengthUnit::In),
            other => Err(MeshError::BadUnit(other.to_string())),
        }
    }
}

/// Where each body axis comes from: `body[k] = sign[k] · file[axis[k]]`.
///
/// Written as three signed file axes for body x, y, z: `"+x,-y,-z"` means body x (nose) =
/// file +x, body y (right wing) = file −y, body z (down) = file −z — the mapping for a file
/// with x forward, y left, z up. The identity `"+x,+y,+z"` is the default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisMap {
    axis: [usize; 3],
    sign: [f64; 3],
}

impl Default for AxisMap {
    fn default() -> Self {
        Self { axis: [0, 1, 2], sign: [1.0; 3] }
    }
}

impl AxisMap {
    /// Maps a file point into the body frame (no scaling).
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|k| self.sign[k] * p[self.axis[k]])
    }

    /// True for the identity mapping.
    pub fn is_identity(&self) -> bool {
        *self == Self::default()
    }
}

impl FromStr for AxisMap {
    type Err = MeshError;
    fn from_str(s: &str) -> Result<Self, MeshError> {
        let bad = |why| MeshError::BadAxes { text: s.to_string(), why };
        let parts: Vec<&str> = s.split(',').map(str::trim).collect();
        if parts.len() != 3 {
            return Err(bad("not three comma-separated axes"));
        }
        let mut map = AxisMap::default();
        let mut seen = [false; 3];
        for (k, p) in parts.iter().enumerate() {
            let (sign, name) = match p.as_bytes() {
                [b'+', n] => (1.0, *n),
                [b'-', n] => (-1.0, *n),
                [n] => (1.0, *n),
                _ => return Err(bad("each axis is an optional sign and one of x, y, z")),
            };
            let a = match name {
                b'x' | b'X' => 0,
                b'y' | b'Y' => 1,
                b'z' | b'Z' => 2,
                _ => return Err(bad("each axis is an optional sign and one of x, y, z")),
            };
            if seen[a] {
                return Err(bad("an axis is used twice"));
            }
            seen[a] = true;
            map.axis[k] = a;
            map.sign[k] = sign;
        }
        Ok(map)
    }
}

/// Optional uniform rescale applied after unit and axis conversion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rescale {
    /// Scale so the y extent (wing span / rotor diameter) equals this, ft.
    SpanFt(f64),
    /// Scale so the x extent (overall length) equals this, ft.
    LengthFt(f64),
}

/// Converts file coordinates into body-frame feet: `p_body = ft_per_unit · map(p_file)`.
pub fn to_body_ft(raw: &[[f64; 3]], unit: LengthUnit, axes: AxisMap) -> Vec<Point3<f64>> {
    let s = unit.ft_per_unit();
    raw.iter()
        .map(|p| {
            let q = axes.apply(*p);
            Point3::new(q[0] * s, q[1] * s, q[2] * s)
        })
        .collect()
}

/// Rescales the mesh uniformly about the origin so the chosen extent equals the target.
pub fn rescale(mesh: &mut Mesh, target: Rescale) -> Result<(), MeshError> {
    let (value, axis) = match target {
        Rescale::SpanFt(v) => (v, 1),
        Rescale::LengthFt(v) => (v, 0),
    };
    let extent = mesh.bounds_ft().map(|(lo, hi)| hi[axis] - lo[axis]).unwrap_or(0.0);
    if !(value.is_finite() && value > 0.0 && extent > 0.0) {
        return Err(MeshError::BadRescale { value });
    }
    let k = value / extent;
    for p in &mut mesh.vertices_ft {
        *p = Point3::from(p.coords * k);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_convert_to_feet() {
        assert_eq!(LengthUnit::Ft.ft_per_unit(), 1.0);
        assert!((LengthUnit::M.ft_per_unit() * 0.3048 - 1.0).abs() < 1e-12);
        assert!((LengthUnit::Cm.ft_per_unit() * 30.48 - 1.0).abs() < 1e-12);
        assert!((LengthUnit::In.ft_per_unit() * 12.0 - 1.0).abs() < 1e-12);
        assert_eq!("cm".parse::<LengthUnit>().unwrap(), LengthUnit::Cm);
        assert_eq!(
            "yd".parse::<LengthUnit>().unwrap_err().to_string(),
            "unknown length unit \"yd\" (expected m, ft, cm or in)"
        );
    }

    #[test]
    fn axis_map_parses_and_applies() {
        let m: AxisMap = "+x,-y,-z".parse().unwrap();
        assert_eq!(m.apply([1.0, 2.0, 3.0]), [1.0, -2.0, -3.0]);
        let m: AxisMap = "-z, x, +y".parse().unwrap();
        assert_eq!(m.apply([1.0, 2.0, 3.0]), [-3.0, 1.0, 2.0]);
        assert!("+x,+y".parse::<AxisMap>().is_err());
        assert!("+x,+x,+z".parse::<AxisMap>().unwrap_err().to_string().contains("used twice"));
        assert!("+x,+w,+z".parse::<AxisMap>().is_err());
        assert!(AxisMap::default().is_identity());
    }

    #[test]
    fn rescale_to_span() {
        let mut m = Mesh {
            vertices_ft: vec![Point3::new(0.0, -1.0, 0.0), Point3::new(2.0, 1.0, 0.0), Point3::new(1.0, 0.0, 1.0)],
            triangles: vec![[0, 1, 2]],
        };
        rescale(&mut m, Rescale::SpanFt(36.1)).unwrap();
        let (lo, hi) = m.bounds_ft().unwrap();
        assert!((hi.y - lo.y - 36.1).abs() < 1e-12);
        assert!((hi.x - lo.x - 36.1).abs() < 1e-12);
        assert!(rescale(&mut m, Rescale::LengthFt(-1.0)).is_err());
    }
}
