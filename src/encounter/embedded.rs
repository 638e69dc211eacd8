//! The MIT LL encounter-model files embedded in the binary: the study's two models,
//! `models/encounter/uncor_1200only_fwse_v1p2.txt` and `uncor_1200only_rotorcraft_v1p2.txt`
//! (em-model-manned-bayes, BSD-2-Clause; byte-identical copies, see
//! `models/encounter/SOURCE.md`). An installed `seebeseen` therefore runs the study's MIT LL
//! sets with no file beside it. A model file is looked up here last, after the `--model` paths
//! / `model_dir`, the config's folder and `models/encounter/` (`EncounterConfig::resolve`), and
//! the config's `model_sha256` pin is checked against these bytes as against any file.

/// (file name, bytes) of every embedded model file.
pub const EMBEDDED_MODELS: &[(&str, &[u8])] = &[
    ("uncor_1200only_fwse_v1p2.txt", include_bytes!("../../models/encounter/uncor_1200only_fwse_v1p2.txt")),
    ("uncor_1200only_rotorcraft_v1p2.txt", include_bytes!("../../models/encounter/uncor_1200only_rotorcraft_v1p2.txt")),
];

/// The embedded copy of the model file `name` (matched exactly, e.g.
/// `uncor_1200only_fwse_v1p2.txt`), if this build carries one.
pub fn embedded_model(name: &str) -> Option<&'static [u8]> {
    EMBEDDED_MODELS.iter().find(|(n, _)| *n == name).map(|(_, b)| *b)
}

/// The label of an embedded model file in messages: `<embedded models/encounter/NAME>`.
pub fn embedded_label(name: &str) -> String {
    format!("<embedded models/encounter/{name}>")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::encounter::MODEL_ASSETS;

    #[test]
    fn embedded_models_are_the_pinned_files() {
        for (name, bytes) in EMBEDDED_MODELS {
            let asset = MODEL_ASSETS.iter().find(|a| a.file_name == *name).unwrap();
            assert_eq!(bytes.len() as u64, asset.bytes, "{name}");
            assert_eq!(crate::io::sha256_hex(bytes), asset.sha256, "{name}");
        }
        assert!(embedded_model("uncor_1200only_fwse_v1p2.txt").is_some());
        assert!(embedded_model("uncor_1200only_fwme_v1p2.txt").is_none());
    }
}
