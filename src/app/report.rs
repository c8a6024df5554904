//! The scene report: what a glTF file contains and what Glint makes of it (`glint info`, the
//! viewer's scene panel).

use std::path::Path;

use glint::scene::gltf::{Import, SUPPORTED_EXTENSIONS};

/// `writeln!` into a String, which cannot fail.
macro_rules! out_line {
    ($out:expr, $($arg:tt)*) => {
        let _ = writeln!($out, $($arg)*);
    };
}

/// The report `glint info` prints (also the viewer's scene panel).
pub fn describe(path: &Path, import: &Import) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let r = &import.report;
    let bounds = import.scene.bounds();
    out_line!(out, "{}", path.display());
    out_line!(
        out,
        "  scenes {}, nodes {}, meshes {}, primitives {}, triangles {}",
        r.scenes,
        r.nodes,
        r.meshes,
        r.primitives,
        r.triangles
    );
    out_line!(out, "  draws {} (mesh instances after flattening the node tree)", import.scene.instances.len());
    out_line!(
        out,
        "  materials {}, cameras {}, lights {}, animations {}",
        r.materials,
        r.cameras,
        r.lights,
        r.animations
    );
    if !bounds.is_empty() {
        out_line!(out, "  bounds min {:.4?} max {:.4?} (metres)", bounds.min.to_array(), bounds.max.to_array());
    }
    out_line!(out, "  textures {}", r.images.len());
    for (i, (name, w, h, format)) in r.images.iter().enumerate() {
        out_line!(out, "    [{i}] {name}: {w}x{h} {format}");
    }
    let support = |e: &String| {
        if SUPPORTED_EXTENSIONS.contains(&e.as_str()) {
            "supported"
        } else {
            "NOT supported"
        }
    };
    out_line!(out, "  extensions used {}", r.extensions_used.len());
    for e in &r.extensions_used {
        out_line!(out, "    {e} ({})", support(e));
    }
    // The file's materials (the importer appends a default one after them).
    let materials = &import.scene.materials[..r.materials.min(import.scene.materials.len())];
    let mut per_extension: Vec<(&str, usize)> = Vec::new();
    for name in materials.iter().flat_map(|m| m.extensions()) {
        match per_extension.iter_mut().find(|(e, _)| *e == name) {
            Some((_, n)) => *n += 1,
            None => per_extension.push((name, 1)),
        }
    }
    per_extension.sort();
    out_line!(out, "  material extensions {}", per_extension.len());
    for (name, count) in &per_extension {
        out_line!(out, "    {name}: {count} of {} materials", materials.len());
    }
    for line in material_extension_lines(materials) {
        out_line!(out, "    {line}");
    }
    let variants = &import.scene.variants.names;
    out_line!(out, "  material variants {}", variants.len());
    for (i, name) in variants.iter().enumerate() {
        out_line!(out, "    [{i}] {name}");
    }
    out_line!(out, "  extensions required {}", r.extensions_required.len());
    for e in &r.extensions_required {
        out_line!(out, "    {e} ({})", support(e));
    }
    out_line!(out, "  warnings {}", r.warnings.len());
    for w in &r.warnings {
        out_line!(out, "    {w}");
    }
    out
}

/// One line per material that uses KHR material extensions: `'name': values`.
pub fn material_extension_lines(materials: &[glint::Material]) -> Vec<String> {
    materials
        .iter()
        .filter_map(|m| {
            let values = extension_values(m);
            (!values.is_empty()).then(|| format!("'{}': {}", m.name, values.join("; ")))
        })
        .collect()
}

/// A material's extension parameters as written (factors, and which textures are set).
fn extension_values(m: &glint::Material) -> Vec<String> {
    let texture =
        |t: Option<glint::scene::TextureRef>, name: &str| t.map_or(String::new(), |_| format!(" × {name} texture"));
    let mut values = Vec::new();
    if let Some(c) = m.clearcoat {
        values.push(format!(
            "clearcoat {:.3}{}, roughness {:.3}{}{}",
            c.factor,
            texture(c.texture, "coat"),
            c.roughness,
            texture(c.roughness_texture, "roughness"),
            c.normal_texture.map_or(String::new(), |_| format!(", normal map (scale {})", c.normal_scale))
        ));
    }
    if let Some(s) = m.specular {
        values.push(format!(
            "specular {:.3}{}, colour {:.3?}{}",
            s.factor,
            texture(s.texture, "specular"),
            s.color.to_array(),
            texture(s.color_texture, "colour")
        ));
    }
    if let Some(s) = m.sheen {
        values.push(format!(
            "sheen colour {:.3?}{}, roughness {:.3}{}",
            s.color.to_array(),
            texture(s.color_texture, "colour"),
            s.roughness,
            texture(s.roughness_texture, "roughness")
        ));
    }
    if let Some(i) = m.iridescence {
        values.push(format!(
            "iridescence {:.3}{}, IOR {:.3}, thickness {}–{} nm{}",
            i.factor,
            texture(i.texture, "iridescence"),
            i.ior,
            i.thickness_range[0],
            i.thickness_range[1],
            texture(i.thickness_texture, "thickness")
        ));
    }
    if let Some(a) = m.anisotropy {
        values.push(format!(
            "anisotropy {:.3}, rotation {:.3} rad{}",
            a.strength,
            a.rotation,
            texture(a.texture, "direction")
        ));
    }
    if let Some(t) = m.transmission {
        values.push(format!("transmission {:.3}{}", t.factor, texture(t.texture, "transmission")));
    }
    if let Some(v) = m.volume {
        let distance = if v.attenuation_distance.is_finite() {
            format!("{}", v.attenuation_distance)
        } else {
            "infinite".to_string()
        };
        values.push(format!(
            "volume thickness {:.3}{}, attenuation colour {:.3?} at {distance}",
            v.thickness,
            texture(v.thickness_texture, "thickness"),
            v.attenuation_color.to_array()
        ));
    }
    if m.dispersion > 0.0 {
        values.push(format!("dispersion {:.3} (Abbe number {:.1})", m.dispersion, 20.0 / m.dispersion));
    }
    if let Some(d) = m.diffuse_transmission {
        values.push(format!(
            "diffuse transmission {:.3}{}, colour {:.3?}{}",
            d.factor,
            texture(d.texture, "transmission"),
            d.color.to_array(),
            texture(d.color_texture, "colour")
        ));
    }
    values
}
