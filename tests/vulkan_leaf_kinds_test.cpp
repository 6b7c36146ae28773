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
  // With the patches' kinds known, only those that are there.
  scene.patches.resize(2);
  scene.patches[0].header.kind = gpu::kPatchQuad;
  scene.patches[1].header.kind = gpu::kPatchQuad;
  EXPECT_EQ(leaf_kinds(scene), kLeafKindQuadPatches);
  scene.patches[1].header.kind = gpu::kPatchTriangle;
  EXPECT_EQ(leaf_kinds(scene), kLeafKindQuadPatches | kLeafKindTriPatches);
  scene.patches[0].header.kind = gpu::kPatchTriangle;
  scene.tri_geom.resize(1);
  EXPECT_EQ(leaf_kinds(scene), kLeafKindTriangles | kLeafKindTriPatches);
}

}  // namespace
}  // namespace smoothrt::vk
