//! The graph itself: a node per skill, an edge from a skill to each skill it depends on,
//! declared (`requires[].via`), called from its body, or both.

use std::collections::{BTreeSet, HashMap};

use petgraph::Direction;
use petgraph::graph::{DiGraph, NodeIndex};
use petgraph::visit::EdgeRef;
use serde::Serialize;

use crate::problem::did_you_mean;
use crate::{Format, Library, Problem, Skill};

/// How one skill depends on another.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Dependency {
    /// Listed as the provider of a requirement: the resolver runs it first when needed.
    pub declared: bool,
    /// Called by name in the body.
    pub called: bool,
}

/// Names a skill may call that are not skills: JavaScript's globals and the engine's.
pub const GLOBAL_FUNCTIONS: &[&str] = &[
    "setTimeout",
    "clearTimeout",
    "setInterval",
    "clearInterval",
    "queueMicrotask",
    "parseInt",
    "parseFloat",
    "isNaN",
    "isFinite",
    "Number",
    "String",
    "Boolean",
    "Array",
    "Object",
    "Symbol",
    "BigInt",
    "Date",
    "Error",
    "TypeError",
    "RangeError",
    "ReferenceError",
    "Promise",
    "JSON",
    "Math",
    "encodeURIComponent",
    "decodeURIComponent",
    "Vec3",
    "Movements",
    "skill",
];

/// The library's primitive that calls a skill's declared providers for what is missing: a
/// skill that calls it calls all of them.
pub const GATHER_REQUIREMENTS: &str = "gatherRequirements";

pub struct SkillGraph {
    pub library: Library,
    graph: DiGraph<String, Dependency>,
    nodes: HashMap<String, NodeIndex>,
}

impl SkillGraph {
    /// Builds the graph; what is wrong with it (cycles, missing skills, unknown functions) and
    /// where declarations and bodies disagree comes back as problems.
    pub fn build(library: Library) -> (SkillGraph, Vec<Problem>) {
        let mut graph = DiGraph::new();
        let nodes: HashMap<String, NodeIndex> = library
            .skills
            .keys()
            .map(|name| (name.clone(), graph.add_node(name.clone())))
            .collect();
        let mut problems = Vec::new();
        for skill in library.skills.values() {
            let from = nodes[&skill.name];
            let mut depends: std::collections::BTreeMap<&str, Dependency> = Default::default();
            for (index, requirement) in skill.meta.requires.iter().enumerate() {
                let Some(via) = &requirement.via else {
                    continue;
                };
                let line = skill
                    .requirement_lines
                    .get(index)
                    .copied()
                    .unwrap_or(skill.meta_line);
                if nodes.contains_key(via) {
                    depends.entry(via).or_default().declared = true;
                } else {
                    problems.push(Problem::error(
                        &skill.file,
                        line,
                        format!(
                            "{} requires {} via {via}, which is not a skill{}",
                            skill.name,
                            requirement.item,
                            did_you_mean(via, library.names())
                        ),
                    ));
                }
            }
            for free in skill
                .free_names
                .iter()
                .filter(|free| free.name != skill.name)
            {
                if nodes.contains_key(&free.name) {
                    depends.entry(&free.name).or_default().called = true;
                } else if free.called && !GLOBAL_FUNCTIONS.contains(&free.name.as_str()) {
                    let what = format!(
                        "{} calls {}, which is neither a skill nor a global function",
                        skill.name, free.name
                    );
                    let hint = did_you_mean(&free.name, library.names());
                    // Voyager's libraries hold such calls in branches that rarely run; in
                    // Node they throw only when that line runs, and so they do here.
                    problems.push(match skill.format {
                        Format::Odyssey => {
                            Problem::error(&skill.file, free.line, format!("{what}{hint}"))
                        }
                        Format::Voyager => Problem::note(
                            &skill.file,
                            free.line,
                            format!("{what} (a ReferenceError if that line runs){hint}"),
                        ),
                    });
                }
            }
            for (name, dependency) in depends {
                graph.add_edge(from, nodes[name], dependency);
            }
        }
        let built = SkillGraph {
            library,
            graph,
            nodes,
        };
        problems.extend(built.cycles());
        problems.extend(built.disagreements());
        (built, problems)
    }

    pub fn skill(&self, name: &str) -> Option<&Skill> {
        self.library.skills.get(name)
    }

    /// The skills `name` depends on, directly.
    pub fn dependencies(&self, name: &str) -> Vec<(&Skill, Dependency)> {
        self.neighbours(name, Direction::Outgoing)
    }

    /// The skills that depend on `name`, directly.
    pub fn dependents(&self, name: &str) -> Vec<(&Skill, Dependency)> {
        self.neighbours(name, Direction::Incoming)
    }

    fn neighbours(&self, name: &str, direction: Direction) -> Vec<(&Skill, Dependency)> {
        let Some(&node) = self.nodes.get(name) else {
            return Vec::new();
        };
        let mut found: Vec<(&Skill, Dependency)> = self
            .graph
            .edges_directed(node, direction)
            .map(|edge| {
                let other = if direction == Direction::Outgoing {
                    edge.target()
                } else {
                    edge.source()
                };
                (&self.library.skills[&self.graph[other]], *edge.weight())
            })
            .collect();
        found.sort_by(|a, b| a.0.name.cmp(&b.0.name));
        found
    }

