//! The fake bot's entities (`crate::ops::entities`).

use async_trait::async_trait;
use protocol::{EntityInfo, ProtocolError};

use super::FakeBot;
use crate::ops::entities::Backend;

#[async_trait]
impl Backend for FakeBot {
    fn entities(&self) -> Result<Vec<EntityInfo>, ProtocolError> {
        Ok(self.world.lock().unwrap().entities.clone())
    }

    async fn attack(&self, entity_id: i32) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        if !world.entities.iter().any(|entity| entity.id == entity_id) {
            return Err(ProtocolError::NoEntity(entity_id));
        }
        world.attacked.push(entity_id);
        Ok(())
    }

    async fn interact(&self, entity_id: i32) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        match world.entities.iter().any(|entity| entity.id == entity_id) {
            true => {
                world.uses.push(format!("interact {entity_id}"));
                Ok(())
            }
            false => Err(ProtocolError::NoEntity(entity_id)),
        }
    }
}
