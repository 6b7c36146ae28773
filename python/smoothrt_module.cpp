// `import smoothrt`: the public C++ API (include/smoothrt/smoothrt.h) for
// numpy. Arrays in and out, the GIL released while the library works, and
// the library's two exception classes as smoothrt.InputError (a ValueError)
// and smoothrt.Error (a RuntimeError) with the CLI's messages.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <smoothrt/smoothrt.h>

namespace py = pybind11;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// A vector's contents as a numpy array of `shape`, without a copy: the array
// owns the vector through a capsule.
template <typename T>
py::array_t<T> to_numpy(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free_when_done);
}

std::vector<float> positions_from(const py::handle& vertices) {
  const FloatArray v = FloatArray::ensure(vertices);
  if (!v || v.ndim() != 2 || v.shape(1) != 3)
    throw smoothrt::InputError("mesh: the vertices must be an (n, 3) array of x, y, z");
  return {v.data(), v.data() + v.size()};
}

// One face's (or every face's) vertex indices, as given: integers, or
// floats that are whole numbers (numpy's default for a list with a 1.0 in
// it). A fraction, NaN or a value out of range is refused naming the face
// and the value as written, where a cast would truncate it (1.7 -> 1) or wrap
// it (-1 -> 4294967295).
void append_indices(const py::handle& values, std::size_t vertex_count, std::size_t first_face,
                    std::size_t corners_per_face, std::vector<std::uint32_t>& corners) {
  const py::array given = py::array::ensure(values);
  if (!given) throw smoothrt::InputError("mesh: the faces must hold vertex indices");
  const char kind = given.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'f')
    throw smoothrt::InputError("mesh: vertex indices must be integers, got an array of dtype " +
                               std::string(py::str(given.dtype())));
  using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
  using Integers = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
  using Unsigned = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>;
  auto refuse = [&](py::ssize_t i, const std::string& value) {
    const std::size_t face = first_face + std::size_t(i) / corners_per_face;
    throw smoothrt::InputError("mesh: face " + std::to_string(face) + " uses vertex " + value +
                               " of " + std::to_string(vertex_count));
  };
  if (kind == 'f') {
    const Doubles d = Doubles::ensure(given);
    for (py::ssize_t i = 0; i < d.size(); ++i) {
      const double x = d.data()[i];
      auto written = [x] { return py::str(py::float_(x)).cast<std::string>(); };
      if (std::isfinite(x) && x != std::floor(x))
        throw smoothrt::InputError("mesh: face " +
                                   std::to_string(first_face + std::size_t(i) / corners_per_face) +
                                   ": vertex index " + written() + " is not a whole number");
      if (!(x >= 0.0 && x < double(vertex_count))) refuse(i, written());
      corners.push_back(std::uint32_t(x));
    }
    return;
  }
  // Each kind through its own 64-bit type, so that no value wraps on the way.
  auto take = [&](const auto& n) {
    for (py::ssize_t i = 0; i < n.size(); ++i) {
      const auto v = n.data()[i];
      bool negative = false;
      if constexpr (std::is_signed_v<decltype(v)>) negative = v < 0;
      if (negative || std::uint64_t(v) >= vertex_count) refuse(i, std::to_string(v));
      corners.push_back(std::uint32_t(v));
    }
  };
  if (kind == 'u')
    take(Unsigned::ensure(given));
  else
    take(Integers::ensure(given));
}

// Faces as an (m, k) array (every face k corners) or as a sequence of index
// sequences (any sizes).
void faces_from(const py::handle& faces, std::size_t vertex_count,
                std::vector<std::uint32_t>& sizes, std::vector<std::uint32_t>& corners) {
  if (py::isinstance<py::array>(faces)) {
    const py::array f = py::array::ensure(faces);
    if (!f || f.ndim() != 2)
      throw smoothrt::InputError("mesh: the faces must be an (m, k) array or a list of lists");
    sizes.assign(std::size_t(f.shape(0)), std::uint32_t(f.shape(1)));
    if (f.shape(1) > 0) append_indices(f, vertex_count, 0, std::size_t(f.shape(1)), corners);
    return;
  }
  for (const py::handle face : faces) {
    const py::array f = py::array::ensure(face);
    if (!f || f.ndim() != 1)
      throw smoothrt::InputError("mesh: each face must be a sequence of vertex indices");
    const std::size_t face_index = sizes.size();
    sizes.push_back(std::uint32_t(f.size()));
    if (f.size() > 0) append_indices(f, vertex_count, face_index, std::size_t(f.size()), corners);
  }
}

