//! Which members the `bot` object has, as the engine reports it, and the check that skills use
//! no other: a skill calling `bot.fly()` fails statically, at its line, instead of with a
//! `TypeError` in the middle of a run.

use std::collections::{BTreeMap, BTreeSet};

use serde::Deserialize;

use crate::problem::closest_names;
use crate::{Format, Library, Problem};

/// The bot's members; for a member that is a plain object of the bot's own (`pathfinder`,
/// `inventory`), its members too. Members whose value is made on each read (`entity`,
/// `heldItem`) or is data (`registry`) have no listed members and are not looked into.
#[derive(Clone, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(transparent)]
pub struct BotApi(pub BTreeMap<String, Option<BTreeSet<String>>>);

impl BotApi {
    /// A problem for each use of a member the bot lacks, at the first line using it: an error
    /// in odyssey's format; a note in Voyager's, whose skills also keep state of their own on
    /// the bot (`bot.explorationSeed`) and in Node fail only where such a member is used.
    pub fn check(&self, library: &Library) -> Vec<Problem> {
        let mut problems = Vec::new();
        for skill in library.skills.values() {
            let unless = match skill.format {
                Format::Odyssey => "",
                Format::Voyager => " (undefined unless the skill sets it)",
            };
            for member in &skill.bot_members {
                let [first, rest @ ..] = member.path.as_slice() else {
                    continue;
                };
                let message = match (self.0.get(first), rest.first()) {
                    (None, _) => missing(&skill.name, "bot", first, unless, self.0.keys()),
                    (Some(Some(members)), Some(second)) if !members.contains(second) => missing(
                        &skill.name,
                        &format!("bot.{first}"),
                        second,
                        unless,
                        members.iter(),
                    ),
                    _ => continue,
                };
                problems.push(match skill.format {
                    Format::Odyssey => Problem::error(&skill.file, member.line, message),
                    Format::Voyager => Problem::note(&skill.file, member.line, message),
                });
            }
        }
        problems
    }
}

fn missing<'a>(
    skill: &str,
    owner: &str,
    name: &str,
    unless: &str,
    known: impl Iterator<Item = &'a String>,
) -> String {
    let closest = closest_names(name, known.map(String::as_str));
    let hint = if closest.is_empty() {
        String::new()
    } else {
        format!(
            "; did you mean {}?",
            closest
                .iter()
                .map(|c| format!("{owner}.{c}"))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    format!("{skill} uses {owner}.{name}, which the bot API does not have{unless}{hint}")
}
