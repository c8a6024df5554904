//! Keyframe animation of node transforms (glTF 2.0 §3.11, interpolation per Appendix C), and
//! the node hierarchy it poses.
//!
//! Sampling clamps before the first and after the last key. LINEAR rotations use spherical
//! linear interpolation along the shorter arc; CUBICSPLINE evaluates the Hermite spline with
//! the tangents scaled by the key interval and normalises rotations afterwards.

use glam::{Mat4, Quat, Vec3, Vec4};

/// How a sampler interpolates between keys (glTF 2.0 §3.11, `animation.sampler.interpolation`; Appendix C).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// STEP: the previous key's value, held until the next key.
    Step,
    /// LINEAR: straight-line interpolation; spherical linear (slerp) for rotations.
    Linear,
    /// CUBICSPLINE: a cubic Hermite spline through the keys, with per-key in- and out-tangents.
    CubicSpline,
}

/// The node property an animation channel drives (glTF 2.0 §3.11, `channel.target.path`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Property {
    /// The node's translation (3 floats per key).
    Translation,
    /// The node's rotation, a unit quaternion in (x, y, z, w) order (4 floats per key).
    Rotation,
    /// The node's scale (3 floats per key).
    Scale,
    /// Morph target weights of the node's mesh (one value per target).
    Weights,
}

/// Key times (seconds, strictly increasing) and values: `width` floats per key, or per
/// (in-tangent, value, out-tangent) triple for CUBICSPLINE.
#[derive(Clone, Debug, PartialEq)]
pub struct Sampler {
    /// How values between keys are computed.
    pub interpolation: Interpolation,
    /// Key times in seconds (the sampler's input accessor).
    pub times: Vec<f32>,
    /// Key values, flattened (the output accessor); each CUBICSPLINE key is in-tangent, value, out-tangent.
    pub values: Vec<f32>,
}

/// One animated property of one node: a glTF animation channel with its sampler (glTF 2.0 §3.11).
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// The target node: index into `Rig::nodes` (the glTF node index).
    pub node: usize,
    /// Which of the node's properties the sampler drives.
    pub property: Property,
    /// The keyframes, copied into the channel (glTF lets channels share a sampler by index).
    pub sampler: Sampler,
}

/// A glTF animation: channels that play together on one timeline (glTF 2.0 §3.11).
#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    /// The glTF animation's name, or `animation N` (its index) when it has none.
    pub name: String,
    /// The channels it plays; its duration is the last key time over all of them.
    pub channels: Vec<Channel>,
}

impl Animation {
    /// The last key time over all channels.
    pub fn duration(&self) -> f32 {
        self.channels.iter().filter_map(|c| c.sampler.times.last().copied()).fold(0.0, f32::max)
    }
}

impl Sampler {
    /// Checks the key layout; `width` floats per value.
    pub fn validate(&self, width: usize) -> Result<(), String> {
        if self.times.is_empty() {
            return Err("the sampler has no keys".into());
        }
        if self.times.iter().any(|t| !t.is_finite()) || self.times.windows(2).any(|w| w[1] <= w[0]) {
            return Err("the sampler's input times are not strictly increasing".into());
        }
        let per_key = if self.interpolation == Interpolation::CubicSpline { 3 * width } else { width };
        if self.values.len() != self.times.len() * per_key {
            return Err(format!(
                "the sampler has {} output values for {} keys (expected {})",
                self.values.len(),
                self.times.len(),
                self.times.len() * per_key
            ));
        }
        Ok(())
    }

    /// Floats per key value (the weight count for Weights channels).
    pub fn width(&self) -> usize {
        let per_key = self.values.len() / self.times.len().max(1);
        if self.interpolation == Interpolation::CubicSpline {
            per_key / 3
        } else {
            per_key
        }
    }

    /// A translation, rotation (xyzw) or scale at time `t`.
    pub fn sample(&self, t: f32, property: Property) -> Vec4 {
        let v = self.sample_n(t, property == Property::Rotation);
        Vec4::new(v[0], v[1], v[2], v.get(3).copied().unwrap_or(0.0))
    }

