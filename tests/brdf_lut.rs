//! The GPU split-sum BRDF LUT (visible-normal sampling, 1,024 Hammersley samples per texel) against
//! the f64 oracle (`reference::dfg`, deterministic quadrature): every texel, both variants. The
//! tables the build ships (`assets/luts/`, what an environment's bake uploads) must be this
//! build's bake: a change to the shader or its constants fails here, with the new tables written
//! out to copy over.

mod common;

use glint::reference::dfg::dfg_with;
use glint::render::ibl::brdf_lut;
use glint::shader_interface::BRDF_LUT_SIZE;
use glint::BrdfVariant;

/// Quadrature resolution for the whole-table comparison: (polar midpoints per interval,
/// azimuths). At grazing view (N·V < 0.05) the integrand has a boundary layer of width ≈ N·V
/// where reflected directions meet the horizon, which needs a finer polar grid.
fn table_resolution(n_dot_v: f64) -> (usize, usize) {
    if n_dot_v < 0.05 {
        (128, 128)
    } else {
        (32, 64)
    }
}

#[test]
fn oracle_resolution_is_fine_enough() {
    let mut worst: f64 = 0.0;
    let grazing = 0.5 / BRDF_LUT_SIZE as f64;
    for (nv, r) in [(grazing, 0.86), (grazing, 0.3), (0.02, 0.02), (0.1, 0.5), (0.5, 0.1), (0.9, 0.9), (0.3, 0.99)] {
        for variant in [BrdfVariant::Khronos, BrdfVariant::Seed] {
            let fine = dfg_with(variant, nv, r, (256, 512));
            let coarse = dfg_with(variant, nv, r, table_resolution(nv));
            worst = worst.max((fine.0 - coarse.0).abs()).max((fine.1 - coarse.1).abs());
        }
    }
    println!("table vs fine quadrature: max |Δ| {worst:.2e}");
    assert!(worst < 4e-4, "{worst}");
}

#[test]
fn lut_matches_oracle_over_the_whole_table() {
    let device = common::gpu();
    let n = BRDF_LUT_SIZE as usize;
    for variant in [BrdfVariant::Khronos, BrdfVariant::Seed] {
        let start = std::time::Instant::now();
        let lut = brdf_lut::bake(&device, variant).expect("bake");
        println!("{variant:?}: baked in {:.0} ms", start.elapsed().as_secs_f64() * 1e3);
        let texels = brdf_lut::read_back(&device, &lut).expect("read back");
        check_shipped_table(&device, variant, &lut, &texels);
        let (mut max_a, mut max_b, mut at) = (0.0f64, 0.0f64, (0, 0));
        for j in 0..n {
            let roughness = (j as f64 + 0.5) / n as f64;
            for i in 0..n {
                let n_dot_v = (i as f64 + 0.5) / n as f64;
                let (a, b) = dfg_with(variant, n_dot_v, roughness, table_resolution(n_dot_v));
                let [ga, gb] = texels[j * n + i];
                let (da, db) = ((ga as f64 - a).abs(), (gb as f64 - b).abs());
                if da.max(db) > max_a.max(max_b) {
                    at = (i, j);
                }
                max_a = max_a.max(da);
                max_b = max_b.max(db);
            }
        }
        let spot = |i: usize, j: usize| texels[j * n + i];
        println!(
            "{variant:?}: max |ΔA| {max_a:.2e}, max |ΔB| {max_b:.2e} (worst texel N·V #{}, roughness #{}); \
             spot (N·V, r) = (0.5, 0.5): {:?}, (1, 0): {:?}, (0, 1): {:?}",
            at.0,
            at.1,
            spot(n / 2, n / 2),
            spot(n - 1, 0),
            spot(0, n - 1)
        );
        assert!(max_a <= 2e-3 && max_b <= 2e-3, "{variant:?}: ΔA {max_a}, ΔB {max_b} at {at:?}");
    }
    common::assert_validation_clean(&device);
}

/// The shipped table of `variant` equals the bake `texels` (to 1e-3, for other devices' rounding)
/// and is what `shipped_or_bake` uploads; on a mismatch the bake is written out to replace it.
fn check_shipped_table(
    device: &std::sync::Arc<glint::gpu::Device>,
    variant: BrdfVariant,
    lut: &glint::gpu::Image,
    texels: &[[f32; 2]],
) {
    let ktx =
        glint::scene::ktx2::Ktx2Image::decode(brdf_lut::shipped_ktx2(variant)).expect("the shipped table decodes");
    let shipped: Vec<[f32; 2]> = ktx.levels[0]
        .chunks_exact(4)
        .map(|t| [half::f16::from_le_bytes([t[0], t[1]]).to_f32(), half::f16::from_le_bytes([t[2], t[3]]).to_f32()])
        .collect();
    let worst = shipped
        .iter()
        .zip(texels)
        .map(|(s, b)| (s[0] - b[0]).abs().max((s[1] - b[1]).abs()))
        .fold(if shipped.len() == texels.len() { 0.0 } else { f32::INFINITY }, f32::max);
    println!("{variant:?}: shipped table against this build's bake: max |Δ| {worst:.2e}");
    if worst > 1e-3 {
        let name = if variant == BrdfVariant::Khronos { "lut-khronos" } else { "lut-seed" };
        let file = common::artefact_dir("brdf-lut").join(format!("{name}.ktx2"));
        glint::render::ibl::cache::store(device, lut, glint::gpu::Access::FRAGMENT_SAMPLED, &file).expect("store");
        panic!(
            "{variant:?}: the shipped table differs from this build's bake by {worst:.2e}; if the bake changed \
             on purpose (and matches the oracle below), copy {} to assets/luts/",
            file.display()
        );
    }
    let uploaded = brdf_lut::shipped_or_bake(device, variant).expect("the shipped table uploads");
    let uploaded = brdf_lut::read_back(device, &uploaded).expect("read back");
    assert!(uploaded == shipped, "{variant:?}: the uploaded table is not the shipped one");
}
