//! Shards of an encounter-id range: the one convention shared by `seebeseen encounters generate
//! --shard`, `seebeseen sweep/study --shard` and the encounter-file header.
//!
//! Shard `I` of `N` is **0-based** (`0 ≤ I < N`, like a Slurm array index) and holds the
//! contiguous ids `⌊I·total/N⌋+1 ..= ⌊(I+1)·total/N⌋` of the ids `1..=total`, so the shards
//! `0..N` partition the ids in order and concatenating them gives the unsharded set.
//!
//! In an encounter-file header a shard is written `{"index": I, "count": N}` (format version 2).
//! Version-1 files wrote the 1-based pair `[i, n]`; it is converted on read (`I = i − 1`).

use std::fmt;
use std::ops::RangeInclusive;
use std::str::FromStr;

/// What is expected of a shard, appended to every shard error.
pub const SHARD_EXPECTED: &str = "expected I/N with 0 ≤ I < N (0-based shard index, shard count ≥ 1)";

/// An invalid shard: the offending text (e.g. `"5/4"`, `"[0, 4]"`).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{text}: {SHARD_EXPECTED}")]
pub struct ShardError {
    /// The shard as given.
    pub text: String,
}

/// Shard `index` (0-based) of `count` shards; always `index < count`, `count ≥ 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Shard {
    index: u64,
    count: u64,
}

impl Shard {
    /// Shard `index` (0-based) of `count`; error unless `index < count`.
    pub fn new(index: u64, count: u64) -> Result<Self, ShardError> {
        if index < count { Ok(Self { index, count }) } else { Err(ShardError { text: format!("{index}/{count}") }) }
    }

    /// Parses `I/N` (0-based; spaces around the numbers allowed).
    pub fn parse(text: &str) -> Result<Self, ShardError> {
        let err = || ShardError { text: text.to_string() };
        let (i, n) = text.split_once('/').ok_or_else(err)?;
        let (i, n) = (i.trim().parse::<u64>().map_err(|_| err())?, n.trim().parse::<u64>().map_err(|_| err())?);
        Self::new(i, n).map_err(|_| err())
    }

    /// The 0-based index `I`.
    pub fn index(self) -> u64 {
        self.index
    }

    /// The shard count `N`.
    pub fn count(self) -> u64 {
        self.count
    }

    /// The ids of this shard among `1..=total`: `⌊I·total/N⌋+1 ..= ⌊(I+1)·total/N⌋` (empty when
    /// the shard holds none, e.g. more shards than ids).
    pub fn ids(self, total: u64) -> RangeInclusive<u64> {
        let lo = self.index as u128 * total as u128 / self.count as u128;
        let hi = (self.index + 1) as u128 * total as u128 / self.count as u128;
        (lo as u64 + 1)..=(hi as u64)
    }

    /// The ids of an optional shard: all of `1..=total` when `None`.
    pub fn ids_of(shard: Option<Self>, total: u64) -> RangeInclusive<u64> {
        shard.map_or(1..=total, |s| s.ids(total))
    }

    /// Directory name of a sharded sweep's work directory: `shard-I-of-N`.
    pub fn dir_name(self) -> String {
        format!("shard-{}-of-{}", self.index, self.count)
    }

    /// The shard of a [`Shard::dir_name`] (`None` for any other name, or `I ≥ N`).
    pub fn from_dir_name(name: &str) -> Option<Self> {
        let (i, n) = name.strip_prefix("shard-")?.split_once("-of-")?;
        Self::new(i.parse().ok()?, n.parse().ok()?).ok()
    }
}

impl fmt::Display for Shard {
    /// `I/N` (0-based), the `--shard` syntax.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = ShardError;
    fn from_str(s: &str) -> Result<Self, ShardError> {
        Self::parse(s)
    }
}

impl serde::Serialize for Shard {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("Shard", 2)?;
        st.serialize_field("index", &self.index)?;
        st.serialize_field("count", &self.count)?;
        st.end()
    }
}

impl<'de> serde::Deserialize<'de> for Shard {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ShardVisitor)
    }
}

struct ShardVisitor;

impl<'de> serde::de::Visitor<'de> for ShardVisitor {
    type Value = Shard;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(r#"a shard {"index": I, "count": N} (0-based) or the version-1 pair [i, n] (1-based)"#)
    }

