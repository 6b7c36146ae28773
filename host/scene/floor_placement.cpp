#include "scene/floor_placement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace smoothrt {
namespace {

glm::vec2 footprint_lo(const Aabb& b) { return {b.lo.x, b.lo.z}; }
glm::vec2 footprint_hi(const Aabb& b) { return {b.hi.x, b.hi.z}; }

}  // namespace

FloorSquare place_floor(const FloorDesc& floor, const Aabb& objects) {
  FloorSquare square;
  const bool none = objects.empty();
  const float extent = none ? 1.0f : std::max({objects.extent().x, objects.extent().y,
                                               objects.extent().z});
  square.center = floor.center.value_or(
      none ? glm::vec2(0.0f) : 0.5f * (footprint_lo(objects) + footprint_hi(objects)));
  square.y = floor.height.value_or(none ? 0.0f : objects.lo.y);
  if (floor.size > 0.0f) {
    square.half_size = 0.5f * floor.size;
  } else if (!floor.center) {
    // The footprint is at most E across, so this reaches 4.5 E past it.
    square.half_size = 5.0f * extent;
  } else {
    // The farthest the footprint reaches from the centre along x or z.
    const glm::vec2 reach =
        none ? glm::vec2(0.0f)
             : glm::max(glm::abs(footprint_lo(objects) - square.center),
                        glm::abs(footprint_hi(objects) - square.center));
    square.half_size = std::max(5.0f * extent, std::max(reach.x, reach.y) + kFloorMargin * extent);
  }
  return square;
}

std::optional<std::string> floor_reach_problem(const FloorSquare& square, const Aabb& objects) {
  const double extent =
      objects.empty() ? 1.0
                      : std::max({double(objects.extent().x), double(objects.extent().y),
                                  double(objects.extent().z)});
  const glm::dvec2 middle = objects.empty() ? glm::dvec2(0.0)
                                            : 0.5 * (glm::dvec2(footprint_lo(objects)) +
                                                     glm::dvec2(footprint_hi(objects)));
  const glm::dvec2 offset = glm::abs(glm::dvec2(square.center) - middle) + double(square.half_size);
  const double reach = std::max(offset.x, offset.y);
  if (reach <= kMaxFloorReach * extent) return std::nullopt;
  char what[320];
  if (objects.empty())
    std::snprintf(what, sizeof what,
                  "the floor reaches %.3g units from the origin; without objects to measure it "
                  "by, single precision traces a floor reaching at most %g units",
                  reach, kMaxFloorReach);
  else
    std::snprintf(what, sizeof what,
                  "the floor reaches %.3g units from the objects, %.3g times their size (%.3g); "
                  "single precision traces a floor reaching at most %g times it (%.3g units), "
                  "which already looks unbounded from the objects",
                  reach, reach / extent, extent, kMaxFloorReach, kMaxFloorReach * extent);
  return std::string(what);
}

std::optional<std::string> floor_coverage_problem(const FloorSquare& square, const Aabb& objects) {
  if (objects.empty()) return std::nullopt;
  const glm::dvec2 lo(square.center - square.half_size), hi(square.center + square.half_size);
  const glm::dvec3 object_lo(objects.lo), object_hi(objects.hi);
  if (lo.x <= object_lo.x && lo.y <= object_lo.z && object_hi.x <= hi.x && object_hi.z <= hi.y)
    return std::nullopt;
  char what[320];
  std::snprintf(what, sizeof what,
                "the floor (x %g to %g, z %g to %g) does not reach under every object (x %g to "
                "%g, z %g to %g); leave out \"size\" or give a larger one, or move \"center\"",
                lo.x, hi.x, lo.y, hi.y, object_lo.x, object_hi.x, object_lo.z, object_hi.z);
  return std::string(what);
}

}  // namespace smoothrt
