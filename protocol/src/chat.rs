//! Chat messages and slash commands.

use crate::{Bot, ProtocolError};

impl Bot {
    /// Sends a chat message; one that starts with `/` is sent as a command.
    pub fn chat(&self, message: &str) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        match message.strip_prefix('/') {
            Some(command) => self.client.write_command_packet(command),
            None => self.client.write_chat_packet(message),
        }
        Ok(())
    }
}
