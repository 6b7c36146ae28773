// A polygon mesh exactly as authored: faces keep their vertex count and order.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace smoothrt {

// OBJ smoothing groups (`s` statements): `s off` and `s 0` turn smoothing off
// for the faces that follow; faces before any `s` statement, and every face of
// a file without one, share kDefaultSmoothingGroup and are smooth together.
inline constexpr std::uint32_t kSmoothingOff = 0;
inline constexpr std::uint32_t kDefaultSmoothingGroup = 0xFFFFFFFFu;

// An edge the file marks sharp (OpenSubdiv's `t crease 2/1/0 a b sharpness`,
// sharpness > 0), by its two vertex indices.
struct CreaseTag {
  std::array<std::uint32_t, 2> vertices;
  std::uint32_t line = 0;  // source line of the tag (0 when not from a file)
};

struct PolyMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> face_offsets{0};  // face f uses face_vertices[offsets[f], offsets[f+1])
  std::vector<std::uint32_t> face_vertices;
  std::vector<std::uint32_t> face_lines;  // source line of each face (0 when not from a file)
  // Smoothing group of each face as add_face records it; a mesh built by
  // hand without add_face may leave it short (smoothing_group() then says
  // kDefaultSmoothingGroup).
  std::vector<std::uint32_t> face_groups;
  std::vector<CreaseTag> creases;

  std::size_t face_count() const { return face_offsets.size() - 1; }
  std::uint32_t smoothing_group(std::size_t f) const {
    return f < face_groups.size() ? face_groups[f] : kDefaultSmoothingGroup;
  }
  std::uint32_t face_size(std::size_t f) const { return face_offsets[f + 1] - face_offsets[f]; }
  std::span<const std::uint32_t> face(std::size_t f) const {
    return {face_vertices.data() + face_offsets[f], face_size(f)};
  }
  void add_face(std::span<const std::uint32_t> vertices, std::uint32_t line = 0,
                std::uint32_t group = kDefaultSmoothingGroup) {
    face_vertices.insert(face_vertices.end(), vertices.begin(), vertices.end());
    face_offsets.push_back(static_cast<std::uint32_t>(face_vertices.size()));
    face_lines.push_back(line);
    face_groups.resize(face_count() - 1, kDefaultSmoothingGroup);
    face_groups.push_back(group);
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
  // Past kMaxEarClippedCorners and not convex enough for the centroid fan:
  // fanned around their centroid too, without the test of whether they are simple.
  std::size_t oversized_ngons = 0;
  std::size_t repeated_indices_removed = 0;
  std::size_t unreferenced_vertices = 0;
  std::size_t welded_vertices = 0;
  std::size_t boundary_edges = 0;
  std::size_t nonmanifold_edges = 0;
  std::size_t inconsistent_edges = 0;
  std::size_t sharp_edges = 0;            // edges made sharp (creases, groups, crease angle)
  std::size_t unmatched_creases = 0;      // crease tags naming two vertices without an edge
  std::uint32_t first_unmatched_crease_line = 0;
  std::vector<std::string> warnings() const;
};

}  // namespace smoothrt
