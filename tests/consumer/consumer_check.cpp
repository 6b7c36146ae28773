// Checks what the public API computes, from outside the project: built
// against an installed smoothrt (tests/install/consumer_test.sh). Prints
// "consumer: ok" and exits 0 when every check holds.
#include <smoothrt/smoothrt.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::printf("consumer: FAILED: %s\n", what.c_str());
    ++failures;
  }
}

smoothrt::MeshArrays unit_cube() {
  return {{-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1},
          {4, 4, 4, 4, 4, 4},
          {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 3, 7, 6, 2, 1, 2, 6, 5, 0, 4, 7, 3}};
}

// Outward axis of each cube face above, in face order.
const int kFaceAxis[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}};

void check_smooth() {
  const smoothrt::SmoothMesh m = smoothrt::smooth(unit_cube(), {.level = 4});
  // 6 quads x 2 L^2 triangles; one shared lattice: 8 corners, 12 edges x
  // (L-1), 6 faces x (L-1)^2.
  check(m.triangles.size() == 3 * 192, "192 triangles at level 4");
  check(m.positions.size() == 3 * (8 + 12 * 3 + 6 * 9), "98 vertices at level 4");
  check(m.normals.size() == m.positions.size(), "a normal per vertex");
  check(m.face_ids.size() == 192, "a face id per triangle");
  std::vector<int> per_face(6, 0);
  for (std::size_t t = 0; t < m.face_ids.size(); ++t) {
    const std::uint32_t f = m.face_ids[t];
    if (f >= 6) { check(false, "face id in range"); continue; }
    ++per_face[f];
    // The triangle's centroid lies on the side of the cube its face is on.
    float c[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) c[a] += m.positions[3 * m.triangles[3 * t + k] + a] / 3.0f;
    const float along = c[0] * kFaceAxis[f][0] + c[1] * kFaceAxis[f][1] + c[2] * kFaceAxis[f][2];
    if (!(along > 0.5f))
      check(false, "triangle " + std::to_string(t) + " lies on face " + std::to_string(f));
  }
  for (int f = 0; f < 6; ++f) check(per_face[f] == 32, "32 triangles of face " + std::to_string(f));
  for (std::size_t v = 0; v < m.normals.size(); v += 3) {
    const double len = std::hypot(m.normals[v], m.normals[v + 1], m.normals[v + 2]);
    if (std::abs(len - 1.0) > 1e-5) { check(false, "unit normals"); break; }
  }
  // The corners stay where they are (the patches interpolate them).
  check(m.positions[0] == -1 && m.positions[1] == -1 && m.positions[2] == -1, "corner 0 kept");

  // Flat: the polygons themselves, two triangles a quad, normals split per face.
  const smoothrt::SmoothMesh flat = smoothrt::smooth(unit_cube(), {.smoothing = "flat"});
  check(flat.triangles.size() == 3 * 12, "flat cube: 12 triangles");
  check(flat.positions.size() == 3 * 24, "flat cube: 24 vertices (4 per face normal)");
}

void check_errors() {
  smoothrt::MeshArrays bad = unit_cube();
  bad.face_vertices[5] = 9;
  try {
    (void)smoothrt::smooth(bad);
    check(false, "an index out of range is refused");
  } catch (const smoothrt::InputError& e) {
    check(std::string(e.what()) == "mesh: face 1 uses vertex 9 of 8",
          std::string("message: ") + e.what());
  }
  try {
    (void)smoothrt::smooth(unit_cube(), {.level = 0});
    check(false, "level 0 is refused");
  } catch (const smoothrt::InputError&) {
  }
  // A scene file is read at once, its meshes when the scene is rendered.
  try {
    (void)smoothrt::Scene::load("no/such/scene.json");
    check(false, "a missing scene file is refused");
  } catch (const smoothrt::InputError& e) {
    check(std::string(e.what()).find("no/such/scene.json") == 0,
          std::string("message: ") + e.what());
  }
  try {
    (void)smoothrt::render(smoothrt::Scene::load("no/such/mesh.obj"), {.backend = "cpu"});
    check(false, "a missing mesh is refused");
  } catch (const smoothrt::InputError& e) {
    check(std::string(e.what()).find("no/such/mesh.obj") == 0, std::string("message: ") + e.what());
  }
}

void check_render() {
  const smoothrt::Scene scene = smoothrt::Scene::from_mesh(unit_cube(), "cube");
  const smoothrt::Image image =
      smoothrt::render(scene, {.backend = "cpu", .width = 40, .height = 30, .level = 4});
  check(image.width == 40 && image.height == 30, "40x30");
  check(image.color.size() == 40 * 30 * 3 && image.depth.size() == 40 * 30, "every AOV filled");
  const std::size_t centre = 15 * 40 + 20;
  check(image.objid[centre] == 0 && image.primid[centre] >= 0, "the centre pixel sees the cube");
  check(std::isfinite(image.depth[centre]) && image.depth[centre] > 0, "a finite depth there");
  check(image.objid[0] == -1 && std::isinf(image.depth[0]), "the corner pixel sees nothing");
  check(image.backend == "cpu", "rendered on the CPU");
  check(image.stats_json.find("\"triangles\": 192") != std::string::npos,
        "stats name 192 triangles");
  smoothrt::save_image(image, "consumer.png");
  std::ifstream png("consumer.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  check(std::string(magic + 1, 3) == "PNG", "a PNG written");
}

// A two-band turntable through the Renderer, its parts stitched: the
// whole of `render --tile` and `stitch` from outside.
void check_split_turntable() {
  const smoothrt::Scene scene = smoothrt::Scene::from_mesh(unit_cube(), "cube");
  smoothrt::RenderSettings settings{.backend = "cpu", .width = 24, .height = 16, .level = 2,
                                    .aov = "color"};
  settings.camera.frames = 3;
  std::vector<std::string> parts;
  std::vector<float> rows;
  for (const char* tile : {"0/2", "1/2"}) {
    settings.tile = tile;
    smoothrt::Renderer renderer(scene, settings);
    check(renderer.frame_count() == 3, "three frames");
    const smoothrt::Image band = renderer.render(2);
    check(band.height == 8 && band.frame_height == 16 && band.frame == 2, "band of frame 2");
    rows.insert(rows.end(), band.color.begin(), band.color.end());
    parts.push_back(std::string("consumer_part") + tile[0] + ".png");
    renderer.save_part(band, parts.back(), "consumer");
  }
  const smoothrt::StitchedImage joined = smoothrt::stitch(parts, "consumer_joined.png");
  check(joined.width == 24 && joined.height == 16 && joined.parts == 2, "two bands joined");
  settings.tile.reset();
  smoothrt::Renderer whole(scene, settings);
  check(whole.render(2).color == rows, "the bands are the frame's rows");
  check(whole.render(0).color != rows, "frame 0 is another view");
}

}  // namespace

int main() {
  check(std::string(smoothrt::version()) == SMOOTHRT_VERSION_STRING, "headers and library agree");
  try {
    check_smooth();
    check_errors();
    check_render();
    check_split_turntable();
  } catch (const std::exception& e) {
    std::printf("consumer: FAILED: unexpected exception: %s\n", e.what());
    return 1;
  }
  if (failures) return 1;
  std::printf("consumer: ok (smoothrt %s)\n", smoothrt::version());
  return 0;
}
