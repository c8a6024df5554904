//! What the `glint` command line (`cli`) and the viewer (`viewer`) both need: the options they
//! share, scene + environment setup, cameras and framing, output files, the scene report and
//! timing statistics. `cli` and `viewer` use this module and never each other.

pub mod device;
pub mod huge_pages;
pub mod option_values;
pub mod options;
pub mod output;
pub mod pipeline_cache;
pub mod report;
pub mod setup;
pub mod stats;
