//! Skill folders read statically: every top-level function of every `*.js` file is a skill.
//! A file with `skill({ ... })` is in odyssey's format (its metadata belongs to the function
//! named like the file); one without is in Voyager/Odyssey format, described by an optional
//! `description/NAME.txt` beside it.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::scan::{self, BotMember, FreeName, ScanError};
use crate::{Problem, SkillMeta};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// `skill({ ... })` metadata above the function.
    Odyssey,
    /// A bare function, as Voyager and the Odyssey paper's library write them.
    Voyager,
}

/// One skill: a top-level function and what is known about it without running it.
#[derive(Clone, Debug)]
pub struct Skill {
    pub name: String,
    pub file: PathBuf,
    pub line: u32,
    pub format: Format,
    pub category: String,
    pub meta: SkillMeta,
    /// Where `skill({ ... })` and each of its requirements sit.
    pub meta_line: u32,
    pub requirement_lines: Vec<u32>,
    pub params: Vec<String>,
    pub free_names: Vec<FreeName>,
    pub bot_members: Vec<BotMember>,
}

/// A source file the engine evaluates, with the skills it defines.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub path: PathBuf,
    pub source: String,
    pub functions: Vec<String>,
}

/// The skills of one or more folders.
#[derive(Clone, Debug, Default)]
pub struct Library {
    pub files: Vec<SourceFile>,
    /// By name.
    pub skills: BTreeMap<String, Skill>,
}

/// A file that could not be read or parsed; the library loads without it.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("cannot read skill folder {path}: {source}")]
    ReadDir { path: PathBuf, source: std::io::Error },
}

impl Library {
    /// Reads every `*.js` file directly inside each folder, in order. Files that do not parse
    /// and skills defined twice are left out and reported as problems.
    pub fn load(dirs: &[PathBuf]) -> Result<(Library, Vec<Problem>), LoadError> {
        let mut paths = Vec::new();
        for dir in dirs {
            // Absolute paths make error locations usable from any working directory.
            let dir = std::fs::canonicalize(dir).map_err(|source| LoadError::ReadDir { path: dir.clone(), source })?;
            let entries = std::fs::read_dir(&dir).map_err(|source| LoadError::ReadDir { path: dir.clone(), source })?;
            let mut found: Vec<PathBuf> = entries
                .filter_map(|entry| entry.ok().map(|entry| entry.path()))
                .filter(|path| path.extension().is_some_and(|ext| ext == "js") && path.is_file())
                .collect();
            found.sort();
            paths.extend(found);
        }
        let mut library = Library::default();
        let mut problems = Vec::new();
        for path in paths {
            match std::fs::read_to_string(&path) {
                Ok(source) => library.add_file(path, source, &mut problems),
                Err(err) => problems.push(Problem::error(&path, 0, format!("cannot read: {err}"))),
            }
        }
        Ok((library, problems))
    }

    /// Adds one file's skills, or reports why they cannot be added.
    pub fn add_file(&mut self, path: PathBuf, source: String, problems: &mut Vec<Problem>) {
        let scanned = match scan::scan(&source) {
            Ok(scanned) => scanned,
            Err(ScanError { line, column, message }) => {
                return problems.push(Problem::error(&path, line, format!("column {column}: {message}")));
            }
        };
        let stem = path.file_stem().and_then(|stem| stem.to_str()).unwrap_or_default().to_string();
        let (meta, meta_line, requirement_lines) = match &scanned.meta {
            Some(found) => match serde_json::from_value::<SkillMeta>(found.value.clone()) {
                Ok(meta) => (Some(meta), found.line, found.requirement_lines.clone()),
                Err(err) => return problems.push(Problem::error(&path, found.line, format!("bad skill metadata: {err}"))),
            },
            None => (None, 0, Vec::new()),
        };
        if meta.is_some() && !scanned.functions.iter().any(|function| function.name == stem) {
            return problems.push(Problem::error(
                &path,
                meta_line,
                format!("declares skill metadata but defines no top-level function named {stem}"),
            ));
        }
        if scanned.functions.is_empty() {
            return problems.push(Problem::error(&path, 1, "defines no top-level function".to_string()));
        }
        let mut functions = Vec::new();
        for function in scanned.functions {
            if let Some(existing) = self.skills.get(&function.name) {
                problems.push(Problem::error(
                    &path,
                    function.line,
                    format!("{} is already defined at {}:{}", function.name, existing.file.display(), existing.line),
                ));
                continue;
            }
            let (format, skill_meta) = match &meta {
                Some(meta) if function.name == stem => (Format::Odyssey, meta.clone()),
                _ => (
                    if meta.is_some() { Format::Odyssey } else { Format::Voyager },
                    SkillMeta { description: voyager_description(&path, &function.name), ..SkillMeta::default() },
                ),
            };
            let is_main = function.name == stem;
            let category = skill_meta.category.clone().unwrap_or_else(|| category_of(&function.name).to_string());
            functions.push(function.name.clone());
            self.skills.insert(
                function.name.clone(),
                Skill {
                    name: function.name,
                    file: path.clone(),
                    line: function.line,
                    format,
                    category,
                    meta: skill_meta,
                    meta_line: if is_main { meta_line } else { 0 },
                    requirement_lines: if is_main { requirement_lines.clone() } else { Vec::new() },
                    params: function.params,
                    free_names: function.free_names,
                    bot_members: function.bot_members,
                },
            );
        }
        if !functions.is_empty() {
            self.files.push(SourceFile { path, source, functions });
        }
    }

    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.skills.keys().map(String::as_str)
    }
}

/// Voyager keeps descriptions in `description/NAME.txt` next to the code.
fn voyager_description(path: &Path, name: &str) -> String {
    let file = path.parent().unwrap_or(Path::new(".")).join("description").join(format!("{name}.txt"));
    std::fs::read_to_string(file).map(|text| text.trim().to_string()).unwrap_or_default()
}

/// The paper's categories, from the name's prefix.
pub fn category_of(name: &str) -> &'static str {
    const PREFIXES: [&str; 11] = ["craft", "collect", "kill", "mine", "equip", "smelt", "cook", "place", "breed", "plant", "make"];
    PREFIXES.into_iter().find(|prefix| name.starts_with(prefix)).unwrap_or("other")
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Format::Odyssey => "odyssey",
            Format::Voyager => "voyager",
        })
    }
}
