//! Prerequisite plans: which providers must run, how often and in what order, for a skill's
//! declared requirements to be met from a given inventory. Demand is totalled before anything
//! runs, so a prerequisite shared by several skills runs once (one crafting table for a whole
//! chain) and a provider needed for several items runs once with the sum.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::fmt;

use serde::{Deserialize, Serialize};

use crate::problem::did_you_mean;
use crate::{ItemPattern, SkillGraph};

/// How deep a prerequisite chain may go before planning gives up.
pub const DEFAULT_MAX_DEPTH: usize = 24;

/// Item counts by name; simulated items such as `*_planks` may appear while planning.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Inventory(pub BTreeMap<String, u32>);

impl Inventory {
    pub fn count(&self, pattern: &ItemPattern) -> u32 {
        self.0
            .iter()
            .filter(|(name, _)| pattern.matches(name))
            .map(|(_, count)| count)
            .sum()
    }

    /// Removes up to `wanted` matching items; returns how many it removed.
    fn take(&mut self, pattern: &ItemPattern, wanted: u32) -> u32 {
        let mut taken = 0;
        for (name, count) in self.0.iter_mut() {
            if taken == wanted {
                break;
            }
            if pattern.matches(name) {
                let now = (*count).min(wanted - taken);
                *count -= now;
                taken += now;
            }
        }
        taken
    }
}

impl<S: Into<String>> FromIterator<(S, u32)> for Inventory {
    fn from_iter<I: IntoIterator<Item = (S, u32)>>(iter: I) -> Self {
        let mut inventory = Inventory::default();
        for (name, count) in iter {
            *inventory.0.entry(name.into()).or_default() += count;
        }
        inventory
    }
}

/// One skill to run, `runs` times (in one call with `runs` as its count when it is `batch`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Step {
    pub skill: String,
    pub runs: u32,
    pub batch: bool,
    /// From the planned skill down to this one.
    pub chain: Vec<String>,
    /// What this step is for: each item and how many the inventory must hold once it ran.
    pub provides: Vec<Provision>,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Provision {
    pub item: ItemPattern,
    pub needed: u32,
    pub had: u32,
}

/// The providers to run, in order, then the planned skill itself as the last step.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Plan {
    pub skill: String,
    pub steps: Vec<Step>,
}

impl Plan {
    pub fn prerequisites(&self) -> &[Step] {
        &self.steps[..self.steps.len() - 1]
    }
}

#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PlanError {
    #[error("no skill named {name}{hint}")]
    UnknownSkill { name: String, hint: String },
    #[error("{}: the prerequisite {provider} is not a skill{hint}", chain.join(" -> "))]
    UnknownProvider {
        chain: Vec<String>,
        provider: String,
        hint: String,
    },
    #[error("dependency cycle: {}", chain.join(" -> "))]
    Cycle { chain: Vec<String> },
    #[error("prerequisites go deeper than {limit} skills: {}", chain.join(" -> "))]
    TooDeep { limit: usize, chain: Vec<String> },
    #[error("{}: needs {needed} {item} (has {had}) and no skill is declared to provide it", chain.join(" -> "))]
    Unprovided {
        chain: Vec<String>,
        item: ItemPattern,
        needed: u32,
        had: u32,
    },
    #[error("{}: is asked for {item} but declares no yield of it", chain.join(" -> "))]
    NoYield {
        chain: Vec<String>,
        item: ItemPattern,
    },
}

/// What one consumer asks of a provider.
struct Demand {
    item: ItemPattern,
    amount: u32,
    keep: bool,
    consumer: String,
}

