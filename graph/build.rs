//! Embeds odyssey's own skill library (`skills-js/`) in the crate, so a binary copied anywhere
//! carries it: the generated file lists each skill file's name with `include_str!` of its text
//! (the text goes into the binary, the build machine's path does not), and a digest of the
//! whole library names its version.

use std::fmt::Write as _;
use std::path::Path;

use sha2::{Digest, Sha256};

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../skills-js");
    // A folder as rerun-if-changed covers every file in it: an edited skill re-embeds.
    println!("cargo:rerun-if-changed={}", dir.display());
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|err| panic!("cannot read the skill library {}: {err}", dir.display()))
        .filter_map(|entry| entry.ok())
        .map(|entry| entry.file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".js"))
        .collect();
    names.sort();
    let mut digest = Sha256::new();
    let mut out = String::from("pub(crate) static FILES: &[(&str, &str)] = &[\n");
    for name in &names {
        let path = dir.join(name).canonicalize().unwrap();
        let text = std::fs::read(&path).unwrap();
        digest.update(name.as_bytes());
        digest.update([0]);
        digest.update(&text);
        writeln!(
            out,
            "    ({name:?}, include_str!({:?})),",
            path.display().to_string()
        )
        .unwrap();
    }
    out.push_str("];\n");
    let hex: String = digest
        .finalize()
        .iter()
        .take(6)
        .map(|byte| format!("{byte:02x}"))
        .collect();
    writeln!(out, "pub(crate) const DIGEST: &str = {hex:?};").unwrap();
    let target = Path::new(&std::env::var("OUT_DIR").unwrap()).join("builtin_skills.rs");
    std::fs::write(target, out).unwrap();
}