    /// The `width()` values at time `t`; `rotation` selects slerp and normalisation.
    pub fn sample_n(&self, t: f32, rotation: bool) -> Vec<f32> {
        let width = self.width();
        let cubic = self.interpolation == Interpolation::CubicSpline;
        let stride = if cubic { 3 * width } else { width };
        // Key values; for CUBICSPLINE the value sits between the in- and out-tangent.
        let part = |k: usize, offset: usize| &self.values[k * stride + offset..k * stride + offset + width];
        let value = |k: usize| part(k, if cubic { width } else { 0 }).to_vec();
        let last = self.times.len() - 1;
        if t <= self.times[0] {
            return value(0);
        }
        if t >= self.times[last] {
            return value(last);
        }
        let k = self.times.partition_point(|&key| key <= t) - 1;
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let dt = t1 - t0;
        let s = (t - t0) / dt;
        match self.interpolation {
            Interpolation::Step => value(k),
            Interpolation::Linear if rotation => {
                let (a, b) = (Quat::from_slice(part(k, 0)), Quat::from_slice(part(k + 1, 0)));
                a.slerp(b, s).to_array().to_vec()
            }
            Interpolation::Linear => part(k, 0).iter().zip(part(k + 1, 0)).map(|(a, b)| a + (b - a) * s).collect(),
            Interpolation::CubicSpline => {
                let (p0, m0) = (part(k, width), part(k, 2 * width));
                let (p1, m1) = (part(k + 1, width), part(k + 1, 0));
                let (s2, s3) = (s * s, s * s * s);
                let mut p: Vec<f32> = (0..width)
                    .map(|i| {
                        (2.0 * s3 - 3.0 * s2 + 1.0) * p0[i]
                            + (s3 - 2.0 * s2 + s) * dt * m0[i]
                            + (-2.0 * s3 + 3.0 * s2) * p1[i]
                            + (s3 - s2) * dt * m1[i]
                    })
                    .collect();
                if rotation {
                    let len = p.iter().map(|x| x * x).sum::<f32>().sqrt();
                    if len > 0.0 {
                        p.iter_mut().for_each(|x| *x /= len);
                    }
                }
                p
            }
        }
    }
}

/// A node's rest transform: TRS (animatable) or a fixed matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LocalTransform {
    /// Translation, rotation and scale, composed as T · R · S (glTF 2.0 §3.5.3); animation channels drive these.
    Trs {
        /// Translation in the parent's space.
        translation: Vec3,
        /// Rotation, a unit quaternion.
        rotation: Quat,
        /// Per-axis scale, applied first.
        scale: Vec3,
    },
    /// A fixed local-to-parent matrix (glTF `node.matrix`); glTF forbids animating such nodes.
    Matrix(Mat4),
}

impl LocalTransform {
    /// The local-to-parent matrix: T · R · S for TRS (glTF 2.0 §3.5.3), or the fixed matrix.
    pub fn matrix(&self) -> Mat4 {
        match *self {
            LocalTransform::Trs { translation, rotation, scale } => {
                Mat4::from_scale_rotation_translation(scale, rotation, translation)
            }
            LocalTransform::Matrix(m) => m,
        }
    }
}

/// One glTF node of the rig: its parent and its rest transform.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// The parent: index into `Rig::nodes`; `None` for a root or a node outside the imported scene.
    pub parent: Option<usize>,
    /// Rest transform relative to the parent; animation channels override its TRS parts.
    pub local: LocalTransform,
}

/// A glTF skin: joint nodes and their inverse bind matrices.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Skin {
    /// Joint nodes as indices into `Rig::nodes`; a vertex's joint indices index this list (glTF 2.0 §3.7.3).
    pub joints: Vec<usize>,
    /// Per joint, its inverse bind matrix (mesh space to the joint's space at bind time); identity when absent.
    pub inverse_bind: Vec<Mat4>,
}

/// The scene's node hierarchy (glTF node indices) and, per `Scene::instances` entry, the node
/// that places it, its skin and its default morph weights. Empty for scenes built in code.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Rig {
    /// Every node of the document, indexed by glTF node index.
    pub nodes: Vec<Node>,
    /// Parents before children: the order in which world transforms are computed.
    pub order: Vec<usize>,
    /// Per `Scene::instances` entry, the node that places it (index into `nodes`).
    pub instance_nodes: Vec<usize>,
    /// Per `Scene::instances` entry, its skin (index into `skins`); `None` when it is not skinned.
    pub instance_skins: Vec<Option<usize>>,
    /// node.weights, else mesh.weights, else zeros (glTF 2.0 §3.7.2.2).
    pub instance_weights: Vec<Vec<f32>>,
    /// The document's skins, indexed by glTF skin index.
    pub skins: Vec<Skin>,
}

/// Everything a pose changes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pose {
    /// Per instance: its world transform (identity for skinned instances, whose node
    /// transform glTF ignores: the joints place them).
    pub transforms: Vec<Mat4>,
    /// Per skin: joint matrices, world(joint) × inverse bind.
    pub joint_matrices: Vec<Vec<Mat4>>,
    /// Per instance: morph weights.
    pub weights: Vec<Vec<f32>>,
}