smoothrt::MeshArrays mesh_from(const py::handle& vertices, const py::handle& faces) {
  smoothrt::MeshArrays mesh;
  mesh.positions = positions_from(vertices);
  faces_from(faces, mesh.positions.size() / 3, mesh.face_sizes, mesh.face_vertices);
  return mesh;
}

// (V, F) back: F an (m, k) array when every face has k corners, else a list
// of index arrays.
py::tuple mesh_to_python(smoothrt::MeshArrays&& mesh) {
  const py::ssize_t n = py::ssize_t(mesh.positions.size() / 3);
  py::array_t<float> V = to_numpy(std::move(mesh.positions), {n, 3});
  const auto& sizes = mesh.face_sizes;
  const bool uniform = !sizes.empty() && std::all_of(sizes.begin(), sizes.end(),
                                                     [&](auto s) { return s == sizes[0]; });
  if (uniform)
    return py::make_tuple(V, to_numpy(std::move(mesh.face_vertices),
                                      {py::ssize_t(sizes.size()), py::ssize_t(sizes[0])}));
  py::list F;
  std::size_t next = 0;
  for (std::uint32_t s : sizes) {
    F.append(py::array_t<std::uint32_t>(py::ssize_t(s), mesh.face_vertices.data() + next));
    next += s;
  }
  return py::make_tuple(V, F);
}

smoothrt::Scene scene_from(const py::object& scene, const std::string& base_dir) {
  if (scene.is_none()) return smoothrt::Scene::load("");
  if (py::isinstance<py::str>(scene)) return smoothrt::Scene::load(scene.cast<std::string>());
  // A pathlib.Path or any other os.PathLike.
  if (py::hasattr(scene, "__fspath__"))
    return smoothrt::Scene::load(
        py::module_::import("os").attr("fspath")(scene).cast<std::string>());
  if (py::isinstance<py::dict>(scene)) {
    const std::string text = py::module_::import("json").attr("dumps")(scene).cast<std::string>();
    return smoothrt::Scene::parse(text, base_dir, "<scene dict>");
  }
  if (py::isinstance<py::tuple>(scene) && py::len(scene) == 2) {
    const py::tuple vf = scene.cast<py::tuple>();
    return smoothrt::Scene::from_mesh(mesh_from(vf[0], vf[1]));
  }
  throw smoothrt::InputError(
      "scene: expected a path (.json or a mesh), a scene dict, a (vertices, faces) tuple or None "
      "(the demo)");
}

py::object image_to_python(smoothrt::Image&& image, bool aovs) {
  const auto h = py::ssize_t(image.height), w = py::ssize_t(image.width);
  const py::object stats = py::module_::import("json").attr("loads")(image.stats_json);
  py::object color = image.color.empty() ? py::object(py::none())
                                         : py::object(to_numpy(std::move(image.color), {h, w, 3}));
  if (!aovs) return py::make_tuple(color, stats);
  py::dict extra;
  if (!image.depth.empty()) extra["depth"] = to_numpy(std::move(image.depth), {h, w});
  if (!image.normal.empty()) extra["normal"] = to_numpy(std::move(image.normal), {h, w, 3});
  if (!image.primid.empty()) extra["primid"] = to_numpy(std::move(image.primid), {h, w});
  if (!image.objid.empty()) extra["objid"] = to_numpy(std::move(image.objid), {h, w});
  return py::make_tuple(color, stats, extra);
}

}  // namespace

