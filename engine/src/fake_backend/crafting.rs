//! The fake bot's crafting (`crate::ops::crafting`).

use async_trait::async_trait;
use protocol::registry::registry;
use protocol::{BlockPos, CraftRecipe, ItemSlot, ProtocolError};

use super::{FakeBot, free_slot};
use crate::ops::crafting::Backend;

#[async_trait]
impl Backend for FakeBot {
    /// Takes the ingredients and adds the result, as a server would.
    async fn craft(
        &self,
        recipe: CraftRecipe,
        times: u32,
        table: Option<BlockPos>,
    ) -> Result<(), ProtocolError> {
        let cells: Vec<u32> = match (&recipe.in_shape, &recipe.ingredients) {
            (Some(shape), _) => shape.iter().flatten().flatten().copied().collect(),
            (None, Some(list)) => list.clone(),
            (None, None) => Vec::new(),
        };
        let wide = recipe
            .in_shape
            .as_ref()
            .is_some_and(|shape| shape.len() > 2 || shape.iter().any(|row| row.len() > 2));
        let item = registry()
            .item_by_id(recipe.result.id)
            .map(|item| item.name.clone())
            .unwrap_or_default();
        if wide && table.is_none() {
            return Err(ProtocolError::Craft {
                item,
                reason: "the recipe needs a crafting table".into(),
            });
        }
        let mut world = self.world.lock().unwrap();
        for _ in 0..times {
            for id in &cells {
                let stack = world
                    .items
                    .iter_mut()
                    .find(|stack| stack.id == *id && stack.count > 0)
                    .ok_or_else(|| ProtocolError::Craft {
                        item: item.clone(),
                        reason: format!("ran out of item {id}"),
                    })?;
                stack.count -= 1;
            }
            world.items.retain(|stack| stack.count > 0);
            match world
                .items
                .iter_mut()
                .find(|stack| stack.id == recipe.result.id)
            {
                Some(stack) => stack.count += recipe.result.count,
                None => {
                    let slot = free_slot(&world.items, 9);
                    world
                        .items
                        .push(ItemSlot::new(slot, recipe.result.id, recipe.result.count));
                }
            }
        }
        Ok(())
    }
}
