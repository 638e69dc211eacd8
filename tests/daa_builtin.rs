//! The built-in noncoop DAIDALUS configuration (avoidance.md §2.2) equals the reference
//! `DEGAS_noncoop.conf` read with the `.conf` reader, parameter for parameter.

use seebeseen::daa::{Config, conf_file};

use crate::util::reference;

#[test]
fn builtin_noncoop_equals_the_reference_conf_file() {
    let Some(path) = reference::path("daidalus-v2.0.1/DEGAS_noncoop.conf") else { return };
    let file = conf_file::read(&path).unwrap();
    let builtin = Config::builtin_noncoop();
    // Field by field first (readable failures), then the whole value (every parameter).
    let (a, b) = (format!("{file:#?}"), format!("{builtin:#?}"));
    for (line, (x, y)) in a.lines().zip(b.lines()).enumerate() {
        assert_eq!(x, y, "line {line} of the Debug dump differs (file vs built-in)");
    }
    assert_eq!(a.lines().count(), b.lines().count());
    assert_eq!(file, builtin);
}
