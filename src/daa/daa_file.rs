//! Reader of DAIDALUS `.daa` scenario files (avoidance.md §7.1).
//!
//! Line 1: column names; line 2: units in brackets (`[none]`/`unitless` for text columns);
//! then one row per aircraft per time, the ownship first in each time block. Separators are
//! commas and/or blanks; `#` starts a comment line. Required columns: `NAME`, `time`, position
//! `sx sy sz` or `lat lon alt`, velocity `vx vy vz` or `trk gs vs`. Optional: `alerter`; other
//! columns (`heading`, `airspeed`, `*_std`) are read and ignored.

use std::path::Path;

use super::si;
use super::vect::Vect3;
use crate::io::{Located, Location};

/// What is wrong with a `.daa` file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DaaError {
    /// The file could not be read.
    #[error("cannot read: {0}")]
    Io(String),
    /// The header or units line is missing.
    #[error("missing {0} line (expected column names on line 1 and [units] on line 2)")]
    Header(&'static str),
    /// A required column is absent.
    #[error("missing column {0} (expected {1})")]
    Column(&'static str, &'static str),
    /// A unit is unknown or of the wrong kind.
    #[error("unit [{0}] is not a {1} unit")]
    Unit(String, &'static str),
    /// Wrong number of fields.
    #[error("{0} fields, expected {1}")]
    Fields(usize, usize),
    /// A value does not parse or is not finite.
    #[error("value {0:?} is not a finite number")]
    Value(String),
}

/// A located `.daa` error.
pub type DaaFileError = Located<DaaError>;

/// A position as written in the file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Position {
    /// Local Euclidean (x East, y North, z up), m.
    Xyz(Vect3),
    /// Latitude, longitude (rad) and altitude (m).
    LatLon {
        /// Latitude, rad.
        lat_rad: f64,
        /// Longitude, rad.
        lon_rad: f64,
        /// Altitude, m.
        alt_m: f64,
    },
}

/// One aircraft at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct DaaRow {
    /// 1-based line number in the file.
    pub line: usize,
    /// Aircraft name.
    pub name: String,
    /// Time, s.
    pub time_s: f64,
    /// Position.
    pub pos: Position,
    /// Ground velocity East, North, up (m/s).
    pub vel: Vect3,
    /// Alerter index (1-based; 1 when the column is absent).
    pub alerter: usize,
}

/// Spherical-earth radius of DAIDALUS (1 nmi = 1 arc minute), m.
pub const EARTH_RADIUS_M: f64 = 1852.0 * 60.0 * 180.0 / std::f64::consts::PI;

impl Position {
    /// Local East-North-Up coordinates in the tangent plane at (`lat0`, `lon0`) and zero
    /// altitude (spherical earth); z is the altitude. Xyz positions are returned unchanged.
    pub fn project(&self, lat0: f64, lon0: f64) -> Vect3 {
        match *self {
            Position::Xyz(v) => v,
            Position::LatLon { lat_rad, lon_rad, alt_m } => {
                let ecef = |la: f64, lo: f64| {
                    Vect3::new(
                        EARTH_RADIUS_M * la.cos() * lo.cos(),
                        EARTH_RADIUS_M * la.cos() * lo.sin(),
                        EARTH_RADIUS_M * la.sin(),
                    )
                };
                let d = ecef(lat_rad, lon_rad) - ecef(lat0, lon0);
                let (sla, cla) = lat0.sin_cos();
                let (slo, clo) = lon0.sin_cos();
                let e = -slo * d.x + clo * d.y;
                let n = -sla * clo * d.x - sla * slo * d.y + cla * d.z;
                Vect3::new(e, n, alt_m)
            }
        }
    }
}

/// Time step of the velocity projection, s: the aircraft is moved this long along its
/// great circle and both ends are projected (reference scenario outputs, `docs/daa.md`).
pub const VELOCITY_PROJECTION_STEP_S: f64 = 10.0;

/// The point reached from (`lat_rad`, `lon_rad`) after `dist_m` along the great circle with
/// initial true course `trk_rad` (spherical earth of radius [`EARTH_RADIUS_M`]); returns
/// (lat, lon) in rad.
pub fn great_circle_destination(lat_rad: f64, lon_rad: f64, trk_rad: f64, dist_m: f64) -> (f64, f64) {
    let d = dist_m / EARTH_RADIUS_M;
    let (sla, cla) = lat_rad.sin_cos();
    let (sd, cd) = d.sin_cos();
    let lat2 = (sla * cd + cla * sd * trk_rad.cos()).clamp(-1.0, 1.0).asin();
    let lon2 = lon_rad + (trk_rad.sin() * sd * cla).atan2(cd - sla * lat2.sin());
    (lat2, lon2)
}

