//! The SPIR-V build.rs compiled from `shaders/`, embedded in the binary.

use crate::gpu::ShaderSource;

mod spirv {
    include!(concat!(env!("OUT_DIR"), "/shaders.rs"));
}

pub const PBR_FORWARD_VERT: ShaderSource = ShaderSource { name: "pbr_forward.vert", spirv: spirv::PBR_FORWARD_VERT };
pub const PBR_FORWARD_FRAG: ShaderSource = ShaderSource { name: "pbr_forward.frag", spirv: spirv::PBR_FORWARD_FRAG };
pub const FULLSCREEN_VERT: ShaderSource = ShaderSource { name: "fullscreen.vert", spirv: spirv::FULLSCREEN_VERT };
pub const TONEMAP_FRAG: ShaderSource = ShaderSource { name: "tonemap.frag", spirv: spirv::TONEMAP_FRAG };

pub const MIPGEN_RGBA8_COMP: ShaderSource = ShaderSource { name: "mipgen_rgba8.comp", spirv: spirv::MIPGEN_RGBA8_COMP };
pub const MIPGEN_RG8_COMP: ShaderSource = ShaderSource { name: "mipgen_rg8.comp", spirv: spirv::MIPGEN_RG8_COMP };
pub const MIPGEN_R8_COMP: ShaderSource = ShaderSource { name: "mipgen_r8.comp", spirv: spirv::MIPGEN_R8_COMP };

pub const BRDF_LUT_COMP: ShaderSource = ShaderSource { name: "ibl/brdf_lut.comp", spirv: spirv::IBL__BRDF_LUT_COMP };

pub const EQUIRECT_TO_CUBE_COMP: ShaderSource =
    ShaderSource { name: "ibl/equirect_to_cube.comp", spirv: spirv::IBL__EQUIRECT_TO_CUBE_COMP };
pub const CUBE_DOWNSAMPLE_COMP: ShaderSource =
    ShaderSource { name: "ibl/cube_downsample.comp", spirv: spirv::IBL__CUBE_DOWNSAMPLE_COMP };

pub const QUADRATURE_TABLE_COMP: ShaderSource =
    ShaderSource { name: "ibl/quadrature_table.comp", spirv: spirv::IBL__QUADRATURE_TABLE_COMP };
pub const IRRADIANCE_COMP: ShaderSource =
    ShaderSource { name: "ibl/irradiance.comp", spirv: spirv::IBL__IRRADIANCE_COMP };

pub const SHEEN_LUT_COMP: ShaderSource = ShaderSource { name: "ibl/sheen_lut.comp", spirv: spirv::IBL__SHEEN_LUT_COMP };
pub const PREFILTER_COMP: ShaderSource = ShaderSource { name: "ibl/prefilter.comp", spirv: spirv::IBL__PREFILTER_COMP };
pub const PREFILTER_QUADRATURE_COMP: ShaderSource =
    ShaderSource { name: "ibl/prefilter_quadrature.comp", spirv: spirv::IBL__PREFILTER_QUADRATURE_COMP };

pub const DEFORM_COMP: ShaderSource = ShaderSource { name: "deform.comp", spirv: spirv::DEFORM_COMP };

pub const SHADOW_VERT: ShaderSource = ShaderSource { name: "shadow.vert", spirv: spirv::SHADOW_VERT };
pub const SHADOW_FRAG: ShaderSource = ShaderSource { name: "shadow.frag", spirv: spirv::SHADOW_FRAG };

pub const DEPTH_PREPASS_VERT: ShaderSource =
    ShaderSource { name: "depth_prepass.vert", spirv: spirv::DEPTH_PREPASS_VERT };
pub const GTAO_FRAG: ShaderSource = ShaderSource { name: "gtao.frag", spirv: spirv::GTAO_FRAG };
pub const GTAO_DEPTH_FRAG: ShaderSource = ShaderSource { name: "gtao_depth.frag", spirv: spirv::GTAO_DEPTH_FRAG };
pub const GTAO_DENOISE_FRAG: ShaderSource = ShaderSource { name: "gtao_denoise.frag", spirv: spirv::GTAO_DENOISE_FRAG };

pub const GROUND_FRAG: ShaderSource = ShaderSource { name: "ground.frag", spirv: spirv::GROUND_FRAG };

pub const SKYBOX_VERT: ShaderSource = ShaderSource { name: "skybox.vert", spirv: spirv::SKYBOX_VERT };
pub const SKYBOX_FRAG: ShaderSource = ShaderSource { name: "skybox.frag", spirv: spirv::SKYBOX_FRAG };

/// Every embedded shader, for tests that reflect over them.
pub const ALL: &[ShaderSource] = &[
    PBR_FORWARD_VERT,
    PBR_FORWARD_FRAG,
    FULLSCREEN_VERT,
    TONEMAP_FRAG,
    MIPGEN_RGBA8_COMP,
    BRDF_LUT_COMP,
    EQUIRECT_TO_CUBE_COMP,
    CUBE_DOWNSAMPLE_COMP,
    QUADRATURE_TABLE_COMP,
    IRRADIANCE_COMP,
    PREFILTER_COMP,
    PREFILTER_QUADRATURE_COMP,
    SKYBOX_VERT,
    SKYBOX_FRAG,
    DEFORM_COMP,
    SHADOW_VERT,
    SHADOW_FRAG,
    GROUND_FRAG,
    DEPTH_PREPASS_VERT,
    GTAO_FRAG,
    GTAO_DEPTH_FRAG,
    GTAO_DENOISE_FRAG,
];
