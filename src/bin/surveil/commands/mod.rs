//! The commands, one file each; each returns the process's exit code.

pub mod bench;
pub mod compare;
pub mod merge;
pub mod reproduce;
pub mod run;
pub mod scenarios;
pub mod size;
pub mod summarize;
pub mod sweep;
pub mod validate;
