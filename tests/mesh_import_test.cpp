// Mesh formats other than OBJ (issue 15, SPEC section 8): each format read
// from a file the test writes by the format's specification (or one
// `assimp export` makes), polygons kept, meshes joined with their node
// transforms, hostile files refused with exit 2 naming the file.
#include "mesh/mesh_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <sys/stat.h>

#include "bvh/aabb.h"
#include "mesh/assimp_loader.h"
#include "mesh/gltf_buffers.h"
#include "mesh_file_writers.h"
#include "test_support.h"

namespace smoothrt {
namespace {

namespace fs = std::filesystem;

using test::contains;

// The mesh as the file holds it: no welding, duplicates kept.
PolyMesh raw_obj(const std::string& path) {
  return parse_obj(test::read_file(path), path, ObjLoadOptions{false, true}).mesh;
}

PolyMesh cube() { return raw_obj(test::mesh_path("catmark_cube.obj")); }

// A triangle, a quad and a pentagon sharing edges.
PolyMesh mixed() {
  PolyMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}, {1, 2, 0}};
  const std::uint32_t quad[] = {0, 1, 4, 5}, pentagon[] = {1, 2, 3, 6, 4}, tri[] = {5, 4, 6};
  m.add_face(quad);
  m.add_face(pentagon);
  m.add_face(tri);
  return m;
}

void expect_same_faces(const PolyMesh& got, const PolyMesh& want, const std::string& what) {
  EXPECT_EQ(got.face_offsets, want.face_offsets) << what;
  EXPECT_EQ(got.face_vertices, want.face_vertices) << what;
}

void expect_same_positions(const PolyMesh& got, const PolyMesh& want, const std::string& what) {
  ASSERT_EQ(got.positions.size(), want.positions.size()) << what;
  for (std::size_t v = 0; v < want.positions.size(); ++v)
    EXPECT_EQ(got.positions[v], want.positions[v]) << what << ", vertex " << v;
}

Aabb bounds_of(const PolyMesh& m) {
  Aabb box;
  for (std::uint32_t v : m.face_vertices) box.grow(m.positions[v]);
  return box;
}

TEST(MeshImport, ExtensionsPickTheLoaderInAnyCase) {
  EXPECT_EQ(mesh_extension("a/b.PlY"), ".ply");
  EXPECT_EQ(mesh_extension("noext"), "");
  for (const char* name : {"m.obj", "m.ply", "m.STL", "m.off", "m.gltf", "m.glb", "m.fbx", "m.dae"})
    EXPECT_TRUE(is_mesh_path(name)) << name;
  EXPECT_FALSE(is_mesh_path("m.json"));
  EXPECT_FALSE(is_mesh_path("m.xyz"));
  EXPECT_FALSE(is_mesh_path("m"));
}

TEST(MeshImport, PlyAsciiAndBinaryKeepQuadsAndTheFileVertexOrder) {
  const PolyMesh want = cube();
  for (const auto& [name, bytes] : {std::pair{"cube.ply", test::ply_ascii(want)},
                                    std::pair{"cube_binary.ply", test::ply_binary(want)}}) {
    const LoadedMesh got = parse_mesh(bytes, name, {false, true});
    expect_same_faces(got.mesh, want, name);
    expect_same_positions(got.mesh, want, name);
    EXPECT_EQ(got.diagnostics.quads, 6u) << name;
  }
}

TEST(MeshImport, OffKeepsTrianglesQuadsAndPentagons) {
  const PolyMesh want = mixed();
  const LoadedMesh got = parse_mesh(test::off_text(want), "mixed.off");
  expect_same_faces(got.mesh, want, "mixed.off");
  expect_same_positions(got.mesh, want, "mixed.off");
  EXPECT_EQ(got.diagnostics.triangles, 1u);
  EXPECT_EQ(got.diagnostics.quads, 1u);
  EXPECT_EQ(got.diagnostics.ngons, 1u);
}

TEST(MeshImport, StlAsciiAndBinaryGiveTheTrianglesWeldedIntoOneSurface) {
  const PolyMesh quads = cube();
  for (const auto& [name, bytes] : {std::pair{"cube.stl", test::stl_ascii(quads)},
                                    std::pair{"cube_binary.stl", test::stl_binary(quads)}}) {
    const LoadedMesh got = parse_mesh(bytes, name);
    EXPECT_EQ(got.mesh.face_count(), 12u) << name;
    EXPECT_EQ(got.diagnostics.triangles, 12u) << name;
    // STL repeats each corner per facet: welding leaves the cube's 8.
    EXPECT_EQ(got.mesh.positions.size() - got.diagnostics.unreferenced_vertices, 8u) << name;
    EXPECT_EQ(got.diagnostics.boundary_edges, 0u) << name;
    EXPECT_EQ(bounds_of(got.mesh).lo, bounds_of(quads).lo) << name;
    EXPECT_EQ(bounds_of(got.mesh).hi, bounds_of(quads).hi) << name;
  }
}

