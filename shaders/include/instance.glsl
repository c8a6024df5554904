#ifndef INSTANCE_GLSL
#define INSTANCE_GLSL

// The draw's instance record (render/gpu_types.rs GpuInstance, instance_attributes) as
// per-instance vertex attributes: vertex binding 1 reads the records where the frame wrote them,
// indexed by gl_InstanceIndex (firstInstance + i). llvmpipe loads a storage buffer one lane at a
// time with a bounds check per lane and component; its vertex fetch gathers attributes in one
// pass (DamagedHelmet at 64×36, where the geometry is all a frame costs: 16 → 8 ms).

#include "common.glsl"

layout(location = LOCATION_INSTANCE_MODEL) in mat4 instance_model;
layout(location = LOCATION_INSTANCE_NORMAL_MATRIX) in mat3 instance_normal_matrix;  // inverse-transpose of model's 3×3
layout(location = LOCATION_INSTANCE_MATERIAL) in uint instance_material_index;

#endif
