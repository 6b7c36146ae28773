// smoothrt's public C++ API: smooth coarse quad, triangle and mixed meshes
// into bicubic Bezier and Curved PN patches, tessellate them to arrays, and
// ray trace scenes on Vulkan or the CPU reference.
//
// Plain arrays in, plain arrays out: no Vulkan and no GLM in these headers.
// Every function takes the CLI's option values by the CLI's names ("auto",
// "bezier", "cpu", ...) and throws InputError or RuntimeError
// (smoothrt/errors.h) with the messages the CLI prints.
//
//   #include <smoothrt/smoothrt.h>
//   smoothrt::SmoothMesh m = smoothrt::smooth(smoothrt::read_mesh("cube.obj"), {.level = 8});
//   smoothrt::Image img = smoothrt::render(smoothrt::Scene::load("cube.obj"), {.backend = "cpu"});
//   smoothrt::save_image(img, "cube.png");
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "smoothrt/errors.h"
#include "smoothrt/export.h"
#include "smoothrt/limits.h"
#include "smoothrt/version.h"

namespace smoothrt {

// The library's version, "MAJOR.MINOR.PATCH" (SMOOTHRT_VERSION_STRING is the
// headers').
SMOOTHRT_API const char* version();

// --- meshes -----------------------------------------------------------------

// A polygon mesh as flat arrays: faces of any size from 3 corners up.
struct MeshArrays {
  std::vector<float> positions;            // x, y, z of each vertex
  std::vector<std::uint32_t> face_sizes;   // corners of each face
  std::vector<std::uint32_t> face_vertices;  // each face's vertex indices in turn
};

// Reads any mesh format `smoothrt render` reads (.obj, .ply, .stl, .off,
// .gltf, .glb, .fbx, .dae), repaired as every render repairs it: vertices at
// equal positions welded, degenerate and duplicate faces dropped.
SMOOTHRT_API MeshArrays read_mesh(const std::string& path);

// How a mesh is smoothed and tessellated: `smoothrt tessellate`'s options.
// (Every member of the settings structs has an initialiser, so designated
// initialisers that name a few, `{.level = 4}`, draw no -Wextra warning.)
struct SmoothSettings {
  std::uint32_t level = 8;                  // --level, 1-256
  std::string smoothing = "auto";           // --smoothing: flat | bezier | pn | auto
  std::string normal_weighting = "uniform";  // --normal-weighting: uniform | area | angle
  std::optional<double> crease_angle{};       // --crease-angle, degrees
  std::string normals = "interpolated";     // --normals: interpolated | geometric
  bool weld = true;                         // false: --no-weld
  bool keep_duplicates = false;             // --keep-duplicates
  bool smoothing_groups = true;             // false: --no-smoothing-groups (OBJ files' `s`)
  // false: a vertex whose normal differs on the two sides of a sharp edge
  // (or, flat, between faces) becomes one vertex per normal, so positions,
  // normals and triangles share one index. true: positions stay shared and
  // SmoothMesh::normal_triangles gives each corner its normal, as OBJ's
  // `f v//n` does (what `smoothrt tessellate` writes).
  bool normal_indices = false;
  // Told as reading, smoothing and tessellating begin.
  std::function<void(const std::string&)> stage{};
};

// What smoothing found and took, as `smoothrt tessellate` reports it.
struct SmoothReport {
  std::size_t input_faces = 0;   // the faces smoothed: after the repairs (welding, dropped faces)
  std::size_t triangles = 0, quads = 0, ngons = 0;  // the faces smoothed, by kind
  std::vector<std::string> warnings;  // one line per tolerated problem (dropped faces, ...)
  double smooth_ms = 0.0, tessellate_ms = 0.0;
};

// The smoothed, uniformly tessellated surface.
struct SmoothMesh {
  std::vector<float> positions;           // x, y, z of each vertex
  std::vector<float> normals;             // unit shading normals, x, y, z each
  std::vector<std::uint32_t> triangles;   // 3 vertex indices each, counter-clockwise
  // Empty, and normals[i] is vertex i's; or (SmoothSettings::normal_indices,
  // where some corner needs a normal of its own) 3 normal indices a triangle.
  std::vector<std::uint32_t> normal_triangles;
  std::vector<std::uint32_t> face_ids;    // per triangle: the input face it is part of
  SmoothReport report;
};

// Smooths and tessellates a mesh. `positions` holds x, y, z per vertex,
// `face_sizes` the corners of each face and `face_vertices` their vertex
// indices. face_ids index the faces as given, degenerate ones included.
SMOOTHRT_API SmoothMesh smooth(std::span<const float> positions,
                               std::span<const std::uint32_t> face_sizes,
                               std::span<const std::uint32_t> face_vertices,
                               const SmoothSettings& settings = {});
SMOOTHRT_API SmoothMesh smooth(const MeshArrays& mesh, const SmoothSettings& settings = {});
// The same from a mesh file (any format read_mesh reads), with what only a
// file has: OBJ smoothing groups and crease tags, and line numbers in
// messages. face_ids index the faces the file has after the repairs these
// settings make: read_mesh(path)'s faces, with the default weld and
// keep_duplicates.
SMOOTHRT_API SmoothMesh smooth_file(const std::string& path, const SmoothSettings& settings = {});

// `smoothrt info`: the mesh as loaded (after the repairs `settings` make),
// its edges, OBJ sharpness tags and bounds, and the triangles and memory each
// tessellation level would need: the text `info` prints or, with `json`,
// `info --json`'s object.
SMOOTHRT_API std::string describe_mesh(const std::string& path, const SmoothSettings& settings = {},
                                       bool json = false);

// Writes `mesh` as OBJ with normals (what `smoothrt tessellate` writes),
// with `comment` as its first line; the file appears whole or not at all.
SMOOTHRT_API void write_obj(const SmoothMesh& mesh, const std::string& path,
                            const std::string& comment = "smoothrt");

// --- scenes and rendering ------------------------------------------------------

// A scene as described (SPEC section 4), its meshes not yet read.
class SMOOTHRT_API Scene {
 public:
  // A scene file (.json), a bare mesh (the default scene around it) or, for
  // "", the embedded demo. `progress` hears the fraction of a scene file
  // parsed (a file of a million lights takes seconds).
  static Scene load(const std::string& path, const std::function<void(double)>& progress = {});
  // Scene JSON text; relative mesh paths are read from `base_dir`, and
  // messages name the text as the file `base_dir`/`name` ("./<scene>:3: ...").
  static Scene parse(const std::string& json_text, const std::string& base_dir = ".",
                     const std::string& name = "<scene>");
  // The default scene of a bare mesh around `mesh` (named `name` in messages).
  // The arrays are checked as smooth() checks them, with the same messages.
  static Scene from_mesh(const MeshArrays& mesh, const std::string& name = "mesh");

