//! Text and number formatting shared by the report's renderers (`report.html` and
//! `summary.md`, and the sections each of them includes).

/// Escapes text for HTML element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// Standard base64 (RFC 4648 §4, with `=` padding).
pub fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(A[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// A ratio with 4 significant decimals, `–` when undefined.
pub fn ratio(v: f64) -> String {
    if v.is_finite() { format!("{v:.4}") } else { "–".into() }
}

/// A small probability in scientific notation, `–` when undefined.
pub fn prob(v: f64) -> String {
    if v.is_finite() { format!("{v:.3e}") } else { "–".into() }
}

/// `[lo, hi]` with [`ratio`].
pub fn ci(lo: f64, hi: f64) -> String {
    format!("[{}, {}]", ratio(lo), ratio(hi))
}

/// A `<figure>` with its PNG inline (base64) and links to its SVG and PNG files under
/// `figures/`; the headless-browser check finds it by `data-figure`.
pub fn figure_html(id: &str, title: &str, caption: &str, size_px: (u32, u32), png: &[u8]) -> String {
    format!(
        "<figure id=\"{id}\">\n<img data-figure=\"{id}\" src=\"data:image/png;base64,{b64}\" width=\"{w}\" \
         height=\"{ht}\" alt=\"{t}\">\n<figcaption><b>{t}.</b> {c} <a href=\"figures/{id}.svg\">SVG</a> · \
         <a href=\"figures/{id}.png\">PNG</a></figcaption>\n</figure>",
        id = escape(id),
        b64 = base64(png),
        w = size_px.0,
        ht = size_px.1,
        t = escape(title),
        c = escape(caption)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc4648_vectors() {
        let cases =
            [("", ""), ("f", "Zg=="), ("fo", "Zm8="), ("foo", "Zm9v"), ("foob", "Zm9vYg=="), ("fooba", "Zm9vYmE=")];
        for (i, o) in cases {
            assert_eq!(base64(i.as_bytes()), o, "{i:?}");
        }
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }

    #[test]
    fn escape_covers_markup() {
        assert_eq!(escape("a<b & \"c\">'"), "a&lt;b &amp; &quot;c&quot;&gt;&#39;");
    }
}
