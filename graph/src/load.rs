//! A library read and checked as a whole, where one bad file does not take the rest down: a
//! file with an error (it does not parse, its metadata is wrong, it calls a skill that is not
//! there in odyssey's strict format, it closes a cycle) is left out, with its problems, and
//! the rest is checked again without it, until what is left checks clean. On a reload, a file
//! that has turned bad is replaced by its last good version instead of being left out.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::layout::{Layout, LayoutError, LayoutKind};
use crate::{Format, Library, Problem, SkillGraph};

/// The checked library and everything said about it.
pub struct Loaded {
    pub graph: SkillGraph,
    /// Errors (each about a file that was left out, or kept at its last good version) and
    /// notes, sorted by file and line.
    pub problems: Vec<Problem>,
    /// What each folder given held.
    pub sources: Vec<SourceReport>,
    /// The files whose last good version is active because the current one has errors.
    pub kept_previous: Vec<PathBuf>,
}

/// What one folder given to `--skills` turned out to hold.
#[derive(Clone, Debug, Serialize)]
pub struct SourceReport {
    pub layout: Layout,
    /// Skills loaded from it (definitions replaced by a later one not counted).
    pub skills: usize,
    /// Of those, the ones with a description.
    pub described: usize,
    pub formats: BTreeSet<Format>,
    /// Files in it that were left out for their errors.
    pub left_out: usize,
}

/// Which version of a file the next round uses.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Version {
    Current,
    Previous,
    LeftOut,
}

struct Input {
    path: PathBuf,
    current: Result<String, String>,
    previous: Option<String>,
    layout: usize,
    version: Version,
}

impl Input {
    fn source(&self) -> Option<&str> {
        match self.version {
            Version::Current => self.current.as_deref().ok(),
            Version::Previous => self.previous.as_deref(),
            Version::LeftOut => None,
        }
    }

    /// Moves to the next version worth trying after this one had errors.
    fn fall_back(&mut self) {
        self.version = match (self.version, &self.previous) {
            (Version::Current, Some(previous))
                if self.current.as_deref().ok() != Some(previous.as_str()) =>
            {
                Version::Previous
            }
            _ => Version::LeftOut,
        };
    }
}

/// What the folders given hold, read once: their layouts, their descriptions, and each
/// skill file in load order with its text (or why it cannot be read) and its folder's index.
pub(crate) struct Sources {
    pub layouts: Vec<Layout>,
    pub descriptions: Vec<BTreeMap<String, String>>,
    pub files: Vec<(PathBuf, Result<String, String>, usize)>,
}

pub(crate) fn read(dirs: &[PathBuf]) -> Result<Sources, LayoutError> {
    let mut sources = Sources {
        layouts: Vec::new(),
        descriptions: Vec::new(),
        files: Vec::new(),
    };
    for dir in dirs {
        let layout = Layout::find(dir)?;
        sources.descriptions.push(layout.descriptions()?);
        for path in layout.files()? {
            let text = match crate::builtin::text(&path) {
                Some(text) if layout.kind == LayoutKind::BuiltIn => Ok(text.to_string()),
                _ => std::fs::read_to_string(&path).map_err(|err| format!("cannot read: {err}")),
            };
            sources.files.push((path, text, sources.layouts.len()));
        }
        sources.layouts.push(layout);
    }
    Ok(sources)
}

