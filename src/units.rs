//! Unit constants and conversions.
//!
//! The upstream codes disagree in the last digits of their conversion factors
//! (`../shared/spec/README.md`, "Cross-cutting conventions"). Each component uses the set of
//! the source it must match, so the sets are kept apart and named after their source.

/// Feet per metre (exact by definition: 1 ft = 0.3048 m).
pub const FT_PER_M: f64 = 1.0 / 0.3048;
/// Degrees per radian.
pub const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;
/// Radians per degree.
pub const RAD_PER_DEG: f64 = std::f64::consts::PI / 180.0;
/// Gravitational acceleration used by both upstream integrators, ft/s².
pub const G_FTPS2: f64 = 32.2;
/// Seconds per minute (vertical rates are given in ft/min).
pub const S_PER_MIN: f64 = 60.0;

/// Conversion factors of the visual-acquisition block (DEGAS `degas-surveillance-jwandrews`).
pub mod visual {
    /// Feet per nautical mile.
    pub const FT_PER_NMI: f64 = 6076.115486;
    /// ft/s per knot (derived from [`FT_PER_NMI`]).
    pub const FTPS_PER_KT: f64 = FT_PER_NMI / 3600.0;
}

/// Conversion factors of the encounter tools (em-model-manned-bayes, em-pairing, em-core).
pub mod encounter {
    /// Feet per nautical mile, as the pairing tool writes it.
    pub const FT_PER_NMI: f64 = 6076.115;
    /// ft/s per knot, as the encounter tools write it.
    pub const FTPS_PER_KT: f64 = 1.687_809_722_222_22;
    /// Knots per ft/s of the pairing tool's speed filter, as it writes it (not the reciprocal of
    /// [`FTPS_PER_KT`], which differs from the 8th digit on).
    pub const KT_PER_FTPS: f64 = 0.592_483_801_295_896;
}

/// Conversion factors of DEGAS core (closed-loop simulation, DAIDALUS coupling).
pub mod degas {
    /// Feet per nautical mile.
    pub const FT_PER_NMI: f64 = 6_076.115_485_564_3;
    /// ft/s per knot.
    pub const FTPS_PER_KT: f64 = 1.687_809_857_101_2;
}

/// Square feet per square metre.
pub const FT2_PER_M2: f64 = FT_PER_M * FT_PER_M;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_agree_to_their_stated_digits() {
        assert!((visual::FTPS_PER_KT - 1.687_809_857).abs() < 1e-9);
        assert!((encounter::FTPS_PER_KT - 1.687_809_722).abs() < 1e-9);
        assert!((degas::FT_PER_NMI / 3600.0 - degas::FTPS_PER_KT).abs() < 1e-12);
        assert!((FT2_PER_M2 - 10.763_910_416_7).abs() < 1e-9);
    }
}
