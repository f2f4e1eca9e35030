//! The ops through which skill JS reaches the bot: the only door from a skill to the host.
//!
//! One capability of the bot is one name in every layer: `protocol/src/NAME.rs` does it over
//! azalea; `engine/src/ops/NAME.rs` holds what the engine needs of the bot for it (its
//! `Backend` trait, that trait for `protocol::Bot`) and its ops; `engine/src/fake_backend/NAME.rs`
//! is the in-memory bot's; `engine/js/plugins/NAME.js` builds its part of `bot`. The
//! declaration at the bottom of this file is the one list the rest follows: [`BotBackend`], the
//! extension's ops, the JS modules and the entry module's imports are all made from it, so a
//! new capability is its own files and one line here.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;

use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::ProtocolError;
use tokio_util::sync::CancellationToken;

/// The bot the ops act on.
pub(crate) struct OpBot(pub Arc<dyn BotBackend>);

/// State of the skill run in progress: its cancellation and what it said and logged.
#[derive(Default)]
pub(crate) struct RunScope {
    pub skill: String,
    pub cancel: CancellationToken,
    pub chat: Vec<String>,
    pub log: Vec<String>,
}

/// How many `console` lines one run keeps for its report (Odyssey's `mineBlock` logs whole
/// block lists in loops); the rest still go to the log.
const LOG_LINES_KEPT: usize = 1000;

pub(crate) fn backend(state: &OpState) -> Arc<dyn BotBackend> {
    state.borrow::<OpBot>().0.clone()
}

pub(crate) fn js_error(err: ProtocolError) -> JsErrorBox {
    JsErrorBox::generic(err.to_string())
}

/// Runs an action until it ends or the skill run is cancelled, whichever comes first.
pub(crate) async fn cancellable<T>(
    state: &Rc<RefCell<OpState>>,
    action: impl std::future::Future<Output = Result<T, ProtocolError>>,
) -> Result<T, JsErrorBox> {
    let cancel = state.borrow().borrow::<RunScope>().cancel.clone();
    tokio::select! {
        result = action => result.map_err(js_error),
        () = cancel.cancelled() => Err(JsErrorBox::generic("cancelled: the skill was stopped")),
    }
}

/// `console.*` from a skill: to the process log (stderr), never stdout, where `exec` prints
/// its report and `serve` its JSON lines; and into the run's report.
#[op2(fast)]
fn op_odyssey_log(state: &mut OpState, #[string] level: &str, #[string] message: &str) {
    let scope = state.borrow_mut::<RunScope>();
    let skill = scope.skill.as_str();
    match level {
        "error" => tracing::error!(target: "odyssey::skill", "{skill}: {message}"),
        "warn" => tracing::warn!(target: "odyssey::skill", "{skill}: {message}"),
        "debug" => tracing::debug!(target: "odyssey::skill", "{skill}: {message}"),
        _ => tracing::info!(target: "odyssey::skill", "{skill}: {message}"),
    }
    if scope.log.len() < LOG_LINES_KEPT {
        scope.log.push(if level == "log" {
            message.to_string()
        } else {
            format!("{level}: {message}")
        });
    } else if scope.log.len() == LOG_LINES_KEPT {
        scope.log.push(format!(
            "... (more than {LOG_LINES_KEPT} lines; the rest are in the process log only)"
        ));
    }
}

/// `setTimeout`'s wait, in wall-clock milliseconds; ends with the run like every other op.
#[op2]
async fn op_odyssey_sleep(
    state: Rc<RefCell<OpState>>,
    #[number] millis: u64,
) -> Result<(), JsErrorBox> {
    cancellable(&state, async {
        tokio::time::sleep(std::time::Duration::from_millis(millis)).await;
        Ok(())
    })
    .await
}

