//! Chat messages and slash commands.

use azalea::chat::ChatPacket;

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

/// What vanilla shows for a private message to the bot (`/msg BOT TEXT`, the chat type
/// `msg_command_incoming`, whose English text is "NAME whispers to you: TEXT"): the sender
/// and the text. A player's own chat cannot look like it: the server puts `<NAME> ` first.
pub(crate) fn whisper(shown: &str) -> Option<(String, String)> {
    let (name, text) = shown.split_once(" whispers to you: ")?;
    is_username(name).then(|| (name.to_string(), text.to_string()))
}

/// Who sent a chat message, and its text. A player's chat packet names its sender; a system
/// message (how servers without chat signing relay chat, the bundled one among them) is read
/// in vanilla's shapes: `<NAME> TEXT`, and `/say`'s `[NAME] TEXT`, either with a prefix a
/// server may put before the name (`<[Owner] NAME> TEXT`). azalea's
/// `ChatPacket::split_sender_and_content` reads the same shapes with four Unicode regexes
/// that, compiled at the first message, held about 5 MB of the process from then on.
pub(crate) fn sender_and_text(packet: &ChatPacket) -> (Option<String>, String) {
    match packet {
        ChatPacket::System(system) => {
            let shown = system.content.to_string();
            match (!system.overlay).then(|| said_by(&shown)).flatten() {
                Some((name, text)) => (Some(name.to_string()), text.to_string()),
                None => (None, shown),
            }
        }
        ChatPacket::Player(player) => (
            Some(player.chat_type.name.to_string()),
            player.body.content.clone(),
        ),
        ChatPacket::Disguised(disguised) => (
            Some(disguised.chat_type.name.to_string()),
            disguised.message.to_string(),
        ),
    }
}

/// `<NAME> TEXT` or `[NAME] TEXT` (each with an optional `[PREFIX] ` before the name): the
/// name and the text, which is never empty.
fn said_by(shown: &str) -> Option<(&str, &str)> {
    let close = match shown.chars().next()? {
        '<' => "> ",
        '[' => "] ",
        _ => return None,
    };
    let inner = &shown[1..];
    // A prefix is bracketed itself, so the name's closing bracket comes after it.
    let name_at = match inner.strip_prefix('[') {
        Some(prefixed) => prefixed.find("] ")? + 3,
        None => 0,
    };
    let end = name_at + inner[name_at..].find(close)?;
    let text = &inner[end + close.len()..];
    let name = &inner[name_at..end];
    (is_username(name) && !text.is_empty()).then_some((name, text))
}

/// What Minecraft accepts as a player's name: 1 to 16 letters, digits and underscores.
fn is_username(name: &str) -> bool {
    (1..=16).contains(&name.len()) && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_whisper_is_told_from_chat_that_quotes_one() {
        assert_eq!(
            super::whisper("alice whispers to you: odyssey run x"),
            Some(("alice".into(), "odyssey run x".into()))
        );
        assert_eq!(super::whisper("<mallory> alice whispers to you: hi"), None);
        assert_eq!(super::whisper("alice said hi"), None);
    }

    #[test]
    fn a_system_message_is_read_in_vanillas_shapes_of_chat() {
        let said = super::said_by;
        assert_eq!(
            said("<alice> odyssey run x"),
            Some(("alice", "odyssey run x"))
        );
        assert_eq!(said("[alice] hello there"), Some(("alice", "hello there")));
        assert_eq!(
            said("<[Owner] bob_2> hi> there"),
            Some(("bob_2", "hi> there"))
        );
        assert_eq!(said("[[Mod] carol] [x] y"), Some(("carol", "[x] y")));
        // Not a player's chat: no name, a name Minecraft would refuse, nothing said.
        assert_eq!(said("alice joined the game"), None);
        assert_eq!(said("<not a name> hi"), None);
        assert_eq!(said("<seventeen_chars_x> hi"), None);
        assert_eq!(said("<alice> "), None);
        assert_eq!(said("[Server] "), None);
        assert_eq!(said("<[Owner] > hi"), None);
        assert_eq!(said(""), None);
    }
}
