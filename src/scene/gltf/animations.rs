//! glTF animations → `scene::animation`. A channel that cannot be played (bad keys, a node
//! outside the scene, TRS on a matrix-transformed node, weights that do not match the node's
//! morph targets, no target node) is dropped with a warning naming it; the rest of the file
//! still loads.

use super::accessor::read_f32;
use crate::scene::animation::{Animation, Channel, Interpolation, LocalTransform, Property, Rig, Sampler};

pub fn import(document: &gltf::Document, buffers: &[Vec<u8>], rig: &Rig, warnings: &mut Vec<String>) -> Vec<Animation> {
    let mut animations = Vec::new();
    for animation in document.animations() {
        let name = animation.name().map_or_else(|| format!("animation {}", animation.index()), str::to_string);
        let mut channels = Vec::new();
        let json = &document.as_json().animations[animation.index()];
        for (c, channel) in json.channels.iter().enumerate() {
            // Checked on the raw JSON first: the gltf crate's accessors unwrap these indices.
            let node = channel.target.node.value();
            let checked = if node >= document.nodes().len() {
                Err(format!("node {node} does not exist"))
            } else if channel.sampler.value() >= json.samplers.len() {
                Err(format!("sampler {} does not exist", channel.sampler.value()))
            } else {
                let wrapped = animation.channels().nth(c).expect("same channel list");
                super::guard::catch(|| import_channel(&wrapped, buffers, rig)).and_then(|r| r)
            };
            match checked {
                Ok(Some(imported)) => channels.push(imported),
                Ok(None) => {}
                Err(e) => warnings.push(format!("{name}, channel {c}: {e}; the channel is ignored")),
            }
        }
        animations.push(Animation { name, channels });
    }
    animations
}

fn import_channel(
    channel: &gltf::animation::Channel<'_>,
    buffers: &[Vec<u8>],
    rig: &Rig,
) -> Result<Option<Channel>, String> {
    let property = match channel.target().property() {
        gltf::animation::Property::Translation => Property::Translation,
        gltf::animation::Property::Rotation => Property::Rotation,
        gltf::animation::Property::Scale => Property::Scale,
        gltf::animation::Property::MorphTargetWeights => Property::Weights,
    };
    let target = channel.target().node();
    let node = target.index();
    let in_scene = rig.order.contains(&node);
    match rig.nodes.get(node).map(|n| n.local) {
        None => return Err(format!("node {node} is not in the scene")),
        _ if !in_scene => return Err(format!("node {node} is not in the scene")),
        // Morph weights belong to the node's mesh, whatever its transform (glTF 2.0 §3.11).
        Some(LocalTransform::Matrix(_)) if property != Property::Weights => {
            return Err(format!("node {node} has a matrix transform, which cannot be animated"));
        }
        Some(_) => {}
    }
    let targets = target.mesh().map_or(0, |m| m.primitives().map(|p| p.morph_targets().len()).max().unwrap_or(0));
    if property == Property::Weights && targets == 0 {
        return Err(format!("node {node} animates morph weights but its mesh has no morph targets"));
    }
    let sampler = channel.sampler();
    let interpolation = match sampler.interpolation() {
        gltf::animation::Interpolation::Step => Interpolation::Step,
        gltf::animation::Interpolation::Linear => Interpolation::Linear,
        gltf::animation::Interpolation::CubicSpline => Interpolation::CubicSpline,
    };
    let (times, _) = read_f32(&sampler.input(), buffers)?;
    let (values, width) = read_f32(&sampler.output(), buffers)?;
    let sampler = Sampler { interpolation, times, values };
    let width = match property {
        Property::Rotation | Property::Translation | Property::Scale => {
            let expected = if property == Property::Rotation { 4 } else { 3 };
            if width != expected {
                return Err(format!("{property:?} needs {expected} components per key, the output has {width}"));
            }
            width
        }
        // SCALAR outputs: one weight per morph target per key (§3.11).
        Property::Weights => {
            if sampler.width() != targets || !sampler.values.len().is_multiple_of(sampler.times.len().max(1)) {
                return Err(format!(
                    "the sampler has {} weights for {} keys but node {node}'s mesh has {targets} morph targets",
                    sampler.values.len(),
                    sampler.times.len()
                ));
            }
            targets
        }
    };
    sampler.validate(width)?;
    Ok(Some(Channel { node, property, sampler }))
}
