//! What skills can make the bot do: the ops reach the bot only through this trait, so engine
//! tests can run skills on an in-memory bot and the binary on a real connection.

use std::time::Duration;

use async_trait::async_trait;
use protocol::{
    BiomeInfo, BlockInfo, BlockPos, BlockRef, Bot, BotEvent, CraftRecipe, Destination, EntityInfo,
    Face, Goal, ItemSlot, Movements, ProtocolError, SelfState, Transfer, Vec3, WorldTime,
};

/// How long one dig or one walk may take when the skill's own limit is longer.
const DIG_LIMIT: Duration = Duration::from_secs(60);
const WALK_LIMIT: Duration = Duration::from_secs(120);

#[async_trait]
pub trait BotBackend: Send + Sync {
    fn position(&self) -> Result<Vec3, ProtocolError>;
    fn state(&self) -> Result<SelfState, ProtocolError>;
    fn inventory(&self) -> Result<Vec<ItemSlot>, ProtocolError>;
    fn entities(&self) -> Result<Vec<EntityInfo>, ProtocolError>;
    fn block_at(&self, pos: BlockPos) -> Result<Option<BlockInfo>, ProtocolError>;
    fn biome_at(&self, pos: BlockPos) -> Result<Option<BiomeInfo>, ProtocolError>;
    /// The distinct block states loaded within `max_distance` (for `matching` predicates).
    fn block_states_near(&self, max_distance: f64) -> Result<Vec<BlockInfo>, ProtocolError>;
    /// Loaded blocks matching any of `matching` within `max_distance`, nearest first.
    fn find_blocks(
        &self,
        matching: &[BlockRef],
        max_distance: f64,
        count: usize,
    ) -> Result<Vec<BlockPos>, ProtocolError>;
    /// A chat message, or a command when it starts with `/`.
    fn chat(&self, message: &str) -> Result<(), ProtocolError>;
    async fn dig(&self, pos: BlockPos) -> Result<(), ProtocolError>;
    async fn place_block(&self, against: BlockPos, face: Face) -> Result<BlockPos, ProtocolError>;
    async fn goto(&self, goal: Goal, movements: Movements) -> Result<(), ProtocolError>;
    /// Whether the pathfinder is computing or following a path.
    fn is_moving(&self) -> bool;
    /// Stops walking (and forgets the goal).
    fn stop_moving(&self);
    async fn look_at(&self, point: Vec3) -> Result<(), ProtocolError>;
    /// Yaw and pitch in Minecraft's degrees.
    async fn look(&self, yaw: f32, pitch: f32) -> Result<(), ProtocolError>;
    /// Moves the item in player-window slot `from` to `destination`.
    async fn equip(&self, from: u16, destination: Destination) -> Result<(), ProtocolError>;
    async fn unequip(&self, destination: Destination) -> Result<(), ProtocolError>;
    async fn attack(&self, entity_id: i32) -> Result<(), ProtocolError>;
    /// Starts using the held item (eat, drink, draw a bow); `off_hand` picks the hand.
    async fn activate_item(&self, off_hand: bool) -> Result<(), ProtocolError>;
    async fn deactivate_item(&self) -> Result<(), ProtocolError>;
    async fn steer_vehicle(&self, left: f32, forward: f32) -> Result<(), ProtocolError>;
    async fn dismount(&self) -> Result<(), ProtocolError>;
    fn is_sleeping(&self) -> Result<bool, ProtocolError>;
    async fn wake(&self) -> Result<(), ProtocolError>;
    /// Right-clicks a block.
    async fn activate_block(&self, pos: BlockPos) -> Result<(), ProtocolError>;
    /// Crafts a recipe `times` times, at the crafting table at `table` or in the inventory grid.
    async fn craft(
        &self,
        recipe: CraftRecipe,
        times: u32,
        table: Option<BlockPos>,
    ) -> Result<(), ProtocolError>;
    async fn interact(&self, entity_id: i32) -> Result<(), ProtocolError>;
    async fn wait_ticks(&self, ticks: u32) -> Result<(), ProtocolError>;
    /// Opens the container at `pos`; returns its slot count.
    async fn open_container(&self, pos: BlockPos) -> Result<usize, ProtocolError>;
    /// What the open container holds.
    fn container_items(&self) -> Result<Vec<ItemSlot>, ProtocolError>;
    /// Moves `count` of item `id` (all when `None`) into or out of the open container, through
    /// container slot `slot` when given.
    async fn transfer(
        &self,
        direction: Transfer,
        id: u32,
        count: Option<u32>,
        slot: Option<usize>,
    ) -> Result<u32, ProtocolError>;
    /// The open window's data properties by id (a furnace's fuel and progress).
    fn window_data(&self) -> std::collections::HashMap<u16, u16>;
    fn close_window(&self);
    /// The world's clock, once the server has sent it.
    fn time(&self) -> Option<WorldTime>;
    /// Waits for at least one event and returns all that are queued.
    async fn next_events(&self) -> Result<Vec<BotEvent>, ProtocolError>;
    /// Drops queued events; called as each skill run starts.
    fn discard_events(&self);
    /// Stops whatever the bot is doing (walking, digging): called when a skill is cancelled.
    fn stop_actions(&self);
}

