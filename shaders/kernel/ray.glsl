// Rays, hits and the camera of SPEC section 4.
#ifndef SMOOTHRT_KERNEL_RAY_GLSL
#define SMOOTHRT_KERNEL_RAY_GLSL

#include "math.glsl"

struct Ray {
  vec3 origin;
  vec3 dir;          // unit length
  vec3 inv_dir;      // 1 / dir, with zero components replaced by a tiny signed value
  vec3 origin_term;  // origin * inv_dir, so a slab distance is one multiply and one subtract
  // The ray-aligned frame of the watertight triangle test (Woop, Benthin &
  // Wald 2013): kz the axis where dir is largest, kx and ky the other two;
  // shear = (dir[kx] / dir[kz], dir[ky] / dir[kz], 1 / dir[kz]).
  int kx;
  int ky;
  int kz;
  vec3 shear;
};

struct Hit {
  float t;
  uint tri;  // index into the triangle arrays (BVH order), kNoPrim on a miss
  float u;   // barycentric weight of v1
  float v;   // barycentric weight of v2
};

// A zero direction component would give 0 * inf = NaN in the slab test; a
// tiny value of the same sign keeps every slab distance finite (DESIGN.md).
float k_safe_reciprocal(float d) {
  float tiny = 1.0e-20f;
  float safe = (d >= 0.0f) ? k_max(d, tiny) : k_min(d, -tiny);
  return k_div(1.0f, safe);
}

Ray make_ray(IN(vec3) origin, IN(vec3) dir) {
  Ray r;
  r.origin = origin;
  r.dir = dir;
  r.inv_dir = vec3(k_safe_reciprocal(dir.x), k_safe_reciprocal(dir.y), k_safe_reciprocal(dir.z));
  precise vec3 term = origin * r.inv_dir;
  r.origin_term = term;
  float ax = k_abs(dir.x);
  float ay = k_abs(dir.y);
  float az = k_abs(dir.z);
  r.kz = (ax >= ay && ax >= az) ? 0 : ((ay >= az) ? 1 : 2);
  r.kx = r.kz == 2 ? 0 : r.kz + 1;
  r.ky = r.kx == 2 ? 0 : r.kx + 1;
  float dz = dir[r.kz];
  r.shear = vec3(k_div(dir[r.kx], dz), k_div(dir[r.ky], dz), k_div(1.0f, dz));
  return r;
}

Hit no_hit(float t_max) {
  Hit h;
  h.t = t_max;
  h.tri = kNoPrim;
  h.u = 0.0f;
  h.v = 0.0f;
  return h;
}

// Pinhole camera: (sx, sy) is a position inside the image in pixels, y = 0 the top row.
Ray camera_ray(IN(FrameParams) frame, float sx, float sy) {
  precise float a = (k_div(2.0f * sx, float(frame.width)) - 1.0f) * frame.tan_half_vfov * frame.aspect;
  precise float b = (1.0f - k_div(2.0f * sy, float(frame.height))) * frame.tan_half_vfov;
  precise vec3 d = frame.cam_forward + frame.cam_right * a + frame.cam_up * b;
  return make_ray(frame.cam_eye, k_normalize(d));
}

#endif
