//! What the bot knows of the world: the blocks and biomes of loaded chunks.

use azalea::block::{BlockState, BlockTrait};
use azalea::core::position::ChunkPos;
use azalea::registry::Registry;
use azalea::registry::builtin::BlockKind;
use azalea::world::find_blocks::find_blocks_in_chunk;
use azalea::world::palette::Palette;

use crate::inventory::bare_name;
use crate::{BlockInfo, BlockPos, Bot, ProtocolError};

impl Bot {
    /// The distinct names of the loaded blocks other than air within `dx`, `dy` and `dz`
    /// blocks of the bot's feet along each axis (a box, read under one lock).
    pub fn block_names_around(
        &self,
        dx: i32,
        dy: i32,
        dz: i32,
    ) -> Result<std::collections::BTreeSet<String>, ProtocolError> {
        let centre = BlockPos::from(self.position()?);
        let world = self.shared_world()?;
        let world = world.read();
        let mut names = std::collections::BTreeSet::new();
        for x in -dx..=dx {
            for y in -dy..=dy {
                for z in -dz..=dz {
                    let pos = to_azalea(BlockPos::new(centre.x + x, centre.y + y, centre.z + z));
                    if let Some(state) = world.get_block_state(pos) {
                        let name = Box::<dyn BlockTrait>::from(state).id().to_string();
                        if !matches!(name.as_str(), "air" | "cave_air" | "void_air") {
                            names.insert(name);
                        }
                    }
                }
            }
        }
        Ok(names)
    }

    /// The block at `pos`, or `None` where the chunk is not loaded.
    pub fn block_at(&self, pos: BlockPos) -> Result<Option<BlockInfo>, ProtocolError> {
        let state = self.shared_world()?.read().get_block_state(to_azalea(pos));
        Ok(state.map(block_info))
    }
}

/// The chunk columns holding any block within `distance` (horizontally) of `centre`.
pub(crate) fn chunks_around(centre: BlockPos, distance: f64) -> impl Iterator<Item = ChunkPos> {
    let reach = distance.max(0.0).ceil() as i32;
    let (xs, zs) = (
        (centre.x - reach).div_euclid(16)..=(centre.x + reach).div_euclid(16),
        (centre.z - reach).div_euclid(16)..=(centre.z + reach).div_euclid(16),
    );
    xs.flat_map(move |x| zs.clone().map(move |z| ChunkPos::new(x, z)))
}

pub(crate) fn to_azalea(pos: BlockPos) -> azalea::BlockPos {
    azalea::BlockPos::new(pos.x, pos.y, pos.z)
}

/// A block named or numbered as in Mineflayer's `matching` option, or one exact state
/// (what a `matching` predicate picked).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(untagged)]
pub enum BlockRef {
    Name(String),
    Id(u32),
    State { state: u32 },
}

impl Bot {
    /// Positions of loaded blocks matching any of `matching` within `max_distance` of the
    /// bot (block centres, straight-line distance), nearest first, at most `count`.
    pub fn find_blocks(
        &self,
        matching: &[BlockRef],
        max_distance: f64,
        count: usize,
    ) -> Result<Vec<BlockPos>, ProtocolError> {
        let mut states = azalea::block::BlockStates {
            set: Default::default(),
        };
        for block in matching {
            match block {
                BlockRef::State { state } => {
                    states.set.insert(
                        BlockState::try_from(*state)
                            .map_err(|_| ProtocolError::UnknownBlockId(*state))?,
                    );
                }
                other => states
                    .set
                    .extend(azalea::block::BlockStates::from(block_kind(other)?).set),
            }
        }
        let origin = self.position()?;
        let world = self.shared_world()?;
        let chunks = &world.read().chunks;
        let mut found = Vec::new();
        for chunk_pos in chunks_around(BlockPos::from(origin), max_distance) {
            let Some(chunk) = chunks.get(&chunk_pos) else {
                continue;
            };
            find_blocks_in_chunk(&states, chunk_pos, &chunk.read(), chunks.min_y(), |pos| {
                let pos = BlockPos::new(pos.x, pos.y, pos.z);
                let distance = pos.center().distance_to(origin);
                if distance <= max_distance {
                    found.push((distance, pos));
                }
            });
        }
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(found.into_iter().take(count).map(|(_, pos)| pos).collect())
    }

