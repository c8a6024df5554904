//! glTF animations → `scene::animation`. A channel that cannot be played (bad keys, a node
//! outside the scene, a matrix-transformed node, morph weights) is dropped with a warning
//! naming it; the rest of the file still loads.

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
    let morphs = document
        .as_json()
        .animations
        .iter()
        .flat_map(|a| &a.channels)
        .filter(|c| {
            c.target.path == gltf::json::validation::Checked::Valid(gltf::animation::Property::MorphTargetWeights)
        })
        .count();
    if morphs > 0 {
        warnings.push(format!("{morphs} morph-weight channel(s) are not played yet (morph targets, issue #6)"));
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
    let node = channel.target().node().index();
    match rig.nodes.get(node).map(|n| n.local) {
        None => return Err(format!("node {node} is not in the scene")),
        Some(LocalTransform::Matrix(_)) if rig.order.contains(&node) => {
            return Err(format!("node {node} has a matrix transform, which cannot be animated"));
        }
        Some(LocalTransform::Matrix(_)) => return Err(format!("node {node} is not in the scene")),
        Some(LocalTransform::Trs { .. }) => {}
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
        // SCALAR outputs: one weight per morph target per key.
        Property::Weights => sampler.width(),
    };
    sampler.validate(width)?;
    Ok(Some(Channel { node, property, sampler }))
}
