# The README's Python example: smooth a cube with numpy, render it, save a PNG with Pillow.
import numpy as np
from PIL import Image
import smoothrt

V = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)], dtype=np.float32)
F = np.array([[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [1, 3, 7, 5], [0, 4, 6, 2]])
mesh = smoothrt.smooth(V, F, level=8, smoothing="auto")
print(len(mesh.triangles), "triangles; face of each:", np.bincount(mesh.face_ids))
rgb, stats = smoothrt.render((V, F), backend="auto", width=320, height=240)
srgb = np.where(rgb <= 0.0031308, 12.92 * rgb, 1.055 * np.power(rgb, 1 / 2.4) - 0.055)
Image.fromarray((np.clip(srgb, 0, 1) * 255 + 0.5).astype(np.uint8)).save("cube.png")
print(stats["backend"], stats["device"], stats["trace_ms"], "ms")
