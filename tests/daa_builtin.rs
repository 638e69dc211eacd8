//! The built-in DAIDALUS configurations equal the reference files read with the `.conf`
//! reader, parameter for parameter: noncoop (avoidance.md §2.2) = `DEGAS_noncoop.conf`,
//! DO-365A = `DO_365A_no_SUM.conf`.

use seebeseen::daa::{Config, conf_file};

use crate::util::reference;

#[test]
fn builtin_noncoop_equals_the_reference_conf_file() {
    same_as_file(Config::builtin_noncoop(), "DEGAS_noncoop.conf");
}

#[test]
fn builtin_do365a_equals_the_reference_conf_file() {
    same_as_file(Config::builtin_do365a(), "DO_365A_no_SUM.conf");
}

fn same_as_file(builtin: Config, name: &str) {
    let Some(path) = reference::path(&format!("daidalus-v2.0.1/{name}")) else { return };
    let file = conf_file::read(&path).unwrap();
    // Field by field first (readable failures), then the whole value (every parameter).
    let (a, b) = (format!("{file:#?}"), format!("{builtin:#?}"));
    for (line, (x, y)) in a.lines().zip(b.lines()).enumerate() {
        assert_eq!(x, y, "line {line} of the Debug dump differs (file vs built-in)");
    }
    assert_eq!(a.lines().count(), b.lines().count());
    assert_eq!(file, builtin);
}
