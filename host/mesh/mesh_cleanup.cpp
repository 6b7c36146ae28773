#include "mesh/mesh_cleanup.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <unordered_map>

#include "mesh/polygon_triangulation.h"

namespace smoothrt {
namespace {

struct PositionHash {
  std::size_t operator()(const glm::vec3& p) const {
    auto bits = [](float f) {
      std::uint32_t u;
      std::memcpy(&u, &f, sizeof u);
      return u == 0x80000000u ? 0u : u;  // -0 and +0 are one position
    };
    std::size_t h = bits(p.x);
    h = h * 0x9E3779B97F4A7C15ull ^ bits(p.y);
    h = h * 0x9E3779B97F4A7C15ull ^ bits(p.z);
    return h;
  }
};

// Maps every vertex to the first vertex with the same position.
std::vector<std::uint32_t> weld_map(const std::vector<glm::vec3>& positions,
                                    std::size_t& welded) {
  std::unordered_map<glm::vec3, std::uint32_t, PositionHash> first;
  first.reserve(positions.size());
  std::vector<std::uint32_t> map(positions.size());
  for (std::uint32_t v = 0; v < positions.size(); ++v) {
    auto [it, inserted] = first.try_emplace(positions[v], v);
    map[v] = it->second;
    if (!inserted) ++welded;
  }
  return map;
}

// The faces kept so far, keyed by their cycle of vertex indices wherever it
// starts and whichever way it runs: open addressing with linear probing (a
// node-based std::unordered_set cost as much as all the rest of cleanup at a
// million faces).
class FaceCycleSet {
 public:
  FaceCycleSet(const PolyMesh& mesh, std::size_t capacity) : mesh_(mesh) {
    std::size_t size = 16;
    while (size < 2 * capacity) size <<= 1;
    slots_.assign(size, Slot{kEmpty, 0u});
    mask_ = size - 1;
  }

  // Adds face f; false when an equal face is already there.
  bool insert(std::uint32_t f) {
    const std::uint64_t wide = hash(f);
    const auto h = static_cast<std::uint32_t>(wide >> 32);
    for (std::size_t i = wide & mask_;; i = (i + 1) & mask_) {
      Slot& slot = slots_[i];
      if (slot.face == kEmpty) {
        slot = {f, h};
        return true;
      }
      if (slot.hash == h && same_cycle(slot.face, f)) return false;
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = ~0u;
  struct Slot {  // 8 bytes: fresh pages are slow to fault in, so the table is kept small
    std::uint32_t face;
    std::uint32_t hash;  // the upper half of hash(face): most unequal faces stop here
  };

  // A sum of mixed indices (splitmix64's finaliser) is the same in any order.
  std::uint64_t hash(std::uint32_t f) const {
    std::uint64_t sum = mesh_.face_size(f);
    for (std::uint32_t v : mesh_.face(f)) {
      std::uint64_t x = v + 0x9E3779B97F4A7C15ull;
      x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
      x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
      sum += x ^ (x >> 31);
    }
    return sum;
  }

  // One cycle of indices, from any corner, either way round. The corners of
  // a face are distinct (pinched faces never get here), so the first corner
  // of one fixes the rotation of the other.
  bool same_cycle(std::uint32_t a, std::uint32_t b) const {
    const auto fa = mesh_.face(a), fb = mesh_.face(b);
    const std::size_t n = fa.size();
    if (fb.size() != n) return false;
    const auto at = std::find(fb.begin(), fb.end(), fa[0]);
    if (at == fb.end()) return false;
    const std::size_t k = std::size_t(at - fb.begin());
    bool forward = true, backward = true;
    for (std::size_t i = 1; i < n && (forward || backward); ++i) {
      forward = forward && fa[i] == fb[(k + i) % n];
      backward = backward && fa[i] == fb[(k + n - i) % n];
    }
    return forward || backward;
  }

  const PolyMesh& mesh_;
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
};

// Why a face with a zero polygon normal has no area.
std::string zero_area_reason(const PolyMesh& mesh, std::size_t face) {
  const auto f = mesh.face(face);
  const glm::dvec3 p0(mesh.positions[f[0]]);
  bool spans_area = false;
  for (std::size_t i = 1; i + 1 < f.size() && !spans_area; ++i) {
    const glm::dvec3 e1 = glm::dvec3(mesh.positions[f[i]]) - p0;
    const glm::dvec3 e2 = glm::dvec3(mesh.positions[f[i + 1]]) - p0;
    spans_area = glm::length(glm::cross(e1, e2)) > 0.0;
  }
  if (!spans_area) return "has zero area: its corners are collinear or coincide";
  if (f.size() == 4) return "is a self-intersecting quad (a bow-tie: its diagonals are parallel)";
  return "is self-intersecting: the loops of its outline cancel to zero area (a figure eight)";
}

}  // namespace

glm::dvec3 polygon_normal(const PolyMesh& mesh, std::size_t face, glm::dvec3* raw) {
  auto f = mesh.face(face);
  auto P = [&](std::size_t i) { return glm::dvec3(mesh.positions[f[i % f.size()]]); };
  glm::dvec3 n(0.0);
  if (f.size() == 3) {
    n = glm::cross(P(1) - P(0), P(2) - P(0));
  } else if (f.size() == 4) {
    n = glm::cross(P(2) - P(0), P(3) - P(1));
  } else {
    for (std::size_t i = 0; i < f.size(); ++i) n += glm::cross(P(i), P(i + 1));
  }
  if (raw) *raw = n;
  double len = glm::length(n);
  return len > 0.0 ? n / len : glm::dvec3(0.0);
}

void clean_mesh(PolyMesh& mesh, const CleanupOptions& options, MeshDiagnostics& diag,
                std::vector<std::uint32_t>* kept_faces) {
  if (kept_faces) kept_faces->clear();
  const bool weld = options.weld;
  std::vector<std::uint32_t> remap;
  if (weld) remap = weld_map(mesh.positions, diag.welded_vertices);

  PolyMesh cleaned;
  cleaned.positions = mesh.positions;
  FaceCycleSet seen(cleaned, options.keep_duplicates ? 0 : mesh.face_count());
  auto drop = [&](std::size_t f, const std::string& reason) {
    if (diag.degenerate_faces_dropped++ == 0) {
      diag.first_degenerate_line = mesh.face_lines[f];
      diag.first_degenerate_reason = reason;
    }
  };
  auto take_back_last = [&] {
    cleaned.face_vertices.resize(cleaned.face_offsets[cleaned.face_count() - 1]);
    cleaned.face_offsets.pop_back();
    cleaned.face_lines.pop_back();
    cleaned.face_groups.pop_back();
  };
  std::vector<std::uint32_t> corners, sorted;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    corners.clear();
    for (std::uint32_t v : mesh.face(f)) {
      std::uint32_t w = weld ? remap[v] : v;
      if (!corners.empty() && corners.back() == w) {
        ++diag.repeated_indices_removed;
        continue;
      }
      corners.push_back(w);
    }
    while (corners.size() > 1 && corners.front() == corners.back()) {
      corners.pop_back();
      ++diag.repeated_indices_removed;
    }
    if (corners.size() < 3) {
      drop(f, "has fewer than three distinct vertices");
      continue;
    }
    // A vertex repeated non-consecutively pinches the face into two loops;
    // no patch can be made of it, so it counts as degenerate.
    sorted.assign(corners.begin(), corners.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      drop(f, "repeats a vertex, which pinches its outline into two loops");
      continue;
    }
    cleaned.add_face(corners, mesh.face_lines[f], mesh.smoothing_group(f));
    const std::size_t last = cleaned.face_count() - 1;
    glm::dvec3 raw;
    polygon_normal(cleaned, last, &raw);
    if (!(glm::length(raw) > 0.0)) {
      drop(f, zero_area_reason(cleaned, last));
      take_back_last();
      continue;
    }
    if (!options.keep_duplicates && !seen.insert(static_cast<std::uint32_t>(last))) {
      ++diag.duplicate_faces_dropped;
      take_back_last();
      continue;
    }
    if (kept_faces) kept_faces->push_back(static_cast<std::uint32_t>(f));
    std::size_t n = corners.size();
    (n == 3 ? diag.triangles : n == 4 ? diag.quads : diag.ngons)++;
    if (n > 4 && triangulate_polygon(cleaned, last).method ==
                     PolygonTriangulation::Method::FallbackFan)
      ++(n > kMaxEarClippedCorners ? diag.oversized_ngons : diag.self_intersecting_ngons);
  }

