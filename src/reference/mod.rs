//! The CPU oracle: an independent f64 implementation of every shading formula, from the same
//! papers as the shaders, and an analytic ray-cast renderer. Builds without `ash`; tests
//! compare GPU output against it.

pub mod ambient_occlusion;
pub mod anisotropy;
pub mod brdf;
pub mod dfg;
pub mod layers;
pub mod lights;
pub mod quadrature;
pub mod raycast;
pub mod shadows;
pub mod skinning;
pub mod tonemap;
pub mod transmission;
