//! The library's module map (style §2): each top-level module may import only the modules
//! listed for it, so dependencies follow the dataflow and cycles cannot creep in.

use std::collections::BTreeSet;
use std::path::Path;

/// (module, modules it may import). Keep in dataflow order; README "Architecture" mirrors it.
const MAP: &[(&str, &[&str])] = &[
    ("units", &[]),
    ("math", &["units"]),
    ("rng", &[]),
    ("io", &[]),
    ("tables", &["units", "io"]),
    ("look", &["tables", "math", "units"]),
    ("acquisition", &["look", "tables", "math", "units", "rng", "io"]),
    ("dynamics", &["math", "units", "io"]),
    ("encounter", &["dynamics", "math", "units", "rng", "io"]),
    ("daa", &["math", "units", "io"]),
    ("pilot", &["daa", "dynamics", "math", "units", "rng", "io"]),
    ("sim", &["encounter", "dynamics", "acquisition", "look", "tables", "daa", "pilot", "math", "units", "rng", "io"]),
    ("metrics", &["sim", "encounter", "dynamics", "math", "units", "rng", "io"]),
    (
        "sweep",
        &[
            "sim",
            "metrics",
            "encounter",
            "acquisition",
            "look",
            "tables",
            "daa",
            "pilot",
            "dynamics",
            "math",
            "units",
            "rng",
            "io",
        ],
    ),
    (
        "study",
        &[
            "sweep",
            "sim",
            "metrics",
            "encounter",
            "acquisition",
            "look",
            "tables",
            "daa",
            "pilot",
            "dynamics",
            "math",
            "units",
            "rng",
            "io",
        ],
    ),
    ("report", &["study", "sweep", "metrics", "io", "units"]),
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn library_modules_follow_the_module_map() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let known: BTreeSet<&str> = MAP.iter().map(|(m, _)| *m).collect();
    let mut violations = Vec::new();
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    for f in files {
        let rel = f.strip_prefix(&src).unwrap();
        let first = rel.components().next().unwrap().as_os_str().to_string_lossy().into_owned();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "cli" || module == "main" || module == "lib" {
            continue;
        }
        assert!(known.contains(module.as_str()), "module `{module}` ({}) is not in the module map", rel.display());
        let allowed: BTreeSet<&str> = MAP.iter().find(|(m, _)| *m == module).unwrap().1.iter().copied().collect();
        let text = std::fs::read_to_string(&f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let mut rest = line;
            while let Some(pos) = rest.find("crate::") {
                let tail = &rest[pos + 7..];
                let dep: String = tail.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if dep != module && known.contains(dep.as_str()) && !allowed.contains(dep.as_str()) {
                    violations.push(format!("{}:{}: `{module}` imports `{dep}`", rel.display(), n + 1));
                }
                rest = tail;
            }
        }
    }
    assert!(violations.is_empty(), "module-map violations:\n{}", violations.join("\n"));
}

#[test]
fn cli_is_not_reachable_from_the_library() {
    let lib = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs")).unwrap();
    assert!(!lib.contains("mod cli"), "src/lib.rs must not declare the cli module");
}
