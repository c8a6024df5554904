//! The renderer's intermediate images for one output size: MSAA colour, depth and the
//! resolved HDR image (R16G16B16A16_SFLOAT, radiance × exposure, premultiplied coverage).

use std::sync::Arc;

use ash::vk;

use crate::gpu::{Device, Image, ImageDesc, Result};
use crate::render::passes::ambient_occlusion::AoTargets;

pub const HDR_FORMAT: vk::Format = vk::Format::R16G16B16A16_SFLOAT;
pub const DEPTH_FORMAT: vk::Format = vk::Format::D32_SFLOAT;

pub struct FrameTargets {
    /// Multisampled colour, `None` at one sample per pixel (the pass renders into `hdr`).
    pub msaa_color: Option<Image>,
    pub depth: Image,
    pub hdr: Image,
    /// KHR_materials_transmission: the opaque draws' colour with its mip chain, made the first
    /// time a frame of this size draws a transmissive material.
    pub scene_color: Option<Image>,
    /// The screen-space ambient occlusion's depth pre-pass and visibility, made the first time
    /// a frame of this size computes it.
    pub ambient_occlusion: Option<AoTargets>,
    pub samples: vk::SampleCountFlags,
    /// Output pixels per ambient-occlusion texel along each axis (`SsaoResolution::scale`).
    pub ao_scale: u32,
}

impl FrameTargets {
    pub fn new(
        device: &Arc<Device>,
        extent: vk::Extent2D,
        samples: vk::SampleCountFlags,
        ao_scale: u32,
    ) -> Result<Self> {
        let (w, h) = (extent.width, extent.height);
        let msaa_color = if samples == vk::SampleCountFlags::TYPE_1 {
            None
        } else {
            // Not transient: a pass split for transmission stores and reloads it.
            let desc = ImageDesc::d2(w, h, HDR_FORMAT).samples(samples).usage(vk::ImageUsageFlags::COLOR_ATTACHMENT);
            Some(Image::new(device, desc, "msaa colour")?)
        };
        let depth = Image::new(
            device,
            ImageDesc::d2(w, h, DEPTH_FORMAT).samples(samples).usage(vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT),
            "depth",
        )?;
        let hdr = Image::new(
            device,
            ImageDesc::d2(w, h, HDR_FORMAT).usage(
                vk::ImageUsageFlags::COLOR_ATTACHMENT
                    | vk::ImageUsageFlags::SAMPLED
                    | vk::ImageUsageFlags::TRANSFER_SRC,
            ),
            "hdr resolve",
        )?;
        Ok(Self { msaa_color, depth, hdr, scene_color: None, ambient_occlusion: None, samples, ao_scale })
    }

    /// The scene colour image (HDR_FORMAT, full mips, sampled and blitted), created on first use.
    pub fn ensure_scene_color(&mut self, device: &Arc<Device>) -> Result<&Image> {
        if self.scene_color.is_none() {
            let extent = self.hdr.extent();
            let desc = ImageDesc::d2(extent.width, extent.height, HDR_FORMAT).full_mips().usage(
                vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_SRC | vk::ImageUsageFlags::TRANSFER_DST,
            );
            self.scene_color = Some(Image::new(device, desc, "scene colour")?);
        }
        Ok(self.scene_color.as_ref().expect("created above"))
    }

    /// The ambient-occlusion images, created on first use.
    pub fn ensure_ambient_occlusion(&mut self, device: &Arc<Device>) -> Result<&AoTargets> {
        if self.ambient_occlusion.is_none() {
            self.ambient_occlusion = Some(AoTargets::new(device, self.hdr.extent(), self.ao_scale)?);
        }
        Ok(self.ambient_occlusion.as_ref().expect("created above"))
    }

    pub fn matches(&self, extent: vk::Extent2D, samples: vk::SampleCountFlags, ao_scale: u32) -> bool {
        self.hdr.extent() == extent && self.samples == samples && self.ao_scale == ao_scale
    }
}
