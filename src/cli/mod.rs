//! The command-line front ends. Each turns a [`spatula::Session`] into a tool.

pub mod bench;
pub mod check_urdf;
pub mod commands;
pub mod complete;
pub mod progress;
pub mod project;
pub mod render;
pub mod repl;
pub mod run;
pub mod test;