    /// `name` and everything it reaches, following `direction`, sorted by name.
    pub fn closure(&self, name: &str, reverse: bool) -> BTreeSet<String> {
        let Some(&start) = self.nodes.get(name) else {
            return BTreeSet::new();
        };
        let direction = if reverse {
            Direction::Incoming
        } else {
            Direction::Outgoing
        };
        let mut seen = BTreeSet::from([start]);
        let mut stack = vec![start];
        while let Some(node) = stack.pop() {
            for next in self.graph.neighbors_directed(node, direction) {
                if seen.insert(next) {
                    stack.push(next);
                }
            }
        }
        seen.into_iter()
            .map(|node| self.graph[node].clone())
            .collect()
    }

    /// Every edge as (from, to, how), sorted.
    pub fn edges(&self) -> Vec<(&str, &str, Dependency)> {
        let mut edges: Vec<_> = self
            .graph
            .edge_references()
            .map(|edge| {
                (
                    self.graph[edge.source()].as_str(),
                    self.graph[edge.target()].as_str(),
                    *edge.weight(),
                )
            })
            .collect();
        edges.sort_by(|a, b| (a.0, a.1).cmp(&(b.0, b.1)));
        edges
    }

    /// One error per strongly connected component with more than one skill, printing one
    /// cycle through it: `a -> b -> c -> a`.
    fn cycles(&self) -> Vec<Problem> {
        let mut problems = Vec::new();
        for component in petgraph::algo::tarjan_scc(&self.graph) {
            if component.len() < 2 {
                continue;
            }
            let members: BTreeSet<NodeIndex> = component.iter().copied().collect();
            let start = *members
                .iter()
                .min_by_key(|node| &self.graph[**node])
                .expect("non-empty");
            let cycle = self.cycle_through(start, &members);
            let names: Vec<&str> = cycle
                .iter()
                .map(|node| self.graph[*node].as_str())
                .collect();
            let files: Vec<String> = cycle[..cycle.len() - 1]
                .iter()
                .map(|node| {
                    let skill = &self.library.skills[&self.graph[*node]];
                    format!("{} ({}:{})", skill.name, skill.file.display(), skill.line)
                })
                .collect();
            let first = &self.library.skills[&self.graph[start]];
            problems.push(Problem::error(
                &first.file,
                first.line,
                format!(
                    "dependency cycle: {}; in {}",
                    names.join(" -> "),
                    files.join(", ")
                ),
            ));
        }
        problems
    }

    /// A path from `start` back to itself inside one strongly connected component.
    fn cycle_through(&self, start: NodeIndex, members: &BTreeSet<NodeIndex>) -> Vec<NodeIndex> {
        // Breadth-first from start's successors to start gives the shortest cycle.
        let mut previous: HashMap<NodeIndex, NodeIndex> = HashMap::new();
        let mut queue = std::collections::VecDeque::from([start]);
        while let Some(node) = queue.pop_front() {
            let mut successors: Vec<NodeIndex> = self
                .graph
                .neighbors(node)
                .filter(|n| members.contains(n))
                .collect();
            successors.sort_by_key(|n| &self.graph[*n]);
            for next in successors {
                if next == start {
                    let mut back = Vec::new();
                    let mut at = node;
                    while at != start {
                        back.push(at);
                        at = previous[&at];
                    }
                    back.reverse();
                    return std::iter::once(start)
                        .chain(back)
                        .chain(std::iter::once(start))
                        .collect();
                }
                if let std::collections::hash_map::Entry::Vacant(entry) = previous.entry(next) {
                    entry.insert(node);
                    queue.push_back(next);
                }
            }
        }
        vec![start, start]
    }

    /// Notes where a declared provider is never called (fine: the resolver runs it) or a body
    /// calls a provider it does not declare (the resolver cannot plan for it).
    fn disagreements(&self) -> Vec<Problem> {
        let mut notes = Vec::new();
        for skill in self.library.skills.values() {
            let gathers = skill
                .free_names
                .iter()
                .any(|free| free.called && free.name == GATHER_REQUIREMENTS);
            for (other, dependency) in self.dependencies(&skill.name) {
                if dependency.declared && !dependency.called && !gathers {
                    notes.push(Problem::note(
                        &skill.file,
                        skill.meta_line,
                        format!(
                            "{} declares {} as a provider but never calls it",
                            skill.name, other.name
                        ),
                    ));
                }
                if dependency.called && !dependency.declared && !other.meta.yields.is_empty() {
                    let line = skill
                        .free_names
                        .iter()
                        .find(|free| free.name == other.name)
                        .map_or(skill.line, |free| free.line);
                    notes.push(Problem::note(
                        &skill.file,
                        line,
                        format!(
                            "{} calls {}, which yields items, without declaring it in requires",
                            skill.name, other.name
                        ),
                    ));
                }
            }
        }
        notes
    }
}
