//! What happens to the bot, as events for skills (Mineflayer's `bot.on(...)`): a bounded
//! queue filled by the client thread and drained by whoever listens.

use std::collections::{HashMap, VecDeque};
use std::sync::Mutex;

use azalea::protocol::packets::game::ClientboundGamePacket;
use serde::Serialize;
use tokio::sync::Notify;

use crate::inventory::bare_name;
use crate::{Bot, ProtocolError, Vec3, WorldTime};

/// Events kept for a listener that has not read them yet; older ones are dropped first.
const QUEUE_LIMIT: usize = 1024;

#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "event", rename_all = "camelCase")]
pub enum BotEvent {
    /// A chat line; `username` is set when a player said it, `whisper` when they said it to
    /// the bot alone (`/msg`).
    #[serde(rename_all = "camelCase")]
    Chat {
        username: Option<String>,
        message: String,
        whisper: bool,
    },
    Spawn,
    Death,
    Health {
        health: f32,
        food: u32,
    },
    EntitySpawn {
        id: i32,
        name: String,
        position: Vec3,
    },
    EntityGone {
        id: i32,
        name: String,
    },
    /// An entity's death (its body stays a moment before it is gone).
    EntityDead {
        id: i32,
    },
    PlayerCollect {
        collector: i32,
        collected: i32,
        count: u32,
    },
    /// The connection ended.
    End {
        reason: String,
    },
}

pub(crate) struct EventHub {
    queue: Mutex<VecDeque<BotEvent>>,
    /// Chat for listeners outside skills (an operator's commands), which must not take
    /// events from the skills' queue.
    chat: tokio::sync::broadcast::Sender<ChatLine>,
    ready: Notify,
    /// Entity names by id, for `EntityGone` (the removal packet carries only ids).
    names: Mutex<HashMap<i32, String>>,
    pub(crate) time: Mutex<Option<WorldTime>>,
    /// The open window's data properties (a furnace's fuel and progress), by property id.
    pub(crate) window_data: Mutex<HashMap<u16, u16>>,
    pub(crate) unlocks: Mutex<crate::unlocks::Unlocks>,
    deaths: std::sync::atomic::AtomicU32,
}

/// One chat message: who sent it (when the server says) and what it says.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ChatLine {
    pub username: Option<String>,
    pub message: String,
    /// Said to the bot alone (`/msg BOT ...`): nobody else on the server saw it.
    pub whisper: bool,
}

impl Default for EventHub {
    fn default() -> Self {
        EventHub {
            queue: Mutex::default(),
            chat: tokio::sync::broadcast::channel(64).0,
            ready: Notify::default(),
            names: Mutex::default(),
            time: Mutex::default(),
            window_data: Mutex::default(),
            unlocks: Mutex::default(),
            deaths: Default::default(),
        }
    }
}

impl EventHub {
    pub(crate) fn push(&self, event: BotEvent) {
        match &event {
            BotEvent::Chat {
                username,
                message,
                whisper,
            } => {
                let _ = self.chat.send(ChatLine {
                    username: username.clone(),
                    message: message.clone(),
                    whisper: *whisper,
                });
            }
            BotEvent::Death => {
                self.deaths
                    .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            _ => {}
        }
        let mut queue = self.queue.lock().expect("event queue lock");
        if queue.len() == QUEUE_LIMIT {
            queue.pop_front();
        }
        queue.push_back(event);
        drop(queue);
        self.ready.notify_one();
    }

    /// Wakes every listener: the connection is gone and they should stop waiting.
    pub(crate) fn close(&self) {
        self.ready.notify_waiters();
    }

    /// Turns the packets skills care about into events.
    pub(crate) fn on_packet(&self, packet: &ClientboundGamePacket) {
        match packet {
            ClientboundGamePacket::AddEntity(add) => {
                let name = bare_name(add.entity_type.to_str()).to_string();
                self.names
                    .lock()
                    .expect("names lock")
                    .insert(add.id.0, name.clone());
                let position = Vec3 {
                    x: add.position.x,
                    y: add.position.y,
                    z: add.position.z,
                };
                self.push(BotEvent::EntitySpawn {
                    id: add.id.0,
                    name,
                    position,
                });
            }
            ClientboundGamePacket::RemoveEntities(remove) => {
                for id in &remove.entity_ids {
                    let name = self
                        .names
                        .lock()
                        .expect("names lock")
                        .remove(&id.0)
                        .unwrap_or_default();
                    self.push(BotEvent::EntityGone { id: id.0, name });
                }
            }
            // Entity event 3 is a living entity's death.
            ClientboundGamePacket::EntityEvent(event) if event.event_id == 3 => {
                self.push(BotEvent::EntityDead {
                    id: event.entity_id.0,
                })
            }
            ClientboundGamePacket::TakeItemEntity(take) => self.push(BotEvent::PlayerCollect {
                collector: take.player_id.0,
                collected: take.item_id as i32,
                count: take.amount,
            }),
            ClientboundGamePacket::SetHealth(health) => self.push(BotEvent::Health {
                health: health.health,
                food: health.food,
            }),
            ClientboundGamePacket::ContainerSetData(data) => {
                self.window_data
                    .lock()
                    .expect("window data lock")
                    .insert(data.id, data.value);
            }
            ClientboundGamePacket::SetTime(time) => {
                // The overworld's clock is the first the server registers.
                let day = time
                    .clock_updates
                    .values()
                    .next()
                    .map(|clock| clock.total_ticks % 24_000);
                let mut current = self.time.lock().expect("time lock");
                let time_of_day = day.or(current.map(|t| t.time_of_day)).unwrap_or_default();
                *current = Some(WorldTime {
                    age: time.game_time,
                    time_of_day,
                });
            }
            ClientboundGamePacket::RecipeBookAdd(_)
            | ClientboundGamePacket::RecipeBookRemove(_)
            | ClientboundGamePacket::UpdateAdvancements(_) => {
                self.unlocks.lock().expect("unlocks lock").on_packet(packet)
            }
            _ => {}
        }
    }
}

impl Bot {
    /// Waits until at least one event is queued and takes all queued events.
    pub async fn next_events(&self) -> Result<Vec<BotEvent>, ProtocolError> {
        loop {
            let notified = self.events.ready.notified();
            {
                let mut queue = self.events.queue.lock().expect("event queue lock");
                if !queue.is_empty() {
                    return Ok(queue.drain(..).collect());
                }
            }
            self.ensure_connected()?;
            notified.await;
        }
    }

    /// Every chat message from now on, independent of the skills' event queue.
    pub fn subscribe_chat(&self) -> tokio::sync::broadcast::Receiver<ChatLine> {
        self.events.chat.subscribe()
    }

    /// Forgets the events nobody has taken: a skill run sees what happens while it runs.
    pub fn discard_events(&self) {
        self.events.queue.lock().expect("event queue lock").clear();
    }

    /// How often the player has died on this connection.
    pub fn deaths(&self) -> u32 {
        self.events
            .deaths
            .load(std::sync::atomic::Ordering::Relaxed)
    }
}
