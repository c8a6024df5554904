//! egui's texture changes turned into whole images before they reach the painter.
//!
//! egui sends a partial delta when it adds glyphs to its font atlas. egui-ash-renderer 0.13
//! writes a partial delta after a layout transition from `VK_IMAGE_LAYOUT_UNDEFINED`, and by
//! the Vulkan spec ("Image Layout Transitions") the texture's other texels are then
//! undefined: a GPU that keeps images compressed may drop them, garbling every glyph drawn
//! before. lavapipe keeps them, so nothing shows here. So each partial delta is applied to a CPU
//! copy of its texture, and the painter gets the whole texture, as a new image.

use std::collections::HashMap;
use std::sync::Arc;

use egui::epaint::{ColorImage, ImageData, ImageDelta};
use egui::TextureId;

/// The CPU copy of every egui texture the painter holds.
#[derive(Default)]
pub struct TextureMirror {
    images: HashMap<TextureId, Arc<ColorImage>>,
}

impl TextureMirror {
    /// The whole-texture delta to give the painter for `delta`: `delta` itself when it already
    /// is one, else the copy with the patch applied. `None` for a patch of a texture it never
    /// saw whole, or one that does not fit it (egui never sends either).
    pub fn whole(&mut self, id: TextureId, delta: &ImageDelta) -> Option<ImageDelta> {
        let ImageData::Color(patch) = &delta.image;
        let Some([x, y]) = delta.pos else {
            self.images.insert(id, patch.clone());
            return Some(delta.clone());
        };
        let image = Arc::make_mut(self.images.get_mut(&id)?);
        let [width, height] = image.size;
        let [w, h] = patch.size;
        if x + w > width || y + h > height {
            return None;
        }
        for row in 0..h {
            let to = (y + row) * width + x;
            image.pixels[to..to + w].copy_from_slice(&patch.pixels[row * w..(row + 1) * w]);
        }
        Some(ImageDelta::full(self.images[&id].clone(), delta.options))
    }

    /// egui released the texture.
    pub fn free(&mut self, id: TextureId) {
        self.images.remove(&id);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::{Color32, TextureOptions};

    fn image(size: [usize; 2], pixel: impl Fn(usize) -> Color32) -> Arc<ColorImage> {
        Arc::new(ColorImage::new(size, (0..size[0] * size[1]).map(pixel).collect()))
    }

    #[test]
    fn a_patch_becomes_the_whole_texture_with_the_patch_in_place() {
        let mut mirror = TextureMirror::default();
        let id = TextureId::Managed(0);
        let options = TextureOptions::LINEAR;
        let base = image([4, 3], |i| Color32::from_gray(i as u8));
        let first = mirror.whole(id, &ImageDelta::full(base, options)).expect("a whole texture");
        assert!(first.pos.is_none());

        let patch = image([2, 2], |i| Color32::from_rgb(200, i as u8, 0));
        let whole = mirror.whole(id, &ImageDelta::partial([1, 1], patch, options)).expect("a known texture");
        assert!(whole.pos.is_none(), "the painter gets the whole texture");
        let ImageData::Color(result) = &whole.image;
        assert_eq!(result.size, [4, 3]);
        for (i, &pixel) in result.pixels.iter().enumerate() {
            let (x, y) = (i % 4, i / 4);
            let expected = if (1..3).contains(&x) && (1..3).contains(&y) {
                Color32::from_rgb(200, ((y - 1) * 2 + x - 1) as u8, 0)
            } else {
                Color32::from_gray(i as u8)
            };
            assert_eq!(pixel, expected, "texel ({x}, {y})");
        }
        assert_eq!(whole.options, options);
    }

    #[test]
    fn patches_of_unknown_or_freed_textures_and_out_of_bounds_ones_are_refused() {
        let mut mirror = TextureMirror::default();
        let id = TextureId::Managed(1);
        let options = TextureOptions::NEAREST;
        let patch = image([2, 2], |_| Color32::WHITE);
        assert!(mirror.whole(id, &ImageDelta::partial([0, 0], patch.clone(), options)).is_none());
        let _ = mirror.whole(id, &ImageDelta::full(image([3, 3], |_| Color32::BLACK), options));
        assert!(mirror.whole(id, &ImageDelta::partial([2, 0], patch.clone(), options)).is_none());
        assert!(mirror.whole(id, &ImageDelta::partial([1, 1], patch.clone(), options)).is_some());
        mirror.free(id);
        assert!(mirror.whole(id, &ImageDelta::partial([0, 0], patch, options)).is_none());
    }
}
