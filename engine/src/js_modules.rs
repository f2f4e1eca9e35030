//! The JS side of the `bot` object, compiled into the binary (no files needed at run time).

use deno_core::{ExtensionFileSource, ascii_str_include};

/// The bootstrap module that builds `bot` and the skill scope.
pub(crate) const ENTRY_POINT: &str = "ext:odyssey/bootstrap.js";

pub(crate) fn sources() -> Vec<ExtensionFileSource> {
    vec![
        ExtensionFileSource::new("ext:odyssey/vec3.js", ascii_str_include!("../js/vec3.js")),
        ExtensionFileSource::new("ext:odyssey/plugins/entity.js", ascii_str_include!("../js/plugins/entity.js")),
        ExtensionFileSource::new(
            "ext:odyssey/plugins/inventory.js",
            ascii_str_include!("../js/plugins/inventory.js"),
        ),
        ExtensionFileSource::new("ext:odyssey/plugins/world.js", ascii_str_include!("../js/plugins/world.js")),
        ExtensionFileSource::new(
            "ext:odyssey/plugins/equipment.js",
            ascii_str_include!("../js/plugins/equipment.js"),
        ),
        ExtensionFileSource::new(
            "ext:odyssey/plugins/entities.js",
            ascii_str_include!("../js/plugins/entities.js"),
        ),
        ExtensionFileSource::new("ext:odyssey/plugins/events.js", ascii_str_include!("../js/plugins/events.js")),
        ExtensionFileSource::new("ext:odyssey/plugins/craft.js", ascii_str_include!("../js/plugins/craft.js")),
        ExtensionFileSource::new(
            "ext:odyssey/plugins/containers.js",
            ascii_str_include!("../js/plugins/containers.js"),
        ),
        ExtensionFileSource::new("ext:odyssey/plugins/tool.js", ascii_str_include!("../js/plugins/tool.js")),
        ExtensionFileSource::new(
            "ext:odyssey/plugins/collectBlock.js",
            ascii_str_include!("../js/plugins/collectBlock.js"),
        ),
        ExtensionFileSource::new("ext:odyssey/plugins/chat.js", ascii_str_include!("../js/plugins/chat.js")),
        ExtensionFileSource::new(
            "ext:odyssey/plugins/pathfinder.js",
            ascii_str_include!("../js/plugins/pathfinder.js"),
        ),
        ExtensionFileSource::new(
            "ext:odyssey/plugins/registry.js",
            ascii_str_include!("../js/plugins/registry.js"),
        ),
        ExtensionFileSource::new("ext:odyssey/bot.js", ascii_str_include!("../js/bot.js")),
        ExtensionFileSource::new(ENTRY_POINT, ascii_str_include!("../js/bootstrap.js")),
    ]
}
