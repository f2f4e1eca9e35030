//! The JS side of the `bot` object, compiled into the binary (no files needed at run time).
//! The plugins and the entry module follow the capability list in `ops/mod.rs`.

use deno_core::ExtensionFileSource;

/// The entry module: the plugins' imports, then `engine/js/bootstrap.js`, which builds `bot`
/// and the skill scope.
pub(crate) const ENTRY_POINT: &str = "ext:odyssey/bootstrap.js";

/// `engine/js/PATH`, served as `ext:odyssey/PATH`.
macro_rules! js_module {
    ($path:expr) => {
        deno_core::ExtensionFileSource::new(
            concat!("ext:odyssey/", $path),
            deno_core::ascii_str_include!(concat!(env!("CARGO_MANIFEST_DIR"), "/js/", $path)),
        )
    };
}
pub(crate) use js_module;

pub(crate) fn sources() -> Vec<ExtensionFileSource> {
    let mut sources = vec![
        js_module!("vec3.js"),
        js_module!("items.js"),
        js_module!("bot.js"),
    ];
    sources.extend(crate::ops::plugin_sources());
    sources.push(js_module!("voyager.js"));
    sources.push(crate::ops::entry_source());
    sources
}