/// Velocity `v` (East, North, up at this position, m/s) expressed in the tangent plane at
/// (`lat0`, `lon0`): the aircraft is moved [`VELOCITY_PROJECTION_STEP_S`] along its great
/// circle (initial course = track, distance = ground speed × step), both points are projected
/// with [`Position::project`] and the horizontal velocity is their difference over the step;
/// vz is kept. Xyz positions return `v` unchanged.
pub fn project_velocity(pos: &Position, v: Vect3, lat0: f64, lon0: f64) -> Vect3 {
    let Position::LatLon { lat_rad, lon_rad, alt_m } = *pos else { return v };
    let dt = VELOCITY_PROJECTION_STEP_S;
    let (lat2, lon2) = great_circle_destination(lat_rad, lon_rad, v.trk(), v.gs() * dt);
    let p1 = pos.project(lat0, lon0);
    let p2 = Position::LatLon { lat_rad: lat2, lon_rad: lon2, alt_m }.project(lat0, lon0);
    Vect3::new((p2.x - p1.x) / dt, (p2.y - p1.y) / dt, v.z)
}

fn factor(unit: &str, kind: &'static str) -> Option<f64> {
    let u = unit.trim_start_matches('[').trim_end_matches(']');
    Some(match (kind, u) {
        ("length", "m") => 1.0,
        ("length", "ft") => si::FT,
        ("length", "nmi" | "NM") => si::NMI,
        ("length", "km") => 1000.0,
        ("angle", "deg") => si::DEG,
        ("angle", "rad") => 1.0,
        ("speed", "knot" | "kn" | "kts") => si::KNOT,
        ("speed", "m/s") => 1.0,
        ("speed", "fpm" | "ft/min") => si::FPM,
        ("speed", "ft/s") => si::FT,
        ("time", "s") => 1.0,
        ("time", "min") => 60.0,
        _ => return None,
    })
}

fn split(line: &str) -> Vec<&str> {
    line.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty()).collect()
}

/// Reads a `.daa` file.
pub fn read(path: &Path) -> Result<Vec<DaaRow>, DaaFileError> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Located::new(Location::file(path), DaaError::Io(e.to_string())))?;
    parse(&text, path)
}

