// The pipeline variant's leaf kinds (kSpecLeafKinds): a scene of one kind of
// primitive compiles the other kind's intersection and shading away, so the
// bits must name every kind the scene's leaves hold.
#include <gtest/gtest.h>

#include "render/packed_scene.h"
#include "vulkan/vk_scene_buffers.h"

namespace smoothrt::vk {
namespace {

TEST(VulkanLeafKinds, NameEveryKindTheSceneHolds) {
  PackedScene scene;
  EXPECT_EQ(leaf_kinds(scene), kLeafKindsAll);  // nothing to trace: the general variant
  scene.tri_geom.resize(2);
  EXPECT_EQ(leaf_kinds(scene), kLeafKindTriangles);
  scene.sub_patches.resize(3);
  EXPECT_EQ(leaf_kinds(scene), kLeafKindTriangles | kLeafKindSubPatches);
  scene.tri_geom.clear();
  EXPECT_EQ(leaf_kinds(scene), kLeafKindSubPatches);
}

}  // namespace
}  // namespace smoothrt::vk
