//! `glint info`: what a glTF file contains and what Glint makes of it.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use glint::scene::gltf::{load, SUPPORTED_EXTENSIONS};

#[derive(Args, Debug)]
pub struct InfoArgs {
    /// A .gltf or .glb file
    #[arg(value_name = "SCENE")]
    pub scene: PathBuf,
}

pub fn run(args: InfoArgs) -> Result<()> {
    let import = load(&args.scene)?;
    let r = &import.report;
    let bounds = import.scene.bounds();
    println!("{}", args.scene.display());
    println!(
        "  scenes {}, nodes {}, meshes {}, primitives {}, triangles {}",
        r.scenes, r.nodes, r.meshes, r.primitives, r.triangles
    );
    println!("  draws {} (mesh instances after flattening the node tree)", import.scene.instances.len());
    println!("  materials {}, cameras {}, lights {}, animations {}", r.materials, r.cameras, r.lights, r.animations);
    if !bounds.is_empty() {
        println!("  bounds min {:.4?} max {:.4?} (metres)", bounds.min.to_array(), bounds.max.to_array());
    }
    println!("  textures {}", r.images.len());
    for (i, (name, w, h, format)) in r.images.iter().enumerate() {
        println!("    [{i}] {name}: {w}x{h} {format}");
    }
    let support = |e: &String| {
        if SUPPORTED_EXTENSIONS.contains(&e.as_str()) {
            "supported"
        } else {
            "NOT supported"
        }
    };
    println!("  extensions used {}", r.extensions_used.len());
    for e in &r.extensions_used {
        println!("    {e} ({})", support(e));
    }
    println!("  extensions required {}", r.extensions_required.len());
    for e in &r.extensions_required {
        println!("    {e} ({})", support(e));
    }
    println!("  warnings {}", r.warnings.len());
    for w in &r.warnings {
        println!("    {w}");
    }
    Ok(())
}
