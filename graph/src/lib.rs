//! The skill dependency DAG: skills read statically from their files, edges from their
//! declared requirements and from the skills their bodies call, checks (cycles, missing skills,
//! unknown functions), prerequisite plans against an inventory, and exports.

mod bot_api;
pub mod builtin;
mod dag;
mod export;
mod item_pattern;
mod layout;
mod library;
mod load;
mod meta;
mod plan;
mod problem;
pub mod scan;

pub use bot_api::BotApi;
pub use dag::{Dependency, GLOBAL_FUNCTIONS, SkillGraph};
pub use export::{ExportFormat, Selection};
pub use item_pattern::ItemPattern;
pub use layout::{Layout, LayoutError, LayoutKind, description_text};
pub use library::{Format, Library, Skill, SourceFile, category_of};
pub use load::{Loaded, SourceReport, load, sort as sort_problems, sources_by_path};
pub use meta::{Requirement, SkillMeta, Yield};
pub use plan::{DEFAULT_MAX_DEPTH, Inventory, Plan, PlanError, Provision, Step};
pub use problem::{Problem, Severity, closest_names, did_you_mean};