/// Reads and checks the library of `dirs`. `previous` gives the last good source of a file
/// (the active library's, on a reload), used in place of a current version with errors.
pub fn load(
    dirs: &[PathBuf],
    previous: &dyn Fn(&Path) -> Option<String>,
) -> Result<Loaded, LayoutError> {
    let Sources {
        layouts,
        descriptions,
        files,
    } = read(dirs)?;
    let mut inputs: Vec<Input> = files
        .into_iter()
        .map(|(path, current, layout)| {
            let previous = previous(&path);
            let mut input = Input {
                path,
                current,
                previous,
                layout,
                version: Version::Current,
            };
            if input.current.is_err() {
                input.fall_back();
            }
            input
        })
        .collect();
    let mut errors: Vec<Problem> = inputs
        .iter()
        .filter_map(|input| {
            input
                .current
                .as_ref()
                .err()
                .map(|err| Problem::error(&input.path, 0, err.clone()))
        })
        .collect();
    loop {
        let mut library = Library::default();
        let mut problems = Vec::new();
        for input in &inputs {
            if let Some(source) = input.source() {
                library.add_file(
                    input.path.clone(),
                    source.to_string(),
                    &descriptions[input.layout],
                    &mut problems,
                );
            }
        }
        // A file's own errors first: a skill that calls one in a file that does not parse is
        // not itself at fault, and checks clean once that file is back at its last version.
        let own_errors = problems.iter().any(Problem::is_error);
        let (graph, more) = SkillGraph::build(library);
        if !own_errors {
            problems.extend(more);
        }
        let bad: BTreeSet<PathBuf> = problems
            .iter()
            .filter(|p| p.is_error())
            .map(|p| p.file.clone())
            .collect();
        let mut fell_back = false;
        for input in inputs
            .iter_mut()
            .filter(|input| input.version != Version::LeftOut && bad.contains(&input.path))
        {
            input.fall_back();
            fell_back = true;
        }
        for problem in problems.iter().filter(|p| p.is_error()) {
            if !errors.contains(problem) {
                errors.push(problem.clone());
            }
        }
        if fell_back {
            continue;
        }
        // What is left checks clean (or its errors name no file of the library).
        let kept_previous: Vec<PathBuf> = inputs
            .iter()
            .filter(|input| input.version == Version::Previous)
            .map(|input| input.path.clone())
            .collect();
        let mut all: Vec<Problem> = errors;
        all.extend(problems.into_iter().filter(|p| !p.is_error()));
        for path in &kept_previous {
            all.push(Problem::note(
                path,
                0,
                "has errors: its last good version stays active until they are fixed".to_string(),
            ));
        }
        sort(&mut all);
        let sources = reports(&layouts, &inputs, &graph);
        return Ok(Loaded {
            graph,
            problems: all,
            sources,
            kept_previous,
        });
    }
}

/// Errors first, then by file and line.
pub fn sort(problems: &mut [Problem]) {
    problems.sort_by(|a, b| (a.severity, &a.file, a.line).cmp(&(b.severity, &b.file, b.line)));
}

fn reports(layouts: &[Layout], inputs: &[Input], graph: &SkillGraph) -> Vec<SourceReport> {
    let layout_of: HashMap<&Path, usize> = inputs
        .iter()
        .map(|input| (input.path.as_path(), input.layout))
        .collect();
    let mut reports: Vec<SourceReport> = layouts
        .iter()
        .enumerate()
        .map(|(index, layout)| SourceReport {
            layout: layout.clone(),
            skills: 0,
            described: 0,
            formats: BTreeSet::new(),
            left_out: inputs
                .iter()
                .filter(|input| input.layout == index && input.version == Version::LeftOut)
                .count(),
        })
        .collect();
    for skill in graph.library.skills.values() {
        let Some(&index) = layout_of.get(skill.file.as_path()) else {
            continue;
        };
        let report = &mut reports[index];
        report.skills += 1;
        report.described += usize::from(!skill.meta.description.is_empty());
        report.formats.insert(skill.format);
    }
    reports
}

impl fmt::Display for SourceReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let formats: Vec<String> = self.formats.iter().map(ToString::to_string).collect();
        let dirs: Vec<String> = self
            .layout
            .code_dirs
            .iter()
            .map(|dir| {
                dir.strip_prefix(&self.layout.root).map_or_else(
                    |_| dir.display().to_string(),
                    |rel| format!("{}/", rel.display()),
                )
            })
            .filter(|dir| dir != "/")
            .collect();
        write!(
            f,
            "{} skills from {} ({}",
            self.skills,
            self.layout.root.display(),
            self.layout.kind
        )?;
        if !dirs.is_empty() {
            write!(f, ": {}", dirs.join(", "))?;
        }
        if !formats.is_empty() {
            write!(f, "; {} format", formats.join(" and "))?;
        }
        write!(f, "), descriptions found for {}", self.described)?;
        if self.left_out > 0 {
            write!(f, "; {} files left out for their errors", self.left_out)?;
        }
        Ok(())
    }
}

/// The sources, the last good source of each file, by path.
pub fn sources_by_path(library: &Library) -> BTreeMap<PathBuf, String> {
    library
        .files
        .iter()
        .map(|file| (file.path.clone(), file.source.clone()))
        .collect()
}
