// What a public smoothrt::Scene holds: the internal scene description.
#pragma once

#include "scene/scene_desc.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt {

struct Scene::Desc {
  SceneDesc scene;
  std::string path;  // what Scene::load read; empty for the demo, parse and from_mesh
};

}  // namespace smoothrt
