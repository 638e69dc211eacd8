//! Key-level help for experiment messages: "did you mean" suggestions for unknown keys
//! (preferring the unit-suffixed key), the line of `key = …` in a section and the key whose
//! value is at a byte offset (for the values serde rejects while parsing).

/// Levenshtein distance (for "did you mean" suggestions).
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            cur.push((prev[j] + usize::from(ca != *cb)).min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The closest expected key: a unit-suffixed extension of `found` or within edit distance 3.
fn suggest<'a>(found: &str, expected: &[&'a str]) -> Option<&'a str> {
    if let Some(e) = expected.iter().find(|e| e.starts_with(found) || found.starts_with(*e)) {
        return Some(e);
    }
    expected.iter().map(|e| (distance(found, e), *e)).filter(|(d, _)| *d <= 3).min().map(|(_, e)| e)
}

/// Rewrites serde's "unknown field `x`, expected one of `a`, `b`" into a message with a suggestion.
pub(super) fn unknown_key_message(msg: &str) -> String {
    let Some(rest) = msg.strip_prefix("unknown field `") else { return msg.to_string() };
    let Some((found, tail)) = rest.split_once('`') else { return msg.to_string() };
    let expected: Vec<&str> = tail.split('`').skip(1).step_by(2).collect();
    let list = expected.iter().map(|e| format!("`{e}`")).collect::<Vec<_>>().join(", ");
    match suggest(found, &expected) {
        Some(s) => {
            format!("unknown key `{found}`; did you mean `{s}`? (keys carry their unit; expected one of {list})")
        }
        None => format!("unknown key `{found}` (expected one of {list})"),
    }
}

/// 1-based line of `key = …` inside `[section]` (the `nth` table of that name for arrays of
/// tables; `""` = top level), if found.
pub(super) fn line_of(text: &str, section: &str, nth: usize, key: &str) -> Option<usize> {
    let mut current = String::new();
    let mut seen = 0usize;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(h) = line.strip_prefix('[') {
            current = h.trim_start_matches('[').split(']').next().unwrap_or("").trim().to_string();
            if current == section {
                seen += 1;
            }
            continue;
        }
        let in_section = current == section && (section.is_empty() || seen == nth + 1);
        if in_section {
            if let Some(rest) = line.strip_prefix(key) {
                if rest.trim_start().starts_with('=') {
                    return Some(i + 1);
                }
            }
        }
    }
    None
}

/// The qualified key (`seed`, `fixed.scan`, `encounter_set[1].generator`) whose value holds
/// byte `offset` of `text`; `None` when the offset is in a key, a header or no assignment
/// (a continuation line of a multi-line array belongs to the key above it).
pub(super) fn field_at(text: &str, offset: usize) -> Option<String> {
    let mut section = String::new();
    let mut tables = std::collections::BTreeMap::<String, usize>::new();
    let mut field = None;
    let mut start = 0;
    for raw in text.split_inclusive('\n') {
        if start > offset {
            break;
        }
        let line = raw.trim();
        if let Some(h) = line.strip_prefix("[[") {
            section = h.split("]]").next().unwrap_or("").trim().to_string();
            *tables.entry(section.clone()).or_default() += 1;
            field = None;
        } else if let Some(h) = line.strip_prefix('[') {
            section = h.split(']').next().unwrap_or("").trim().to_string();
            field = None;
        } else if let Some((key, _)) = line.split_once('=') {
            let key = key.trim();
            let eq = start + raw.find('=').unwrap_or(0);
            if !key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') {
                field = (offset > eq).then(|| match tables.get(&section) {
                    Some(n) => format!("{section}[{}].{key}", n - 1),
                    None if section.is_empty() => key.to_string(),
                    None => format!("{section}.{key}"),
                });
            }
        }
        start += raw.len();
    }
    field
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_prefer_the_unit_suffixed_key() {
        assert_eq!(suggest("visual_range", &["beta_per_sr_s", "visual_range_nmi"]), Some("visual_range_nmi"));
        assert_eq!(suggest("beta", &["visual_range_nmi", "beta_per_sr_s"]), Some("beta_per_sr_s"));
        assert_eq!(suggest("delay", &["delay_s"]), Some("delay_s"));
        assert_eq!(suggest("zzzzzzzz", &["delay_s"]), None);
        assert_eq!(distance("kitten", "sitting"), 3);
    }

    #[test]
    fn line_of_finds_keys_in_sections() {
        let t = "name = \"x\"\n[axes]\nscan = []\n[[encounter_set]]\ncount = 1\n[[encounter_set]]\ncount = 2\n";
        assert_eq!(line_of(t, "", 0, "name"), Some(1));
        assert_eq!(line_of(t, "axes", 0, "scan"), Some(3));
        assert_eq!(line_of(t, "encounter_set", 1, "count"), Some(7));
        assert_eq!(line_of(t, "fixed", 0, "scan"), None);
    }

    #[test]
    fn field_at_names_the_key_of_a_value() {
        let t = "seed = \"x\"\n[axes]\nscan = [\n  \"a\",\n]\n[[encounter_set]]\nn = 1\n[[encounter_set]]\ngenerator = \"g\"\n";
        let at = |needle: &str| field_at(t, t.find(needle).unwrap());
        assert_eq!(at("\"x\"").as_deref(), Some("seed"));
        assert_eq!(at("seed"), None);
        assert_eq!(at("\"a\"").as_deref(), Some("axes.scan"));
        assert_eq!(at("\"g\"").as_deref(), Some("encounter_set[1].generator"));
        assert_eq!(at("[axes]"), None);
    }
}
