//! Level 0 streamed through two staging chunks (`gpu::stream_upload`): every texel lands where
//! it belongs, whatever the chunk size, and the blitted mip chain is the one a whole-image
//! upload makes. Buffers: a large one streamed in whole records, and many small ones that
//! overflow the uploader's staging budget, hold every byte they were given. Images whose texel data does not match their size, or that have none, are
//! refused by name.

mod common;

use glint::gpu::stream_upload::{stream_base_level, ThenLevels};
use glint::gpu::upload::{read_back_buffer, read_back_subresource, Uploader};
use glint::gpu::{vk, Access, Buffer, Image, ImageDesc};
use glint::scene::texture::{ImageData, SamplerInfo};
use glint::scene::Image as SceneImage;
use glint::{ColorSpace, Renderer};

/// Distinct bytes for every texel and channel (a row or chunk out of place changes them).
fn pattern(len: usize, seed: u64) -> Vec<u8> {
    let mut rng = common::Rng::new(seed);
    (0..len).map(|_| (rng.next_f64() * 256.0) as u8).collect()
}

fn streamed(
    device: &std::sync::Arc<glint::gpu::Device>,
    desc: ImageDesc,
    texels: &[u8],
    chunk: usize,
    then: ThenLevels,
) -> Image {
    let image = Image::new(device, desc, "streamed").expect("image");
    let row = texels.len() / desc.extent.height as usize;
    let mut write = |first_row: u32, out: &mut [u8]| {
        let start = first_row as usize * row;
        out.copy_from_slice(&texels[start..start + out.len()]);
    };
    stream_base_level(device, &image, chunk, &mut write, then, "streamed").expect("streamed upload");
    image
}

#[test]
fn every_row_lands_in_place_for_any_chunk_size() {
    let device = common::gpu();
    let usage = vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST | vk::ImageUsageFlags::TRANSFER_SRC;
    // (width, height, format, bytes per texel, chunk bytes): many chunks with a short last one,
    // chunks smaller than a row (one row each), and one chunk for the whole image.
    let cases = [
        (300, 157, vk::Format::R8G8B8A8_UNORM, 4, 4096),
        (37, 29, vk::Format::R8_UNORM, 1, 100),
        (64, 9, vk::Format::R8G8_UNORM, 2, 1),
        (16, 16, vk::Format::R8G8B8A8_SRGB, 4, 1 << 20),
    ];
    for (i, &(width, height, format, texel, chunk)) in cases.iter().enumerate() {
        let texels = pattern(width as usize * height as usize * texel, i as u64 + 1);
        let desc = ImageDesc::d2(width, height, format).usage(usage);
        let image = streamed(&device, desc, &texels, chunk, ThenLevels::Level0(Access::FRAGMENT_SAMPLED));
        let back = read_back_subresource(&device, &image, 0, 0, Access::FRAGMENT_SAMPLED).expect("read back");
        assert!(
            back == texels,
            "{width}x{height} {format:?} in chunks of {chunk} bytes: level 0 differs from its source"
        );
    }
    common::assert_validation_clean(&device);
}

#[test]
fn a_streamed_image_gets_the_mip_chain_of_a_whole_upload() {
    let device = common::gpu();
    let usage = vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST | vk::ImageUsageFlags::TRANSFER_SRC;
    let desc = ImageDesc::d2(64, 48, vk::Format::R8G8B8A8_UNORM).usage(usage).full_mips();
    let texels = pattern(64 * 48 * 4, 7);
    // 5 rows a chunk: ten chunks, the last of three rows.
    let image = streamed(&device, desc, &texels, 5 * 64 * 4, ThenLevels::BlitMips(Access::FRAGMENT_SAMPLED));
    let whole = Image::new(&device, desc, "whole").expect("image");
    let mut uploader = Uploader::new(&device);
    uploader.image(&whole, &texels, Access::FRAGMENT_SAMPLED, "whole").expect("stage");
    uploader.finish().expect("whole upload");
    assert_eq!(desc.mip_levels, 7);
    for level in 0..desc.mip_levels {
        let a = read_back_subresource(&device, &image, 0, level, Access::FRAGMENT_SAMPLED).expect("read back");
        let b = read_back_subresource(&device, &whole, 0, level, Access::FRAGMENT_SAMPLED).expect("read back");
        assert!(a == b, "mip level {level} differs between the streamed and the whole upload");
        if level == 0 {
            assert!(a == texels, "level 0 differs from its source");
        }
    }
    common::assert_validation_clean(&device);
}

#[test]
fn a_texture_whose_texels_do_not_fit_its_size_is_refused_by_name() {
    let device = common::gpu();
    let renderer = Renderer::new(&device).expect("renderer");
    let mut live = renderer.create_scene().expect("empty scene");
    let short =
        SceneImage { name: "short.png".into(), width: 8, height: 8, data: ImageData::Rgba8(vec![0; 8 * 7 * 4]) };
    let Err(error) = live.add_texture(&short, SamplerInfo::default(), ColorSpace::Srgb) else {
        panic!("an 8x8 image with 7 rows of texels was uploaded");
    };
    let message = error.to_string();
    assert!(message.contains("short.png") && message.contains("8x8"), "{message}");
    let empty = SceneImage { name: "empty.png".into(), width: 0, height: 4, data: ImageData::Rgba8(Vec::new()) };
    let Err(error) = live.add_texture(&empty, SamplerInfo::default(), ColorSpace::Linear) else {
        panic!("a 0x4 image was uploaded");
    };
    assert!(error.to_string().contains("empty.png"), "{error}");
    common::assert_validation_clean(&device);
}

#[test]
fn buffers_hold_what_they_were_given_streamed_or_batched() {
    let device = common::gpu();
    let usage = vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::TRANSFER_SRC;
    let mut uploader = Uploader::new(&device);
    // 5 MiB + 80 bytes of 80-byte records, written by offset: streamed (from 4 MiB), in chunks
    // of whole records, the last one short.
    let records = (5 << 20) / 80 + 1;
    let large = pattern(records * 80, 11);
    let mut offsets = Vec::new();
    let mut write = |offset: usize, out: &mut [u8]| {
        offsets.push((offset, out.len()));
        out.copy_from_slice(&large[offset..offset + out.len()]);
    };
    let streamed = uploader.buffer_from(usage, (large.len(), 80), &mut write, "large").expect("large buffer");
    assert!(offsets.len() > 1, "a 5 MiB buffer is written in more than one chunk");
    assert!(offsets.iter().all(|&(o, len)| o % 80 == 0 && len % 80 == 0), "chunks of whole records: {offsets:?}");
    // Twelve 2 MiB buffers: more than the uploader stages before it submits early.
    let small: Vec<Vec<u8>> = (0..12).map(|i| pattern(2 << 20, 100 + i)).collect();
    let batched: Vec<Buffer> = small
        .iter()
        .enumerate()
        .map(|(i, bytes)| uploader.buffer(usage, bytes, &format!("small {i}")).expect("small buffer"))
        .collect();
    uploader.finish().expect("upload");
    assert!(
        read_back_buffer(&device, &streamed).expect("read back") == large,
        "the streamed buffer differs from its bytes"
    );
    for (i, (buffer, bytes)) in batched.iter().zip(&small).enumerate() {
        assert!(
            read_back_buffer(&device, buffer).expect("read back") == *bytes,
            "batched buffer {i} differs from its bytes"
        );
    }
    common::assert_validation_clean(&device);
}
