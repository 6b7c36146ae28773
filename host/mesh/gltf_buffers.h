// The files a glTF reads besides itself: the buffers its "buffers" array
// names by URI (the usual .gltf + .bin pair; a .glb may name some too).
// They are inputs like the mesh itself: an output must never overwrite one,
// and a tile's render hash must cover their bytes.
#pragma once

#include <string>
#include <vector>

namespace smoothrt {

// The paths of the external buffers of the .gltf or .glb at `path`,
// resolved against its folder as glTF readers do, in the file's order, each
// once; data: URIs are inside the file and not listed. Empty for other
// formats and for a file that cannot be read or parsed (its loading reports
// that).
std::vector<std::string> gltf_buffer_files(const std::string& path);

}  // namespace smoothrt