TEST(MeshImport, GltfAndGlbJoinEveryNodeOfTheSceneWithItsTranslation) {
  const PolyMesh box = cube();
  const Aabb one = bounds_of(box);
  const std::vector<glm::vec3> at = {glm::vec3(0.0f), glm::vec3(3.0f, 0.0f, 0.0f)};
  for (const auto& [name, bytes] : {std::pair{"two.gltf", test::gltf_embedded(box, at)},
                                    std::pair{"two.glb", test::glb(box, at)}}) {
    const LoadedMesh got = parse_mesh(bytes, name);
    EXPECT_EQ(got.mesh.face_count(), 24u) << name;  // glTF holds triangles: 12 per cube
    const Aabb both = bounds_of(got.mesh);
    EXPECT_EQ(both.lo, one.lo) << name;
    EXPECT_EQ(both.hi, one.hi + glm::vec3(3.0f, 0.0f, 0.0f)) << name;
    EXPECT_EQ(got.diagnostics.boundary_edges, 0u) << name;  // two closed cubes
  }
}

// The corners of every face, as positions (Collada's reader renumbers the
// vertices), through `map`.
template <typename Map>
void expect_same_face_corners(const PolyMesh& got, const PolyMesh& want, Map map,
                              const std::string& what) {
  ASSERT_EQ(got.face_count(), want.face_count()) << what;
  for (std::size_t f = 0; f < want.face_count(); ++f) {
    ASSERT_EQ(got.face_size(f), want.face_size(f)) << what << ", face " << f;
    for (std::size_t c = 0; c < want.face_size(f); ++c)
      EXPECT_EQ(got.positions[got.face(f)[c]], map(want.positions[want.face(f)[c]]))
          << what << ", face " << f << " corner " << c;
  }
}

TEST(MeshImport, ColladaPolylistKeepsQuadsAndTurnsZUpToYUp) {
  const PolyMesh want = mixed();
  const LoadedMesh y_up = parse_mesh(test::collada(want, "Y_UP"), "mixed.dae");
  EXPECT_EQ(y_up.diagnostics.quads, 1u);
  EXPECT_EQ(y_up.diagnostics.ngons, 1u);
  EXPECT_EQ(y_up.diagnostics.triangles, 1u);
  expect_same_face_corners(
      y_up.mesh, want, [](glm::vec3 p) { return p; }, "Y_UP");
  // assimp turns a Z_UP document to Y-up through its root node: (x, y, z) -> (x, z, -y).
  const LoadedMesh z_up = parse_mesh(test::collada(want, "Z_UP"), "mixed.dae");
  expect_same_face_corners(
      z_up.mesh, want, [](glm::vec3 p) { return glm::vec3(p.x, p.z, -p.y); }, "Z_UP");
}

