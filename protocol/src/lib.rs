//! Everything azalea: a Minecraft bot's connection, its view of the world and its inventory,
//! and the actions it takes. Nothing else in odyssey imports azalea; the rest of the
//! project sees the plain types of this crate.

pub mod account;
mod chat;
mod connection;
mod containers;
mod crafting;
mod digging;
mod entities;
mod equipment;
mod error;
mod events;
mod inventory;
mod pathfinder;
mod placing;
pub mod registry;
mod sleeping;
mod sockets;
mod state;
mod swarm;
mod time;
mod types;
mod unlocks;
mod using;
mod vehicles;
mod world;

pub use account::Auth;
pub use connection::{Bot, ConnectOptions};
pub use containers::{ItemTransfer, Transfer};
pub use crafting::{CraftRecipe, CraftResult};
pub use entities::EntityInfo;
pub use equipment::Destination;
pub use error::ProtocolError;
pub use events::{BotEvent, ChatLine};
pub use pathfinder::{Goal, Movements};
pub use placing::Face;
pub use state::SelfState;
pub use swarm::Swarm;
pub use time::WorldTime;
pub use types::{BlockInfo, BlockPos, ItemSlot, Vec3};
pub use world::{BiomeInfo, BlockRef};