PYBIND11_MODULE(smoothrt, m) {
  m.doc() =
      "smoothrt: smooth coarse quad, triangle and mixed meshes into Bezier and PN patches and ray "
      "trace them on Vulkan or the CPU";
  m.attr("__version__") = smoothrt::version();
  py::register_exception<smoothrt::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<smoothrt::RuntimeError>(m, "Error", PyExc_RuntimeError);

  const py::object SmoothMesh = py::module_::import("collections").attr("namedtuple")(
      "SmoothMesh", "positions normals triangles face_ids");
  m.attr("SmoothMesh") = SmoothMesh;

  m.def("read_mesh",
        [](const std::string& path) {
          smoothrt::MeshArrays mesh;
          {
            py::gil_scoped_release unlocked;
            mesh = smoothrt::read_mesh(path);
          }
          return mesh_to_python(std::move(mesh));
        },
        py::arg("path"),
        "Reads a mesh (.obj .ply .stl .off .gltf .glb .fbx .dae) as render does, welded and "
        "repaired: (V (n, 3) float32, F) with F an (m, k) array when every face has k corners, "
        "else a list of index arrays.");

  // smooth() and smooth_file() take the same keywords.
  auto smooth_settings = [](std::uint32_t level, const std::string& smoothing,
                            const std::string& normal_weighting, std::optional<double> crease_angle,
                            const std::string& normals, bool weld, bool keep_duplicates) {
    smoothrt::SmoothSettings settings;
    settings.level = level;
    settings.smoothing = smoothing;
    settings.normal_weighting = normal_weighting;
    settings.crease_angle = crease_angle;
    settings.normals = normals;
    settings.weld = weld;
    settings.keep_duplicates = keep_duplicates;
    return settings;
  };
  auto smooth_mesh_to_python = [SmoothMesh](smoothrt::SmoothMesh&& out) {
    const auto n = py::ssize_t(out.positions.size() / 3);
    const auto t = py::ssize_t(out.triangles.size() / 3);
    return SmoothMesh(to_numpy(std::move(out.positions), {n, 3}),
                      to_numpy(std::move(out.normals), {n, 3}),
                      to_numpy(std::move(out.triangles), {t, 3}),
                      to_numpy(std::move(out.face_ids), {t}));
  };

  m.def("smooth",
        [=](const py::handle& vertices, const py::handle& faces, std::uint32_t level,
            const std::string& smoothing, const std::string& normal_weighting,
            std::optional<double> crease_angle, const std::string& normals, bool weld,
            bool keep_duplicates) {
          const smoothrt::MeshArrays mesh = mesh_from(vertices, faces);
          const smoothrt::SmoothSettings settings = smooth_settings(
              level, smoothing, normal_weighting, crease_angle, normals, weld, keep_duplicates);
          smoothrt::SmoothMesh out;
          {
            py::gil_scoped_release unlocked;
            out = smoothrt::smooth(mesh, settings);
          }
          return smooth_mesh_to_python(std::move(out));
        },
        py::arg("vertices"), py::arg("faces"), py::arg("level") = 8,
        py::arg("smoothing") = "auto", py::arg("normal_weighting") = "uniform",
        py::arg("crease_angle") = py::none(), py::arg("normals") = "interpolated",
        py::arg("weld") = true, py::arg("keep_duplicates") = false,
        "Smooths and tessellates a polygon mesh (smoothrt tessellate): vertices (n, 3), faces "
        "an (m, k) array or a list of index lists. Returns SmoothMesh(positions (v, 3), "
        "normals (v, 3), triangles (t, 3), face_ids (t,): the input face of each triangle).");

  m.def("smooth_file",
        [=](const std::string& path, std::uint32_t level, const std::string& smoothing,
            const std::string& normal_weighting, std::optional<double> crease_angle,
            const std::string& normals, bool weld, bool keep_duplicates, bool smoothing_groups) {
          smoothrt::SmoothSettings settings = smooth_settings(
              level, smoothing, normal_weighting, crease_angle, normals, weld, keep_duplicates);
          settings.smoothing_groups = smoothing_groups;
          smoothrt::SmoothMesh out;
          {
            py::gil_scoped_release unlocked;
            out = smoothrt::smooth_file(path, settings);
          }
          return smooth_mesh_to_python(std::move(out));
        },
        py::arg("path"), py::arg("level") = 8, py::arg("smoothing") = "auto",
        py::arg("normal_weighting") = "uniform", py::arg("crease_angle") = py::none(),
        py::arg("normals") = "interpolated", py::arg("weld") = true,
        py::arg("keep_duplicates") = false, py::arg("smoothing_groups") = true,
        "smooth() from a mesh file, with what only a file has: OBJ smoothing groups and crease "
        "tags, line numbers in errors. face_ids index the faces of read_mesh(path).");

  // render() and Renderer() take the same keywords: these, in this order.
#define SMOOTHRT_RENDER_ARGS                                                                    \
  py::arg("scene") = py::none(), py::arg("backend") = "auto", py::arg("width") = py::none(),    \
      py::arg("height") = py::none(), py::arg("spp") = py::none(),                              \
      py::arg("level") = py::none(), py::arg("smoothing") = py::none(),                         \
      py::arg("geometry") = py::none(), py::arg("bvh") = py::none(),                            \
      py::arg("gpu_math") = "exact", py::arg("device") = py::none(), py::arg("threads") = 0,    \
      py::arg("aovs") = false, py::arg("quiet") = true, py::arg("base_dir") = ".",              \
      py::arg("up") = py::none(), py::arg("view") = py::none(), py::arg("vfov") = py::none(),   \
      py::arg("overlay") = "none"
  using OptU32 = std::optional<std::uint32_t>;
  using OptStr = std::optional<std::string>;
  auto render_settings = [](const std::string& backend, OptU32 width, OptU32 height, OptU32 spp,
                            OptU32 level, OptStr smoothing, OptStr geometry, OptStr bvh,
                            const std::string& gpu_math, OptU32 device, unsigned threads,
                            bool aovs, bool quiet, OptStr up, OptStr view,
                            std::optional<float> vfov, const std::string& overlay) {
    return smoothrt::RenderSettings{
        .backend = backend, .device = device, .gpu_math = gpu_math, .width = width,
        .height = height, .spp = spp, .level = level, .smoothing = smoothing,
        .geometry = geometry, .bvh = bvh, .aov = aovs ? "all" : "color",
        .camera = {.up = up, .view = view, .vfov = vfov}, .overlay = overlay,
        .threads = threads, .quiet = quiet};
  };

  m.def("render",
        [=](const py::object& scene, const std::string& backend, OptU32 width, OptU32 height,
            OptU32 spp, OptU32 level, OptStr smoothing, OptStr geometry, OptStr bvh,
            const std::string& gpu_math, OptU32 device, unsigned threads, bool aovs, bool quiet,
            const std::string& base_dir, OptStr up, OptStr view, std::optional<float> vfov,
            const std::string& overlay) {
          const smoothrt::Scene s = scene_from(scene, base_dir);
          const smoothrt::RenderSettings settings =
              render_settings(backend, width, height, spp, level, smoothing, geometry, bvh,
                              gpu_math, device, threads, aovs, quiet, up, view, vfov, overlay);
          smoothrt::Image image;
          {
            py::gil_scoped_release unlocked;
            image = smoothrt::render(s, settings);
          }
          return image_to_python(std::move(image), aovs);
        },
        SMOOTHRT_RENDER_ARGS,
        "Ray traces a scene (smoothrt render): a path (.json scene or a mesh), a scene dict (mesh "
        "paths relative to base_dir), a (vertices, faces) tuple (the default scene around it) or "
        "None (the demo). up, view ('AZ,EL' degrees) and vfov place the camera as render's flags "
        "do; overlay 'edges' or 'control' draws the input edges or control nets (colour only). "
        "Returns (image (h, w, 3) float32 linear RGB, stats dict), and with aovs=True a third "
        "item: {'depth', 'normal', 'primid', 'objid'} arrays.");

  // The scene built once, frames of it rendered in turn (a turntable, or one
  // band of rows of each: tile="K/N").
  struct PyRenderer {
    smoothrt::Renderer renderer;
    bool aovs;
  };
  py::class_<PyRenderer>(m, "Renderer",
                         "smoothrt.Renderer(scene, ..., frames=None, tile=None): render()'s "
                         "keywords, the scene built once; .render(frame) per frame.")
      .def(py::init([=](const py::object& scene, const std::string& backend, OptU32 width,
                        OptU32 height, OptU32 spp, OptU32 level, OptStr smoothing,
                        OptStr geometry, OptStr bvh, const std::string& gpu_math,
                        OptU32 device, unsigned threads, bool aovs, bool quiet,
                        const std::string& base_dir, OptStr up, OptStr view,
                        std::optional<float> vfov, const std::string& overlay, OptU32 frames,
                        OptStr tile) {
             const smoothrt::Scene s = scene_from(scene, base_dir);
             smoothrt::RenderSettings settings =
                 render_settings(backend, width, height, spp, level, smoothing, geometry, bvh,
                                 gpu_math, device, threads, aovs, quiet, up, view, vfov, overlay);
             settings.camera.frames = frames;
             settings.tile = tile;
             py::gil_scoped_release unlocked;
             return std::make_unique<PyRenderer>(PyRenderer{smoothrt::Renderer(s, settings), aovs});
           }),
           SMOOTHRT_RENDER_ARGS, py::arg("frames") = py::none(), py::arg("tile") = py::none())
      .def_property_readonly("frame_count",
                             [](const PyRenderer& r) { return r.renderer.frame_count(); })
      .def_property_readonly("backend", [](const PyRenderer& r) { return r.renderer.backend(); })
      .def_property_readonly("device", [](const PyRenderer& r) { return r.renderer.device(); })
      .def_property_readonly("warnings",
                             [](const PyRenderer& r) { return r.renderer.warnings(); })
      .def("render",
           [](PyRenderer& r, std::uint32_t frame) {
             smoothrt::Image image;
             {
               py::gil_scoped_release unlocked;
               image = r.renderer.render(frame);
               image.stats_json = r.renderer.stats_json();
             }
             return image_to_python(std::move(image), r.aovs);
           },
           py::arg("frame") = 0,
           "Frame `frame` (or its band): (rgb, stats) as render() gives, the stats summed over "
           "every frame rendered so far; with aovs=True a third item.");
#undef SMOOTHRT_RENDER_ARGS

  m.def("info",
        [=](const std::string& path, std::uint32_t level, const std::string& smoothing,
            bool weld, bool keep_duplicates) {
          smoothrt::SmoothSettings settings = smooth_settings(
              level, smoothing, "uniform", std::nullopt, "interpolated", weld, keep_duplicates);
          std::string text;
          {
            py::gil_scoped_release unlocked;
            text = smoothrt::describe_mesh(path, settings, /*json=*/true);
          }
          return py::module_::import("json").attr("loads")(text);
        },
        py::arg("path"), py::arg("level") = 8, py::arg("smoothing") = "auto",
        py::arg("weld") = true, py::arg("keep_duplicates") = false,
        "smoothrt info --json as a dict: the mesh's vertices, faces by kind, edges, sharpness "
        "tags, bounds, and the triangles and memory of each tessellation level.");

  m.def("conform",
        [](const py::object& scene, std::optional<std::uint32_t> width,
           std::optional<std::uint32_t> height, std::optional<std::uint32_t> level,
           std::optional<std::string> geometry, const std::string& gpu_math,
           std::optional<std::uint32_t> device, bool bit_identical, const std::string& base_dir) {
          const smoothrt::Scene s = scene_from(scene, base_dir);
          const smoothrt::RenderSettings settings{.device = device, .gpu_math = gpu_math,
                                                  .width = width, .height = height,
                                                  .level = level, .geometry = geometry};
          smoothrt::ConformanceResult r;
          std::string name;
          {
            py::gil_scoped_release unlocked;
            smoothrt::Conformance conformance(settings);
            name = conformance.device();
            r = conformance.compare(s, {}, bit_identical);
          }
          py::dict out;
          out["passed"] = r.passed;
          out["device"] = name;
          out["pixels"] = r.pixels;
          out["bit_different"] = r.bit_different;
          out["primid_mismatches"] = r.primid_mismatches;
          out["objid_mismatches"] = r.objid_mismatches;
          out["max_color_diff"] = r.max_color_diff;
          out["ray_count_difference"] = r.ray_count_difference;
          out["vulkan"] = image_to_python(std::move(r.vulkan), true);
          out["cpu"] = image_to_python(std::move(r.cpu), true);
          return out;
        },
        py::arg("scene") = py::none(), py::arg("width") = py::none(),
        py::arg("height") = py::none(), py::arg("level") = py::none(),
        py::arg("geometry") = py::none(), py::arg("gpu_math") = "exact",
        py::arg("device") = py::none(), py::arg("bit_identical") = false,
        py::arg("base_dir") = ".",
        "smoothrt conform for one scene: renders it on the Vulkan device and on the CPU and "
        "compares them. Returns a dict of the figures, with 'vulkan' and 'cpu' each "
        "(rgb, stats, aovs) as render(aovs=True) gives. Raises smoothrt.Error without Vulkan.");

  m.def("devices", [] {
    const smoothrt::VulkanDevices found = smoothrt::vulkan_devices();
    py::list out;
    for (const smoothrt::DeviceInfo& d : found.devices) {
      py::dict entry;
      entry["index"] = d.index;
      entry["name"] = d.name;
      entry["type"] = d.type;
      entry["driver"] = d.driver;
      entry["api_version"] = d.api_version;
      entry["usable"] = d.unusable_reason.empty();
      entry["auto"] = found.auto_pick && *found.auto_pick == d.index;
      out.append(entry);
    }
    return out;
  }, "The Vulkan devices (smoothrt devices), as dicts; empty without Vulkan.");
}