#[async_trait]
impl BotBackend for Bot {
    fn position(&self) -> Result<Vec3, ProtocolError> {
        Bot::position(self)
    }
    fn state(&self) -> Result<SelfState, ProtocolError> {
        Bot::state(self)
    }
    fn inventory(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        Bot::inventory(self)
    }
    fn entities(&self) -> Result<Vec<EntityInfo>, ProtocolError> {
        Bot::entities(self)
    }
    fn block_at(&self, pos: BlockPos) -> Result<Option<BlockInfo>, ProtocolError> {
        Bot::block_at(self, pos)
    }
    fn biome_at(&self, pos: BlockPos) -> Result<Option<BiomeInfo>, ProtocolError> {
        Bot::biome_at(self, pos)
    }
    fn block_states_near(&self, max_distance: f64) -> Result<Vec<BlockInfo>, ProtocolError> {
        Bot::block_states_near(self, max_distance)
    }
    fn find_blocks(
        &self,
        matching: &[BlockRef],
        max_distance: f64,
        count: usize,
    ) -> Result<Vec<BlockPos>, ProtocolError> {
        Bot::find_blocks(self, matching, max_distance, count)
    }
    fn chat(&self, message: &str) -> Result<(), ProtocolError> {
        Bot::chat(self, message)
    }
    async fn dig(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        Bot::dig(self, pos, DIG_LIMIT).await
    }
    async fn place_block(&self, against: BlockPos, face: Face) -> Result<BlockPos, ProtocolError> {
        Bot::place_block(self, against, face).await
    }
    async fn goto(&self, goal: Goal, movements: Movements) -> Result<(), ProtocolError> {
        Bot::goto(self, &goal, &movements, WALK_LIMIT).await
    }
    fn is_moving(&self) -> bool {
        Bot::is_moving(self)
    }
    fn stop_moving(&self) {
        Bot::stop_moving(self)
    }
    async fn look_at(&self, point: Vec3) -> Result<(), ProtocolError> {
        Bot::look_at(self, point).await
    }
    async fn look(&self, yaw: f32, pitch: f32) -> Result<(), ProtocolError> {
        Bot::look(self, yaw, pitch).await
    }
    async fn equip(&self, from: u16, destination: Destination) -> Result<(), ProtocolError> {
        Bot::equip(self, from, destination).await
    }
    async fn unequip(&self, destination: Destination) -> Result<(), ProtocolError> {
        Bot::unequip(self, destination).await
    }
    async fn attack(&self, entity_id: i32) -> Result<(), ProtocolError> {
        Bot::attack(self, entity_id).await
    }
    async fn activate_item(&self, off_hand: bool) -> Result<(), ProtocolError> {
        Bot::activate_item(self, off_hand).await
    }
    async fn deactivate_item(&self) -> Result<(), ProtocolError> {
        Bot::deactivate_item(self).await
    }
    async fn steer_vehicle(&self, left: f32, forward: f32) -> Result<(), ProtocolError> {
        Bot::steer_vehicle(self, left, forward).await
    }
    async fn dismount(&self) -> Result<(), ProtocolError> {
        Bot::dismount(self).await
    }
    fn is_sleeping(&self) -> Result<bool, ProtocolError> {
        Bot::is_sleeping(self)
    }
    async fn wake(&self) -> Result<(), ProtocolError> {
        Bot::wake(self).await
    }
    async fn activate_block(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        Bot::activate_block(self, pos).await
    }
    async fn craft(
        &self,
        recipe: CraftRecipe,
        times: u32,
        table: Option<BlockPos>,
    ) -> Result<(), ProtocolError> {
        Bot::craft(self, &recipe, times, table).await
    }
    async fn interact(&self, entity_id: i32) -> Result<(), ProtocolError> {
        Bot::interact(self, entity_id).await
    }
    async fn wait_ticks(&self, ticks: u32) -> Result<(), ProtocolError> {
        Bot::wait_ticks(self, ticks).await
    }
    async fn open_container(&self, pos: BlockPos) -> Result<usize, ProtocolError> {
        Bot::open_container(self, pos).await
    }
    fn container_items(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        Bot::container_items(self)
    }
    async fn transfer(
        &self,
        direction: Transfer,
        id: u32,
        count: Option<u32>,
        slot: Option<usize>,
    ) -> Result<u32, ProtocolError> {
        Bot::transfer(self, direction, id, count, slot).await
    }
    fn window_data(&self) -> std::collections::HashMap<u16, u16> {
        Bot::window_data(self)
    }
    fn close_window(&self) {
        Bot::close_window(self)
    }
    fn time(&self) -> Option<WorldTime> {
        Bot::time(self)
    }
    async fn next_events(&self) -> Result<Vec<BotEvent>, ProtocolError> {
        Bot::next_events(self).await
    }
    fn discard_events(&self) {
        Bot::discard_events(self)
    }
    fn stop_actions(&self) {
        self.stop_moving();
        self.stop_digging();
    }
}
