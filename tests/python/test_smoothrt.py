"""The Python module against the CLI: the same mesh smoothed, the same scene
rendered, the same errors. Run by ctest (python.pytest) with PYTHONPATH at
the built module and SMOOTHRT_BINARY / SMOOTHRT_SOURCE_DIR set."""
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import smoothrt

BINARY = os.environ["SMOOTHRT_BINARY"]
SOURCE = os.environ["SMOOTHRT_SOURCE_DIR"]
MESHES = os.path.join(SOURCE, "scenes", "meshes")

# A cube, x + 2y + 4z numbering, every face wound outward.
V = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)], dtype=np.float32)
F = np.array([[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [1, 3, 7, 5], [0, 4, 6, 2]])
OUTWARD = np.array([[0, 0, -1], [0, 0, 1], [0, -1, 0], [0, 1, 0], [1, 0, 0], [-1, 0, 0]])


def read_obj(path):
    """Vertices, normals and (vertex, normal) index triangles of an OBJ."""
    v, n, t = [], [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                v.append([float(x) for x in w[1:4]])
            elif w[0] == "vn":
                n.append([float(x) for x in w[1:4]])
            elif w[0] == "f":
                t.append([[int(i) - 1 for i in c.split("//")] for c in w[1:]])
    return np.array(v, np.float32), np.array(n, np.float32), np.array(t)


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF"
        w, h = (int(x) for x in f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    return data.reshape(h, w, 3)[::-1]  # PFM rows run bottom to top


def test_version_is_the_programs():
    out = subprocess.run([BINARY, "--version"], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "smoothrt " + smoothrt.__version__


def test_cube_triangles_lie_on_their_faces():
    m = smoothrt.smooth(V, F, level=4)
    assert m.positions.shape == (98, 3) and m.positions.dtype == np.float32
    assert m.triangles.shape == (192, 3)
    assert np.bincount(m.face_ids).tolist() == [32] * 6
    centroids = m.positions[m.triangles].mean(axis=1)
    along = np.einsum("ij,ij->i", centroids, OUTWARD[m.face_ids])
    assert (along > 0.5).all()
    assert np.allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-5)


def test_smooth_gives_the_tessellate_commands_mesh(tmp_path):
    """smoothrt.smooth on read_mesh's arrays and `smoothrt tessellate` on the
    file: the same positions, normals and triangles (the OBJ prints the
    shortest text that reads back as the same float)."""
    path = os.path.join(MESHES, "bunny_hybrid.obj")
    out = tmp_path / "cli.obj"
    subprocess.run([BINARY, "tessellate", path, "-o", str(out), "--level", "3", "--quiet"],
                   check=True)
    v, n, t = read_obj(out)
    assert (t[:, :, 0] == t[:, :, 1]).all()  # a smooth mesh: normals share the vertex index
    V2, F2 = smoothrt.read_mesh(path)
    m = smoothrt.smooth(V2, F2, level=3)
    assert m.triangles.tolist() == t[:, :, 0].tolist()
    assert np.array_equal(m.positions, v)
    assert np.array_equal(m.normals, n)


def test_mixed_faces_as_a_list_and_face_ids_across_dropped_faces():
    verts = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0.5, 0]]
    faces = [[0, 1, 2, 3], [1, 1, 2], [1, 4, 2]]  # the middle face is degenerate
    m = smoothrt.smooth(verts, faces, level=2, smoothing="flat")
    assert m.face_ids.tolist() == [0, 0, 2]


def test_render_is_the_cli_render(tmp_path):
    mesh = os.path.join(MESHES, "catmark_cube.obj")
    out = tmp_path / "cli.pfm"
    subprocess.run([BINARY, "render", mesh, "--backend", "cpu", "--width", "64", "--height", "48",
                    "--level", "4", "-o", str(out), "--quiet"], check=True)
    rgb, stats = smoothrt.render(mesh, backend="cpu", width=64, height=48, level=4)
    assert rgb.shape == (48, 64, 3) and rgb.dtype == np.float32
    assert np.array_equal(rgb, read_pfm(out))  # the same float bits
    assert stats["backend"] == "cpu" and stats["width"] == 64 and stats["triangles"] > 0


def test_aovs_are_arrays():
    rgb, stats, aovs = smoothrt.render((V, F), backend="cpu", width=40, height=30, aovs=True)
    assert sorted(aovs) == ["depth", "normal", "objid", "primid"]
    assert aovs["depth"].shape == (30, 40) and aovs["normal"].shape == (30, 40, 3)
    assert aovs["objid"][15, 20] == 0 and aovs["primid"][15, 20] >= 0
    assert aovs["objid"][0, 0] == -1 and np.isinf(aovs["depth"][0, 0])
    hit = aovs["objid"] >= 0
    assert np.isfinite(aovs["depth"][hit]).all()
    assert np.allclose(np.linalg.norm(aovs["normal"][hit], axis=-1), 1.0, atol=1e-5)


def test_scene_dict_with_relative_mesh():
    scene = {"camera": {"eye": [0, 0, 6], "target": [0, 0, 0]},
             "image": {"width": 32, "height": 24},
             "objects": [{"mesh": "catmark_cube.obj", "level": 2}]}
    rgb, stats = smoothrt.render(scene, backend="cpu", base_dir=MESHES)
    assert rgb.shape == (24, 32, 3) and stats["triangles"] == 6 * 2 * 4


def test_errors_carry_the_cli_messages(tmp_path):
    with pytest.raises(smoothrt.InputError, match=r"^mesh: face 0 uses vertex 9 of 8$"):
        smoothrt.smooth(V, [[0, 1, 9]])
    with pytest.raises(ValueError, match="level"):
        smoothrt.smooth(V, F, level=0)
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
    cli = subprocess.run([BINARY, "render", str(bad), "--backend", "cpu", "-o",
                          str(tmp_path / "x.png")], capture_output=True, text=True)
    assert cli.returncode == 2
    with pytest.raises(smoothrt.InputError) as err:
        smoothrt.render(str(bad), backend="cpu")
    assert cli.stderr.strip() == "smoothrt: error: " + str(err.value)
    with pytest.raises(smoothrt.InputError, match="backend: 'gpu' is not one of"):
        smoothrt.render((V, F), backend="gpu")


def test_face_indices_are_whole_numbers_in_range_or_refused_as_written():
    """A cast would truncate 1.7 to 1 and wrap -1 to 4294967295; whole floats
    (numpy's dtype for a list with 1.0 in it) are indices like any other."""
    assert np.array_equal(smoothrt.smooth(V, F.astype(float)).triangles,
                          smoothrt.smooth(V, F).triangles)
    for faces, message in [
        (F.astype(float) + 0.5, r"^mesh: face 0: vertex index 0.5 is not a whole number$"),
        ([[0, 1.7, 2]], r"^mesh: face 0: vertex index 1.7 is not a whole number$"),
        (F - 1, r"^mesh: face 0 uses vertex -1 of 8$"),
        ([[0, 1, 2], [0, 2, -3]], r"^mesh: face 1 uses vertex -3 of 8$"),
        (F + 2**40, r"^mesh: face 0 uses vertex 1099511627776 of 8$"),
        (F.astype(np.uint64) + np.uint64(2**63), r"^mesh: face 0 uses vertex 9223372036854775808 of 8$"),
        (np.where(F == 0, np.nan, F), r"^mesh: face 0 uses vertex nan of 8$"),
        (F.astype(bool), "must be integers, got an array of dtype bool"),
        ([[0, None, 2]], "must be integers, got an array of dtype object"),
    ]:
        with pytest.raises(smoothrt.InputError, match=message):
            smoothrt.smooth(V, faces)


def test_a_path_object_is_a_path():
    import pathlib
    mesh = os.path.join(MESHES, "catmark_cube.obj")
    kw = dict(backend="cpu", width=16, height=12, level=2)
    assert np.array_equal(smoothrt.render(pathlib.Path(mesh), **kw)[0], smoothrt.render(mesh, **kw)[0])


@pytest.mark.parametrize("backend", ["cpu", "vulkan"])
def test_threads_sharing_a_renderer_take_turns(backend):
    """Each frame sets the one scene's camera on the one backend: threads
    rendering one Renderer at once got other frames' pixels on the CPU and
    crashed the interpreter on Vulkan."""
    if backend == "vulkan" and not any(d["usable"] for d in smoothrt.devices()):
        pytest.skip("no usable Vulkan device")
    r = smoothrt.Renderer((V, F), backend=backend, width=32, height=24, level=2, frames=6)
    alone = [r.render(k)[0] for k in range(6)]
    wrong = []

    def work(i):
        for k in range(6):
            frame = (k + i) % 6
            try:
                if not np.array_equal(r.render(frame)[0], alone[frame]):
                    wrong.append((i, frame))
            except Exception as e:  # a thread's exception would only be a warning
                wrong.append((i, frame, repr(e)))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert wrong == []


def test_the_gil_is_released_while_rendering():
    """A Python thread keeps running while another renders: the longest gap
    between its ticks stays far below the render's time."""
    done = threading.Event()
    took = []

    def work():
        start = time.perf_counter()
        smoothrt.render((V, F), backend="cpu", width=320, height=240, spp=16, level=16, threads=1)
        took.append(time.perf_counter() - start)
        done.set()

    thread = threading.Thread(target=work)
    longest, last = 0.0, time.perf_counter()
    thread.start()
    while not done.is_set():
        time.sleep(0.001)
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    thread.join()
    assert took[0] > 0.1, "the render is too quick to tell"
    assert longest < took[0] / 2


def test_smooth_file_keeps_the_creases_the_arrays_lose():
    """The pawn's crease tags live in its OBJ: smooth_file honours them (its
    normals jump across the creased rim), smooth on read_mesh's arrays does
    not, and both cover the same faces."""
    path = os.path.join(MESHES, "catmark_pawn_creased.obj")
    creased = smoothrt.smooth_file(path, level=2)
    V2, F2 = smoothrt.read_mesh(path)
    plain = smoothrt.smooth(V2, F2, level=2)
    assert creased.face_ids.tolist() == plain.face_ids.tolist()
    # Split at the creases: more vertices than the one smooth surface.
    assert len(creased.positions) > len(plain.positions)
    with pytest.raises(smoothrt.InputError, match="no/such.obj"):
        smoothrt.smooth_file("no/such.obj")


def test_conform_on_the_vulkan_device():
    if not any(d["usable"] for d in smoothrt.devices()):
        pytest.skip("no usable Vulkan device")
    r = smoothrt.conform(os.path.join(MESHES, "bunny_hybrid.obj"), width=40, height=30,
                         level=3, bit_identical=True)
    assert r["passed"] and r["bit_different"] == 0 and r["pixels"] == 1200
    gpu_rgb, gpu_stats, gpu_aovs = r["vulkan"]
    cpu_rgb, cpu_stats, cpu_aovs = r["cpu"]
    assert gpu_stats["backend"] == "vulkan" and cpu_stats["backend"] == "cpu"
    assert np.array_equal(gpu_rgb, cpu_rgb)
    assert np.array_equal(gpu_aovs["primid"], cpu_aovs["primid"])


def test_camera_flags_and_overlay_are_the_cli_render(tmp_path):
    mesh = os.path.join(MESHES, "bunny_hybrid.obj")
    rgb, _ = smoothrt.render(mesh, backend="cpu", width=40, height=30, level=2,
                             view="60,10", overlay="edges")
    out = tmp_path / "cli.pfm"
    subprocess.run([BINARY, "render", mesh, "--backend", "cpu", "--width", "40", "--height",
                    "30", "--level", "2", "--view", "60,10", "--overlay", "edges", "--quiet",
                    "-o", str(out)], check=True)
    assert np.array_equal(rgb, read_pfm(out))
    plain, _ = smoothrt.render(mesh, backend="cpu", width=40, height=30, level=2)
    assert not np.array_equal(plain, rgb)
    with pytest.raises(smoothrt.InputError, match="--view 'up'"):
        smoothrt.render(mesh, backend="cpu", width=8, height=6, view="up")


def test_info_counts_the_cube():
    info = smoothrt.info(os.path.join(MESHES, "catmark_cube.obj"), level=2)
    assert info["vertices"] == 8
    assert info["faces"]["quads"] == 6
    assert info["edges"]["total"] == 12
    assert info["render"]["triangles"] == 48


def test_renderer_builds_once_and_renders_frames_and_bands():
    mesh = os.path.join(MESHES, "bunny_hybrid.obj")
    kw = dict(backend="cpu", width=40, height=30, level=2)
    whole, one = smoothrt.render(mesh, **kw)
    turntable = smoothrt.Renderer(mesh, frames=3, **kw)
    assert turntable.frame_count == 3 and turntable.backend == "cpu"
    first, _ = turntable.render(0)
    second, stats = turntable.render(1)
    assert np.array_equal(first, whole)  # frame 0 is the plain view
    assert not np.array_equal(second, first)
    assert stats["frames"] == 3
    assert stats["primary_rays"] == 2 * one["primary_rays"]
    band, _, aovs = smoothrt.Renderer(mesh, tile="1/2", aovs=True, **kw).render()
    assert band.shape == (15, 40, 3) and aovs["depth"].shape == (15, 40)
    assert np.array_equal(band, whole[15:])
    with pytest.raises(smoothrt.InputError, match="frames 0 to 2"):
        turntable.render(3)
