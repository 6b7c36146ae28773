// Mesh files written by the tests, each by its format's specification, from
// a PolyMesh: PLY 1.0 (ascii and binary_little_endian), OFF, STL (ascii and
// binary), glTF 2.0 (.gltf with the buffer in a data: URI, and .glb), and
// Collada 1.4 (<polylist>). Faces keep their corners where the format can
// (PLY, OFF, Collada); STL and glTF hold triangles, so faces are fanned.
#pragma once

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/poly_mesh.h"

namespace smoothrt::test {

inline void append_bytes(std::string& out, const void* data, std::size_t n) {
  out.append(static_cast<const char*>(data), n);
}
template <typename T>
void append_le(std::string& out, T value) {  // x86-64 is little-endian
  append_bytes(out, &value, sizeof value);
}

inline std::string ply_header(const PolyMesh& m, const char* format) {
  std::ostringstream h;
  h << "ply\nformat " << format << " 1.0\ncomment written by smoothrt's tests\n"
    << "element vertex " << m.positions.size()
    << "\nproperty float x\nproperty float y\nproperty float z\n"
    << "element face " << m.face_count()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  return h.str();
}

// Coordinates with %.9g: a float's shortest exact decimal form or longer.
inline std::string ply_ascii(const PolyMesh& m) {
  std::string out = ply_header(m, "ascii");
  char line[128];
  for (const glm::vec3& p : m.positions) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", double(p.x), double(p.y), double(p.z));
    out += line;
  }
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    out += std::to_string(m.face_size(f));
    for (std::uint32_t v : m.face(f)) out += " " + std::to_string(v);
    out += "\n";
  }
  return out;
}

inline std::string ply_binary(const PolyMesh& m) {
  std::string out = ply_header(m, "binary_little_endian");
  for (const glm::vec3& p : m.positions) append_bytes(out, &p, sizeof p);
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    append_le(out, std::uint8_t(m.face_size(f)));
    for (std::uint32_t v : m.face(f)) append_le(out, std::int32_t(v));
  }
  return out;
}

inline std::string off_text(const PolyMesh& m) {
  std::ostringstream out;
  out << "OFF\n" << m.positions.size() << " " << m.face_count() << " 0\n";
  char line[128];
  for (const glm::vec3& p : m.positions) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", double(p.x), double(p.y), double(p.z));
    out << line;
  }
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    out << m.face_size(f);
    for (std::uint32_t v : m.face(f)) out << " " << v;
    out << "\n";
  }
  return out.str();
}

// Each face fanned from its first corner.
inline std::vector<std::uint32_t> fan_triangles(const PolyMesh& m) {
  std::vector<std::uint32_t> out;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      out.insert(out.end(), {face[0], face[k], face[k + 1]});
  }
  return out;
}

inline std::string stl_ascii(const PolyMesh& m) {
  std::string out = "solid smoothrt_test\n";
  const std::vector<std::uint32_t> t = fan_triangles(m);
  char line[128];
  for (std::size_t i = 0; i < t.size(); i += 3) {
    out += " facet normal 0 0 0\n  outer loop\n";
    for (int c = 0; c < 3; ++c) {
      const glm::vec3 p = m.positions[t[i + c]];
      std::snprintf(line, sizeof line, "   vertex %.9g %.9g %.9g\n", double(p.x), double(p.y),
                    double(p.z));
      out += line;
    }
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid smoothrt_test\n";
}

inline std::string stl_binary(const PolyMesh& m) {
  std::string out(80, ' ');
  std::memcpy(out.data(), "binary STL from smoothrt's tests", 32);  // must not start "solid"
  const std::vector<std::uint32_t> t = fan_triangles(m);
  append_le(out, std::uint32_t(t.size() / 3));
  for (std::size_t i = 0; i < t.size(); i += 3) {
    const glm::vec3 normal(0.0f);
    append_bytes(out, &normal, sizeof normal);
    for (int c = 0; c < 3; ++c) append_bytes(out, &m.positions[t[i + c]], sizeof(glm::vec3));
    append_le(out, std::uint16_t(0));
  }
  return out;
}

inline std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = std::uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= std::uint8_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= std::uint8_t(bytes[i + 2]);
    out += k[n >> 18 & 63];
    out += k[n >> 12 & 63];
    out += i + 1 < bytes.size() ? k[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? k[n & 63] : '=';
  }
  return out;
}

