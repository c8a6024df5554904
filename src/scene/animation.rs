//! Keyframe animation of node transforms (glTF 2.0 §3.11, interpolation per Appendix C), and
//! the node hierarchy it poses.
//!
//! Sampling clamps before the first and after the last key. LINEAR rotations use spherical
//! linear interpolation along the shorter arc; CUBICSPLINE evaluates the Hermite spline with
//! the tangents scaled by the key interval and normalises rotations afterwards.

use glam::{Mat4, Quat, Vec3, Vec4};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    Step,
    Linear,
    CubicSpline,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Property {
    Translation,
    Rotation,
    Scale,
}

impl Property {
    fn width(self) -> usize {
        match self {
            Property::Rotation => 4,
            _ => 3,
        }
    }
}

/// Key times (seconds, strictly increasing) and values: `width` floats per key, or per
/// (in-tangent, value, out-tangent) triple for CUBICSPLINE.
#[derive(Clone, Debug, PartialEq)]
pub struct Sampler {
    pub interpolation: Interpolation,
    pub times: Vec<f32>,
    pub values: Vec<f32>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    pub node: usize,
    pub property: Property,
    pub sampler: Sampler,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    pub name: String,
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

    /// The value at time `t` (the first `width` components are meaningful).
    pub fn sample(&self, t: f32, property: Property) -> Vec4 {
        let width = property.width();
        let cubic = self.interpolation == Interpolation::CubicSpline;
        let stride = if cubic { 3 * width } else { width };
        // Key values; for CUBICSPLINE the value sits between the in- and out-tangent.
        let value = |k: usize| vec4(&self.values[k * stride + if cubic { width } else { 0 }..], width);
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
            Interpolation::Linear if property == Property::Rotation => {
                let (a, b) = (Quat::from_vec4(value(k)), Quat::from_vec4(value(k + 1)));
                Vec4::from(a.slerp(b, s))
            }
            Interpolation::Linear => value(k).lerp(value(k + 1), s),
            Interpolation::CubicSpline => {
                let out_tangent = vec4(&self.values[k * stride + 2 * width..], width);
                let in_tangent = vec4(&self.values[(k + 1) * stride..], width);
                let (s2, s3) = (s * s, s * s * s);
                let p = (2.0 * s3 - 3.0 * s2 + 1.0) * value(k)
                    + (s3 - 2.0 * s2 + s) * dt * out_tangent
                    + (-2.0 * s3 + 3.0 * s2) * value(k + 1)
                    + (s3 - s2) * dt * in_tangent;
                if property == Property::Rotation {
                    p.normalize_or(Vec4::W)
                } else {
                    p
                }
            }
        }
    }
}

fn vec4(values: &[f32], width: usize) -> Vec4 {
    let mut v = Vec4::ZERO;
    for (i, x) in values.iter().take(width).enumerate() {
        v[i] = *x;
    }
    v
}

/// A node's rest transform: TRS (animatable) or a fixed matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LocalTransform {
    Trs { translation: Vec3, rotation: Quat, scale: Vec3 },
    Matrix(Mat4),
}

impl LocalTransform {
    pub fn matrix(&self) -> Mat4 {
        match *self {
            LocalTransform::Trs { translation, rotation, scale } => {
                Mat4::from_scale_rotation_translation(scale, rotation, translation)
            }
            LocalTransform::Matrix(m) => m,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    pub parent: Option<usize>,
    pub local: LocalTransform,
}

/// The scene's node hierarchy (glTF node indices) and, per `Scene::instances` entry, the node
/// that places it. Empty for scenes built in code.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Rig {
    pub nodes: Vec<Node>,
    /// Parents before children: the order in which world transforms are computed.
    pub order: Vec<usize>,
    pub instance_nodes: Vec<usize>,
}

impl Rig {
    /// World transforms of every node with `animation` applied at `time` seconds.
    pub fn world_transforms(&self, animation: Option<(&Animation, f32)>) -> Vec<Mat4> {
        let mut locals: Vec<LocalTransform> = self.nodes.iter().map(|n| n.local).collect();
        if let Some((animation, time)) = animation {
            for channel in &animation.channels {
                let Some(LocalTransform::Trs { translation, rotation, scale }) = locals.get_mut(channel.node) else {
                    continue; // matrix nodes are not animatable (glTF 2.0 §3.11); checked at import
                };
                let v = channel.sampler.sample(time, channel.property);
                match channel.property {
                    Property::Translation => *translation = v.truncate(),
                    Property::Rotation => *rotation = Quat::from_vec4(v).normalize(),
                    Property::Scale => *scale = v.truncate(),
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

    /// Instance transforms (in `Scene::instances` order) at `time`.
    pub fn instance_transforms(&self, animation: Option<(&Animation, f32)>) -> Vec<Mat4> {
        let world = self.world_transforms(animation);
        self.instance_nodes.iter().map(|&n| world[n]).collect()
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
        };
        let animation = Animation {
            name: "move".into(),
            channels: vec![Channel {
                node: 0,
                property: Property::Translation,
                sampler: sampler(Interpolation::Linear, &[0.0, 1.0], &[0.0, 0.0, 0.0, 0.0, 2.0, 0.0]),
            }],
        };
        let at_half = rig.instance_transforms(Some((&animation, 0.5)))[0];
        assert!(at_half.transform_point3(Vec3::ZERO).abs_diff_eq(Vec3::new(1.0, 1.0, 0.0), 1e-6));
        assert_eq!(rig.instance_transforms(None)[0].transform_point3(Vec3::ZERO), Vec3::new(2.0, 0.0, 0.0));
    }
}
