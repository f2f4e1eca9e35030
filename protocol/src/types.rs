//! The plain data the rest of odyssey sees, in Mineflayer's shapes.

use std::fmt;

use serde::{Deserialize, Serialize};

/// A point in the world (an entity's position).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vec3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// The integer coordinates of a block.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize,
)]
pub struct BlockPos {
    pub x: i32,
    pub y: i32,
    pub z: i32,
}

impl BlockPos {
    pub fn new(x: i32, y: i32, z: i32) -> Self {
        BlockPos { x, y, z }
    }

    /// The centre of the block.
    pub fn center(self) -> Vec3 {
        Vec3 {
            x: self.x as f64 + 0.5,
            y: self.y as f64 + 0.5,
            z: self.z as f64 + 0.5,
        }
    }
}

impl fmt::Display for BlockPos {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}, {}, {})", self.x, self.y, self.z)
    }
}

impl From<Vec3> for BlockPos {
    fn from(v: Vec3) -> Self {
        BlockPos::new(v.x.floor() as i32, v.y.floor() as i32, v.z.floor() as i32)
    }
}

impl Vec3 {
    pub fn distance_to(self, other: Vec3) -> f64 {
        ((self.x - other.x).powi(2) + (self.y - other.y).powi(2) + (self.z - other.z).powi(2))
            .sqrt()
    }
}

/// One inventory slot that holds something; `slot` uses Mineflayer's numbering of the player
/// window (0 craft output, 1-4 craft grid, 5-8 armour, 9-35 main, 36-44 hotbar, 45 off-hand).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ItemSlot {
    pub slot: u16,
    /// Registry name without the `minecraft:` prefix, e.g. `oak_log`.
    pub name: String,
    /// Numeric item id of this Minecraft version.
    #[serde(rename = "type")]
    pub id: u32,
    pub count: u32,
    #[serde(rename = "displayName")]
    pub display_name: String,
    #[serde(rename = "stackSize")]
    pub stack_size: u32,
}

impl ItemSlot {
    /// A slot holding `count` of the item with this registry id.
    pub fn new(slot: u16, id: u32, count: u32) -> ItemSlot {
        let info = crate::registry::registry().item_by_id(id);
        ItemSlot {
            slot,
            name: info
                .map(|item| item.name.clone())
                .unwrap_or_else(|| format!("item_{id}")),
            id,
            count,
            display_name: info
                .map(|item| item.display_name.clone())
                .unwrap_or_default(),
            stack_size: info.map(|item| item.stack_size).unwrap_or(64),
        }
    }
}

/// A block as a skill sees it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BlockInfo {
    /// Registry name without the `minecraft:` prefix, e.g. `stone`.
    pub name: String,
    /// Numeric block id of this Minecraft version.
    #[serde(rename = "type")]
    pub id: u32,
    #[serde(rename = "stateId")]
    pub state_id: u32,
    /// The state's properties as the protocol names them (`age` = `"7"`, `facing` = `"north"`).
    #[serde(default)]
    pub properties: std::collections::BTreeMap<String, String>,
}
