//! The optional device features Glint turns on where the physical device has them.

use ash::vk;

use super::instance::Instance;

/// samplerAnisotropy.
pub(super) fn supports_anisotropy(instance: &Instance, physical: vk::PhysicalDevice) -> bool {
    // SAFETY: plain query.
    unsafe { instance.raw.get_physical_device_features(physical) }.sampler_anisotropy == vk::TRUE
}

/// shaderStorageImageExtendedFormats, with R8 and R8G8 UNORM images storable and filterable in
/// optimal tiling: the mip generator can then write textures packed to one or two channels.
pub(super) fn supports_packed_storage(instance: &Instance, physical: vk::PhysicalDevice) -> bool {
    // SAFETY: plain queries.
    let features = unsafe { instance.raw.get_physical_device_features(physical) };
    let needed = vk::FormatFeatureFlags::STORAGE_IMAGE | vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR;
    features.shader_storage_image_extended_formats == vk::TRUE
        && [vk::Format::R8_UNORM, vk::Format::R8G8_UNORM].iter().all(|&format| {
            // SAFETY: plain query.
            let properties = unsafe { instance.raw.get_physical_device_format_properties(physical, format) };
            properties.optimal_tiling_features.contains(needed)
        })
}
