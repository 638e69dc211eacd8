//! Importance-sampling pieces (spec `encounters.md` §3.2, §3.4, §3.6): the VMD acceptance
//! bins, the HMD proposal, and the relative-flux term with the complete elliptic integral.

use crate::math::Real;
use crate::rng::Stream;

use super::sample::u01_open;

/// Complete elliptic integral of the second kind `E(m) = ∫₀^{π/2} √(1 − m·sin²θ) dθ` with
/// **parameter** m ∈ [0, 1], by the arithmetic–geometric mean:
/// `E = K·(1 − Σ_{n≥0} 2^{n−1} c_n²)`, `K = π / (2·AGM(1, √(1−m)))`, `c_0² = m`,
/// `c_{n+1} = (a_n − b_n)/2`. Relative error ≈ 1e-15.
pub fn elliptic_e(m: Real) -> Real {
    let m = m.clamp(0.0, 1.0);
    if m == 1.0 {
        return 1.0;
    }
    let (mut a, mut b) = (1.0f64, (1.0 - m).sqrt());
    let mut sum = 0.5 * m;
    let mut pow = 0.5;
    for _ in 0..60 {
        let c = 0.5 * (a - b);
        let (a1, b1) = (0.5 * (a + b), (a * b).sqrt());
        pow *= 2.0;
        sum += pow * c * c;
        a = a1;
        b = b1;
        if c.abs() < 1e-17 * a {
            break;
        }
    }
    std::f64::consts::PI / (2.0 * a) * (1.0 - sum)
}

/// Which argument the relative-flux term passes to E (§3.6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EllipticArgument {
    /// `E(m = k²)`: the exact `∫₀^{2π} |v_rel(ψ)| dψ`.
    #[default]
    Exact,
    /// `E(m = k)`: what the pairing tool computes (underestimates by ≤ 8 %).
    Compat,
}

/// Relative-flux term `vrelnorm = 4·√A·E(m)`, `A = (v1 + v2)² + (d2 − d1)²`,
/// `k = 2·√(v1·v2)/√A`; v = horizontal, d = vertical speeds at tCPA, ft/s. Result ft/s.
pub fn vrelnorm_ftps(v1: Real, v2: Real, d1: Real, d2: Real, arg: EllipticArgument) -> Real {
    let a = (v1 + v2).powi(2) + (d2 - d1).powi(2);
    if a <= 0.0 {
        return 0.0;
    }
    let k = 2.0 * (v1 * v2).sqrt() / a.sqrt();
    let m = match arg {
        EllipticArgument::Exact => k * k,
        EllipticArgument::Compat => k,
    };
    4.0 * a.sqrt() * elliptic_e(m)
}

/// Bins with edges `e_0 < … < e_m` (ft) and proportions `p_i` → masses `P_i = p_i/Σp`.
#[derive(Debug, Clone, PartialEq)]
pub struct Bins {
    edges: Vec<Real>,
    masses: Vec<Real>,
}

impl Bins {
    /// Validated bins; the message names the problem.
    pub fn new(edges: &[Real], proportions: &[Real]) -> Result<Self, String> {
        if edges.len() < 2 || proportions.len() != edges.len() - 1 {
            return Err(format!(
                "{} edges and {} proportions (expected ≥ 2 edges and one proportion per bin)",
                edges.len(),
                proportions.len()
            ));
        }
        if !edges.iter().all(|e| e.is_finite()) || edges.windows(2).any(|w| w[1] <= w[0]) {
            return Err(format!("edges {edges:?} (expected finite and strictly increasing)"));
        }
        if !proportions.iter().all(|p| p.is_finite() && *p >= 0.0) || proportions.iter().all(|p| *p == 0.0) {
            return Err(format!("proportions {proportions:?} (expected ≥ 0, not all 0)"));
        }
        let total: Real = proportions.iter().sum();
        Ok(Self { edges: edges.to_vec(), masses: proportions.iter().map(|p| p / total).collect() })
    }

    /// The edges, ft.
    pub fn edges(&self) -> &[Real] {
        &self.edges
    }

    /// Bin of `x` with `e_{i} ≤ x < e_{i+1}`, or `None` outside `[e_0, e_m)`.
    pub fn bin(&self, x: Real) -> Option<usize> {
        if !(x >= self.edges[0] && x < self.edges[self.edges.len() - 1]) {
            return None;
        }
        Some(self.edges.partition_point(|&e| e <= x) - 1)
    }

