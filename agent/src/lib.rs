//! The odyssey agent: the `odyssey` command line and what it drives.

pub mod bench;
pub mod bundled_server;
pub mod exec;
pub mod inspect;
