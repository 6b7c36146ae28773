// What a render takes as its input: a .json scene, a bare mesh (its default
// scene) or nothing (the embedded demo). The CLI and the library API both
// resolve an input here.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scene/scene_desc.h"
#include "util/file_overlap.h"

namespace smoothrt {

// Throws InputError for a file that is neither a scene nor a mesh format
// mesh/mesh_import.h reads. `progress` hears the fraction of a scene file
// parsed (scene_parser.h); it may be empty.
SceneDesc load_scene_input(const std::string& input,
                           const std::function<void(double)>& progress = {});

// The files a render of `desc` (loaded from `input`) reads: INPUT itself,
// every mesh its objects name (a mesh held as text, like the demo's, is no
// file) and the external buffers of each glTF among them, for
// check_outputs_distinct and a tile's render hash.
std::vector<NamedPath> scene_input_files(const std::string& input, const SceneDesc& desc);

}  // namespace smoothrt
