// Where the floor of a scene goes (scenes/README-scene-format.md, "floor"):
// a square at y = height, centred on `center` or on the objects' footprint,
// by default wide enough to reach well past every object.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "bvh/aabb.h"
#include "scene/scene_desc.h"

namespace smoothrt {

struct FloorSquare {
  glm::vec2 center{0.0f};  // x and z
  float y = 0.0f;
  float half_size = 0.5f;  // half the side length
};

// Without `size`, the floor reaches kFloorMargin times the objects' largest
// extent E beyond every object's footprint and is at least 10 E across (10 E
// exactly when it is centred on the footprint, as it always was).
inline constexpr float kFloorMargin = 4.5f;

// `objects` is the world-space box of every object (empty: no objects, the
// floor is a 10 x 10 square at the origin unless the file says otherwise).
FloorSquare place_floor(const FloorDesc& floor, const Aabb& objects);

// How far past the objects a floor can reach, in units of their largest
// extent E. A hit's distance along a ray is a weighted mean of the
// triangle's vertices' distances, so its error grows with the triangle's
// size: a floor 1e7 E across speckles and loses shadows at the camera's
// usual distance. 1e5 E is far enough past the horizon to look unbounded.
inline constexpr double kMaxFloorReach = 1e5;

// Why the floor reaches too far from the objects to be traced (see
// kMaxFloorReach), or nothing when it does not.
std::optional<std::string> floor_reach_problem(const FloorSquare& square, const Aabb& objects);

// Why the floor does not lie under every object (a `size` too small for the
// objects' footprint, or a `center` beside them), or nothing when it does.
std::optional<std::string> floor_coverage_problem(const FloorSquare& square, const Aabb& objects);

}  // namespace smoothrt
