//! `glint info`: what a glTF file contains and what Glint makes of it.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use glint::scene::gltf::load;

use crate::app::report::describe;

#[derive(Args, Debug)]
pub struct InfoArgs {
    /// A .gltf or .glb file
    #[arg(value_name = "SCENE")]
    pub scene: PathBuf,
}

pub fn run(args: InfoArgs) -> Result<()> {
    let import = load(&args.scene)?;
    print!("{}", describe(&args.scene, &import));
    Ok(())
}