/// Parses `.daa` text; `path` is used in error locations.
pub fn parse(text: &str, path: &Path) -> Result<Vec<DaaRow>, DaaFileError> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let loc = |n: usize| Location::file(path).at_line(n + 1);
    let (hn, header) =
        lines.next().ok_or_else(|| Located::new(Location::file(path), DaaError::Header("column-name")))?;
    let names: Vec<String> = split(header).iter().map(|s| s.to_ascii_lowercase()).collect();
    let (un, units_line) = lines.next().ok_or_else(|| Located::new(loc(hn), DaaError::Header("units")))?;
    let units = split(units_line);
    if units.len() != names.len() {
        return Err(Located::new(loc(un), DaaError::Fields(units.len(), names.len())));
    }
    let find = |n: &str| names.iter().position(|c| c == n);
    let need =
        |n: &'static str, what: &'static str| find(n).ok_or_else(|| Located::new(loc(hn), DaaError::Column(n, what)));
    let name_col = need("name", "an aircraft NAME column")?;
    let time_col = need("time", "a time column [s]")?;
    let unit_of = |c: usize, kind: &'static str| {
        factor(units[c], kind).ok_or_else(|| {
            Located::new(
                loc(un).with_field(names[c].clone()),
                DaaError::Unit(units[c].trim_start_matches('[').trim_end_matches(']').to_string(), kind),
            )
        })
    };
    let latlon = find("lat").is_some();
    let pos_cols: [usize; 3] = if latlon {
        [need("lat", "lat lon alt or sx sy sz")?, need("lon", "lat lon alt")?, need("alt", "lat lon alt")?]
    } else {
        [need("sx", "sx sy sz or lat lon alt")?, need("sy", "sx sy sz")?, need("sz", "sx sy sz")?]
    };
    let polar = find("trk").is_some();
    let vel_cols: [usize; 3] = if polar {
        [need("trk", "trk gs vs or vx vy vz")?, need("gs", "trk gs vs")?, need("vs", "trk gs vs")?]
    } else {
        [need("vx", "vx vy vz or trk gs vs")?, need("vy", "vx vy vz")?, need("vz", "vx vy vz")?]
    };
    let pk = if latlon { ["angle", "angle", "length"] } else { ["length", "length", "length"] };
    let vk = if polar { ["angle", "speed", "speed"] } else { ["speed", "speed", "speed"] };
    let pf = [unit_of(pos_cols[0], pk[0])?, unit_of(pos_cols[1], pk[1])?, unit_of(pos_cols[2], pk[2])?];
    let vf = [unit_of(vel_cols[0], vk[0])?, unit_of(vel_cols[1], vk[1])?, unit_of(vel_cols[2], vk[2])?];
    let tf = unit_of(time_col, "time")?;
    let alerter_col = find("alerter");
    let mut rows = Vec::new();
    for (n, line) in lines {
        let f = split(line);
        if f.len() != names.len() {
            return Err(Located::new(loc(n), DaaError::Fields(f.len(), names.len())));
        }
        let num = |c: usize| -> Result<f64, DaaFileError> {
            f[c].parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| Located::new(loc(n).with_field(names[c].clone()), DaaError::Value(f[c].to_string())))
        };
        let p = [num(pos_cols[0])? * pf[0], num(pos_cols[1])? * pf[1], num(pos_cols[2])? * pf[2]];
        let v = [num(vel_cols[0])? * vf[0], num(vel_cols[1])? * vf[1], num(vel_cols[2])? * vf[2]];
        let pos = if latlon {
            Position::LatLon { lat_rad: p[0], lon_rad: p[1], alt_m: p[2] }
        } else {
            Position::Xyz(Vect3::new(p[0], p[1], p[2]))
        };
        let vel =
            if polar { Vect3::new(v[1] * v[0].sin(), v[1] * v[0].cos(), v[2]) } else { Vect3::new(v[0], v[1], v[2]) };
        let alerter = match alerter_col {
            Some(c) => num(c)?.max(0.0) as usize,
            None => 1,
        };
        rows.push(DaaRow {
            line: n + 1,
            name: f[name_col].to_string(),
            time_s: num(time_col)? * tf,
            pos,
            vel,
            alerter,
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_xyz_and_reports_missing_columns() {
        let t =
            "NAME sx sy sz vx vy vz time\n[none] [nmi] [nmi] [ft] [knot] [knot] [fpm] [s]\nown 0 0 1000 0 100 0 0\n";
        let r = parse(t, Path::new("a.daa")).unwrap();
        assert_eq!(r.len(), 1);
        assert!((r[0].vel.y - 100.0 * si::KNOT).abs() < 1e-12);
        let e = parse("NAME sx sy sz vx vy time\n[none] [nmi] [nmi] [ft] [knot] [knot] [s]\n", Path::new("a.daa"))
            .unwrap_err();
        assert_eq!(e.to_string(), "a.daa: line 1: missing column vz (expected vx vy vz)");
        let e =
            parse("NAME sx sy sz vx vy vz time\n[none] [nmi] [nmi] [kg] [knot] [knot] [fpm] [s]\n", Path::new("a.daa"))
                .unwrap_err();
        assert!(e.to_string().contains("field sz: unit [kg] is not a length unit"), "{e}");
    }

    #[test]
    fn great_circle_and_velocity_projection() {
        // 60 nmi along a meridian is 1 degree (1 nmi = 1 arc minute); along the equator too.
        let (la, lo) = great_circle_destination(0.0, 0.0, 0.0, 60.0 * si::NMI);
        assert!((la - si::DEG).abs() < 1e-15 && lo.abs() < 1e-15);
        let (la, lo) = great_circle_destination(0.0, 0.0, std::f64::consts::FRAC_PI_2, 60.0 * si::NMI);
        assert!(la.abs() < 1e-15 && (lo - si::DEG).abs() < 1e-15);
        // At the tangent point the projected velocity is the velocity, to the step's chord
        // shortening (gs·step/R)²/6 ≈ 4e-9 relative here.
        let p = Position::LatLon { lat_rad: 0.6, lon_rad: -2.0, alt_m: 5000.0 };
        let v = Vect3::new(60.0, -80.0, 3.0);
        let w = project_velocity(&p, v, 0.6, -2.0);
        assert!((w - v).gs() < 1e-6 && w.z == v.z, "{w:?}");
        // A northbound aircraft at angular distance a north of the tangent point moves in the
        // plane at v·cos(a + h/2)·sin(h/2)/(h/2), h = ω·step (North coordinate R·sin(lat − lat0)).
        let a = 0.01;
        let p = Position::LatLon { lat_rad: 0.6 + a, lon_rad: -2.0, alt_m: 0.0 };
        let v = Vect3::new(0.0, 300.0, 0.0);
        let w = project_velocity(&p, v, 0.6, -2.0);
        let h2 = 300.0 * VELOCITY_PROJECTION_STEP_S / 2.0 / EARTH_RADIUS_M;
        let want = 300.0 * (a + h2).cos() * h2.sin() / h2;
        assert!((w.y - want).abs() < 1e-9 && w.x.abs() < 1e-9, "{} vs {want}", w.y);
        assert!(Position::Xyz(v).project(0.6, -2.0) == v);
    }
}
