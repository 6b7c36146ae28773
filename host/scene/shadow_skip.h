// Issue 14: how far a shadow ray ignores what is in its way near where it
// leaves, as a fraction of the height the shading normals claim over the
// patch the surface comes from (the patch's size times how far the normals
// lean from the true surface). One value for triangles (scene_builder.cpp)
// and patches (patch_pieces.cpp), so the two geometries shadow alike; 0.5
// covers the wrinkles of every model in tests/self_shadow_test.cpp.
#pragma once

namespace smoothrt {

inline constexpr double kShadowSkipScale = 0.5;

}  // namespace smoothrt
