//! Decoding the document's images (PNG 8/16-bit, JPEG) in parallel. A missing or broken image
//! becomes a warning and `None`; materials then use a neutral fallback texture.

use super::container::{image_bytes, Container};
use crate::scene::texture::{Image, ImageData};

fn decode(bytes: &[u8], name: &str) -> Result<Image, String> {
    let decoded = super::guard::catch(|| image::load_from_memory(bytes))
        .map_err(|panic| format!("the image decoder failed ({panic})"))?
        .map_err(|e| e.to_string())?;
    let (width, height) = (decoded.width(), decoded.height());
    if width == 0 || height == 0 {
        return Err("it has zero size".into());
    }
    let data = match decoded {
        image::DynamicImage::ImageLuma16(_)
        | image::DynamicImage::ImageLumaA16(_)
        | image::DynamicImage::ImageRgb16(_)
        | image::DynamicImage::ImageRgba16(_) => ImageData::Rgba16(decoded.into_rgba16().into_raw()),
        other => ImageData::Rgba8(other.into_rgba8().into_raw()),
    };
    Ok(Image { name: name.to_string(), width, height, data })
}

/// Decodes every image; index i of the result is glTF image i.
pub fn decode_all(container: &Container, warnings: &mut Vec<String>) -> Vec<Option<Image>> {
    let images: Vec<gltf::Image<'_>> = container.document.images().collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(images.len().max(1));
    let mut results: Vec<Option<Result<Image, String>>> = (0..images.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let chunk = images.len().div_ceil(threads).max(1);
        let handles: Vec<_> = images
            .chunks(chunk)
            .map(|batch| {
                scope.spawn(move || {
                    batch
                        .iter()
                        .map(|image| {
                            let name = image.name().map_or_else(|| format!("image {}", image.index()), str::to_string);
                            super::guard::catch(|| image_bytes(image, container))
                                .unwrap_or_else(|panic| Err(format!("its source is invalid ({panic})")))
                                .and_then(|bytes| decode(&bytes, &name))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let mut i = 0;
        for handle in handles {
            let batch = handle.join().unwrap_or_else(|_| vec![Err("the image decoder thread failed".to_string())]);
            for result in batch {
                if i < results.len() {
                    results[i] = Some(result);
                }
                i += 1;
            }
        }
    });
    results
        .into_iter()
        .enumerate()
        .map(|(i, result)| match result.unwrap_or_else(|| Err("it was not decoded".into())) {
            Ok(image) => Some(image),
            Err(e) => {
                warnings.push(format!("image {i}: {e}; using a neutral fallback texture"));
                None
            }
        })
        .collect()
}
