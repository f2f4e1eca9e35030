//! The world's clock (Mineflayer's `bot.time`), kept from the server's time updates by the
//! event hub; waiting for ticks is the connection's (`Bot::wait_ticks`).

use serde::Serialize;

use crate::Bot;

/// The world's clock, from the server's time updates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct WorldTime {
    /// Ticks since the world was made.
    pub age: u64,
    /// Ticks into the current day, 0-23999 (0 is sunrise, 6000 noon).
    pub time_of_day: u64,
}

impl Bot {
    /// The world's time, once the server has sent it.
    pub fn time(&self) -> Option<WorldTime> {
        *self.events.time.lock().expect("time lock")
    }
}
