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

fn local_transform(node: &gltf::Node<'_>) -> Mat4 {
    match node.transform() {
        gltf::scene::Transform::Matrix { matrix } => Mat4::from_cols_array_2d(&matrix),
        gltf::scene::Transform::Decomposed { translation, rotation, scale } => Mat4::from_scale_rotation_translation(
            Vec3::from(scale),
            Quat::from_array(rotation).normalize(),
            Vec3::from(translation),
        ),
    }
}

/// Walks the scene's node trees (parent × child, glTF 2.0 §3.5.3), depth-first.
pub fn place(scene: &gltf::Scene<'_>, meshes: &MeshPrimitives) -> Result<Placed, String> {
    let mut placed = Placed { instances: Vec::new(), rig: rig(scene), cameras: Vec::new(), lights: Vec::new() };
    let mut stack: Vec<(gltf::Node<'_>, Mat4, usize)> = scene.nodes().map(|n| (n, Mat4::IDENTITY, 0)).collect();
    let mut visited = 0usize;
    while let Some((node, parent, depth)) = stack.pop() {
        visited += 1;
        if depth > 1024 || visited > 1_000_000 {
            return Err("the node hierarchy is too deep or cyclic".into());
        }
        let world = parent * local_transform(&node);
        placed.rig.order.push(node.index());
        if !world.is_finite() {
            return Err(format!("node {} has a non-finite transform", node.index()));
        }
        if let Some(mesh) = node.mesh() {
            for &(mesh_index, material) in &meshes[mesh.index()] {
                placed.instances.push(Instance { mesh: mesh_index, material, transform: world });
                placed.rig.instance_nodes.push(node.index());
                placed.rig.instance_skins.push(node.skin().map(|s| s.index()));
                let weights = node.weights().or_else(|| mesh.weights()).map(<[f32]>::to_vec).unwrap_or_default();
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
            stack.push((child, world, depth + 1));
        }
    }
    Ok(placed)
}

/// Every node of the document with its parent (from the children lists) and rest transform;
/// `order` and `instance_nodes` are filled by the walk in `place`.
fn rig(scene: &gltf::Scene<'_>) -> Rig {
    let document_nodes: Vec<gltf::Node<'_>> = match scene.nodes().next() {
        Some(_) => {
            let mut all = Vec::new();
            let mut stack: Vec<gltf::Node<'_>> = scene.nodes().collect();
            let mut seen = std::collections::HashSet::new();
            while let Some(n) = stack.pop() {
                if seen.insert(n.index()) {
                    stack.extend(n.children());
                    all.push(n);
                }
            }
            all
        }
        None => Vec::new(),
    };
    let count = document_nodes.iter().map(|n| n.index() + 1).max().unwrap_or(0);
    let mut nodes = vec![Node { parent: None, local: LocalTransform::Matrix(Mat4::IDENTITY) }; count];
    for node in &document_nodes {
        nodes[node.index()].local = match node.transform() {
            gltf::scene::Transform::Matrix { matrix } => LocalTransform::Matrix(Mat4::from_cols_array_2d(&matrix)),
            gltf::scene::Transform::Decomposed { translation, rotation, scale } => LocalTransform::Trs {
                translation: Vec3::from(translation),
                rotation: Quat::from_array(rotation).normalize(),
                scale: Vec3::from(scale),
            },
        };
        for child in node.children() {
            nodes[child.index()].parent = Some(node.index());
        }
    }
    Rig { nodes, ..Default::default() }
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
    }
}