  // Movable; a moved-from Scene may only be assigned to or destroyed.
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  ~Scene();

  // The files a render of it reads, so that no output overwrites one: the
  // file it was loaded from, every mesh file its objects name (not a mesh
  // held in memory) and the external buffers of each glTF among them.
  // `role` names each in messages: "the input", "the mesh of /objects/2",
  // "the glTF buffer of m.gltf".
  struct File {
    std::string role, path;
  };
  std::vector<File> files() const;

  struct Desc;  // the internal description (host/scene/scene_desc.h)
  const Desc& desc() const { return *desc_; }

 private:
  explicit Scene(std::unique_ptr<Desc> desc);
  std::unique_ptr<Desc> desc_;
};

// `smoothrt render`'s camera flags (SPEC section 8); unset values leave the
// scene's camera. A bare mesh (or a scene without "camera") is framed from
// `up` and `view`; a scene's own camera keeps its place and takes `vfov`.
struct CameraSettings {
  std::optional<std::string> up{};    // --up: x | y | z | -x | -y | -z (default y)
  std::optional<std::string> view{};  // --view "AZIMUTH,ELEVATION" in degrees
  std::optional<float> vfov{};        // --vfov, degrees
  std::optional<std::uint32_t> frames{};  // --frames N: a turntable about the up axis
};

// `smoothrt render`'s options; unset values leave the scene's own.
struct RenderSettings {
  std::string backend = "auto";  // auto | vulkan | cpu
  std::optional<std::uint32_t> device{};  // Vulkan device index (see vulkan_devices())
  std::string gpu_math = "exact";  // exact | native
  std::optional<std::uint32_t> width{}, height{}, spp{}, level{};
  std::optional<std::string> smoothing{};  // flat | bezier | pn | auto, for every object
  std::optional<std::string> geometry{};   // triangles | patches
  std::optional<std::string> bvh{};        // wide | binary
  // The sharp-edge and smoothing flags, for every object (SPEC section 8).
  std::string normal_weighting = "uniform";  // uniform | area | angle
  std::optional<double> crease_angle{};      // degrees
  std::optional<std::string> normals{};      // interpolated | geometric
  bool smoothing_groups = true;              // false: --no-smoothing-groups
  bool weld = true;                          // false: --no-weld
  bool keep_duplicates = false;              // --keep-duplicates
  // color | depth | normal | primid | objid | all. A single AOV traces only
  // what it needs and fills only its array; `all` (the default) fills every
  // array from one trace, as `render --aov all` does.
  std::string aov = "all";
  CameraSettings camera{};
  // none | edges | control: the input polygon edges or the control nets
  // drawn over the colour, hidden lines hidden (colour AOVs only).
  std::string overlay = "none";
  // "K/N" (--tile): trace only band K (from 0, the top) of N horizontal
  // bands of rows; the Image holds those rows.
  std::optional<std::string> tile{};
  unsigned threads = 0;  // CPU threads; 0: every core
  bool quiet = true;     // false: the CPU fallback notice and warnings on stderr
  std::function<void(double)> progress{};  // fraction of a frame done, from the calling thread
  // Told as reading, smoothing, tessellating and building begin.
  std::function<void(const std::string&)> stage{};
};

// A rendered frame, or a band of one (RenderSettings::tile), rows top to bottom.
struct Image {
  std::uint32_t width = 0, height = 0;
  std::uint32_t first_row = 0;     // of the frame: 0 but for a band
  std::uint32_t frame_height = 0;  // the whole frame's rows: height but for a band
  std::uint32_t frame = 0;         // which frame of a turntable (Renderer::render(frame))
  std::vector<float> color;   // linear RGB, 3 per pixel
  std::vector<float> depth;   // distance along the unit primary ray, +inf on a miss
  std::vector<float> normal;  // shading normal at the first hit, 3 per pixel (0 on a miss)
  std::vector<std::int32_t> primid, objid;  // -1 on a miss
  std::string backend, device;  // what traced it: "cpu" or "vulkan", and the device's name
  std::string stats_json;       // what `render --stats` writes (render(); Renderer: stats_json())
};

// Throws the InputError a Renderer would for settings wrong in themselves
// (a value outside its choices, a malformed tile or view, a size out of
// range), so that a caller can refuse them before loading a scene. What
// needs the scene (--up on a scene with its own camera, more bands than
// rows) waits for the Renderer.
SMOOTHRT_API void check_render_settings(const RenderSettings& settings);

// Opens the backend and builds the scene once (reading, smoothing and
// tessellating its meshes, and the BVH), then renders frames of it: the
// frames of a turntable (CameraSettings::frames), or the same frame again.
// It keeps a copy of the settings, callbacks included: what they capture by
// reference must outlive it. Its calls from several threads run one at a
// time (each frame sets the one scene's camera and uses the one backend).
class SMOOTHRT_API Renderer {
 public:
  explicit Renderer(const Scene& scene, const RenderSettings& settings = {});
  // Movable; a moved-from Renderer may only be assigned to or destroyed.
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();

