//! Skill files evaluated the first time one of their functions is read, not when the library
//! loads. A bot that runs a handful of skills then holds those in its heap, not the whole
//! library (the built-in one is about 0.8 MiB of heap per engine, compiled): with one engine
//! per bot, that is most of what an extra bot costs after the runtime itself.
//!
//! Only files whose evaluation does nothing but bind their own functions are deferred
//! ([`deferrable`]): evaluating them later cannot change what they do, and what fails in them
//! is a syntax error the graph's parser has already reported. The bootstrap's
//! `__odysseyDefer(path, names)` puts a getter on each name; the first read (a call, `typeof`,
//! the invoke function) evaluates the file here, under the file's own name, so errors and
//! stacks name it as an eagerly evaluated one would.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use deno_core::{JsRuntime, op2, serde_v8, v8};
use deno_error::JsErrorBox;

/// The library the engine has loaded, in its op state: where a deferred file's source is
/// read from when it is first used (the version the last swap deferred).
pub(crate) struct LoadedLibrary(pub Arc<graph::SkillGraph>);

/// Whether `file` can wait for its first use: it runs nothing at load but its function
/// declarations and `skill({...})`, and every name it declares is its own (no other file of
/// the library declares it, so no evaluation order decides which definition wins).
pub(super) fn deferrable(file: &graph::SourceFile, declared_by: &BTreeMap<&str, usize>) -> bool {
    file.runs_at_load.is_none()
        && !file.functions.is_empty()
        && file
            .functions
            .iter()
            .all(|name| declared_by.get(name.as_str()) == Some(&1))
}

/// How many files of `files` declare each name.
pub(super) fn declared_by(files: &[graph::SourceFile]) -> BTreeMap<&str, usize> {
    let mut counts = BTreeMap::new();
    for name in files.iter().flat_map(|file| file.functions.iter()) {
        *counts.entry(name.as_str()).or_insert(0) += 1;
    }
    counts
}

/// The name a file is evaluated under (its stack frames and errors carry it).
pub(super) fn script_name(path: &Path) -> String {
    path.display().to_string()
}

/// Evaluates the deferred file `path` in the global scope, checks that it defined each
/// function it declares and attaches each skill's metadata (`NAME.meta`). What the file throws
/// is thrown on to the reader, whose getter puts itself back so a later read tries again.
#[op2(nofast, reentrant)]
pub(crate) fn op_odyssey_define_skill_file<'s, 'i>(
    scope: &mut v8::PinScope<'s, 'i>,
    #[string] path: String,
) -> Result<(), JsErrorBox> {
    let graph = JsRuntime::op_state_from(scope)
        .borrow()
        .borrow::<LoadedLibrary>()
        .0
        .clone();
    let file = graph
        .library
        .files
        .iter()
        .find(|file| script_name(&file.path) == path)
        .ok_or_else(|| JsErrorBox::generic(format!("{path} is no longer in the skill library")))?;
    let too_long = || JsErrorBox::generic(format!("{path} is too long to evaluate"));
    let source = v8::String::new(scope, &file.source).ok_or_else(too_long)?;
    let name = v8::String::new(scope, &path).ok_or_else(too_long)?;
    let origin = v8::ScriptOrigin::new(
        scope,
        name.into(),
        0,
        0,
        false,
        0,
        None,
        false,
        false,
        false,
        None,
    );
    v8::tc_scope!(let scope, scope);
    let evaluated =
        v8::Script::compile(scope, source, Some(&origin)).and_then(|script| script.run(scope));
    if evaluated.is_none() {
        scope.rethrow();
        return Ok(());
    }
    let global = scope.get_current_context().global(scope);
    let meta_key = v8::String::new(scope, "meta").expect("a short string");
    for name in &file.functions {
        let key = v8::String::new(scope, name).ok_or_else(too_long)?;
        let function = global
            .get(scope, key.into())
            .and_then(|value| v8::Local::<v8::Object>::try_from(value).ok())
            .filter(|value| value.is_function())
            .ok_or_else(|| {
                JsErrorBox::generic(format!(
                    "{path} declares function {name} but evaluating it left none"
                ))
            })?;
        if let Some(skill) = graph.skill(name)
            && let Ok(meta) = serde_v8::to_v8(scope, &skill.meta)
        {
            function.set(scope, meta_key.into(), meta);
        }
    }
    Ok(())
}
