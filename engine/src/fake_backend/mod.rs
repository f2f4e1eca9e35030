//! An in-memory bot for engine tests and benchmarks: a few blocks, an inventory, entities.
//! It is no proof that a skill works in Minecraft; the end-to-end tests are.

use std::collections::HashMap;
use std::sync::Mutex;

use protocol::registry::registry;
use protocol::{BlockInfo, BlockPos, BotEvent, EntityInfo, ItemSlot, Vec3};

use crate::BotBackend;

/// Where a standing player's eyes are above its feet.
const EYE_HEIGHT: f64 = 1.62;

#[derive(Default)]
struct FakeWorld {
    position: Vec3,
    yaw: f32,
    pitch: f32,
    selected: u8,
    blocks: HashMap<BlockPos, String>,
    items: Vec<ItemSlot>,
    entities: Vec<EntityInfo>,
    said: Vec<String>,
    attacked: Vec<i32>,
    activated: Vec<BlockPos>,
    vehicle_inputs: Vec<String>,
    /// `interact ID`, `use HAND ITEM`, `release`: what the bot was told to use, in order.
    uses: Vec<String>,
    /// A fishing rod has been cast and not reeled in yet.
    cast: bool,
    /// In a bed: right-clicking a bed at night puts the bot in it.
    sleeping: bool,
    time_of_day: u64,
    food: u32,
    events: Vec<BotEvent>,
    /// Container contents by position, and which one is open.
    containers: HashMap<BlockPos, Vec<ItemSlot>>,
    open: Option<BlockPos>,
    stops: usize,
    /// Skills acting on the bot now, and how many began.
    acting: (i64, usize),
}

/// A bot whose world is a map of named blocks; digging a block adds it to the inventory.
#[derive(Default)]
pub struct FakeBot {
    world: Mutex<FakeWorld>,
    event_ready: tokio::sync::Notify,
}

impl FakeBot {
    /// A fed bot at the origin with nothing around it.
    pub fn new() -> Self {
        let bot = Self::default();
        bot.set_food(20);
        bot.set_time_of_day(1_000);
        bot
    }

    /// Sets the clock, 0-23999 (1000 when the bot is made: morning).
    pub fn set_time_of_day(&self, time: u64) {
        self.world.lock().unwrap().time_of_day = time;
    }

    pub fn set_block(&self, pos: BlockPos, name: &str) {
        self.world
            .lock()
            .unwrap()
            .blocks
            .insert(pos, name.to_string());
    }

    /// Puts `count` of the named item into player-window slot `slot`.
    pub fn give(&self, slot: u16, name: &str, count: u32) {
        let id = registry().item(name).expect("a known item").id;
        let mut world = self.world.lock().unwrap();
        world.items.retain(|item| item.slot != slot);
        world.items.push(ItemSlot::new(slot, id, count));
    }

    pub fn add_entity(&self, entity: EntityInfo) {
        self.world.lock().unwrap().entities.push(entity);
    }

    /// Takes an entity out of the world (picked up, killed, gone out of view).
    pub fn remove_entity(&self, id: i32) {
        self.world
            .lock()
            .unwrap()
            .entities
            .retain(|entity| entity.id != id);
    }

    /// Queues an event for the skills' listeners.
    pub fn push_event(&self, event: BotEvent) {
        self.world.lock().unwrap().events.push(event);
        self.event_ready.notify_one();
    }

    /// `interact ID`, `use main|off ITEM` and `release`, in the order the skills sent them.
    pub fn uses(&self) -> Vec<String> {
        self.world.lock().unwrap().uses.clone()
    }

    /// `steer LEFT FORWARD` and `dismount`, in the order the skills sent them.
    pub fn vehicle_inputs(&self) -> Vec<String> {
        self.world.lock().unwrap().vehicle_inputs.clone()
    }

    /// Everything sent through `chat`, commands included.
    pub fn said(&self) -> Vec<String> {
        self.world.lock().unwrap().said.clone()
    }

    /// Sets the food level (0-20).
    pub fn set_food(&self, food: u32) {
        self.world.lock().unwrap().food = food;
    }

    /// The blocks right-clicked, in order.
    pub fn activated(&self) -> Vec<BlockPos> {
        self.world.lock().unwrap().activated.clone()
    }

    /// The ids of the entities attacked, in order.
    pub fn attacked(&self) -> Vec<i32> {
        self.world.lock().unwrap().attacked.clone()
    }

    /// How often the engine asked the bot to stop what it was doing.
    pub fn stops(&self) -> usize {
        self.world.lock().unwrap().stops
    }

    /// How many skills the engine says act on the bot now, and how many it said began.
    pub fn acting(&self) -> (i64, usize) {
        self.world.lock().unwrap().acting
    }
}

/// The first empty slot from `first` to 44 (or `first` when all are taken).
fn free_slot(items: &[ItemSlot], first: u16) -> u16 {
    (first..=44)
        .find(|slot| items.iter().all(|item| item.slot != *slot))
        .unwrap_or(first)
}

/// One state per block: the fake world's state id is the block id.
fn block_info(name: &str) -> BlockInfo {
    let id = registry()
        .block(name)
        .map(|block| block.id)
        .unwrap_or_default();
    BlockInfo {
        name: name.to_string(),
        id,
        state_id: id,
        properties: Default::default(),
    }
}

impl BotBackend for FakeBot {
    fn stop_actions(&self) {
        self.world.lock().unwrap().stops += 1;
    }

    fn acting(&self, acting: bool) {
        let counts = &mut self.world.lock().unwrap().acting;
        if acting {
            counts.0 += 1;
            counts.1 += 1;
        } else {
            counts.0 -= 1;
        }
    }
}

crate::ops::fake_backend_modules!();
