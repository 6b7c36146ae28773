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
  // Wald 2013): with kz the axis where dir is largest and kx, ky the other
  // two, a point a (relative to the origin) maps to
  //   (a[kx] - a[kz] dir[kx]/dir[kz], a[ky] - a[kz] dir[ky]/dir[kz], a[kz]/dir[kz]).
  // Written as a matrix (rows: one 1, one shear factor and a zero in the
  // first two) without the per-lane variable index llvmpipe would scalarise,
  // and kept as its columns, the images of the x, y and z axes (fourth lane
  // 0), so shear() is three four-lane multiply-adds.
  vec4 shear_col_x;
  vec4 shear_col_y;
  vec4 shear_col_z;
};

struct Hit {
  float t;
  uint prim;  // a triangle (BVH order) or patch_hit(patch); kNoPrim on a miss
  float u;   // triangles: barycentric weight of v1; patches: the patch parameter u
  float v;   // triangles: weight of v2; patches: v
};

// A zero direction component would give 0 * inf = NaN in the slab test; a
// tiny value of the same sign keeps every slab distance finite (DESIGN.md).
float k_safe_reciprocal(float d) {
  float tiny = 1.0e-20f;
  float safe = (d >= 0.0f) ? k_max(d, tiny) : k_min(d, -tiny);
  return k_div(1.0f, safe);
}

// The ray without its sheared frame: all a box test needs. The walk adds
// the frame (add_ray_frame) only on reaching its first leaf, so a ray that
// leaves at the root's boxes (most camera rays around a small object) never
// pays for it.
Ray make_box_ray(IN(vec3) origin, IN(vec3) dir) {
  Ray r;
  // Component by component: GCC copies a whole vec3 as an 8-byte and a
  // 4-byte move, and the 8-byte load over the two floats the camera ray has
  // just stored cannot be forwarded from them (1-4 % of a CPU depth render).
  r.origin = vec3(origin.x, origin.y, origin.z);
  r.dir = vec3(dir.x, dir.y, dir.z);
  r.inv_dir = vec3(k_safe_reciprocal(dir.x), k_safe_reciprocal(dir.y), k_safe_reciprocal(dir.z));
  precise vec3 term = origin * r.inv_dir;
  r.origin_term = term;
  r.shear_col_x = vec4(0.0f);
  r.shear_col_y = vec4(0.0f);
  r.shear_col_z = vec4(0.0f);
  return r;
}

// Sets the frame of the watertight triangle test from dir and inv_dir.
void add_ray_frame(INOUT(Ray) r) {
  float ax = k_abs(r.dir.x);
  float ay = k_abs(r.dir.y);
  float az = k_abs(r.dir.z);
  // (x, y, z) -> (y, z, x) for kz = x, (z, x, y) for kz = y, (x, y, z) for kz = z.
  // The shear factors multiply by 1/dir[kz] (already in inv_dir: dir[kz] is
  // the largest component, never replaced by the tiny value) rather than
  // divide again: divisions are what an exact kernel pays for on devices
  // that round them loosely (kernel/exact_math.glsl).
  // Rows (-sx, 1, 0), (-sy, 0, 1), (1/dir.x, 0, 0) for kz = x, and so on.
  vec4 x_axis = vec4(1.0f, 0.0f, 0.0f, 0.0f);
  vec4 y_axis = vec4(0.0f, 1.0f, 0.0f, 0.0f);
  if (ax >= ay && ax >= az) {
    precise float sx = r.dir.y * r.inv_dir.x;
    precise float sy = r.dir.z * r.inv_dir.x;
    r.shear_col_x = vec4(-sx, -sy, r.inv_dir.x, 0.0f);
    r.shear_col_y = x_axis;
    r.shear_col_z = y_axis;
  } else if (ay >= az) {
    precise float sx = r.dir.z * r.inv_dir.y;
    precise float sy = r.dir.x * r.inv_dir.y;
    r.shear_col_x = y_axis;
    r.shear_col_y = vec4(-sx, -sy, r.inv_dir.y, 0.0f);
    r.shear_col_z = x_axis;
  } else {
    precise float sx = r.dir.x * r.inv_dir.z;
    precise float sy = r.dir.y * r.inv_dir.z;
    r.shear_col_x = x_axis;
    r.shear_col_y = y_axis;
    r.shear_col_z = vec4(-sx, -sy, r.inv_dir.z, 0.0f);
  }
}

// The whole ray, frame included.
Ray make_ray(IN(vec3) origin, IN(vec3) dir) {
  Ray r = make_box_ray(origin, dir);
  add_ray_frame(r);
  return r;
}

// A vector in the ray's sheared frame: lane k is the dot product of a with
// row k, a.x * row.x + a.y * row.y + a.z * row.z in that order (the rounding
// of k_dot), four lanes at once.
vec3 shear(IN(Ray) r, IN(vec3) a) {
  return vec3(K_ADD_SCALED4(K_ADD_SCALED4(K_SCALE4(r.shear_col_x, a.x), r.shear_col_y, a.y),
                            r.shear_col_z, a.z));
}

Hit no_hit(float t_max) {
  Hit h;
  h.t = t_max;
  h.prim = kNoPrim;
  h.u = 0.0f;
  h.v = 0.0f;
  return h;
}

// Pinhole camera: the unit direction through (sx, sy), a position inside
// the image in pixels, y = 0 the top row. From frame.cam_eye.
vec3 camera_dir(IN(FrameParams) frame, float sx, float sy) {
  precise float a = (k_div(2.0f * sx, float(frame.width)) - 1.0f) * frame.tan_half_vfov * frame.aspect;
  precise float b = (1.0f - k_div(2.0f * sy, float(frame.height))) * frame.tan_half_vfov;
  precise vec3 d = frame.cam_forward + frame.cam_right * a + frame.cam_up * b;
  return k_normalize(d);
}

Ray camera_ray(IN(FrameParams) frame, float sx, float sy) {
  return make_ray(frame.cam_eye, camera_dir(frame, sx, sy));
}

#endif