  // Crease tags follow their vertices to the welded ones.
  cleaned.creases = mesh.creases;
  if (weld)
    for (CreaseTag& c : cleaned.creases)
      for (std::uint32_t& v : c.vertices) v = remap[v];

  std::vector<bool> referenced(cleaned.positions.size(), false);
  for (std::uint32_t v : cleaned.face_vertices) referenced[v] = true;
  diag.unreferenced_vertices = 0;
  for (std::size_t v = 0; v < referenced.size(); ++v)
    if (!referenced[v] && (!weld || remap[v] == v)) ++diag.unreferenced_vertices;
  mesh = std::move(cleaned);
}

std::vector<std::string> MeshDiagnostics::warnings() const {
  std::vector<std::string> out;
  auto add = [&](std::size_t n, const char* what) {
    if (n) out.push_back(std::to_string(n) + " " + what);
  };
  if (degenerate_faces_dropped) {
    const std::string where =
        first_degenerate_line ? ", at line " + std::to_string(first_degenerate_line) + "," : "";
    out.push_back(std::to_string(degenerate_faces_dropped) +
                  " degenerate face(s) dropped; the first" + where + " " +
                  first_degenerate_reason);
  }
  add(duplicate_faces_dropped,
      "duplicate face(s) dropped (the same corners as an earlier face, in either direction; "
      "--keep-duplicates keeps them)");
  add(self_intersecting_ngons,
      "self-intersecting n-gon(s): fanned around the centroid of their corners, which may "
      "cover more than their outline");
  if (oversized_ngons)
    out.push_back(std::to_string(oversized_ngons) + " n-gon(s) of more than " +
                  std::to_string(kMaxEarClippedCorners) +
                  " corners, too many to triangulate along their outline: fanned around the "
                  "centroid of their corners, which may cover more than their outline");
  add(repeated_indices_removed, "repeated vertex index(es) removed from faces");
  add(unreferenced_vertices, "unreferenced vertex(es) ignored");
  add(nonmanifold_edges, "non-manifold edge(s) (more than two faces): extra faces split off there");
  add(inconsistent_edges, "edge(s) between inconsistently oriented faces: normals re-oriented");
  add(boundary_edges, "boundary edge(s): the mesh is open");
  if (unmatched_creases)
    out.push_back(std::to_string(unmatched_creases) +
                  " crease tag(s) naming two vertices that share no edge, ignored; the first at "
                  "line " + std::to_string(first_unmatched_crease_line));
  return out;
}

}  // namespace smoothrt