  std::uint32_t frame_count() const;  // CameraSettings::frames, or 1
  // Renders frame `frame` (0 to frame_count() - 1), or its band.
  Image render(std::uint32_t frame = 0);

  const std::string& backend() const;  // "cpu" or "vulkan"
  const std::string& device() const;
  // Why the backend, as set up, may give other bits than the CPU reference
  // (the CPU itself, and a Vulkan device with exact math and declared float
  // controls, promise them: empty).
  const std::vector<std::string>& bit_identity_caveats() const;
  // One line per tolerated problem of the scene's meshes.
  const std::vector<std::string>& warnings() const;
  // Writes `image`, a frame or band this Renderer rendered, as save_image
  // does with the settings' aov, and beside it the placement record stitch()
  // reads: which rows of which frame it holds, the engine that traced it,
  // the version and binary of smoothrt, and `render_hash`. Parts join only
  // when their hashes agree: make it identify the scene and every setting
  // that shapes the pixels (`smoothrt render` hashes the scene's files and
  // its options).
  void save_part(const Image& image, const std::string& path,
                 const std::string& render_hash) const;

  // `render --stats` of every frame rendered so far: rays and times summed,
  // the time counted from the Renderer's construction.
  std::string stats_json() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// One frame: Renderer(scene, settings).render(0), its stats_json() in the Image.
SMOOTHRT_API Image render(const Scene& scene, const RenderSettings& settings = {});

// Writes one AOV of `image` (or `all`) in the format the path's extension
// names, byte for byte what `smoothrt render -o PATH --aov AOV` writes:
// colour as .png, .pfm or .exr, a single AOV as .pfm or .exr, `all` as .exr.
SMOOTHRT_API void save_image(const Image& image, const std::string& path,
                             const std::string& aov = "color");
// Throws the InputError save_image would for a path whose extension cannot
// hold `aov`: a check to make before a long render.
SMOOTHRT_API void check_image_path(const std::string& path, const std::string& aov = "color");

// --- splitting a render across machines (`render --tile`, `stitch`) ----------

// The placement record written beside a part: PATH.json.
SMOOTHRT_API std::string part_record_path(const std::string& image_path);

// What stitch() wrote.
struct StitchedImage {
  std::uint32_t width = 0, height = 0;  // the whole frame
  std::uint32_t parts = 0;              // the bands joined
  std::string aov, format;              // as render's --aov names it; png | pfm | exr
};

// `smoothrt stitch`: joins the parts of one render (in any order) into the
// image a one-machine render writes, byte for byte, in their format. Refuses
// parts of different renders, a band missing or given twice, and parts
// traced by engines that do not all promise the CPU reference's bits.
SMOOTHRT_API StitchedImage stitch(const std::vector<std::string>& parts,
                                  const std::string& output);

// --- benchmarks ------------------------------------------------------------------

// `smoothrt bench`'s options.
struct BenchSettings {
  // The scene flags and the engine. backend: cpu | vulkan | auto, or all:
  // every backend this build has. threads 0: every core (the JSON records
  // the count). aov, camera, overlay, tile and the callbacks are not read.
  RenderSettings render{.backend = "cpu"};
  unsigned repeat = 3;  // traces per figure, the fastest counting (1-100)
  // --json: where the figures go as JSON ("": nowhere; bench() returns them too).
  std::string json_output{};
  // Told each line of the table as it is measured, the header first.
  std::function<void(const std::string&)> print{};
};

// `smoothrt bench`: loading, smoothing, tessellation, the BVH and tracing of
// each input timed on each backend (a depth render of camera rays, and the
// full render), with the triangle tessellations beside a patch render and,
// in a build with Embree, Embree on the same triangles and rays. Returns the
// --json document: one run's SPEC section 7 keys at the top, every run in `runs`.
SMOOTHRT_API std::string bench(const std::vector<std::string>& inputs,
                               const BenchSettings& settings = {});

// --- devices and conformance ---------------------------------------------------

struct DeviceInfo {
  std::uint32_t index = 0;  // what RenderSettings::device takes
  std::string name, type, driver, api_version;
  std::string unusable_reason;  // empty when the tracer can run on it
  // What the device guarantees for 32-bit floats (Vulkan 1.2 float controls;
  // empty before 1.2), and why it cannot promise the CPU reference's bits
  // with exact GPU math (empty: it promises them).
  std::string float_controls;
  std::vector<std::string> bit_identity_caveats;
};

struct VulkanDevices {
  std::vector<DeviceInfo> devices;
  std::optional<std::uint32_t> auto_pick;  // backend "auto"'s device; none: the CPU
  std::string no_vulkan_reason;  // why there is no Vulkan at all; empty when there is
  bool compiled_in = true;       // false: this build has no Vulkan backend
};

// The Vulkan devices (`smoothrt devices`).
SMOOTHRT_API VulkanDevices vulkan_devices();

// Which AOVs decide a conformance verdict (`conform --aov`).
struct ConformanceAovs {
  bool color = true, depth = true, normal = true, primid = true, objid = true;
};

struct ConformanceResult {
  bool passed = false;
  std::uint64_t pixels = 0;
  std::uint64_t bit_different = 0;      // pixels whose output bytes differ at all
  std::uint64_t primid_mismatches = 0, objid_mismatches = 0;
  int max_color_diff = 0;               // 0-255
  double p999_color_diff = 0.0;         // 99.9th percentile of each pixel's largest byte diff
  std::uint64_t over_tolerance = 0;     // pixels whose colour differs past the tolerance
  double max_depth_rel_diff = 0.0;      // over pixels both hit
  double max_normal_diff = 0.0;         // largest component difference
  std::int64_t ray_count_difference = 0;  // Vulkan's rays less the CPU's
  Image vulkan, cpu;                    // the two renders, every AOV
  // 8-bit RGB, rows top to bottom: each pixel's largest colour byte
  // difference times 32 in red, full green where the primid differs.
  std::vector<std::uint8_t> diff_rgb8;
};

// `smoothrt conform`: a Vulkan device against the CPU reference, scene by
// scene, the device opened once. Throws RuntimeError when there is no usable
// Vulkan device (settings.device picks one; settings.backend is not read).
class SMOOTHRT_API Conformance {
 public:
  explicit Conformance(const RenderSettings& settings = {});
  // Movable; a moved-from Conformance may only be assigned to or destroyed.
  Conformance(Conformance&&) noexcept;
  Conformance& operator=(Conformance&&) noexcept;
  ~Conformance();

  const std::string& device() const;
  // The device's float controls, and why it cannot promise the CPU's bits
  // with these settings (gpu_math "native" is one reason); empty: promised.
  const std::string& float_controls() const;
  const std::vector<std::string>& bit_identity_caveats() const;

  // Renders `scene` on both and compares them. Passes when both traced the
  // same rays and, for each AOV of `aovs`, no id differs, depth and normal
  // are equal and at most 1e-4 of the pixels differ in colour; with
  // `bit_identical`, only when every pixel has the same bits.
  ConformanceResult compare(const Scene& scene, const ConformanceAovs& aovs = {},
                            bool bit_identical = false);

  // Messages of the Vulkan validation layer so far (SMOOTHRT_VALIDATION=1).
  static std::uint64_t validation_messages();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// An 8-bit RGB image (rows top to bottom) as PNG, written whole or not at all.
SMOOTHRT_API void save_png(std::uint32_t width, std::uint32_t height,
                           std::span<const std::uint8_t> rgb, const std::string& path);

}  // namespace smoothrt
