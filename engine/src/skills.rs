//! Skill files: one top-level `async function NAME(bot, ...args)` per `NAME.js`.

use std::path::{Path, PathBuf};

/// A skill file read from disk.
#[derive(Clone, Debug)]
pub struct SkillFile {
    /// The function name, which is the file's stem.
    pub name: String,
    pub path: PathBuf,
    pub source: String,
}

/// The skill files of one folder, sorted by name.
#[derive(Clone, Debug, Default)]
pub struct SkillLibrary {
    pub files: Vec<SkillFile>,
}

#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("cannot read skill folder {path}: {source}")]
    ReadDir { path: PathBuf, source: std::io::Error },
    #[error("cannot read skill file {path}: {source}")]
    ReadFile { path: PathBuf, source: std::io::Error },
    #[error("{path}: a skill file's name must be a JavaScript identifier, e.g. mineBlock.js")]
    BadName { path: PathBuf },
    #[error("{path}:{line}:{column}: {message}")]
    Script { path: PathBuf, line: u32, column: u32, message: String },
    #[error("{path}: defines no top-level function named {name}")]
    MissingFunction { path: PathBuf, name: String },
}

impl SkillLibrary {
    /// Reads every `*.js` file directly inside `dir`.
    pub fn load_dir(dir: &Path) -> Result<SkillLibrary, LoadError> {
        // Absolute paths make error locations usable from any working directory.
        let dir = &std::fs::canonicalize(dir).map_err(|source| LoadError::ReadDir { path: dir.to_path_buf(), source })?;
        let entries =
            std::fs::read_dir(dir).map_err(|source| LoadError::ReadDir { path: dir.to_path_buf(), source })?;
        let mut files = Vec::new();
        for entry in entries {
            let path = entry.map_err(|source| LoadError::ReadDir { path: dir.to_path_buf(), source })?.path();
            if path.extension().is_some_and(|ext| ext == "js") && path.is_file() {
                files.push(SkillFile::read(&path)?);
            }
        }
        files.sort_by(|a, b| a.name.cmp(&b.name));
        Ok(SkillLibrary { files })
    }

    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.files.iter().map(|file| file.name.as_str())
    }
}

impl SkillFile {
    pub fn read(path: &Path) -> Result<SkillFile, LoadError> {
        let name = path
            .file_stem()
            .and_then(|stem| stem.to_str())
            .filter(|stem| is_identifier(stem))
            .ok_or_else(|| LoadError::BadName { path: path.to_path_buf() })?
            .to_string();
        let source = std::fs::read_to_string(path)
            .map_err(|source| LoadError::ReadFile { path: path.to_path_buf(), source })?;
        Ok(SkillFile { name, path: path.to_path_buf(), source })
    }
}

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '$')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '$')
}

/// The loaded names closest to `wanted`, best first: for "unknown skill" errors.
pub(crate) fn closest_names<'a>(wanted: &str, names: impl Iterator<Item = &'a str>) -> Vec<String> {
    let wanted_lower = wanted.to_lowercase();
    let mut scored: Vec<(f64, &str)> = names
        .map(|name| (strsim::jaro_winkler(&wanted_lower, &name.to_lowercase()), name))
        .filter(|(score, _)| *score > 0.6)
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0));
    scored.into_iter().take(3).map(|(_, name)| name.to_string()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_names_rank_near_misses_first() {
        let names = ["mineBlock", "mineWoodLog", "craftItem", "placeItem"];
        assert_eq!(closest_names("minBlock", names.into_iter())[0], "mineBlock");
        assert!(closest_names("zzzz", names.into_iter()).is_empty());
    }

    #[test]
    fn file_names_must_be_identifiers() {
        assert!(is_identifier("mineBlock"));
        assert!(!is_identifier("mine-block"));
        assert!(!is_identifier("1mine"));
    }
}
