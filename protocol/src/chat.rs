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

    /// Everything the server has said to the bot since it connected, oldest first.
    pub fn received_chat(&self) -> Vec<String> {
        self.received_chat.lock().expect("chat lock").clone()
    }
}
