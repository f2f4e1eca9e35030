use std::time::Duration;

use crate::BlockPos;

/// What went wrong talking to the server; each names the server's address or the target.
#[derive(Debug, thiserror::Error)]
pub enum ProtocolError {
    #[error("cannot connect to {address}: {reason}")]
    Connect { address: String, reason: String },
    #[error(transparent)]
    Account(#[from] crate::account::AccountError),
    #[error("connected to {address} but did not spawn within {timeout:?}")]
    SpawnTimeout { address: String, timeout: Duration },
    #[error("the connection to {address} was lost: {reason}")]
    Disconnected { address: String, reason: String },
    #[error(transparent)]
    UnknownName(#[from] crate::registry::UnknownName),
    #[error("no block has id {0} in Minecraft 26.1")]
    UnknownBlockId(u32),
    #[error("the chunk holding {0} is not loaded")]
    ChunkNotLoaded(BlockPos),
    #[error("cannot dig {block} at {pos}: {reason}")]
    Dig {
        pos: BlockPos,
        block: String,
        reason: String,
    },
    #[error("cannot equip to {destination}: {reason}")]
    Equip {
        destination: &'static str,
        reason: String,
    },
    #[error("cannot craft {item}: {reason}")]
    Craft { item: String, reason: String },
    #[error("container: {0}")]
    Container(String),
    #[error("another window is open; close it first")]
    WindowOpen,
    #[error("cannot place a block at {pos}: {reason}")]
    Place { pos: BlockPos, reason: String },
    #[error("no entity with id {0} is loaded")]
    NoEntity(i32),
    #[error("{name} (entity {id}) is {distance:.1} blocks away, out of reach")]
    EntityOutOfReach {
        id: i32,
        name: String,
        distance: f64,
    },
    #[error("no path to {goal}: {reason}")]
    NoPath { goal: String, reason: String },
    #[error("{action} did not finish within {timeout:?}")]
    Timeout { action: String, timeout: Duration },
}
