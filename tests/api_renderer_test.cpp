// The public API's Renderer, split renders, mesh description and bench: the
// whole of what `smoothrt render`, `stitch`, `info` and `bench` do, checked
// on what they compute (pixels of frames and bands, joined bytes, counts).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "smoothrt/smoothrt.h"
#include "test_support.h"

namespace smoothrt {
namespace {

using test::mesh_path;
using test::read_file;

std::string error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

RenderSettings small(const std::string& aov = "all") {
  return {.backend = "cpu", .width = 40, .height = 30, .level = 2, .aov = aov};
}

TEST(ApiRenderer, TurntableFramesTurnAndTheirStatsAddUp) {
  const Scene scene = Scene::load(mesh_path("bunny_hybrid.obj"));
  RenderSettings settings = small();
  settings.camera.frames = 4;
  Renderer renderer(scene, settings);
  ASSERT_EQ(renderer.frame_count(), 4u);
  const Image first = renderer.render(0);
  const Image second = renderer.render(1);
  // Frame 0 of a turntable is the plain render's view; the next one has turned.
  EXPECT_EQ(first.color, render(scene, small()).color);
  EXPECT_NE(second.color, first.color);
  EXPECT_EQ(second.frame, 1u);
  EXPECT_EQ(error_of([&] { (void)renderer.render(4); }), "frame 4: the render has frames 0 to 3");

  const nlohmann::json stats = nlohmann::json::parse(renderer.stats_json());
  const nlohmann::json one = nlohmann::json::parse(render(scene, small()).stats_json);
  EXPECT_EQ(stats["frames"], 4);
  EXPECT_EQ(stats["primary_rays"].get<std::uint64_t>(),
            2 * one["primary_rays"].get<std::uint64_t>());  // two frames rendered so far
  EXPECT_EQ(stats["triangles"], one["triangles"]);
  EXPECT_EQ(renderer.backend(), "cpu");
  EXPECT_TRUE(renderer.bit_identity_caveats().empty());  // the CPU is the reference
}

TEST(ApiRenderer, BandsHoldTheirRowsOfTheWholeFrame) {
  const Scene scene = Scene::load(mesh_path("bunny_hybrid.obj"));
  const Image whole = render(scene, small());
  std::vector<float> depth;
  std::vector<std::int32_t> primid;
  std::uint32_t next_row = 0;
  for (const char* tile : {"0/3", "1/3", "2/3"}) {
    RenderSettings settings = small();
    settings.tile = tile;
    const Image band = Renderer(scene, settings).render();
    EXPECT_EQ(band.first_row, next_row) << tile;
    EXPECT_EQ(band.frame_height, 30u);
    EXPECT_EQ(band.depth.size(), std::size_t(band.width) * band.height);
    next_row += band.height;
    depth.insert(depth.end(), band.depth.begin(), band.depth.end());
    primid.insert(primid.end(), band.primid.begin(), band.primid.end());
  }
  EXPECT_EQ(next_row, 30u);
  EXPECT_EQ(depth, whole.depth);
  EXPECT_EQ(primid, whole.primid);
  RenderSettings bad = small();
  bad.tile = "3/3";
  EXPECT_NE(error_of([&] { Renderer(scene, bad); }).find("--tile"), std::string::npos);
}

TEST(ApiRenderer, SavedPartsStitchIntoTheWholeImagesBytes) {
  const test::TempDir dir("api_parts");
  const Scene scene = Scene::load(mesh_path("bunny_hybrid.obj"));
  save_image(render(scene, small("color")), dir.file("whole.png"), "color");
  std::vector<std::string> parts;
  for (const char* tile : {"1/2", "0/2"}) {  // any order
    RenderSettings settings = small("color");
    settings.tile = tile;
    Renderer renderer(scene, settings);
    parts.push_back(dir.file(std::string("part") + tile[0] + ".png"));
    renderer.save_part(renderer.render(), parts.back(), "hash-of-this-render");
  }
  const StitchedImage joined = stitch(parts, dir.file("joined.png"));
  EXPECT_EQ(joined.width, 40u);
  EXPECT_EQ(joined.height, 30u);
  EXPECT_EQ(joined.parts, 2u);
  EXPECT_EQ(read_file(dir.file("joined.png")), read_file(dir.file("whole.png")));

  // A part of another render (another hash) is refused, and nothing is written.
  RenderSettings settings = small("color");
  settings.tile = "0/2";
  Renderer other(scene, settings);
  other.save_part(other.render(), dir.file("other0.png"), "another render");
  const std::string message =
      error_of([&] { (void)stitch({dir.file("other0.png"), parts[0]}, dir.file("mixed.png")); });
  EXPECT_NE(message.find("render hash"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(dir.file("mixed.png")));
  // Only this render's own bands are its parts.
  const Image whole = render(scene, small("color"));
  EXPECT_NE(error_of([&] { other.save_part(whole, dir.file("w.png"), "h"); }).find("not a frame or band"),
            std::string::npos);
  EXPECT_EQ(error_of([] { (void)stitch({}, "x.png"); }), "stitch: no parts given");
}

TEST(ApiRenderer, OverlaysDrawOnTheColourOnly) {
  const Scene scene = Scene::load(mesh_path("bunny_hybrid.obj"));
  RenderSettings edges = small("color");
  edges.overlay = "edges";
  const Image drawn = render(scene, edges);
  const Image plain = render(scene, small("color"));
  std::size_t changed = 0;
  for (std::size_t i = 0; i < plain.color.size(); ++i) changed += drawn.color[i] != plain.color[i];
  EXPECT_GT(changed, 0u);
  EXPECT_LT(changed, plain.color.size());  // lines, not a repaint
  RenderSettings depth = small("depth");
  depth.overlay = "edges";
  EXPECT_EQ(error_of([&] { (void)render(scene, depth); }),
            "--overlay draws over the colour image; it cannot go with --aov depth");
}

TEST(ApiRenderer, SettingsAreCheckedWithoutAScene) {
  RenderSettings bad_view{.camera = {.view = "30"}};
  EXPECT_NE(error_of([&] { check_render_settings(bad_view); }).find("--view '30'"),
            std::string::npos);
  RenderSettings bad_tile{.tile = "2"};
  EXPECT_NE(error_of([&] { check_render_settings(bad_tile); }).find("--tile"), std::string::npos);
  RenderSettings overlay_on_depth{.aov = "depth", .overlay = "control"};
  EXPECT_EQ(error_of([&] { check_render_settings(overlay_on_depth); }),
            "--overlay draws over the colour image; it cannot go with --aov depth");
  RenderSettings no_frames;
  no_frames.camera.frames = 0;
  EXPECT_EQ(error_of([&] { check_render_settings(no_frames); }),
            "--frames 0 is outside 1 to 100000");
  EXPECT_EQ(error_of([] { check_render_settings({}); }), "no error");
}

TEST(ApiRenderer, ImagePathsAreCheckedBeforeTheWork) {
  EXPECT_NE(error_of([] { check_image_path("x.png", "depth"); }).find("x.png"), std::string::npos);
  EXPECT_EQ(error_of([] { check_image_path("x.exr", "all"); }), "no error");
}

// A 0x0 IHDR is a file no PNG reader opens: refused, nothing written.
TEST(ApiRenderer, SavePngRefusesAnImageWithoutPixels) {
  const test::TempDir dir("api_png");
  const std::string path = dir.file("z.png");
  EXPECT_EQ(error_of([&] { save_png(0, 0, {}, path); }),
            path + ": a PNG needs at least one pixel, not 0x0");
  EXPECT_EQ(error_of([&] { save_png(0, 5, {}, path); }),
            path + ": a PNG needs at least one pixel, not 0x5");
  EXPECT_TRUE(dir.empty());
  const std::vector<std::uint8_t> one_pixel{255, 0, 0};
  EXPECT_EQ(error_of([&] { save_png(1, 1, one_pixel, path); }), "no error");
}

// A .gltf's external buffer is a file the render reads too.
TEST(ApiRenderer, SceneFilesIncludeAGltfsExternalBuffers) {
  const test::TempDir dir("api_gltf_files");
  const std::string gltf = dir.write(
      "m.gltf", R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4, "uri": "m%20data.bin"},)"
                R"( {"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}]})");
  const std::vector<Scene::File> gltf_files = Scene::load(gltf).files();
  ASSERT_EQ(gltf_files.size(), 2u);
  EXPECT_EQ(gltf_files[1].role, "the glTF buffer of " + gltf);
  EXPECT_EQ(gltf_files[1].path, dir.file("m data.bin"));
}

