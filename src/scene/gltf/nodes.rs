//! The node hierarchy: world transforms, mesh instances, cameras and KHR_lights_punctual.

use glam::{Mat4, Quat, Vec3};

use crate::scene::animation::{LocalTransform, Node, Rig};
use crate::scene::{Camera, Instance, Light, LightKind};

/// Per glTF mesh, the scene (mesh, material) pairs of its primitives.
pub type MeshPrimitives = Vec<Vec<(usize, usize)>>;

pub struct Placed {
    pub instances: Vec<Instance>,
    pub rig: Rig,
    pub cameras: Vec<(usize, Camera)>,
    pub lights: Vec<Light>,
}

/// A node's rest transform as glTF gives it (TRS rotations normalised).
fn local_transform(node: &gltf::Node<'_>) -> LocalTransform {
    match node.transform() {
        gltf::scene::Transform::Matrix { matrix } => LocalTransform::Matrix(Mat4::from_cols_array_2d(&matrix)),
        gltf::scene::Transform::Decomposed { translation, rotation, scale } => LocalTransform::Trs {
            translation: Vec3::from(translation),
            rotation: Quat::from_array(rotation).normalize(),
            scale: Vec3::from(scale),
        },
    }
}

/// Walks the scene's node trees (parent × child, glTF 2.0 §3.5.3), depth-first, placing
/// instances, cameras and lights and recording the hierarchy in the rig (`node_count`: the
/// document's nodes; those outside the scene keep an identity matrix and no parent).
pub fn place(scene: &gltf::Scene<'_>, meshes: &MeshPrimitives, node_count: usize) -> Result<Placed, String> {
    let rig = Rig {
        nodes: vec![Node { parent: None, local: LocalTransform::Matrix(Mat4::IDENTITY) }; node_count],
        ..Default::default()
    };
    let mut placed = Placed { instances: Vec::new(), rig, cameras: Vec::new(), lights: Vec::new() };
    let mut stack: Vec<(gltf::Node<'_>, Mat4, Option<usize>, usize)> =
        scene.nodes().map(|n| (n, Mat4::IDENTITY, None, 0)).collect();
    let mut visited = 0usize;
    while let Some((node, parent_world, parent, depth)) = stack.pop() {
        visited += 1;
        if depth > 1024 || visited > 1_000_000 {
            return Err("the node hierarchy is too deep or cyclic".into());
        }
        let local = local_transform(&node);
        let world = parent_world * local.matrix();
        if !world.is_finite() {
            return Err(format!("node {} has a non-finite transform", node.index()));
        }
        placed.rig.nodes[node.index()] = Node { parent, local };
        placed.rig.order.push(node.index());
        if let Some(mesh) = node.mesh() {
            for &(mesh_index, material) in &meshes[mesh.index()] {
                placed.instances.push(Instance { mesh: mesh_index, material, transform: world });
                placed.rig.instance_nodes.push(node.index());
                placed.rig.instance_skins.push(node.skin().map(|s| s.index()));
                // node.weights, else mesh.weights, else zeros, one per morph target (§3.7.2.2).
                let targets = mesh.primitives().map(|p| p.morph_targets().len()).max().unwrap_or(0);
                let mut weights = node.weights().or_else(|| mesh.weights()).map(<[f32]>::to_vec).unwrap_or_default();
                weights.resize(targets.max(weights.len()), 0.0);
                placed.rig.instance_weights.push(weights);
            }
        }
        if let Some(camera) = node.camera() {
            placed.cameras.push((camera.index(), camera_from(&camera, world)));
        }
        if let Some(light) = node.light() {
            placed.lights.push(light_from(&light, world));
        }
        for child in node.children() {
            stack.push((child, world, Some(node.index()), depth + 1));
        }
    }
    Ok(placed)
}

fn camera_from(camera: &gltf::Camera<'_>, world: Mat4) -> Camera {
    let eye = world.transform_point3(Vec3::ZERO);
    let forward = world.transform_vector3(Vec3::NEG_Z).normalize_or(Vec3::NEG_Z);
    let up = world.transform_vector3(Vec3::Y).normalize_or(Vec3::Y);
    match camera.projection() {
        gltf::camera::Projection::Perspective(p) => Camera {
            eye,
            target: eye + forward,
            up,
            fov_y: p.yfov(),
            near: p.znear().max(1e-5),
            far: p.zfar(),
            orthographic: None,
        },
        gltf::camera::Projection::Orthographic(o) => Camera {
            eye,
            target: eye + forward,
            up,
            fov_y: 0.8,
            near: o.znear(),
            far: Some(o.zfar()),
            orthographic: Some(glam::Vec2::new(o.xmag().abs().max(1e-6), o.ymag().abs().max(1e-6))),
        },
    }
}

fn light_from(light: &gltf::khr_lights_punctual::Light<'_>, world: Mat4) -> Light {
    use gltf::khr_lights_punctual::Kind;
    let position = world.transform_point3(Vec3::ZERO);
    // Lights point down their node's −Z.
    let direction = world.transform_vector3(Vec3::NEG_Z).normalize_or(Vec3::NEG_Z);
    let kind = match light.kind() {
        Kind::Directional => LightKind::Directional,
        Kind::Point => LightKind::Point,
        Kind::Spot { inner_cone_angle, outer_cone_angle } => {
            LightKind::Spot { inner_cone: inner_cone_angle, outer_cone: outer_cone_angle }
        }
    };
    Light {
        kind,
        color: Vec3::from(light.color()),
        intensity: light.intensity(),
        range: light.range().filter(|r| *r > 0.0),
        position,
        direction,
        casts_shadows: true,
    }
}