// assimp-utils' `assimp export` writes the FBX from an OBJ: a file made by
// a real tool. Binary FBX is not tried: assimp 5.2.5 cannot read back its own
// binary FBX export ("block offset is out of range"); ASCII FBX it can.
TEST(MeshImport, FbxMadeByAssimpExportKeepsItsQuads) {
  if (std::system("command -v assimp > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "assimp (Debian assimp-utils) is not installed";
  test::TempDir dir("fbx_export");
  const std::string obj = dir.write("mixed.obj",
                                    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\n"
                                    "v 0 1 0\nv 1 2 0\nf 1 2 5 6\nf 2 3 4 7 5\n"
                                    "f 6 5 7\n");
  const std::string fbx = dir.file("mixed.fbx");
  ASSERT_EQ(std::system(("assimp export " + obj + " " + fbx + " -ffbxa > /dev/null 2>&1").c_str()),
            0);
  const LoadedMesh got = load_mesh(fbx);
  EXPECT_EQ(got.diagnostics.quads, 1u);
  EXPECT_EQ(got.diagnostics.ngons, 1u);
  EXPECT_EQ(got.diagnostics.triangles, 1u);
  EXPECT_EQ(bounds_of(got.mesh).lo, glm::vec3(0.0f));
  EXPECT_EQ(bounds_of(got.mesh).hi, glm::vec3(2.0f, 2.0f, 0.0f));
  auto r = test::run_smoothrt("render " + fbx + " -o " + dir.file("fbx.png") +
                              " --backend cpu --width 32 --height 24");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(MeshImport, EveryFormatRendersFromTheCommandLineAndFromAScene) {
  test::TempDir dir("formats_render");
  const PolyMesh m = cube();
  const std::pair<const char*, std::string> files[] = {
      {"c.ply", test::ply_ascii(m)}, {"cb.ply", test::ply_binary(m)},
      {"c.stl", test::stl_ascii(m)}, {"cb.stl", test::stl_binary(m)},
      {"c.off", test::off_text(m)},  {"c.gltf", test::gltf_embedded(m)},
      {"c.glb", test::glb(m)},       {"c.dae", test::collada(m)}};
  for (const auto& [name, bytes] : files) {
    const std::string path = dir.write(name, bytes), out = dir.file(std::string(name) + ".png");
    auto r = test::run_smoothrt("render " + path + " -o " + out +
                                " --backend cpu --width 32 --height 24");
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output;
    EXPECT_TRUE(fs::exists(out)) << name;
  }
  const std::string scene =
      dir.write("scene.json", R"({"objects": [{"mesh": "cb.ply"}, {"mesh": "c.glb",)"
                              R"( "transform": {"translate": [3, 0, 0]}}]})");
  auto r =
      test::run_smoothrt("render " + scene + " -o " + dir.file("scene.png") +
                         " --backend cpu --width 32 --height 24 --stats " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto stats = nlohmann::json::parse(test::read_file(dir.file("s.json")));
  EXPECT_EQ(stats["input_faces"].get<int>(), 6 + 12);
}

// The point of keeping polygons: the same quads in a PLY and an OBJ are the
// same surface, traced to the same bytes.
TEST(MeshImport, PlyQuadsRenderExactlyTheImageOfTheObjQuads) {
  test::TempDir dir("ply_vs_obj");
  const std::string obj = test::mesh_path("bunny_1k_quad.obj");
  const PolyMesh quads = raw_obj(obj);
  const std::string ply = dir.write("bunny.ply", test::ply_binary(quads));
  const std::string ascii = dir.write("bunny_ascii.ply", test::ply_ascii(quads));
  const std::string args = " --backend cpu --width 96 --height 72 --level 4";
  std::string image[3];
  const std::string inputs[3] = {obj, ply, ascii};
  for (int i = 0; i < 3; ++i) {
    const std::string out = dir.file("o" + std::to_string(i) + ".png");
    auto r = test::run_smoothrt("render " + inputs[i] + " -o " + out + args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    image[i] = test::read_file(out);
  }
  ASSERT_FALSE(image[0].empty());
  EXPECT_TRUE(image[1] == image[0]) << "binary PLY and OBJ renders differ";
  EXPECT_TRUE(image[2] == image[0]) << "ASCII PLY and OBJ renders differ";
}

std::string binary_ply_cube_with(const std::string& patch, std::size_t at) {
  std::string bytes = test::ply_binary(cube());
  const std::size_t body = bytes.find("end_header\n") + 11;
  bytes.replace(body + at, patch.size(), patch);
  return bytes;
}

std::string float_bytes(float f) { return std::string(reinterpret_cast<const char*>(&f), 4); }

TEST(MeshImport, HostileFilesAreRefusedWithExitTwoNamingTheFile) {
  test::TempDir dir("hostile_formats");
  const PolyMesh m = cube();
  const std::string ply = test::ply_ascii(m), bin = test::ply_binary(m);
  std::string garbage;
  for (int i = 0; i < 1001; ++i) garbage += char((i * 197 + 13) % 256);
  const std::string header_only = bin.substr(0, bin.find("end_header\n") + 11);
  std::string huge = bin;
  huge.replace(huge.find("vertex 8"), 8, "vertex 4000000000");
  std::string bad_off = test::off_text(m);
  bad_off.replace(bad_off.rfind('\n', bad_off.size() - 2) + 1, std::string::npos, "4 0 1 2 80\n");
  // The last face line of a text format replaced by `face`.
  auto last_face = [](const std::string& text, const std::string& face) {
    return text.substr(0, text.rfind('\n', text.size() - 2) + 1) + face;
  };
  // A face count one past the faces the data holds.
  std::string ply_short = ply;
  ply_short.replace(ply_short.find("element face 6"), 14, "element face 7");
  // A glTF whose last index names vertex 80 of 8.
  std::string gltf_bad_index = test::gltf_buffer(m);
  gltf_bad_index.replace(gltf_bad_index.size() - 4, 4, std::string("\x50\0\0\0", 4));
  nlohmann::json gltf_doc = test::gltf_document(m, gltf_bad_index, {glm::vec3(0.0f)});
  gltf_doc["buffers"][0]["uri"] =
      "data:application/octet-stream;base64," + test::base64(gltf_bad_index);
  const std::string nan_ply = ply.substr(0, ply.find("end_header\n") + 11) + "nan 0 0\n" +
                              ply.substr(ply.find('\n', ply.find("end_header\n") + 11) + 1);
  struct Case {
    const char* name;
    std::string bytes;
    const char* says;
  };
  const Case cases[] = {
      {"empty.ply", "", "the file is empty"},
      {"garbage.ply", garbage, "cannot read it as .ply"},
      {"garbage.stl", garbage, "cannot read it as .stl"},
      {"garbage.glb", garbage, "cannot read it as .glb"},
      {"garbage.off", garbage, "cannot read it as .off"},
      {"garbage.dae", garbage, "cannot read it as .dae"},
      {"garbage.fbx", garbage, "cannot read it as .fbx"},
      {"nan.ply", nan_ply, "not a finite number"},
      {"inf.ply", binary_ply_cube_with(float_bytes(std::numeric_limits<float>::infinity()), 4),
       "not a finite number"},
      {"huge_coordinate.ply", binary_ply_cube_with(float_bytes(std::nanf("")), 20),
       "not a finite number"},
      // Face 0 starts after the 8 vertices (96 bytes) and its count byte.
      {"bad_index.ply", binary_ply_cube_with(std::string("\x63\0\0\0", 4), 97), "out of range"},
      {"negative_index.ply", binary_ply_cube_with(std::string("\xff\xff\xff\xff", 4), 97),
       "out of range"},
      {"bad_index.off", bad_off, "out of range"},
      // assimp's readers took these for vertex 0, or repeated the last face.
      {"negative_index.off", last_face(test::off_text(m), "4 0 1 2 -1\n"), "not a whole number"},
      {"letter_index.off", last_face(test::off_text(m), "4 0 1 2 x\n"), "not a whole number"},
      {"letter_index.ply", last_face(ply, "4 0 1 2 x\n"), "not a whole number"},
      {"bad_index_ascii.ply", last_face(ply, "4 0 1 2 80\n"), "out of range"},
      {"short_faces.ply", ply_short, "the file ends before face 6"},
      {"bad_index.gltf", gltf_doc.dump(), "out-of-range"},
      {"truncated.ply", bin.substr(0, bin.size() - 30), "cannot read it as .ply"},
      {"header_only.ply", header_only, "the header declares more data"},
      // The fuzzer's first find: assimp allocates what the header declares.
      {"huge_count.ply", huge, "the header declares more data than the file holds"},
      {"huge_count.off", "OFF\n4000000000 1 0\n0 0 0\n", "the header declares more data"},
      {"huge_ascii_count.ply",
       ply.substr(0, ply.find("element vertex")) + "element vertex 99999999999999999999999" +
           ply.substr(ply.find('\n', ply.find("element vertex"))),
       "the header declares more data"},
      // The fuzzer's third find: assimp's PLY reader crashed on these headers.
      // ... and looped for ever on an element line without a count.
      {"no_end_header.ply", ply.substr(0, ply.find("end_header")), "no end_header line"},
      {"element_without_count.ply",
       ply.substr(0, ply.find("element face")) + "element face" +
           ply.substr(ply.find('\n', ply.find("element face"))),
       "an element without a count"},
      {"unknown_type.ply",
       ply.substr(0, ply.find("property float y")) + "property foatl y" +
           ply.substr(ply.find("property float y") + 16),
       "unknown type"},
      {"lines.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n2 1 2\n", "no faces"},
      {"header.glb", std::string("glTF\x02\0\0\0\x0c\0\0\0", 12), "cannot read it as .glb"},
      {"mesh.xyz", ply, "unknown"},
      {"noextension", ply, "unknown input type"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write(c.name, c.bytes), out = dir.file("out.png");
    auto r = test::run_smoothrt(
        "render " + path + " -o " + out + " --backend cpu --width 16 --height 12", "timeout 60");
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_TRUE(contains(r.output, path)) << c.name << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.says)) << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

// What assimp reads fine, the faces check must pass too: a value past a
// line's properties is ignored by both (an element a line).
TEST(MeshImport, AsciiPlyLinesWithExtraValuesStillRead) {
  test::TempDir dir("ply_extra_values");
  const std::string ply = dir.write(
      "extra.ply",
      "ply\nformat ascii 1.0\ncomment values past the properties\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 0 9\n1 0 0 9\n1 1 0 9\n0 1 0 9\n4 0 1 2 3 7\n");
  const LoadedMesh m = load_mesh(ply);
  ASSERT_EQ(m.mesh.face_count(), 1u);
  EXPECT_EQ(m.mesh.face_size(0), 4u);
}

// A .glb's header may claim a JSON chunk of 4 GiB in 20 bytes: the buffer
// lister reads nothing it claims past the file's real size.
TEST(MeshImport, AGlbClaimingMoreThanItHoldsListsNoBuffers) {
  test::TempDir dir("glb_claims");
  std::string glb = "glTF";
  for (std::uint32_t w : {2u, 20u, 0xFFFFFFF0u, 0x4E4F534Au})
    for (int b = 0; b < 4; ++b) glb += char((w >> (8 * b)) & 0xFF);
  EXPECT_TRUE(gltf_buffer_files(dir.write("claims.glb", glb)).empty());
}

// The usual glTF: the JSON in m.gltf, its data in m.bin beside it. The .bin
// is an input like the mesh: no output may overwrite it, a tile's render hash
// covers it, and a FIFO in its place is refused rather than waited on.
TEST(MeshImport, AGltfsExternalBufferIsAnInputOfTheRender) {
  test::TempDir dir("gltf_external");
  const PolyMesh m = cube();
  const std::string buffer = test::gltf_buffer(m);
  nlohmann::json doc = test::gltf_document(m, buffer, {glm::vec3(0.0f)});
  doc["buffers"][0]["uri"] = "m.bin";
  const std::string gltf = dir.write("m.gltf", doc.dump()), bin = dir.write("m.bin", buffer);
  const std::string small = " --backend cpu --width 16 --height 12 --level 2 --quiet";

  for (const std::string& args :
       {"render " + gltf + " -o " + dir.file("o.png") + " --stats " + bin + small,
        "bench " + gltf + " --repeat 1 --width 16 --height 12 --level 2 --json " + bin,
        "tessellate " + gltf + " -o " + bin}) {
    auto r = test::run_smoothrt(args, "timeout 60");
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "glTF buffer")) << args << ": " << r.output;
    EXPECT_EQ(test::read_file(bin), buffer) << args;
  }
  EXPECT_FALSE(fs::exists(dir.file("o.png")));

  // Two bands of one render, the buffer changed between them: not one render.
  auto band = [&](int k) {
    return test::run_smoothrt("render " + gltf + " --tile " + std::to_string(k) + "/2 -o " +
                              dir.file("t" + std::to_string(k) + ".png") + small);
  };
  ASSERT_EQ(band(0).exit_code, 0);
  std::string moved = buffer;
  moved[8] = char(moved[8] ^ 0x01);  // vertex 0's z, one bit
  dir.write("m.bin", moved);
  ASSERT_EQ(band(1).exit_code, 0);
  auto r = test::run_smoothrt("stitch " + dir.file("t0.png") + " " + dir.file("t1.png") + " -o " +
                              dir.file("whole.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "render hash")) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("whole.png")));

  // A FIFO named as the buffer: refused at once, never opened.
  fs::remove(bin);
  ASSERT_EQ(::mkfifo(bin.c_str(), 0600), 0);
  r = test::run_smoothrt("render " + gltf + " -o " + dir.file("f.png") + small, "timeout 60");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "not a regular file")) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("f.png")));
}

TEST(MeshImport, AMeshInASceneWithAnUnknownExtensionIsRefusedNamingTheScene) {
  test::TempDir dir("unknown_scene_mesh");
  dir.write("m.xyz", "whatever");
  const std::string scene = dir.write("s.json", R"({"objects": [{"mesh": "m.xyz"}]})");
  auto r = test::run_smoothrt("render " + scene + " -o " + dir.file("o.png") + " --backend cpu");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "/objects/0")) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown mesh format '.xyz'")) << r.output;
}

}  // namespace
}  // namespace smoothrt
