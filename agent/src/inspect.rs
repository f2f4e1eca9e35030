//! `odyssey skills list`, `check`, `graph` and `plan`: the skill library seen without playing.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use graph::{ExportFormat, Inventory, Problem, Selection, SkillGraph};

/// The library of `dirs` and every problem found loading and checking it (files with errors
/// are left out of the graph), with what each folder held said on stderr.
pub fn load(dirs: &[PathBuf]) -> anyhow::Result<(SkillGraph, Vec<Problem>)> {
    let loaded = graph::load(dirs, &|_| None)?;
    crate::library::announce_sources(&loaded.sources);
    Ok((loaded.graph, loaded.problems))
}

/// One line per skill: name, category, format and the first sentence of its description.
pub fn skills_list(graph: &SkillGraph) -> String {
    let skills: Vec<_> = graph.library.skills.values().collect();
    let width = skills
        .iter()
        .map(|skill| skill.name.len())
        .max()
        .unwrap_or(0);
    let mut out = String::new();
    for skill in &skills {
        let description = skill
            .meta
            .description
            .split_inclusive(". ")
            .next()
            .unwrap_or_default()
            .trim();
        let _ = writeln!(
            out,
            "{:width$}  {:9} {:8} {description}",
            skill.name,
            skill.category,
            skill.format.to_string()
        );
    }
    let _ = writeln!(out, "{} skills", skills.len());
    out
}

/// The problems, those of uses of bot members the engine's bot lacks added (only this check
/// starts an engine to ask it), then a summary line; `ok` is false when any is an error.
pub fn check_report(graph: &SkillGraph, problems: &[Problem]) -> anyhow::Result<(String, bool)> {
    let mut problems = problems.to_vec();
    problems.extend(engine::Engine::describe_bot()?.check(&graph.library));
    graph::sort_problems(&mut problems);
    let mut out = String::new();
    for problem in &problems {
        let _ = writeln!(out, "{problem}");
    }
    let errors = problems.iter().filter(|p| p.is_error()).count();
    let notes = problems.len() - errors;
    let files = graph.library.files.len();
    let _ = writeln!(
        out,
        "{} skills in {files} files: {errors} errors, {notes} notes",
        graph.library.skills.len()
    );
    Ok((out, errors == 0))
}

pub fn parse_format(name: &str) -> Result<ExportFormat, String> {
    match name {
        "tree" => Ok(ExportFormat::Tree),
        "dot" => Ok(ExportFormat::Dot),
        "mermaid" => Ok(ExportFormat::Mermaid),
        "json" => Ok(ExportFormat::Json),
        other => Err(format!(
            "unknown format {other}: use tree, dot, mermaid or json"
        )),
    }
}

pub fn graph_output(
    graph: &SkillGraph,
    skill: Option<&str>,
    format: ExportFormat,
    reverse: bool,
) -> anyhow::Result<String> {
    if let Some(skill) = skill
        && graph.skill(skill).is_none()
    {
        anyhow::bail!(
            "no skill named {skill}{}",
            graph::did_you_mean(skill, graph.library.names())
        );
    }
    Ok(graph.export(
        format,
        &Selection {
            skill: skill.map(str::to_string),
            reverse,
        },
    ))
}

/// Reads an inventory file: `{"oak_log": 3}`, or a list of `{ "name": ..., "count": ... }`
/// as `odyssey exec` reports and Mineflayer's `inventory.items()` give.
pub fn read_inventory(path: &Path) -> anyhow::Result<Inventory> {
    let text = std::fs::read_to_string(path)
        .map_err(|err| anyhow::anyhow!("cannot read {}: {err}", path.display()))?;
    #[derive(serde::Deserialize)]
    #[serde(untagged)]
    enum File {
        Counts(Inventory),
        Slots(Vec<Slot>),
    }
    #[derive(serde::Deserialize)]
    struct Slot {
        name: String,
        count: u32,
    }
    match serde_json::from_str::<File>(&text) {
        Ok(File::Counts(inventory)) => Ok(inventory),
        Ok(File::Slots(slots)) => Ok(slots
            .into_iter()
            .map(|slot| (slot.name, slot.count))
            .collect()),
        Err(err) => anyhow::bail!(
            "{}: not an inventory ({err}); expected {{\"item\": count}} or [{{\"name\": \"item\", \"count\": n}}]",
            path.display()
        ),
    }
}
