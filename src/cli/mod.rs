//! The `glint` subcommands that draw no window: one file per subcommand (the viewer is
//! `crate::viewer`; both use `crate::app`).

pub mod bake;
pub mod batch;
pub mod bench;
pub mod compare;
mod frames;
pub mod info;
pub mod render;
