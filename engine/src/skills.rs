//! The skill library the engine runs: skill folders read and checked by the graph crate, so a
//! syntax error, a missing skill or a cycle is found before any code is evaluated.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use graph::{Library, Problem, SkillGraph, SourceReport};

/// A checked library: the files to evaluate and the dependency graph over their skills.
#[derive(Clone)]
pub struct SkillLibrary {
    pub graph: Arc<SkillGraph>,
    /// What the checks found: errors about files left out (or kept at their last good
    /// version), and notes. Neither stops the rest of the library from loading.
    pub problems: Vec<Problem>,
    /// What each skill folder held.
    pub sources: Vec<SourceReport>,
}

#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error(transparent)]
    Layout(#[from] graph::LayoutError),
    #[error("{path}:{line}:{column}: {message}")]
    Script {
        path: PathBuf,
        line: u32,
        column: u32,
        message: String,
    },
    #[error("{path}: evaluating it defined no function named {name}")]
    MissingFunction { path: PathBuf, name: String },
}

impl SkillLibrary {
    pub fn load_dir(dir: &Path) -> Result<SkillLibrary, LoadError> {
        SkillLibrary::load(&[dir.to_path_buf()])
    }

    /// Reads and checks the skill files of each folder, in order. Files with errors are left
    /// out and reported in `problems`; only a folder that cannot be read, or holds no skill
    /// files at all, fails.
    pub fn load(dirs: &[PathBuf]) -> Result<SkillLibrary, LoadError> {
        Ok(SkillLibrary::from(graph::load(dirs, &|_| None)?))
    }

    /// The folders read again for a reload of `active`: a file that now has errors keeps the
    /// version `active` runs.
    pub fn reload(dirs: &[PathBuf], active: &SkillLibrary) -> Result<SkillLibrary, LoadError> {
        let previous = graph::sources_by_path(&active.graph.library);
        Ok(SkillLibrary::from(graph::load(dirs, &|path| {
            previous.get(path).cloned()
        })?))
    }

    /// The errors among the problems.
    pub fn errors(&self) -> impl Iterator<Item = &Problem> {
        self.problems.iter().filter(|problem| problem.is_error())
    }

    /// No skills at all.
    pub fn empty() -> SkillLibrary {
        SkillLibrary {
            graph: Arc::new(SkillGraph::build(Library::default()).0),
            problems: Vec::new(),
            sources: Vec::new(),
        }
    }

    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.graph.library.names()
    }

    /// Why `name` is not loaded, when the file named after it was left out for its errors.
    pub fn left_out(&self, name: &str) -> Option<&Problem> {
        self.errors()
            .find(|problem| problem.file.file_stem().is_some_and(|stem| stem == name))
    }
}

impl From<graph::Loaded> for SkillLibrary {
    fn from(loaded: graph::Loaded) -> SkillLibrary {
        SkillLibrary {
            graph: Arc::new(loaded.graph),
            problems: loaded.problems,
            sources: loaded.sources,
        }
    }
}
