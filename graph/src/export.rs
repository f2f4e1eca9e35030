//! The graph in the formats `odyssey graph` prints: an indented tree, Graphviz DOT, Mermaid
//! and JSON. Solid edges are declared requirements, dashed ones calls found only in the body.

use std::collections::BTreeSet;
use std::fmt::Write;

use serde::Serialize;

use crate::{Dependency, ItemPattern, SkillGraph};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    Tree,
    Dot,
    Mermaid,
    Json,
}

/// Which part of the graph to export.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// One skill's closure; the whole library when `None`.
    pub skill: Option<String>,
    /// What depends on the skill instead of what it depends on.
    pub reverse: bool,
}

impl SkillGraph {
    pub fn export(&self, format: ExportFormat, selection: &Selection) -> String {
        let names: BTreeSet<String> = match &selection.skill {
            Some(skill) => self.closure(skill, selection.reverse),
            None => self.library.skills.keys().cloned().collect(),
        };
        let edges: Vec<(&str, &str, Dependency)> = self
            .edges()
            .into_iter()
            .filter(|(from, to, _)| names.contains(*from) && names.contains(*to))
            .collect();
        match format {
            ExportFormat::Tree => self.tree(selection, &names),
            ExportFormat::Dot => self.dot(&names, &edges),
            ExportFormat::Mermaid => mermaid(&names, &edges),
            ExportFormat::Json => self.json(&names, &edges),
        }
    }

    /// Roots first (or the selected skill), each dependency indented under its dependent;
    /// a subtree already printed is referred to, not repeated.
    fn tree(&self, selection: &Selection, names: &BTreeSet<String>) -> String {
        let roots: Vec<String> = match &selection.skill {
            Some(skill) => vec![skill.clone()],
            None => names
                .iter()
                .filter(|name| self.dependents(name).is_empty())
                .cloned()
                .collect(),
        };
        let mut out = String::new();
        let mut printed = BTreeSet::new();
        for root in roots {
            self.tree_node(&root, 0, selection.reverse, &mut printed, &mut out);
        }
        out
    }

    fn tree_node(
        &self,
        name: &str,
        depth: usize,
        reverse: bool,
        printed: &mut BTreeSet<String>,
        out: &mut String,
    ) {
        let next = if reverse {
            self.dependents(name)
        } else {
            self.dependencies(name)
        };
        let repeat = !next.is_empty() && !printed.insert(name.to_string());
        let _ = writeln!(
            out,
            "{}{name}{}",
            "  ".repeat(depth),
            if repeat { " (see above)" } else { "" }
        );
        if repeat {
            return;
        }
        for (skill, _) in next {
            self.tree_node(&skill.name, depth + 1, reverse, printed, out);
        }
    }

    fn dot(&self, names: &BTreeSet<String>, edges: &[(&str, &str, Dependency)]) -> String {
        let mut out = String::from(
            "digraph skills {\n  rankdir=LR;\n  node [shape=box, style=\"rounded,filled\", fillcolor=\"#f4f4f4\", fontname=\"Helvetica\"];\n",
        );
        for name in names {
            let skill = &self.library.skills[name];
            let _ = writeln!(
                out,
                "  {} [tooltip={}, fillcolor={}];",
                quoted(name),
                quoted(&skill.category),
                quoted(category_colour(&skill.category))
            );
        }
        for (from, to, dependency) in edges {
            let style = if dependency.declared {
                "solid"
            } else {
                "dashed"
            };
            let _ = writeln!(out, "  {} -> {} [style={style}];", quoted(from), quoted(to));
        }
        out.push_str("}\n");
        out
    }

    fn json(&self, names: &BTreeSet<String>, edges: &[(&str, &str, Dependency)]) -> String {
        #[derive(Serialize)]
        struct Node<'a> {
            name: &'a str,
            category: &'a str,
            format: crate::Format,
            file: String,
            line: u32,
            description: &'a str,
            requires: Vec<JsonRequirement<'a>>,
            yields: &'a [crate::Yield],
            batch: bool,
        }
        #[derive(Serialize)]
        struct JsonRequirement<'a> {
            item: &'a ItemPattern,
            count: u32,
            via: Option<&'a str>,
            keep: bool,
            per: u32,
        }
        #[derive(Serialize)]
        struct Edge<'a> {
            from: &'a str,
            to: &'a str,
            declared: bool,
            called: bool,
        }
        #[derive(Serialize)]
        struct Graph<'a> {
            skills: Vec<Node<'a>>,
            edges: Vec<Edge<'a>>,
        }
        let skills = names
            .iter()
            .map(|name| {
                let skill = &self.library.skills[name];
                Node {
                    name,
                    category: &skill.category,
                    format: skill.format,
                    file: skill
                        .file
                        .file_name()
                        .map(|f| f.to_string_lossy().into_owned())
                        .unwrap_or_default(),
                    line: skill.line,
                    description: &skill.meta.description,
                    requires: skill
                        .meta
                        .requires
                        .iter()
                        .map(|r| JsonRequirement {
                            item: &r.item,
                            count: r.count,
                            via: r.via.as_deref(),
                            keep: r.keep,
                            per: r.per,
                        })
                        .collect(),
                    yields: &skill.meta.yields,
                    batch: skill.meta.batch,
                }
            })
            .collect();
        let edges = edges
            .iter()
            .map(|(from, to, d)| Edge {
                from,
                to,
                declared: d.declared,
                called: d.called,
            })
            .collect();
        serde_json::to_string_pretty(&Graph { skills, edges }).expect("the graph serialises") + "\n"
    }
}

fn mermaid(names: &BTreeSet<String>, edges: &[(&str, &str, Dependency)]) -> String {
    let mut out = String::from("graph LR\n");
    for name in names {
        let _ = writeln!(out, "  {name}");
    }
    for (from, to, dependency) in edges {
        let arrow = if dependency.declared { "-->" } else { "-.->" };
        let _ = writeln!(out, "  {from} {arrow} {to}");
    }
    out
}

fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('\\', "\\\\").replace('"', "\\\""))
}

fn category_colour(category: &str) -> &'static str {
    match category {
        "craft" => "#fde2b8",
        "mine" | "collect" => "#d6e6f5",
        "smelt" | "cook" => "#f7c9c0",
        "kill" => "#e8d0f0",
        "equip" => "#d9f0d3",
        "primitive" => "#e6e6e6",
        _ => "#f4f4f4",
    }
}