    pub(crate) fn shared_world(
        &self,
    ) -> Result<std::sync::Arc<parking_lot::RwLock<azalea::world::World>>, ProtocolError> {
        self.ensure_connected()?;
        self.client
            .get_component::<azalea::local_player::WorldHolder>()
            .map(|holder| holder.shared.clone())
            .ok_or_else(|| self.lost("the bot is in no world"))
    }
}

fn block_kind(block: &BlockRef) -> Result<BlockKind, ProtocolError> {
    let id = match block {
        BlockRef::Name(name) => crate::registry::registry().block(name)?.id,
        BlockRef::Id(id) | BlockRef::State { state: id } => *id,
    };
    BlockKind::from_u32(id).ok_or(ProtocolError::UnknownBlockId(id))
}

/// A biome, named as the server's registry names it.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct BiomeInfo {
    pub id: u32,
    /// Without `minecraft:`, e.g. `plains`.
    pub name: String,
}

impl Bot {
    /// The biome at `pos`, or `None` where the chunk is not loaded.
    pub fn biome_at(&self, pos: BlockPos) -> Result<Option<BiomeInfo>, ProtocolError> {
        use azalea::registry::DataRegistry;
        let Some(biome) = self.shared_world()?.read().chunks.get_biome(to_azalea(pos)) else {
            return Ok(None);
        };
        let id = biome.protocol_id();
        let name = self.client.with_registry_holder(|registries| {
            registries
                .protocol_id_to_identifier(azalea::Identifier::from("minecraft:worldgen/biome"), id)
                .map(|identifier| bare_name(&identifier.to_string()).to_string())
        });
        Ok(Some(BiomeInfo {
            id,
            name: name.unwrap_or_else(|| format!("biome_{id}")),
        }))
    }

    /// The distinct block states in loaded chunks within `max_distance` of the bot (whole
    /// chunk sections, read from their palettes): what a `matching` predicate is asked about.
    pub fn block_states_near(&self, max_distance: f64) -> Result<Vec<BlockInfo>, ProtocolError> {
        let centre = BlockPos::from(self.position()?);
        let world = self.shared_world()?;
        let chunks = &world.read().chunks;
        let reach = max_distance.max(0.0).ceil() as i32;
        let mut seen = std::collections::BTreeSet::new();
        for chunk_pos in chunks_around(centre, max_distance) {
            let Some(chunk) = chunks.get(&chunk_pos) else {
                continue;
            };
            let chunk = chunk.read();
            for (index, section) in chunk.sections.iter().enumerate() {
                let bottom = chunks.min_y() + 16 * index as i32;
                if bottom + 15 < centre.y - reach || bottom > centre.y + reach {
                    continue;
                }
                match &section.states.palette {
                    Palette::SingleValue(state) => {
                        seen.insert(state.id());
                    }
                    Palette::Linear(states) | Palette::Hashmap(states) => {
                        seen.extend(states.iter().map(|s| s.id()))
                    }
                    Palette::Global => {
                        seen.extend((0..4096).map(|i| section.states.get_at_index(i).id()))
                    }
                }
            }
        }
        Ok(seen
            .into_iter()
            .filter_map(|id| BlockState::try_from(id).ok())
            .map(block_info)
            .collect())
    }
}

/// A block state as skills see it.
fn block_info(state: BlockState) -> BlockInfo {
    let block = Box::<dyn BlockTrait>::from(state);
    BlockInfo {
        name: block.id().to_string(),
        id: BlockKind::from(state).to_u32(),
        state_id: state.id() as u32,
        properties: block
            .property_map()
            .into_iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect(),
    }
}
