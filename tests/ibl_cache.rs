//! The IBL bake cache: a second load performs no bake and yields the same texels; a corrupt
//! entry is detected by its checksum and rebaked (and rewritten), never trusted.

mod common;

use glint::gpu::upload::read_back_subresource;
use glint::gpu::Access;
use glint::render::ibl::cache;
use glint::scene::environment::EnvironmentImage;
use glint::Environment;

#[test]
fn second_run_reads_the_cache_and_corruption_forces_a_rebake() {
    let device = common::gpu();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("ibl-cache");
    let _ = std::fs::remove_dir_all(&dir);
    let image = EnvironmentImage::studio(256);

    let (first, cached) = Environment::load_or_bake(&device, &image, Some(&dir)).expect("bake");
    assert!(!cached, "an empty cache cannot serve the set");
    let key = cache::key(&image);
    for name in ["irradiance", "prefiltered", "sheen"] {
        assert!(cache::path(&dir, key, name).exists(), "{name} was not written");
    }
    // The BRDF LUTs depend on no environment: the build ships them, the cache holds none.
    for name in ["lut-khronos", "lut-seed"] {
        assert!(!cache::path(&dir, key, name).exists(), "{name} was written to the cache");
    }
    let (second, cached) = Environment::load_or_bake(&device, &image, Some(&dir)).expect("load");
    assert!(cached, "the second run must not bake");
    for level in [0, 3, 8] {
        for face in [0, 5] {
            let a = read_back_subresource(&device, &first.prefiltered, face, level, Access::FRAGMENT_SAMPLED).unwrap();
            let b = read_back_subresource(&device, &second.prefiltered, face, level, Access::FRAGMENT_SAMPLED).unwrap();
            assert_eq!(a, b, "prefiltered level {level} face {face} differs after the round trip");
        }
    }

    // Flip one payload byte: the checksum catches it, the set is rebaked and rewritten.
    let file = cache::path(&dir, key, "prefiltered");
    let mut bytes = std::fs::read(&file).unwrap();
    let at = bytes.len() - 100;
    bytes[at] ^= 0x40;
    std::fs::write(&file, &bytes).unwrap();
    let (_, cached) = Environment::load_or_bake(&device, &image, Some(&dir)).expect("rebake");
    assert!(!cached, "a corrupt entry must not be trusted");
    let (_, cached) = Environment::load_or_bake(&device, &image, Some(&dir)).expect("load");
    assert!(cached, "the rewritten entry serves the next run");

    // Another environment has another key.
    assert_ne!(cache::key(&EnvironmentImage::sky(256)), key);
    drop((first, second));
    common::assert_validation_clean(&device);
}