    /// `{"index": I, "count": N}`, 0-based.
    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Shard, A::Error> {
        use serde::de::Error;
        let (mut index, mut count) = (None, None);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "index" => index = Some(map.next_value::<u64>()?),
                "count" => count = Some(map.next_value::<u64>()?),
                other => return Err(A::Error::unknown_field(other, &["index", "count"])),
            }
        }
        let index = index.ok_or_else(|| A::Error::missing_field("index"))?;
        let count = count.ok_or_else(|| A::Error::missing_field("count"))?;
        Shard::new(index, count).map_err(|e| A::Error::custom(format!("shard {e}")))
    }

    /// Version-1 `[i, n]`, 1-based (`1 ≤ i ≤ n`): converted to `I = i − 1`.
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Shard, A::Error> {
        use serde::de::Error;
        let i: u64 = seq.next_element()?.ok_or_else(|| A::Error::invalid_length(0, &self))?;
        let n: u64 = seq.next_element()?.ok_or_else(|| A::Error::invalid_length(1, &self))?;
        if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
            return Err(A::Error::invalid_length(3, &self));
        }
        match i.checked_sub(1) {
            Some(index) if i <= n => Ok(Shard { index, count: n }),
            _ => Err(A::Error::custom(format!("version-1 shard [{i}, {n}]: expected 1 ≤ i ≤ n (1-based)"))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dir_names_round_trip() {
        let s = Shard::new(3, 8).unwrap();
        assert_eq!(Shard::from_dir_name(&s.dir_name()), Some(s));
        for bad in ["shard-8-of-8", "shard-1-of-", "shard--of-2", "shard-1of-2", "chunks", "shard-a-of-2"] {
            assert_eq!(Shard::from_dir_name(bad), None, "{bad}");
        }
    }

    #[test]
    fn shards_partition_the_ids_in_order() {
        for (total, k) in [(10u64, 3u64), (7, 7), (5, 8), (100_000, 6), (0, 2)] {
            let mut next = 1;
            for i in 0..k {
                let r = Shard::new(i, k).unwrap().ids(total);
                assert_eq!(*r.start(), next);
                next = r.end() + 1;
            }
            assert_eq!(next, total + 1);
        }
        assert_eq!(Shard::new(0, 3).unwrap().ids(10), 1..=3);
        assert_eq!(Shard::new(2, 3).unwrap().ids(10), 7..=10);
        assert_eq!(Shard::new(1, 4).unwrap().ids(100_000), 25_001..=50_000);
        assert_eq!(Shard::ids_of(None, 5), 1..=5);
    }

    #[test]
    fn parse_is_zero_based_with_one_message() {
        assert_eq!(Shard::parse("0/1"), Ok(Shard { index: 0, count: 1 }));
        assert_eq!(Shard::parse(" 3 / 4 "), Ok(Shard { index: 3, count: 4 }));
        assert_eq!(Shard::parse("3/4").unwrap().to_string(), "3/4");
        assert_eq!(Shard::parse("3/4").unwrap().dir_name(), "shard-3-of-4");
        for bad in ["4/4", "0/0", "5/4", "-1/4", "1", "a/b", "1/2/3", ""] {
            let e = Shard::parse(bad).unwrap_err();
            assert_eq!(e.to_string(), format!("{bad}: {SHARD_EXPECTED}"));
        }
        assert_eq!(Shard::new(2, 2).unwrap_err().text, "2/2");
    }

    #[test]
    fn header_form_round_trips_and_version_1_pairs_convert() {
        let s = Shard::new(1, 4).unwrap();
        let json = serde_json::to_string(&s).unwrap();
        assert_eq!(json, r#"{"index":1,"count":4}"#);
        assert_eq!(serde_json::from_str::<Shard>(&json).unwrap(), s);
        assert_eq!(serde_json::from_str::<Shard>("[2, 4]").unwrap(), s);
        assert_eq!(serde_json::from_str::<Shard>("[4, 4]").unwrap(), Shard::new(3, 4).unwrap());
        let e = |t: &str| serde_json::from_str::<Shard>(t).unwrap_err().to_string();
        assert_eq!(e("[0, 4]"), "version-1 shard [0, 4]: expected 1 ≤ i ≤ n (1-based) at line 1 column 6");
        assert_eq!(e("[5, 4]"), "version-1 shard [5, 4]: expected 1 ≤ i ≤ n (1-based) at line 1 column 6");
        assert_eq!(e(r#"{"index":4,"count":4}"#), format!("shard 4/4: {SHARD_EXPECTED} at line 1 column 21"));
        assert!(e(r#"{"index":1}"#).starts_with("missing field `count`"), "{}", e(r#"{"index":1}"#));
        assert!(e(r#""1/4""#).contains(r#"expected a shard {"index": I, "count": N} (0-based)"#), "{}", e(r#""1/4""#));
    }
}
