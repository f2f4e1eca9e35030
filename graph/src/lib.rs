//! The skill dependency DAG (issue: "The skill dependency DAG"). Not built yet: this crate
//! holds the workspace's place for it.
