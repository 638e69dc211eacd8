//! Random streams keyed by (seed, encounter id, purpose).
//!
//! Every random draw in seebeseen comes from a stream derived from the run seed, the
//! encounter id and a purpose label (`"acquisition/own"`, `"pilot/intruder"`, …). A stream
//! never depends on the thread or shard that computes the encounter, so results are identical
//! for any thread count or shard split. The key is mixed with SplitMix64 (fixed, documented,
//! independent of Rust's `Hash`) into the 256-bit seed of a ChaCha8 generator.

use rand::SeedableRng;

/// The generator behind every stream: ChaCha8 (portable, reproducible, fast).
pub type Stream = rand_chacha::ChaCha8Rng;

/// A purpose label. Each consumer defines its own constants, e.g.
/// `pub const ACQUISITION_OWN: Purpose = Purpose("acquisition/own");`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Purpose(pub &'static str);

/// SplitMix64 step (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
pub const fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// FNV-1a hash of a label: stable across platforms and Rust versions.
pub const fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xCBF2_9CE4_8422_2325;
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01B3);
        i += 1;
    }
    h
}

/// The stream for `(seed, encounter_id, purpose)`.
pub fn stream(seed: u64, encounter_id: u64, purpose: Purpose) -> Stream {
    Stream::from_seed(key_bytes(seed, encounter_id, fnv1a64(purpose.0.as_bytes())))
}

/// The stream for `(seed, encounter_id, purpose, index)`, for purposes with several
/// independent sub-streams (e.g. one per re-acquisition attempt or bootstrap replicate).
pub fn substream(seed: u64, encounter_id: u64, purpose: Purpose, index: u64) -> Stream {
    let p = splitmix64(fnv1a64(purpose.0.as_bytes()) ^ splitmix64(index));
    Stream::from_seed(key_bytes(seed, encounter_id, p))
}

fn key_bytes(seed: u64, id: u64, purpose: u64) -> [u8; 32] {
    let a = splitmix64(seed);
    let b = splitmix64(a ^ id);
    let c = splitmix64(b ^ purpose);
    let d = splitmix64(c ^ 0x5EEB_E5EE_0000_0001);
    let mut out = [0u8; 32];
    for (chunk, w) in out.chunks_exact_mut(8).zip([a, b, c, d]) {
        chunk.copy_from_slice(&w.to_le_bytes());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    const P: Purpose = Purpose("test/a");
    const Q: Purpose = Purpose("test/b");

    #[test]
    fn same_key_same_stream_different_key_different_stream() {
        let x: Vec<u64> = (0..4).map(|_| 0).scan(stream(7, 3, P), |s, _: u64| Some(s.random())).collect();
        let y: Vec<u64> = (0..4).map(|_| 0).scan(stream(7, 3, P), |s, _: u64| Some(s.random())).collect();
        assert_eq!(x, y);
        let first = |mut s: Stream| s.random::<u64>();
        assert_ne!(first(stream(7, 3, P)), first(stream(7, 3, Q)));
        assert_ne!(first(stream(7, 3, P)), first(stream(7, 4, P)));
        assert_ne!(first(stream(7, 3, P)), first(stream(8, 3, P)));
        assert_ne!(first(substream(7, 3, P, 0)), first(substream(7, 3, P, 1)));
    }

    #[test]
    fn fixed_values_guard_against_silent_changes() {
        // If this changes, every published result changes: bump the results format version.
        assert_eq!(fnv1a64(b"a"), 0xAF63_DC4C_8601_EC8C);
        assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
    }
}
