// Scene files: JSON in, a validated SceneDesc out (format: scenes/README-scene-format.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "scene/scene_desc.h"
#include "smoothrt/limits.h"

namespace smoothrt {

// Documents nested deeper than this are rejected as the parser meets the
// first bracket too deep; a valid scene is at most 5 deep.
inline constexpr int kMaxSceneNesting = 64;

// The ranges a scene file may ask for (the command line uses the same).
inline constexpr std::uint32_t kMaxExponent = 10000;   // exponent in [0, this]
inline constexpr std::uint32_t kMaxBounces = 64;       // max_bounces in [0, this]
// level is in [1, kMaxLevel] of smooth/smoothing_options.h.

// The material a floor without "material" gets, appended to the materials
// when first used; a user material of this name takes its place.
inline constexpr const char* kFloorMaterialName = "floor_checker";

// Reads and validates the scene file at `path`. Throws InputError (exit
// code 2) for a missing, unreadable or non-regular file and for everything
// parse_scene rejects. The meshes are not opened here.
SceneDesc load_scene_file(const std::string& path,
                          const std::function<void(double)>& progress = {});

// The same, from text already in memory. `path` names the file in messages
// and its folder is the one mesh paths are resolved against. Every error is an
// InputError "PATH:LINE: /json/pointer: what is wrong" (the line is left out
// where none is known): JSON syntax, nesting deeper than kMaxSceneNesting,
// duplicate or unknown keys, missing required keys, wrong types, values out of
// range, unknown material or smoothing names. Linear in the size of the text;
// `progress`, when set, hears the fraction of the text parsed, about every MiB.
SceneDesc parse_scene(const std::string& text, const std::string& path,
                      const std::function<void(double)>& progress = {});

// The line of `pointer` (e.g. "/objects/2/mesh") in the text `scene` was
// parsed from, for an error found later (a mesh the scene names); 0 for a
// scene without a file. Parses the text again: call it for errors only.
std::uint32_t scene_line(const SceneDesc& scene, const std::string& pointer);

}  // namespace smoothrt
