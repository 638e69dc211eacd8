//! Band regions (avoidance.md §6.3) and the DEGAS region codes (§2.3).

use std::fmt;

/// A band region, ordered by severity for the conflict regions NONE < FAR < MID < NEAR.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Region {
    /// Conflict-free.
    None,
    /// Preventive-type conflict region.
    Far,
    /// Corrective-type conflict region.
    Mid,
    /// Warning-type conflict region.
    Near,
    /// Recovery band (conflict-free with respect to the recovery volume).
    Recovery,
    /// Not computed.
    Unknown,
}

impl Region {
    /// The DAIDALUS spelling (`NONE`, `FAR`, `MID`, `NEAR`, `RECOVERY`, `UNKNOWN`).
    pub fn as_str(self) -> &'static str {
        match self {
            Region::None => "NONE",
            Region::Far => "FAR",
            Region::Mid => "MID",
            Region::Near => "NEAR",
            Region::Recovery => "RECOVERY",
            Region::Unknown => "UNKNOWN",
        }
    }

    /// Parses the DAIDALUS spelling.
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "NONE" => Region::None,
            "FAR" => Region::Far,
            "MID" => Region::Mid,
            "NEAR" => Region::Near,
            "RECOVERY" => Region::Recovery,
            "UNKNOWN" => Region::Unknown,
            _ => return None,
        })
    }

    /// True for FAR, MID and NEAR.
    pub fn is_conflict(self) -> bool {
        matches!(self, Region::Far | Region::Mid | Region::Near)
    }

    /// DEGAS guidance code (avoidance.md §2.3): NONE 0, RECOVERY 1, MID 3, NEAR 4, UNKNOWN 4;
    /// FAR is unmapped (−1).
    pub fn degas_code(self) -> i32 {
        match self {
            Region::None => 0,
            Region::Recovery => 1,
            Region::Mid => 3,
            Region::Near | Region::Unknown => 4,
            Region::Far => -1,
        }
    }
}

impl fmt::Display for Region {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}
