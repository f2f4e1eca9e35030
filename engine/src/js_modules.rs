//! The JS side of the `bot` object, compiled into the binary (no files needed at run time).

use deno_core::{ExtensionFileSource, ascii_str_include};

/// The bootstrap module that builds `bot` and the skill scope.
pub(crate) const ENTRY_POINT: &str = "ext:odyssey/bootstrap.js";

/// `engine/js/PATH`, served as `ext:odyssey/PATH`.
macro_rules! js_module {
    ($path:literal) => {
        ExtensionFileSource::new(
            concat!("ext:odyssey/", $path),
            ascii_str_include!(concat!("../js/", $path)),
        )
    };
}

pub(crate) fn sources() -> Vec<ExtensionFileSource> {
    vec![
        js_module!("vec3.js"),
        js_module!("items.js"),
        js_module!("bot.js"),
        js_module!("plugins/registry.js"),
        js_module!("plugins/events.js"),
        js_module!("plugins/entity.js"),
        js_module!("plugins/inventory.js"),
        js_module!("plugins/equipment.js"),
        js_module!("plugins/entities.js"),
        js_module!("plugins/world.js"),
        js_module!("plugins/chat.js"),
        js_module!("plugins/pathfinder.js"),
        js_module!("plugins/using.js"),
        js_module!("plugins/craft.js"),
        js_module!("plugins/containers.js"),
        js_module!("plugins/tool.js"),
        js_module!("plugins/collectBlock.js"),
        js_module!("plugins/pvp.js"),
        js_module!("plugins/hawkEye.js"),
        js_module!("voyager.js"),
        js_module!("bootstrap.js"),
    ]
}
