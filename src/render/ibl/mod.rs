//! Image-based lighting bakes, compute pipelines only: equirect → environment cube (with mips)
//! → diffuse irradiance cube and GGX-prefiltered cube; the split-sum BRDF LUT per variant.
//! `render::Environment` runs them in order and holds the results.

mod bake_pass;
pub mod brdf_lut;
pub mod cache;
pub mod cubemap;
pub mod irradiance;
pub mod prefilter;
mod quadrature_table;
