//! Axis-aligned bounding boxes.

use glam::{Mat4, Vec3};

/// An axis-aligned bounding box; it is empty when any `min` component exceeds `max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The corner with the smallest coordinates.
    pub min: Vec3,
    /// The corner with the largest coordinates.
    pub max: Vec3,
}

impl Aabb {
    /// The box containing nothing (min = +∞, max = −∞): the starting value for `union` and `from_points`.
    pub const EMPTY: Self = Self { min: Vec3::splat(f32::INFINITY), max: Vec3::splat(f32::NEG_INFINITY) };

    /// The smallest box containing every point; `EMPTY` when there are none.
    pub fn from_points(points: impl IntoIterator<Item = Vec3>) -> Self {
        points.into_iter().fold(Self::EMPTY, |b, p| Self { min: b.min.min(p), max: b.max.max(p) })
    }

    /// Whether the box contains no point at all (some `min` component greater than `max`).
    pub fn is_empty(&self) -> bool {
        self.min.cmpgt(self.max).any()
    }

    /// The smallest box containing both boxes.
    pub fn union(&self, other: &Self) -> Self {
        Self { min: self.min.min(other.min), max: self.max.max(other.max) }
    }

    /// The midpoint of `min` and `max` (NaN for an empty box).
    pub fn center(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// The extent along each axis, `max − min` (negative for an empty box).
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }

    /// The box around this box's eight corners after `transform`. For an affine transform
    /// (every glTF node transform) that is the transformed centre ± |M₃ₓ₃| · half extent
    /// (Arvo, "Transforming Axis-Aligned Bounding Boxes", Graphics Gems 1990): a third of the
    /// cost of transforming the corners, which matters when 10,000 instances move per frame.
    pub fn transformed(&self, transform: &Mat4) -> Self {
        if self.is_empty() {
            return *self;
        }
        if transform.row(3) == glam::Vec4::W {
            let center = transform.transform_point3(self.center());
            let half = (self.max - self.min) * 0.5;
            let abs = |v: glam::Vec4| v.truncate().abs();
            let extent =
                abs(transform.x_axis) * half.x + abs(transform.y_axis) * half.y + abs(transform.z_axis) * half.z;
            return Self { min: center - extent, max: center + extent };
        }
        Self::from_points((0..8).map(|i| {
            let corner = Vec3::new(
                if i & 1 == 0 { self.min.x } else { self.max.x },
                if i & 2 == 0 { self.min.y } else { self.max.y },
                if i & 4 == 0 { self.min.z } else { self.max.z },
            );
            transform.transform_point3(corner)
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Quat, Vec4};

    /// The affine shortcut against the eight transformed corners it replaces.
    #[test]
    fn affine_transform_equals_the_box_around_the_transformed_corners() {
        let local = Aabb { min: Vec3::new(-1.0, -0.5, -2.0), max: Vec3::new(3.0, 0.25, 1.0) };
        let corners = |m: &Mat4| {
            Aabb::from_points((0..8).map(|i| {
                let pick = |bit: u32, lo: f32, hi: f32| if i & bit == 0 { lo } else { hi };
                let c = Vec3::new(
                    pick(1, local.min.x, local.max.x),
                    pick(2, local.min.y, local.max.y),
                    pick(4, local.min.z, local.max.z),
                );
                m.transform_point3(c)
            }))
        };
        for k in 0..50 {
            let t = k as f32;
            let m = Mat4::from_scale_rotation_translation(
                Vec3::new(0.5 + t * 0.1, -1.0 + (t * 0.3).sin(), 2.0),
                Quat::from_euler(glam::EulerRot::XYZ, t * 0.7, t * 1.3, t * 0.2),
                Vec3::new(t, -2.0 * t, 5.0),
            );
            let (fast, slow) = (local.transformed(&m), corners(&m));
            let error = (fast.min - slow.min).abs().max_element().max((fast.max - slow.max).abs().max_element());
            assert!(error < 1e-4, "transform {k}: {fast:?} vs {slow:?}");
        }
        // A projective matrix takes the corner path (the shortcut only holds for affine ones).
        let projective =
            Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::new(0.0, 0.0, 1.0, 0.5), Vec4::new(0.0, 0.0, 3.0, 1.0));
        let (fast, slow) = (local.transformed(&projective), corners(&projective));
        assert!((fast.min - slow.min).abs().max_element() < 1e-5 && (fast.max - slow.max).abs().max_element() < 1e-5);
    }
}