// One buffer (positions, then 32-bit indices), one mesh, and one node per
// entry of `translations` placing it.
inline nlohmann::json gltf_document(const PolyMesh& m, const std::string& buffer,
                                    const std::vector<glm::vec3>& translations) {
  const std::size_t position_bytes = m.positions.size() * sizeof(glm::vec3);
  glm::vec3 lo(m.positions[0]), hi(m.positions[0]);
  for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  nlohmann::json nodes = nlohmann::json::array(), roots = nlohmann::json::array();
  for (std::size_t i = 0; i < translations.size(); ++i) {
    const glm::vec3 t = translations[i];
    nodes.push_back({{"mesh", 0}, {"translation", {t.x, t.y, t.z}}});
    roots.push_back(i);
  }
  return {{"asset", {{"version", "2.0"}}},
          {"scene", 0},
          {"scenes", {{{"nodes", roots}}}},
          {"nodes", nodes},
          {"meshes",
           {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"mode", 4}}}}}}},
          {"buffers", {{{"byteLength", buffer.size()}}}},
          {"bufferViews",
           {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", position_bytes}},
            {{"buffer", 0},
             {"byteOffset", position_bytes},
             {"byteLength", buffer.size() - position_bytes}}}},
          {"accessors",
           {{{"bufferView", 0},
             {"componentType", 5126},
             {"count", m.positions.size()},
             {"type", "VEC3"},
             {"min", {lo.x, lo.y, lo.z}},
             {"max", {hi.x, hi.y, hi.z}}},
            {{"bufferView", 1},
             {"componentType", 5125},
             {"count", (buffer.size() - position_bytes) / 4},
             {"type", "SCALAR"}}}}};
}

inline std::string gltf_buffer(const PolyMesh& m) {
  std::string buffer;
  for (const glm::vec3& p : m.positions) append_bytes(buffer, &p, sizeof p);
  for (std::uint32_t v : fan_triangles(m)) append_le(buffer, v);
  return buffer;
}

inline std::string gltf_embedded(const PolyMesh& m,
                                 const std::vector<glm::vec3>& translations = {glm::vec3(0.0f)}) {
  const std::string buffer = gltf_buffer(m);
  nlohmann::json doc = gltf_document(m, buffer, translations);
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(buffer);
  return doc.dump();
}

// GLB: a 12-byte header, a JSON chunk padded with spaces, a BIN chunk
// padded with zeros, each chunk's length a multiple of 4.
inline std::string glb(const PolyMesh& m,
                       const std::vector<glm::vec3>& translations = {glm::vec3(0.0f)}) {
  std::string buffer = gltf_buffer(m);
  std::string json = gltf_document(m, buffer, translations).dump();
  while (json.size() % 4) json += ' ';
  while (buffer.size() % 4) buffer += '\0';
  std::string out = "glTF";
  append_le(out, std::uint32_t(2));
  append_le(out, std::uint32_t(12 + 8 + json.size() + 8 + buffer.size()));
  append_le(out, std::uint32_t(json.size()));
  append_le(out, std::uint32_t(0x4E4F534A));  // "JSON"
  out += json;
  append_le(out, std::uint32_t(buffer.size()));
  append_le(out, std::uint32_t(0x004E4942));  // "BIN\0"
  return out + buffer;
}

// Collada 1.4.1 with one <polylist> (faces of any size) under one node;
// `up_axis` is Y_UP or Z_UP.
inline std::string collada(const PolyMesh& m, const char* up_axis = "Y_UP") {
  std::ostringstream positions, counts, indices;
  char number[48];
  for (const glm::vec3& p : m.positions)
    for (int k = 0; k < 3; ++k) {
      std::snprintf(number, sizeof number, "%.9g ", double(p[k]));
      positions << number;
    }
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    counts << m.face_size(f) << " ";
    for (std::uint32_t v : m.face(f)) indices << v << " ";
  }
  std::ostringstream out;
  out << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>)"
      << up_axis << R"(</up_axis></asset>
  <library_geometries>
    <geometry id="mesh" name="mesh"><mesh>
      <source id="mesh-positions">
        <float_array id="mesh-positions-array" count=")"
      << 3 * m.positions.size() << "\">" << positions.str() << R"(</float_array>
        <technique_common><accessor source="#mesh-positions-array" count=")"
      << m.positions.size() << R"(" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="mesh-vertices"><input semantic="POSITION" source="#mesh-positions"/></vertices>
      <polylist count=")"
      << m.face_count() << R"(">
        <input semantic="VERTEX" source="#mesh-vertices" offset="0"/>
        <vcount>)"
      << counts.str() << "</vcount>\n        <p>" << indices.str() << R"(</p>
      </polylist>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="node" name="node">
      <instance_geometry url="#mesh"/>
    </node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  return out.str();
}

}  // namespace smoothrt::test