/// Makes, from the lists of capabilities (each with its ops) and the list of plugins written
/// on top of them (Mineflayer's plugins of those names, no ops of their own):
/// the capability modules, the fake bot's, [`BotBackend`], the `odyssey` extension with every
/// op, the plugins' JS sources and the entry module, which imports them all.
macro_rules! capabilities {
    (
        of_the_host { $( $host:ident: [ $( $host_op:ident ),* $(,)? ], )* }
        of_the_bot { $( $name:ident: [ $( $op:ident ),* $(,)? ], )* }
        built_on_them { $( $plugin:ident ),* $(,)? }
    ) => {
        $( pub mod $host; )*
        $( pub mod $name; )*

        /// The fake bot's file of each capability of the bot (`fake_backend/NAME.rs`), declared
        /// in `fake_backend/mod.rs` from this list.
        macro_rules! fake_backend_modules {
            () => { $( mod $name; )* };
        }
        pub(crate) use fake_backend_modules;

        /// Every capability's `Backend` trait, unnamed: `use engine::ops::prelude::*` lets code
        /// call the bot's methods through a `dyn BotBackend`.
        pub mod prelude {
            $( pub use super::$name::Backend as _; )*
        }

        /// The capabilities' names, in injection order.
        pub const CAPABILITIES: &[&str] = &[ $( stringify!($host), )* $( stringify!($name), )* ];
        /// The plugins written on them.
        pub const BUILT_ON_THEM: &[&str] = &[ $( stringify!($plugin), )* ];

        /// Everything the engine needs of the bot: each capability's `Backend`, and stopping.
        pub trait BotBackend: $( $name::Backend + )* Send + Sync {
            /// Stops whatever the bot is doing (walking, digging): called when a skill is
            /// cancelled.
            fn stop_actions(&self);
            /// A skill starts (`true`) or stops running on the bot: a bot that paces its
            /// client by what it does (`protocol::Bot::acting`) hears it here.
            fn acting(&self, _acting: bool) {}
        }

        deno_core::extension!(
            odyssey,
            ops = [
                $( $( $host::$host_op, )* )*
                $( $( $name::$op, )* )*
                op_odyssey_log,
                op_odyssey_sleep,
            ],
        );

        /// `engine/js/plugins/NAME.js` of every capability and plugin, in injection order.
        pub(crate) fn plugin_sources() -> Vec<deno_core::ExtensionFileSource> {
            vec![
                $( crate::js_modules::js_module!(concat!("plugins/", stringify!($host), ".js")), )*
                $( crate::js_modules::js_module!(concat!("plugins/", stringify!($name), ".js")), )*
                $( crate::js_modules::js_module!(concat!("plugins/", stringify!($plugin), ".js")), )*
            ]
        }

        /// The entry module: imports of every plugin (on the QuickJS backend deno_core's module
        /// map mishandles import edges between extension modules other than the entry
        /// point's, so the entry imports them all), `capabilities` and `builtOnThem` as
        /// objects of modules in injection order, then `engine/js/bootstrap.js`.
        pub(crate) fn entry_source() -> deno_core::ExtensionFileSource {
            deno_core::ExtensionFileSource::new(
                crate::js_modules::ENTRY_POINT,
                deno_core::ascii_str!(concat!(
                    $( "import * as ", stringify!($host), " from \"ext:odyssey/plugins/", stringify!($host), ".js\";\n", )*
                    $( "import * as ", stringify!($name), " from \"ext:odyssey/plugins/", stringify!($name), ".js\";\n", )*
                    $( "import * as ", stringify!($plugin), " from \"ext:odyssey/plugins/", stringify!($plugin), ".js\";\n", )*
                    "const capabilities = { ", $( stringify!($host), ", ", )* $( stringify!($name), ", ", )* "};\n",
                    "const builtOnThem = { ", $( stringify!($plugin), ", ", )* "};\n",
                    include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/js/bootstrap.js")),
                )),
            )
        }
    };
}

// The capabilities, in the order their plugins are injected (later plugins read what earlier
// ones define): those the host serves alone (no bot, no `Backend`, no fake bot's file), those
// of the bot; and the plugins built on them.
capabilities! {
    of_the_host {
        registry: [op_odyssey_registry_find, op_odyssey_registry_entry, op_odyssey_registry_len, op_odyssey_registry_keys, op_odyssey_registry_part, op_odyssey_item_id, op_odyssey_block_id],
    }
    of_the_bot {
        events: [op_odyssey_next_events],
        time: [op_odyssey_time, op_odyssey_wait_ticks],
        state: [op_odyssey_position, op_odyssey_state, op_odyssey_look_at, op_odyssey_look],
        inventory: [op_odyssey_inventory],
        equipment: [op_odyssey_equip, op_odyssey_unequip],
        entities: [op_odyssey_entities, op_odyssey_attack, op_odyssey_interact],
        vehicles: [op_odyssey_steer_vehicle, op_odyssey_dismount],
        world: [op_odyssey_block_at, op_odyssey_find_blocks, op_odyssey_block_states, op_odyssey_biome_at],
        digging: [op_odyssey_dig],
        placing: [op_odyssey_place_block],
        chat: [op_odyssey_chat],
        pathfinder: [op_odyssey_goto, op_odyssey_is_moving, op_odyssey_stop_moving],
        using: [op_odyssey_activate_item, op_odyssey_deactivate_item, op_odyssey_activate_block],
        sleeping: [op_odyssey_is_sleeping, op_odyssey_wake],
        crafting: [op_odyssey_craft],
        containers: [op_odyssey_open_container, op_odyssey_container_items, op_odyssey_container_transfer, op_odyssey_close_window, op_odyssey_window_data],
    }
    built_on_them { fishing, tool, collectBlock, pvp, hawkEye }
}

impl BotBackend for protocol::Bot {
    fn stop_actions(&self) {
        self.stop_moving();
        self.stop_digging();
    }

    fn acting(&self, acting: bool) {
        protocol::Bot::acting(self, acting);
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    /// The compiler holds the engine's side to the list (each module, fake bot's file and
    /// plugin must exist); this holds the protocol's.
    #[test]
    fn every_capability_has_its_file_in_every_layer() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        for name in super::CAPABILITIES {
            let protocol = root.join(format!("../protocol/src/{name}.rs"));
            assert!(protocol.is_file(), "{name}: no {}", protocol.display());
        }
        let plugins = std::fs::read_dir(root.join("js/plugins")).unwrap().count();
        assert_eq!(
            plugins,
            super::CAPABILITIES.len() + super::BUILT_ON_THEM.len(),
            "a file in js/plugins/ that the list in ops/mod.rs does not name"
        );
    }
}
