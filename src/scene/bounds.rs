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

    /// The box around this box's eight corners after `transform` (the scene bounds that frame
    /// cameras; see `transformed_affine` for the per-frame culling bounds).
    pub fn transformed(&self, transform: &Mat4) -> Self {
        if self.is_empty() {
            return *self;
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

    /// `transformed` for an affine `transform` (every glTF node transform), as the transformed
    /// centre ± |M₃ₓ₃| · half extent (Arvo, "Transforming Axis-Aligned Bounding Boxes",
    /// Graphics Gems, 1990): no corner loop, for instances moved every frame. Equal to
    /// `transformed` up to rounding, so it is kept out of camera framing, where an ulp moves
    /// pixels.
    pub fn transformed_affine(&self, transform: &Mat4) -> Self {
        if self.is_empty() {
            return *self;
        }
        let center = transform.transform_point3(self.center());
        let half = (self.max - self.min) * 0.5;
        let extent = transform.x_axis.truncate().abs() * half.x
            + transform.y_axis.truncate().abs() * half.y
            + transform.z_axis.truncate().abs() * half.z;
        Self { min: center - extent, max: center + extent }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{EulerRot, Quat};

    #[test]
    fn affine_bounds_equal_the_box_around_the_transformed_corners() {
        let local = Aabb { min: Vec3::new(-1.0, -0.5, -2.0), max: Vec3::new(3.0, 0.25, 1.0) };
        for k in 0..50 {
            let t = k as f32;
            let m = Mat4::from_scale_rotation_translation(
                Vec3::new(0.5 + t * 0.1, -1.0 + (t * 0.3).sin(), 2.0),
                Quat::from_euler(EulerRot::XYZ, t * 0.7, t * 1.3, t * 0.2),
                Vec3::new(t, -2.0 * t, 5.0),
            );
            let (fast, corners) = (local.transformed_affine(&m), local.transformed(&m));
            let error = (fast.min - corners.min).abs().max((fast.max - corners.max).abs()).max_element();
            assert!(error < 1e-4, "transform {k}: {fast:?} vs {corners:?}");
        }
        assert!(Aabb::EMPTY.transformed_affine(&Mat4::IDENTITY).is_empty());
    }
}
