//! Skinning and morph targets on the GPU: a compute pre-pass (`shaders/deform.comp`) writes
//! each deformable draw's posed vertices into that draw's own vertex buffer before the forward
//! pass reads it. Joint matrices and morph weights travel in the frame's ring buffer.

use std::sync::Arc;

use ash::vk;
use glam::Mat4;

use crate::gpu::barrier::memory_barrier;
use crate::gpu::buffer::BufferDesc;
use crate::gpu::descriptors::{write_descriptors, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::frame::FrameSlot;
use crate::gpu::pipeline::{Pipeline, PipelineLayout};
use crate::gpu::upload::Uploader;
use crate::gpu::{Buffer, Device, Result};
use crate::render::shaders;
use crate::scene::Mesh;
use crate::shader_interface as si;

/// What one deformable draw owns on the GPU.
pub struct DeformBuffers {
    /// JOINTS/WEIGHTS per vertex (`SkinVertex`, 64 bytes), when skinned.
    skin: Option<Buffer>,
    /// Morph deltas, [target][vertex] × (position, normal, tangent) as vec4s.
    morph: Option<Buffer>,
    /// The posed vertices (the forward pass's vertex buffer for this draw).
    pub output: Buffer,
    pub vertex_count: u32,
    pub target_count: u32,
}

impl DeformBuffers {
    pub fn new(uploader: &mut Uploader, device: &Arc<Device>, mesh: &Mesh, name: &str) -> Result<Self> {
        let vertex_count = mesh.positions.len();
        // Both are written record by record straight into staging (`Uploader::buffer_from`): a
        // mesh with many morph targets has targets × vertices of them.
        let skin = if mesh.joints.is_empty() {
            None
        } else {
            // Per vertex: eight joint indices, then their eight weights.
            const RECORD: usize = 64;
            let count = mesh.joints.len().min(mesh.weights.len());
            let mut write = |offset: usize, out: &mut [u8]| {
                for (k, record) in out.chunks_exact_mut(RECORD).enumerate() {
                    let v = offset / RECORD + k;
                    let (joints, weights) = record.split_at_mut(RECORD / 2);
                    joints.copy_from_slice(bytemuck::cast_slice(&mesh.joints[v]));
                    weights.copy_from_slice(bytemuck::cast_slice(&mesh.weights[v]));
                }
            };
            let usage = vk::BufferUsageFlags::STORAGE_BUFFER;
            Some(uploader.buffer_from(usage, (count * RECORD, RECORD), &mut write, &format!("{name} skin"))?)
        };
        let morph = if mesh.targets.is_empty() {
            None
        } else {
            // Per target and vertex: the position, normal and tangent deltas, each padded to a vec4.
            const RECORD: usize = 48;
            let mut write = |offset: usize, out: &mut [u8]| {
                for (k, record) in out.chunks_exact_mut(RECORD).enumerate() {
                    let i = offset / RECORD + k;
                    let (target, v) = (&mesh.targets[i / vertex_count], i % vertex_count);
                    let mut floats = [0f32; 12];
                    for (slot, list) in [&target.positions, &target.normals, &target.tangents].into_iter().enumerate() {
                        let d = list.get(v).copied().unwrap_or_default();
                        floats[slot * 4..slot * 4 + 3].copy_from_slice(&[d.x, d.y, d.z]);
                    }
                    record.copy_from_slice(bytemuck::cast_slice(&floats));
                }
            };
            let len = mesh.targets.len() * vertex_count * RECORD;
            let usage = vk::BufferUsageFlags::STORAGE_BUFFER;
            Some(uploader.buffer_from(usage, (len, RECORD), &mut write, &format!("{name} morph targets"))?)
        };
        let size = (vertex_count * si::VERTEX_FLOATS as usize * 4) as u64;
        let output = Buffer::new(
            device,
            BufferDesc::gpu_only(
                size,
                vk::BufferUsageFlags::STORAGE_BUFFER
                    | vk::BufferUsageFlags::VERTEX_BUFFER
                    | vk::BufferUsageFlags::TRANSFER_SRC,
            ),
            &format!("{name} posed vertices"),
        )?;
        Ok(Self { skin, morph, output, vertex_count: vertex_count as u32, target_count: mesh.targets.len() as u32 })
    }
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct DeformConstants {
    vertex_count: u32,
    target_count: u32,
    skinned: u32,
    _pad: u32,
}

/// One deformation job of a frame.
pub struct DeformJob<'a> {
    pub rest: &'a Buffer,
    pub buffers: &'a DeformBuffers,
    pub joints: Option<&'a [Mat4]>,
    pub weights: &'a [f32],
}

pub struct DeformPass {
    set_layout: DescriptorSetLayout,
    layout: PipelineLayout,
    pipeline: Pipeline,
    device: Arc<Device>,
}

impl DeformPass {
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let storage = vk::DescriptorType::STORAGE_BUFFER;
        let compute = vk::ShaderStageFlags::COMPUTE;
        let set_layout = DescriptorSetLayout::new(
            device,
            &[
                (si::BINDING_DEFORM_REST, storage, compute),
                (si::BINDING_DEFORM_SKIN, storage, compute),
                (si::BINDING_DEFORM_MORPH, storage, compute),
                (si::BINDING_DEFORM_WEIGHTS, storage, compute),
                (si::BINDING_DEFORM_JOINTS, storage, compute),
                (si::BINDING_DEFORM_OUTPUT, storage, compute),
            ],
            "deform set layout",
        )?;
        let layout = PipelineLayout::new(
            device,
            &[&set_layout],
            std::mem::size_of::<DeformConstants>() as u32,
            compute,
            "deform layout",
        )?;
        let pipeline = Pipeline::compute(device, shaders::DEFORM_COMP, &[], &layout, "deform")?;
        Ok(Self { set_layout, layout, pipeline, device: device.clone() })
    }

    /// Records the jobs (with the barriers around them) into the slot's command buffer.
    pub fn record(&self, cmd: vk::CommandBuffer, slot: &mut FrameSlot, jobs: &[DeformJob<'_>]) -> Result<()> {
        if jobs.is_empty() {
            return Ok(());
        }
        let device = &self.device;
        // The previous frame's vertex fetches of these buffers come first (write after read).
        memory_barrier(
            device,
            cmd,
            (vk::PipelineStageFlags2::VERTEX_ATTRIBUTE_INPUT, vk::AccessFlags2::VERTEX_ATTRIBUTE_READ),
            (vk::PipelineStageFlags2::COMPUTE_SHADER, vk::AccessFlags2::SHADER_STORAGE_WRITE),
        );
        // SAFETY: cmd is recording; the pipeline outlives the submission.
        unsafe { device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::COMPUTE, self.pipeline.raw()) };
        for job in jobs {
            let weights: &[u8] = if job.weights.is_empty() { &[0u8; 16] } else { bytemuck::cast_slice(job.weights) };
            let (weights_offset, weights_size) = slot.ring.push(weights)?;
            let joints: &[u8] = job.joints.map_or(&[0u8; 64], |j| bytemuck::cast_slice(j));
            let (joints_offset, joints_size) = slot.ring.push(joints)?;
            let set = slot.descriptors.allocate(&self.set_layout, "deform set")?;
            let b = job.buffers;
            write_descriptors(
                device,
                set,
                &[
                    whole(si::BINDING_DEFORM_REST, job.rest),
                    // Unused inputs are bound to the rest vertices (never read: counts are 0).
                    whole(si::BINDING_DEFORM_SKIN, b.skin.as_ref().unwrap_or(job.rest)),
                    whole(si::BINDING_DEFORM_MORPH, b.morph.as_ref().unwrap_or(job.rest)),
                    DescriptorWrite::StorageBuffer {
                        binding: si::BINDING_DEFORM_WEIGHTS,
                        buffer: &slot.ring.buffer,
                        offset: weights_offset,
                        range: weights_size,
                    },
                    DescriptorWrite::StorageBuffer {
                        binding: si::BINDING_DEFORM_JOINTS,
                        buffer: &slot.ring.buffer,
                        offset: joints_offset,
                        range: joints_size,
                    },
                    whole(si::BINDING_DEFORM_OUTPUT, &b.output),
                ],
            );
            let constants = DeformConstants {
                vertex_count: b.vertex_count,
                target_count: b.target_count.min(job.weights.len() as u32),
                skinned: (job.joints.is_some() && b.skin.is_some()) as u32,
                _pad: 0,
            };
            // SAFETY: cmd is recording; set, buffers and layout outlive the submission.
            unsafe {
                device.raw.cmd_bind_descriptor_sets(
                    cmd,
                    vk::PipelineBindPoint::COMPUTE,
                    self.layout.raw(),
                    0,
                    &[set],
                    &[],
                );
                device.raw.cmd_push_constants(
                    cmd,
                    self.layout.raw(),
                    vk::ShaderStageFlags::COMPUTE,
                    0,
                    bytemuck::bytes_of(&constants),
                );
                device.raw.cmd_dispatch(cmd, b.vertex_count.div_ceil(si::DEFORM_GROUP_SIZE), 1, 1);
            }
        }
        memory_barrier(
            device,
            cmd,
            (vk::PipelineStageFlags2::COMPUTE_SHADER, vk::AccessFlags2::SHADER_STORAGE_WRITE),
            (
                vk::PipelineStageFlags2::VERTEX_ATTRIBUTE_INPUT | vk::PipelineStageFlags2::COPY,
                vk::AccessFlags2::VERTEX_ATTRIBUTE_READ | vk::AccessFlags2::TRANSFER_READ,
            ),
        );
        Ok(())
    }
}

/// A whole buffer as a storage-buffer descriptor.
fn whole(binding: u32, buffer: &Buffer) -> DescriptorWrite<'_> {
    DescriptorWrite::StorageBuffer { binding, buffer, offset: 0, range: vk::WHOLE_SIZE }
}
