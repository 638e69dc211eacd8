//! Run-time choice of the instruction set for the batched kernels (the closed loop's batched
//! looks, `look::batch`, over `math::lanes`): the **only** module allowed to use `unsafe`.
//!
//! A kernel is written once as a [`Kernel`] whose `run` is `#[inline(always)]` (and whose
//! callees are `#[inline(always)]`), then instantiated by [`run_with`] twice or three times:
//! plainly (portable baseline x86-64: two-lane SSE2) and inside a function compiled with
//! `#[target_feature(enable = "avx2")]` (four lanes) or `"avx512f"` (eight lanes), chosen
//! when the CPU reports the feature at run time. The kernels are the same IEEE operations in
//! the same order in every instantiation; FMA is never enabled and Rust does not contract
//! `a·b + c` on its own, so the results are **bit-identical** (the tests of each kernel run
//! every available instantiation and compare with the scalar functions bit for bit).
//!
//! [`selected`] is read once per process: the best available level, or the environment
//! override [`ENV_VAR`] (`SEEBESEEN_SIMD`): `off`/`portable` forces the baseline code,
//! `avx2` at most AVX2, `avx512` or `auto` (or unset/empty) the best the CPU has; any other
//! value is taken as `off` (the results do not depend on it, only the speed). Non-x86-64
//! targets compile only the portable instantiation.
#![allow(unsafe_code)]

use std::sync::OnceLock;

/// Environment variable overriding the instruction-set choice (`off`, `avx2`, `avx512`, `auto`).
pub const ENV_VAR: &str = "SEEBESEEN_SIMD";

/// Instruction-set level of a kernel instantiation, ordered from the narrowest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Simd {
    /// The baseline build (x86-64: SSE2, two f64 lanes), on every target.
    Portable,
    /// x86-64 with AVX2 (four f64 lanes), when detected.
    Avx2,
    /// x86-64 with AVX-512F (eight f64 lanes), when detected.
    Avx512,
}

impl Simd {
    /// All levels, narrowest first.
    pub const ALL: [Simd; 3] = [Simd::Portable, Simd::Avx2, Simd::Avx512];

