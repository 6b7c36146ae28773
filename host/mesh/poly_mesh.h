// A polygon mesh exactly as authored: faces keep their vertex count and order.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace smoothrt {

struct PolyMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> face_offsets{0};  // face f uses face_vertices[offsets[f], offsets[f+1])
  std::vector<std::uint32_t> face_vertices;
  std::vector<std::uint32_t> face_lines;  // source line of each face (0 when not from a file)

  std::size_t face_count() const { return face_offsets.size() - 1; }
  std::uint32_t face_size(std::size_t f) const { return face_offsets[f + 1] - face_offsets[f]; }
  std::span<const std::uint32_t> face(std::size_t f) const {
    return {face_vertices.data() + face_offsets[f], face_size(f)};
  }
  void add_face(std::span<const std::uint32_t> vertices, std::uint32_t line = 0) {
    face_vertices.insert(face_vertices.end(), vertices.begin(), vertices.end());
    face_offsets.push_back(static_cast<std::uint32_t>(face_vertices.size()));
    face_lines.push_back(line);
  }
};

// Counts of what loading tolerated, each reported as a one-line warning.
struct MeshDiagnostics {
  std::size_t triangles = 0, quads = 0, ngons = 0;
  std::size_t degenerate_faces_dropped = 0;
  std::uint32_t first_degenerate_line = 0;  // source line of the first one dropped
  std::string first_degenerate_reason;      // why, e.g. "has fewer than three distinct vertices"
  std::size_t duplicate_faces_dropped = 0;  // the same corners as an earlier face
  std::size_t self_intersecting_ngons = 0;  // fanned around their centroid as a fallback
  std::size_t repeated_indices_removed = 0;
  std::size_t unreferenced_vertices = 0;
  std::size_t welded_vertices = 0;
  std::size_t boundary_edges = 0;
  std::size_t nonmanifold_edges = 0;
  std::size_t inconsistent_edges = 0;
  std::vector<std::string> warnings() const;
};

}  // namespace smoothrt
