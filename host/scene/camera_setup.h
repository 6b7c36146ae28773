// The camera of SPEC section 4 turned into frame parameters, the default
// framing of a bare mesh, and the sub-pixel sample pattern.
#pragma once

#include <cstdint>
#include <vector>

#include "bvh/aabb.h"
#include "gpu_layout/gpu_layout.h"
#include "scene/scene_desc.h"

namespace smoothrt {

// Looks at the box from the front (+z), a little from the right and above,
// far enough that its bounding sphere fits the vertical and horizontal view.
CameraDesc auto_frame_camera(const Aabb& bounds, float aspect);

// Writes the camera basis f, r, u and tan(vfov/2) into the frame, computed in
// double on the host once, so both backends read the same float bits.
void set_camera(gpu::FrameParams& frame, const CameraDesc& camera);

// Sub-pixel positions in [0,1)^2 of the spp samples. Sample 0 is the pixel
// centre (0.5, 0.5), the SPEC's single sample; sample k is
// frac(0.5 + k (1/g, 1/g^2)) with g = 1.32471795724474602596 (the plastic
// number: Roberts' R2 low-discrepancy sequence), computed in double.
std::vector<glm::vec2> sample_offsets(std::uint32_t spp);

}  // namespace smoothrt
