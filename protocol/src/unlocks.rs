//! What the server says the player has unlocked: recipes in the recipe book and advancements
//! made, counted by exploration benchmarks (the paper's "recipes and advancements unlocked").

use std::collections::{BTreeMap, BTreeSet, HashSet};

use azalea::protocol::packets::game::ClientboundGamePacket;

use crate::Bot;

#[derive(Debug, Default)]
pub(crate) struct Unlocks {
    /// The recipe book's entries, by display id.
    recipes: BTreeSet<u32>,
    /// Each advancement's requirements: every group needs one of its criteria.
    advancements: BTreeMap<String, Vec<Vec<String>>>,
    /// The criteria met, by advancement.
    met: BTreeMap<String, HashSet<String>>,
}

impl Unlocks {
    pub(crate) fn on_packet(&mut self, packet: &ClientboundGamePacket) {
        match packet {
            ClientboundGamePacket::RecipeBookAdd(add) => {
                if add.replace {
                    self.recipes.clear();
                }
                self.recipes
                    .extend(add.entries.iter().map(|entry| entry.contents.id));
            }
            ClientboundGamePacket::RecipeBookRemove(remove) => {
                for id in &remove.recipes {
                    self.recipes.remove(id);
                }
            }
            ClientboundGamePacket::UpdateAdvancements(update) => {
                if update.reset {
                    self.advancements.clear();
                    self.met.clear();
                }
                for holder in &update.added {
                    self.advancements
                        .insert(holder.id.to_string(), holder.value.requirements.clone());
                }
                for id in &update.removed {
                    self.advancements.remove(&id.to_string());
                    self.met.remove(&id.to_string());
                }
                for (id, criteria) in &update.progress {
                    let met = self.met.entry(id.to_string()).or_default();
                    for (criterion, progress) in criteria {
                        match progress.date {
                            Some(_) => met.insert(criterion.clone()),
                            None => met.remove(criterion),
                        };
                    }
                }
            }
            _ => {}
        }
    }

    fn made(&self) -> Vec<String> {
        let done = |id: &String, requirements: &Vec<Vec<String>>| {
            let met = self.met.get(id);
            !requirements.is_empty()
                && requirements.iter().all(|group| {
                    group
                        .iter()
                        .any(|criterion| met.is_some_and(|met| met.contains(criterion)))
                })
        };
        self.advancements
            .iter()
            .filter(|(id, requirements)| done(id, requirements))
            .map(|(id, _)| id.clone())
            .collect()
    }
}

impl Bot {
    /// How many recipes the player's recipe book holds.
    pub fn recipes_unlocked(&self) -> usize {
        self.events
            .unlocks
            .lock()
            .expect("unlocks lock")
            .recipes
            .len()
    }

    /// The advancements the player has made (every requirement met), by id, sorted.
    pub fn advancements_made(&self) -> Vec<String> {
        self.events.unlocks.lock().expect("unlocks lock").made()
    }
}
