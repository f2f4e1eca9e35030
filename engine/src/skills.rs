//! The skill library the engine runs: skill folders read and checked by the graph crate, so a
//! syntax error, a missing skill or a cycle is found before any code is evaluated.

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use graph::{Library, Problem, SkillGraph};

/// A checked library: the files to evaluate and the dependency graph over their skills.
#[derive(Clone)]
pub struct SkillLibrary {
    pub graph: Arc<SkillGraph>,
    /// Notes from the checks (they do not stop loading).
    pub notes: Vec<Problem>,
}

#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error(transparent)]
    Read(#[from] graph::LoadError),
    /// The checks found errors; each names its file and line.
    #[error("{}", Problems(.0))]
    Problems(Vec<Problem>),
    #[error("{path}:{line}:{column}: {message}")]
    Script { path: PathBuf, line: u32, column: u32, message: String },
    #[error("{path}: evaluating it defined no function named {name}")]
    MissingFunction { path: PathBuf, name: String },
}

struct Problems<'a>(&'a [Problem]);

impl fmt::Display for Problems<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let lines: Vec<String> = self.0.iter().map(ToString::to_string).collect();
        f.write_str(&lines.join("\n"))
    }
}

impl SkillLibrary {
    pub fn load_dir(dir: &Path) -> Result<SkillLibrary, LoadError> {
        SkillLibrary::load(&[dir.to_path_buf()])
    }

    /// Reads the `*.js` files of each folder, in order; fails with every error found.
    pub fn load(dirs: &[PathBuf]) -> Result<SkillLibrary, LoadError> {
        let (library, mut problems) = Library::load(dirs)?;
        let (graph, more) = SkillGraph::build(library);
        problems.extend(more);
        SkillLibrary::checked(graph, problems)
    }

    /// A library from a graph already built, refused when its problems include errors.
    pub fn checked(graph: SkillGraph, problems: Vec<Problem>) -> Result<SkillLibrary, LoadError> {
        let (errors, notes): (Vec<Problem>, Vec<Problem>) = problems.into_iter().partition(Problem::is_error);
        if !errors.is_empty() {
            return Err(LoadError::Problems(errors));
        }
        Ok(SkillLibrary { graph: Arc::new(graph), notes })
    }

    /// No skills at all.
    pub fn empty() -> SkillLibrary {
        SkillLibrary { graph: Arc::new(SkillGraph::build(Library::default()).0), notes: Vec::new() }
    }

    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.graph.library.names()
    }
}