TEST(ApiRenderer, SceneFilesNameTheInputAndItsMeshes) {
  const test::TempDir dir("api_files");
  const std::string scene_path = dir.write(
      "s.json", "{\"objects\": [{\"mesh\": \"" + mesh_path("catmark_cube.obj") + "\"}]}");
  const std::vector<Scene::File> files = Scene::load(scene_path).files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].role, "the input");
  EXPECT_EQ(files[0].path, scene_path);
  EXPECT_EQ(files[1].role, "the mesh of /objects/0");
  EXPECT_TRUE(Scene::load("").files().empty());  // the demo's mesh is compiled in
}

TEST(ApiRenderer, DescribeMeshCountsTheCube) {
  const nlohmann::json info =
      nlohmann::json::parse(describe_mesh(mesh_path("catmark_cube.obj"), {}, /*json=*/true));
  EXPECT_EQ(info["vertices"], 8);
  EXPECT_EQ(info["faces"]["quads"], 6);
  EXPECT_EQ(info["edges"]["total"], 12);
  EXPECT_EQ(info["edges"]["boundary"], 0);
  const std::string text = describe_mesh(mesh_path("catmark_cube.obj"));
  EXPECT_NE(text.find("catmark_cube.obj"), std::string::npos) << text;
}

TEST(ApiRenderer, BenchReportsEveryRunAndPrintsItsTable) {
  std::vector<std::string> lines;
  BenchSettings settings;
  settings.render.width = 32;
  settings.render.height = 24;
  settings.render.level = 2;
  settings.repeat = 1;
  settings.print = [&](const std::string& line) { lines.push_back(line); };
  const nlohmann::json out = nlohmann::json::parse(bench({mesh_path("catmark_cube.obj")}, settings));
  ASSERT_EQ(out["runs"].size(), 1u);
  EXPECT_EQ(out["backend"], "cpu");
  // Level 2 of six quads: 6 * 2 * 2 * 2 triangles.
  EXPECT_EQ(out["triangles"], 48);
  EXPECT_GT(out["primary_mrays_per_s"].get<double>(), 0.0);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[0].rfind("input", 0), 0u);
  EXPECT_EQ(lines[1].rfind("catmark_cube.obj", 0), 0u);
  settings.repeat = 0;
  EXPECT_EQ(error_of([&] { (void)bench({mesh_path("catmark_cube.obj")}, settings); }),
            "repeat: 0 is outside 1 to 100");
}

}  // namespace
}  // namespace smoothrt
