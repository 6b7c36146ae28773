// The README's C++ example: smooth a cube's six quads, then render it.
#include <smoothrt/smoothrt.h>

#include <cstdio>

int main() {
  smoothrt::MeshArrays cube{{-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1,
                             -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1},
                            {4, 4, 4, 4, 4, 4},
                            {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 3, 7, 6, 2, 1, 2, 6, 5, 0, 4, 7, 3}};
  const smoothrt::SmoothMesh mesh = smoothrt::smooth(cube, {.level = 8, .smoothing = "bezier"});
  std::printf("%zu triangles, %zu vertices\n", mesh.triangles.size() / 3, mesh.positions.size() / 3);
  const smoothrt::Image image = smoothrt::render(smoothrt::Scene::from_mesh(cube),
                                                 {.backend = "cpu", .width = 320, .height = 240});
  smoothrt::save_image(image, "cube.png");
}
