//! Image-based lighting bakes (compute pipelines only). Issue #4 in progress: the split-sum
//! BRDF LUT is here; environment cubes, irradiance and prefiltering follow.

pub mod brdf_lut;
