//! Image-based lighting bakes (compute pipelines only). Issue #4 in progress: the split-sum
//! BRDF LUT and the environment cube are here; irradiance and prefiltering follow.

mod bake_pass;
pub mod brdf_lut;
pub mod cubemap;
pub mod irradiance;
pub mod prefilter;