    /// VMD acceptance probability `a_i = P_i / max_j P_j` of bin i.
    pub fn acceptance(&self, i: usize) -> Real {
        let max = self.masses.iter().cloned().fold(0.0, Real::max);
        self.masses[i] / max
    }

    /// Proposal density `q(x) = P_i / width_i`, 1/ft; the bin is the first edge > x minus one,
    /// clamped to the first/last bin (the tool's lookup).
    pub fn density(&self, x: Real) -> Real {
        let last = self.masses.len() - 1;
        let i = self.edges.partition_point(|&e| e <= x).saturating_sub(1).min(last);
        self.masses[i] / (self.edges[i + 1] - self.edges[i])
    }

    /// Draws a bin by its mass, then uniformly inside it.
    pub fn sample(&self, rng: &mut Stream) -> Real {
        let u = u01_open(rng);
        let mut acc = 0.0;
        let mut i = self.masses.len() - 1;
        for (k, p) in self.masses.iter().enumerate() {
            acc += p;
            if u <= acc && *p > 0.0 {
                i = k;
                break;
            }
        }
        self.edges[i] + u01_open(rng) * (self.edges[i + 1] - self.edges[i])
    }
}

/// HMD weight `(1 / (2·max_hmd)) / q(hmd)`: nominal uniform HMD on ±max_hmd over the proposal.
pub fn hmd_weight(proposal: &Bins, hmd_ft: Real, max_hmd_ft: Real) -> Real {
    (0.5 / max_hmd_ft) / proposal.density(hmd_ft)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Purpose, stream};

    #[test]
    fn elliptic_e_known_values() {
        assert!((elliptic_e(0.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((elliptic_e(0.5) - 1.350_643_881_047_675_5).abs() < 1e-14);
        assert!((elliptic_e(0.9) - 1.104_774_732_704_073_3).abs() < 1e-14);
        assert!((elliptic_e(0.999_999) - 1.000_003_897_026_17).abs() < 1e-12); // mpmath ellipe
        assert_eq!(elliptic_e(1.0), 1.0);
    }

    #[test]
    fn vrelnorm_is_the_flux_integral() {
        // ∫₀^{2π} |v_rel(ψ)| dψ by the midpoint rule vs 4√A·E(k²).
        let (v1, v2, d1, d2): (f64, f64, f64, f64) = (100.0, 250.0, 3.0, -5.0);
        let n = 200_000;
        let h = std::f64::consts::TAU / n as f64;
        let integral: f64 = (0..n)
            .map(|i| {
                let psi = (i as f64 + 0.5) * h;
                ((v2 * psi.cos() - v1).powi(2) + (v2 * psi.sin()).powi(2) + (d2 - d1).powi(2)).sqrt() * h
            })
            .sum();
        let exact = vrelnorm_ftps(v1, v2, d1, d2, EllipticArgument::Exact);
        assert!((integral - exact).abs() < 1e-6 * exact, "{integral} vs {exact}");
        assert!(vrelnorm_ftps(v1, v2, d1, d2, EllipticArgument::Compat) < exact);
    }

    #[test]
    fn bins_lookup_and_acceptance() {
        let b = Bins::new(&[-450.0, -100.0, 100.0, 450.0], &[1.0, 5.0, 1.0]).unwrap();
        assert_eq!(b.bin(-450.0), Some(0));
        assert_eq!(b.bin(100.0), Some(2));
        assert_eq!(b.bin(450.0), None);
        assert!((b.acceptance(0) - 0.2).abs() < 1e-15);
        assert!((b.density(0.0) - (5.0 / 7.0) / 200.0).abs() < 1e-15);
        assert!(Bins::new(&[0.0, 0.0], &[1.0]).is_err());
        let mut rng = stream(1, 1, Purpose("test/bins"));
        let mut inner = 0;
        for _ in 0..70_000 {
            let x = b.sample(&mut rng);
            assert!((-450.0..450.0).contains(&x));
            inner += usize::from(b.bin(x) == Some(1));
        }
        let p = inner as f64 / 70_000.0;
        assert!((p - 5.0 / 7.0).abs() < 0.01, "{p}");
    }
}
