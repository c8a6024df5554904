//! Decoding the document's images (PNG 8/16-bit, JPEG) in parallel. A missing or broken image
//! becomes a warning and `None`; materials then use a neutral fallback texture.

use super::container::{image_bytes, Container};
use super::ImageOptions;
use crate::scene::image_cache::ImageCache;
use crate::scene::texture::{Image, ImageData};

fn decode(bytes: &[u8], name: &str) -> Result<Image, String> {
    if let Some(image) = decode_jpeg_rgba(bytes, name) {
        return Ok(image);
    }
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

/// A colour JPEG decoded straight to RGBA8. Through the image crate it decodes to RGB and is
/// then copied into a second, RGBA buffer: for DamagedHelmet's five 2048² JPEGs that is 80 MiB
/// more memory touched and one more pass over it. `None` for anything else (grey or CMYK
/// JPEGs, other formats, anything this path fails on), which the general path then decodes or
/// reports.
fn decode_jpeg_rgba(bytes: &[u8], name: &str) -> Option<Image> {
    use zune_core::bytestream::ZCursor;
    use zune_core::colorspace::ColorSpace;
    use zune_core::options::DecoderOptions;
    if !bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
        return None;
    }
    let options = DecoderOptions::default()
        .set_max_width(usize::MAX)
        .set_max_height(usize::MAX)
        .jpeg_set_out_colorspace(ColorSpace::RGBA);
    let mut decoder = zune_jpeg::JpegDecoder::new_with_options(ZCursor::new(bytes), options);
    super::guard::catch(|| decoder.decode_headers()).ok()?.ok()?;
    if !matches!(decoder.input_colorspace(), Some(ColorSpace::YCbCr | ColorSpace::RGB)) {
        return None;
    }
    let pixels = super::guard::catch(|| decoder.decode()).ok()?.ok()?;
    let (width, height) = decoder.dimensions()?;
    if width == 0 || height == 0 || pixels.len() != width * height * 4 {
        return None;
    }
    Some(Image { name: name.to_string(), width: width as u32, height: height as u32, data: ImageData::Rgba8(pixels) })
}

/// An image from `cache` when it holds it, else decoded (and stored there).
fn decode_cached(bytes: &[u8], name: &str, cache: Option<&ImageCache>) -> Result<Image, String> {
    let Some(cache) = cache else { return decode(bytes, name) };
    let key = ImageCache::key(bytes);
    if let Some(image) = cache.read(key, name) {
        log::debug!("image '{name}' read from the image cache");
        return Ok(image);
    }
    let image = decode(bytes, name)?;
    cache.write(key, &image);
    Ok(image)
}

/// Puts the calling thread, a decoder of its own, at the lowest CPU priority (nice 19; on Linux
/// a thread's own).
fn lowest_priority() {
    #[cfg(target_os = "linux")]
    // SAFETY: setpriority only reads its arguments; PRIO_PROCESS with id 0 is the calling thread.
    unsafe {
        libc::setpriority(libc::PRIO_PROCESS, 0, 19);
    }
}

/// Decodes every image, or reads it from the options' cache; index i of the result is glTF
/// image i.
pub fn decode_all(container: &Container, options: ImageOptions<'_>, warnings: &mut Vec<String>) -> Vec<Option<Image>> {
    let cache = options.cache;
    let images: Vec<gltf::Image<'_>> = container.document.images().collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(images.len().max(1));
    let mut results: Vec<Option<Result<Image, String>>> = (0..images.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let chunk = images.len().div_ceil(threads).max(1);
        let handles: Vec<_> = images
            .chunks(chunk)
            .map(|batch| {
                scope.spawn(move || {
                    if options.low_priority {
                        lowest_priority();
                    }
                    batch
                        .iter()
                        .map(|image| {
                            let name = image.name().map_or_else(|| format!("image {}", image.index()), str::to_string);
                            super::guard::catch(|| image_bytes(image, container))
                                .unwrap_or_else(|panic| Err(format!("its source is invalid ({panic})")))
                                .and_then(|bytes| decode_cached(&bytes, &name, cache))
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

#[cfg(test)]
mod tests {
    use super::{decode, decode_jpeg_rgba};
    use crate::scene::texture::ImageData;

    fn rgba(data: &ImageData) -> &[u8] {
        match data {
            ImageData::Rgba8(bytes) => bytes,
            ImageData::Rgba16(_) => panic!("a JPEG decodes to 8 bits"),
        }
    }

    #[test]
    fn a_colour_jpeg_decodes_to_the_image_crates_texels() {
        let path =
            concat!(env!("CARGO_MANIFEST_DIR"), "/assets/models/LightsPunctualLamp/glTF/material0_basecolor.jpeg");
        let bytes = std::fs::read(path).expect("the sample JPEG");
        let fast = decode_jpeg_rgba(&bytes, "base colour").expect("a colour JPEG takes the direct path");
        let general = image::load_from_memory(&bytes).expect("image decodes it").into_rgba8();
        assert_eq!((fast.width, fast.height), general.dimensions());
        assert!(rgba(&fast.data) == general.as_raw().as_slice(), "the direct path's texels differ");
    }

    #[test]
    fn a_grey_jpeg_takes_the_general_path() {
        let mut bytes = Vec::new();
        let grey = image::GrayImage::from_fn(16, 8, |x, y| image::Luma([(x * 16 + y) as u8]));
        grey.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Jpeg).expect("encode");
        assert!(decode_jpeg_rgba(&bytes, "grey").is_none());
        let image = decode(&bytes, "grey").expect("the general path decodes it");
        assert_eq!((image.width, image.height, rgba(&image.data).len()), (16, 8, 16 * 8 * 4));
    }
}