    /// Name as accepted by [`ENV_VAR`] (`portable`, `avx2`, `avx512`).
    pub fn name(self) -> &'static str {
        match self {
            Simd::Portable => "portable",
            Simd::Avx2 => "avx2",
            Simd::Avx512 => "avx512",
        }
    }

    /// Whether this CPU (and target) can run the level (run-time detection, cached by std).
    #[inline]
    pub fn is_available(self) -> bool {
        match self {
            Simd::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Simd::Avx2 => std::is_x86_feature_detected!("avx2"),
            #[cfg(target_arch = "x86_64")]
            Simd::Avx512 => std::is_x86_feature_detected!("avx512f"),
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The levels this CPU can run, narrowest first (always starts with [`Simd::Portable`]).
    pub fn available() -> impl Iterator<Item = Simd> {
        Self::ALL.into_iter().filter(|s| s.is_available())
    }

    /// The widest available level.
    pub fn best() -> Simd {
        Self::available().last().unwrap_or(Simd::Portable)
    }

    /// Checks a value of [`ENV_VAR`]: `Err` names the value and the accepted ones (the CLI
    /// refuses a misspelt override instead of silently running the portable code).
    pub fn check_env_value(value: &str) -> Result<(), String> {
        match value.trim().to_ascii_lowercase().as_str() {
            "" | "auto" | "on" | "off" | "portable" | "avx2" | "avx512" => Ok(()),
            _ => Err(format!("{ENV_VAR}={value:?}: expected off, portable, avx2, avx512, auto or empty")),
        }
    }

    /// The level for a value of [`ENV_VAR`] (`None`: unset) on this CPU; never wider than
    /// [`Simd::best`].
    pub fn from_env_value(value: Option<&str>) -> Simd {
        let best = Self::best();
        match value.map(|v| v.trim().to_ascii_lowercase()).as_deref() {
            None | Some("" | "auto" | "on") => best,
            Some("avx512") => best,
            Some("avx2") => best.min(Simd::Avx2),
            _ => Simd::Portable,
        }
    }
}

/// The level [`run`] uses, chosen once per process from [`ENV_VAR`] and the CPU.
pub fn selected() -> Simd {
    static SELECTED: OnceLock<Simd> = OnceLock::new();
    *SELECTED.get_or_init(|| Simd::from_env_value(std::env::var(ENV_VAR).ok().as_deref()))
}

/// A batched kernel: `run` must be `#[inline(always)]` (as everything it calls in its loops),
/// so that each instantiation in [`run_with`] compiles the whole loop nest for its level.
pub trait Kernel {
    /// What the kernel returns.
    type Output;
    /// The kernel body.
    fn run(self) -> Self::Output;
}

/// Runs `k` at the [`selected`] level.
#[inline]
pub fn run<K: Kernel>(k: K) -> K::Output {
    run_with(selected(), k)
}

/// Runs `k` at level `simd`, or portably when the CPU lacks it (so any `simd` is safe to
/// pass; tests and benchmarks compare the levels with it).
#[inline]
pub fn run_with<K: Kernel>(simd: Simd, k: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    match simd {
        Simd::Avx512 if Simd::Avx512.is_available() => {
            // SAFETY: `avx512f` (and thus AVX2 and below) was detected on this CPU at run time.
            return unsafe { x86::avx512(k) };
        }
        Simd::Avx2 if Simd::Avx2.is_available() => {
            // SAFETY: `avx2` was detected on this CPU at run time.
            return unsafe { x86::avx2(k) };
        }
        _ => {}
    }
    let _ = simd;
    k.run()
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Kernel;

    /// `k.run()` compiled for AVX2 (no FMA: results as the portable code).
    #[target_feature(enable = "avx2")]
    pub(super) fn avx2<K: Kernel>(k: K) -> K::Output {
        k.run()
    }

    /// `k.run()` compiled for AVX-512F (no FMA: results as the portable code).
    #[target_feature(enable = "avx512f")]
    pub(super) fn avx512<K: Kernel>(k: K) -> K::Output {
        k.run()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Sum<'a>(&'a [f64]);
    impl Kernel for Sum<'_> {
        type Output = f64;
        #[inline(always)]
        fn run(self) -> f64 {
            self.0.iter().map(|x| x * 0.1 + 1.0).sum()
        }
    }

    #[test]
    fn env_values() {
        let best = Simd::best();
        assert_eq!(Simd::from_env_value(None), best);
        assert_eq!(Simd::from_env_value(Some("auto")), best);
        assert_eq!(Simd::from_env_value(Some("off")), Simd::Portable);
        assert_eq!(Simd::from_env_value(Some("Portable")), Simd::Portable);
        assert_eq!(Simd::from_env_value(Some("bogus")), Simd::Portable);
        assert!(Simd::check_env_value(" AVX2").is_ok() && Simd::check_env_value("").is_ok());
        let e = Simd::check_env_value("avx").unwrap_err();
        assert_eq!(e, "SEEBESEEN_SIMD=\"avx\": expected off, portable, avx2, avx512, auto or empty");
        assert_eq!(Simd::from_env_value(Some("avx2")), best.min(Simd::Avx2));
        assert!(Simd::from_env_value(Some("avx512")).is_available());
        assert_eq!(Simd::available().next(), Some(Simd::Portable));
        assert!(selected().is_available());
    }

    #[test]
    fn every_level_gives_the_same_bits() {
        let x: Vec<f64> = (0..1000).map(|k| f64::from(k).sin() * 1e3).collect();
        let want = Sum(&x).run().to_bits();
        for simd in Simd::ALL {
            // Unavailable levels fall back to the portable code.
            assert_eq!(run_with(simd, Sum(&x)).to_bits(), want, "{simd:?}");
        }
    }
}