impl Rig {
    /// World transforms of every node with `animation` applied at `time` seconds.
    pub fn world_transforms(&self, animation: Option<(&Animation, f32)>) -> Vec<Mat4> {
        let mut locals: Vec<LocalTransform> = self.nodes.iter().map(|n| n.local).collect();
        if let Some((animation, time)) = animation {
            for channel in animation.channels.iter().filter(|c| c.property != Property::Weights) {
                let Some(LocalTransform::Trs { translation, rotation, scale }) = locals.get_mut(channel.node) else {
                    continue; // matrix nodes are not animatable (glTF 2.0 §3.11); checked at import
                };
                let v = channel.sampler.sample(time, channel.property);
                match channel.property {
                    Property::Translation => *translation = v.truncate(),
                    Property::Rotation => *rotation = Quat::from_vec4(v).normalize(),
                    Property::Scale => *scale = v.truncate(),
                    Property::Weights => {} // filtered out above; `pose` applies them
                }
            }
        }
        let mut world = vec![Mat4::IDENTITY; self.nodes.len()];
        for &i in &self.order {
            let parent = self.nodes[i].parent.map_or(Mat4::IDENTITY, |p| world[p]);
            world[i] = parent * locals[i].matrix();
        }
        world
    }

    /// The full pose: instance transforms, joint matrices and morph weights.
    pub fn pose(&self, animation: Option<(&Animation, f32)>) -> Pose {
        let world = self.world_transforms(animation);
        let skinned = |i: usize| self.instance_skins.get(i).copied().flatten().is_some();
        let transforms = self
            .instance_nodes
            .iter()
            .enumerate()
            .map(|(i, &n)| if skinned(i) { Mat4::IDENTITY } else { world[n] })
            .collect();
        let joint_matrices = self
            .skins
            .iter()
            .map(|skin| {
                skin.joints
                    .iter()
                    .enumerate()
                    .map(|(j, &node)| {
                        world.get(node).copied().unwrap_or(Mat4::IDENTITY)
                            * skin.inverse_bind.get(j).copied().unwrap_or(Mat4::IDENTITY)
                    })
                    .collect()
            })
            .collect();
        let mut weights = self.instance_weights.clone();
        if let Some((animation, time)) = animation {
            for channel in animation.channels.iter().filter(|c| c.property == Property::Weights) {
                let values = channel.sampler.sample_n(time, false);
                for (i, &node) in self.instance_nodes.iter().enumerate() {
                    if node == channel.node {
                        for (w, v) in weights[i].iter_mut().zip(&values) {
                            *w = *v;
                        }
                    }
                }
            }
        }
        Pose { transforms, joint_matrices, weights }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sampler(interpolation: Interpolation, times: &[f32], values: &[f32]) -> Sampler {
        Sampler { interpolation, times: times.to_vec(), values: values.to_vec() }
    }

    #[test]
    fn clamps_and_steps() {
        let s = sampler(Interpolation::Step, &[1.0, 2.0], &[1.0, 1.0, 1.0, 3.0, 3.0, 3.0]);
        assert_eq!(s.sample(0.0, Property::Scale).x, 1.0);
        assert_eq!(s.sample(1.99, Property::Scale).x, 1.0);
        assert_eq!(s.sample(2.0, Property::Scale).x, 3.0);
        assert_eq!(s.sample(9.0, Property::Scale).x, 3.0);
    }

    #[test]
    fn rejects_bad_keys() {
        assert!(sampler(Interpolation::Linear, &[0.0, 0.0], &[0.0; 6]).validate(3).is_err());
        assert!(sampler(Interpolation::Linear, &[0.0, 1.0], &[0.0; 5]).validate(3).is_err());
        assert!(sampler(Interpolation::CubicSpline, &[0.0, 1.0], &[0.0; 18]).validate(3).is_ok());
    }

    #[test]
    fn children_follow_animated_parents() {
        let trs = LocalTransform::Trs { translation: Vec3::X, rotation: Quat::IDENTITY, scale: Vec3::ONE };
        let rig = Rig {
            nodes: vec![Node { parent: None, local: trs }, Node { parent: Some(0), local: trs }],
            order: vec![0, 1],
            instance_nodes: vec![1],
            ..Default::default()
        };
        let animation = Animation {
            name: "move".into(),
            channels: vec![Channel {
                node: 0,
                property: Property::Translation,
                sampler: sampler(Interpolation::Linear, &[0.0, 1.0], &[0.0, 0.0, 0.0, 0.0, 2.0, 0.0]),
            }],
        };
        let at_half = rig.pose(Some((&animation, 0.5))).transforms[0];
        assert!(at_half.transform_point3(Vec3::ZERO).abs_diff_eq(Vec3::new(1.0, 1.0, 0.0), 1e-6));
        assert_eq!(rig.pose(None).transforms[0].transform_point3(Vec3::ZERO), Vec3::new(2.0, 0.0, 0.0));
    }
}
