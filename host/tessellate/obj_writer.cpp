#include "tessellate/obj_writer.h"

#include <charconv>

namespace smoothrt {
namespace {

void append_float(std::string& out, float value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest round-trip
  out.append(buffer, result.ptr);
}

void append_uint(std::string& out, std::uint32_t value) {
  char buffer[16];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_vec(std::string& out, const char* tag, const glm::vec3& v) {
  out += tag;
  for (int c = 0; c < 3; ++c) {
    out += ' ';
    append_float(out, v[c]);
  }
  out += '\n';
}

}  // namespace

std::string format_obj(const TriMesh& mesh, const std::string& comment) {
  std::string out;
  out.reserve(mesh.positions.size() * 64 + mesh.triangles.size() * 40);
  out += "# " + comment + "\n";
  for (const glm::vec3& p : mesh.positions) append_vec(out, "v", p);
  for (const glm::vec3& n : mesh.normals) append_vec(out, "vn", n);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3 v = mesh.triangles[t], n = mesh.normal_index(t);
    out += 'f';
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      append_uint(out, v[c] + 1);
      out += "//";
      append_uint(out, n[c] + 1);
    }
    out += '\n';
  }
  return out;
}

}  // namespace smoothrt
