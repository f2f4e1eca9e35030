//! Skill files evaluated the first time one of their functions is read, not when the library
//! loads. A bot that runs a handful of skills then holds those in its heap, not the whole
//! library (the built-in one is about 0.8 MiB of heap per engine, compiled): with one engine
//! per bot, that is most of what an extra bot costs after the runtime itself.
//!
//! Only files whose evaluation does nothing but bind their own functions are deferred
//! ([`deferrable`]): evaluating them later cannot change what they do, and what fails in them
//! is a syntax error the graph's parser has already reported. Each of a deferred file's names is
//! a lazy data property of the global object ([`defer`]); the first read of one (a call,
//! `typeof`, the invoke function) evaluates the file here, under the file's own name, so
//! errors and stacks name it as an eagerly evaluated one would.
//!
//! The property is V8's lazy data property, not a JavaScript getter: one native callback
//! serves every name (it is told which was read), so a name waiting costs its property (and,
//! on QuickJS, the small native function v8x makes for it). Getters written in the bootstrap
//! cost 320 KiB of each engine's memory for the built-in library's 239 names (two closures a
//! name, two a file, and their captures); the lazy properties about 65 KiB.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::sync::Arc;

use deno_core::{JsRuntime, serde_v8, v8};

/// The library the engine has loaded, in its op state: where a deferred file's source is
/// read from when it is first used (the version the last swap deferred).
pub(crate) struct LoadedLibrary(pub Arc<graph::SkillGraph>);

/// The names whose files wait for their first read, in the op state.
#[derive(Default)]
pub(crate) struct Deferred(BTreeSet<String>);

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

/// Makes each of `file`'s functions a lazy property of the global object that evaluates the
/// file when first read; false, and nothing changed, when one of its names is already a
/// function an evaluated script declared (a non-configurable global, which stays put).
pub(super) fn defer(scope: &mut v8::PinScope<'_, '_>, file: &graph::SourceFile) -> bool {
    let global = scope.get_current_context().global(scope);
    for name in &file.functions {
        if is_deferred(scope, name) {
            continue;
        }
        let Some(key) = v8::String::new(scope, name) else {
            return false;
        };
        let configurable = global
            .get_own_property_descriptor(scope, key.into())
            .and_then(|descriptor| descriptor.to_object(scope))
            .and_then(|descriptor| {
                let field = v8::String::new(scope, "configurable")?;
                descriptor.get(scope, field.into())
            })
            .is_none_or(|configurable| configurable.is_undefined() || configurable.is_true());
        if !configurable {
            return false;
        }
    }
    file.functions.iter().all(|name| wait(scope, global, name))
}

/// Puts the lazy property on global `name` and counts the name as waiting; false when the
/// property could not be put.
fn wait(scope: &mut v8::PinScope<'_, '_>, global: v8::Local<'_, v8::Object>, name: &str) -> bool {
    let Some(key) = v8::String::new(scope, name) else {
        return false;
    };
    if global.set_lazy_data_property(scope, key.into(), evaluate_on_first_read) != Some(true) {
        return false;
    }
    JsRuntime::op_state_from(scope)
        .borrow_mut()
        .borrow_mut::<Deferred>()
        .0
        .insert(name.to_string());
    true
}

/// Whether `name` is a deferred file's function not yet evaluated.
pub(super) fn is_deferred(scope: &mut v8::PinScope<'_, '_>, name: &str) -> bool {
    JsRuntime::op_state_from(scope)
        .borrow()
        .borrow::<Deferred>()
        .0
        .contains(name)
}

/// `name` no longer waits for its file: the file is being evaluated, or the name is gone.
pub(super) fn forget(scope: &mut v8::PinScope<'_, '_>, name: &str) {
    JsRuntime::op_state_from(scope)
        .borrow_mut()
        .borrow_mut::<Deferred>()
        .0
        .remove(name);
}

/// The lazy property's callback: evaluates the file that declares `key` in the global scope,
/// and gives its function. What the evaluation throws is thrown on to the reader, and the
/// file's names wait again, so a later read tries again.
fn evaluate_on_first_read<'s>(
    scope: &mut v8::PinScope<'s, '_>,
    key: v8::Local<'s, v8::Name>,
    _args: v8::PropertyCallbackArguments<'s>,
    mut value: v8::ReturnValue<v8::Value>,
) {
    let name = key.to_rust_string_lossy(scope);
    let graph = JsRuntime::op_state_from(scope)
        .borrow()
        .borrow::<LoadedLibrary>()
        .0
        .clone();
    let Some(file) = graph
        .library
        .files
        .iter()
        .rev()
        .find(|file| file.functions.contains(&name))
    else {
        return;
    };
    let global = scope.get_current_context().global(scope);
    // The lazy properties go first: the file's declarations then define plain globals, as an
    // eagerly evaluated file's do.
    for function in &file.functions {
        forget(scope, function);
        if let Some(function) = v8::String::new(scope, function) {
            global.delete(scope, function.into());
        }
    }
    let left_out = {
        v8::tc_scope!(let scope, scope);
        match evaluate(scope, &graph, file) {
            Ok(()) => None,
            Err(None) => {
                wait_again(scope, file);
                scope.rethrow();
                return;
            }
            Err(Some(message)) => Some(message),
        }
    };
    if let Some(message) = left_out {
        wait_again(scope, file);
        let message = v8::String::new(scope, &message).unwrap_or_else(|| v8::String::empty(scope));
        let error = v8::Exception::error(scope, message);
        scope.throw_exception(error);
        return;
    }
    if let Some(function) = global.get(scope, key.into()) {
        value.set(function);
    }
}

/// After a failed evaluation: each of `file`'s names that it did not define waits again.
fn wait_again(scope: &mut v8::PinScope<'_, '_>, file: &graph::SourceFile) {
    let global = scope.get_current_context().global(scope);
    for name in &file.functions {
        let Some(key) = v8::String::new(scope, name) else {
            continue;
        };
        if global.has_own_property(scope, key.into()) == Some(false) {
            wait(scope, global, name);
        }
    }
}

/// Evaluates `file` (a deferred one) in the global scope, checks that it defined each function
/// it declares and attaches each skill's metadata (`NAME.meta`). `Err(None)`: the file threw,
/// and the exception is the scope's; `Err(Some(message))`: it ran but left a function out.
fn evaluate(
    scope: &mut v8::PinScope<'_, '_>,
    graph: &graph::SkillGraph,
    file: &graph::SourceFile,
) -> Result<(), Option<String>> {
    let path = script_name(&file.path);
    let too_long = || Some(format!("{path} is too long to evaluate"));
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
    v8::Script::compile(scope, source, Some(&origin))
        .and_then(|script| script.run(scope))
        .ok_or(None)?;
    let global = scope.get_current_context().global(scope);
    let meta_key = v8::String::new(scope, "meta").expect("a short string");
    for name in &file.functions {
        let key = v8::String::new(scope, name).ok_or_else(too_long)?;
        let function = global
            .get(scope, key.into())
            .and_then(|value| v8::Local::<v8::Object>::try_from(value).ok())
            .filter(|value| value.is_function())
            .ok_or_else(|| {
                Some(format!(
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