impl SkillGraph {
    /// Plans `skill` against `inventory` without running anything.
    pub fn plan(
        &self,
        skill: &str,
        inventory: &Inventory,
        max_depth: usize,
    ) -> Result<Plan, PlanError> {
        if self.skill(skill).is_none() {
            return Err(PlanError::UnknownSkill {
                name: skill.into(),
                hint: did_you_mean(skill, self.library.names()),
            });
        }
        let providers_first = self.providers_first(skill, max_depth)?;
        let mut inventory = inventory.clone();
        let mut demands: HashMap<String, Vec<Demand>> = HashMap::new();
        let mut parent: HashMap<String, String> = HashMap::new();
        let mut planned: HashMap<String, (u32, Vec<Provision>)> = HashMap::new();
        let chain_to = |parent: &HashMap<String, String>, name: &str| {
            let mut chain = vec![name.to_string()];
            while let Some(up) = parent.get(chain.last().expect("non-empty")) {
                chain.push(up.clone());
            }
            chain.reverse();
            chain
        };

        for name in providers_first.iter().rev() {
            let meta = &self.library.skills[name].meta;
            let (runs, provides) = if name == skill {
                (1, Vec::new())
            } else {
                let asked = demands.remove(name).unwrap_or_default();
                // The chain goes through the consumer that runs first.
                let Some(first) = asked.last() else { continue };
                parent.insert(name.clone(), first.consumer.clone());
                let mut provides = Vec::new();
                // What is still missing, per pattern asked for: consumed items add up, kept ones
                // (a tool) are one item serving all.
                let mut missing = Vec::new();
                for (item, consumed, kept) in totals(&asked) {
                    let taken = inventory.take(&item, consumed);
                    let kept_had = inventory.count(&item).min(kept);
                    let (needed, had) = (consumed + kept, taken + kept_had);
                    if needed > had && !meta.yields.iter().any(|y| item.matches(&y.item)) {
                        return Err(PlanError::NoYield {
                            chain: chain_to(&parent, name),
                            item,
                        });
                    }
                    missing.push((item.clone(), consumed - taken, kept - kept_had));
                    provides.push(Provision { item, needed, had });
                }
                // Patterns that the same yield serves ("coal" and "coal or charcoal") share its runs.
                let runs = meta
                    .yields
                    .iter()
                    .map(|made| {
                        let serving = missing.iter().filter(|(item, ..)| item.matches(&made.item));
                        let consumed: u32 = serving.clone().map(|(_, consumed, _)| consumed).sum();
                        let kept = serving.map(|(.., kept)| *kept).max().unwrap_or(0);
                        (consumed + kept).div_ceil(made.count.max(1))
                    })
                    .max()
                    .unwrap_or(0);
                (runs, provides)
            };
            if runs == 0 {
                continue;
            }
            for requirement in &meta.requires {
                let amount = requirement.amount(runs);
                match &requirement.via {
                    Some(via) => demands.entry(via.clone()).or_default().push(Demand {
                        item: requirement.item.clone(),
                        amount,
                        keep: requirement.keep,
                        consumer: name.clone(),
                    }),
                    None => {
                        let had = if requirement.keep {
                            inventory.count(&requirement.item)
                        } else {
                            inventory.take(&requirement.item, amount)
                        };
                        if had < amount {
                            let chain = chain_to(&parent, name);
                            return Err(PlanError::Unprovided {
                                chain,
                                item: requirement.item.clone(),
                                needed: amount,
                                had,
                            });
                        }
                    }
                }
            }
            planned.insert(name.clone(), (runs, provides));
        }

        let steps = providers_first
            .iter()
            .filter_map(|name| {
                let (runs, provides) = planned.remove(name)?;
                let batch = self.library.skills[name].meta.batch;
                Some(Step {
                    skill: name.clone(),
                    runs,
                    batch,
                    chain: chain_to(&parent, name),
                    provides,
                })
            })
            .collect();
        Ok(Plan {
            skill: skill.to_string(),
            steps,
        })
    }

    /// The declared prerequisite closure of `skill`, each skill after everything it requires
    /// (a depth-first post-order that follows requirements in their declared order).
    fn providers_first(&self, skill: &str, max_depth: usize) -> Result<Vec<String>, PlanError> {
        let mut order = Vec::new();
        let mut done = HashSet::new();
        let mut path = vec![skill.to_string()];
        self.visit(skill, &mut path, &mut done, &mut order, max_depth)?;
        Ok(order)
    }

    fn visit(
        &self,
        name: &str,
        path: &mut Vec<String>,
        done: &mut HashSet<String>,
        order: &mut Vec<String>,
        max_depth: usize,
    ) -> Result<(), PlanError> {
        if path.len() > max_depth {
            return Err(PlanError::TooDeep {
                limit: max_depth,
                chain: path.clone(),
            });
        }
        for requirement in &self.library.skills[name].meta.requires {
            let Some(via) = &requirement.via else {
                continue;
            };
            if self.skill(via).is_none() {
                return Err(PlanError::UnknownProvider {
                    chain: path.clone(),
                    provider: via.clone(),
                    hint: did_you_mean(via, self.library.names()),
                });
            }
            if path.contains(via) {
                let mut chain = path.clone();
                chain.push(via.clone());
                return Err(PlanError::Cycle { chain });
            }
            if done.contains(via) {
                continue;
            }
            path.push(via.clone());
            self.visit(via, path, done, order, max_depth)?;
            path.pop();
        }
        done.insert(name.to_string());
        order.push(name.to_string());
        Ok(())
    }
}

/// Per item asked for: the sum consumed and the most any one consumer keeps.
fn totals(asked: &[Demand]) -> Vec<(ItemPattern, u32, u32)> {
    let mut totals: Vec<(ItemPattern, u32, u32)> = Vec::new();
    for demand in asked {
        let index = match totals.iter().position(|(item, _, _)| *item == demand.item) {
            Some(index) => index,
            None => {
                totals.push((demand.item.clone(), 0, 0));
                totals.len() - 1
            }
        };
        let entry = &mut totals[index];
        if demand.keep {
            entry.2 = entry.2.max(demand.amount);
        } else {
            entry.1 += demand.amount;
        }
    }
    totals
}

impl fmt::Display for Plan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (index, step) in self.steps.iter().enumerate() {
            let times = match (step.runs, step.batch) {
                (1, _) => String::new(),
                (runs, true) => format!("({runs})"),
                (runs, false) => format!(" x{runs}"),
            };
            let why: Vec<String> = step
                .provides
                .iter()
                .map(|p| format!("{} {} (have {})", p.needed, p.item, p.had))
                .collect();
            let why = if why.is_empty() {
                String::new()
            } else {
                format!("  for {}", why.join(", "))
            };
            let by = match step.chain.len() {
                0 | 1 => String::new(),
                n => format!("  <- {}", step.chain[n - 2]),
            };
            writeln!(f, "{:>2}. {}{times}{why}{by}", index + 1, step.skill)?;
        }
        Ok(())
    }
}
