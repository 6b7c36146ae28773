// The smooth patches evaluated where the kernel needs them: the point and
// its two partial derivatives (the Newton iteration of patch_intersect.glsl,
// the geometric normal), and the shading normal. The same polynomials as
// host/smooth/control_nets.cpp evaluates in double for the tessellator, here
// in float with every operation spelled out, so C++ and GLSL round alike.
#ifndef SMOOTHRT_KERNEL_PATCH_EVAL_GLSL
#define SMOOTHRT_KERNEL_PATCH_EVAL_GLSL

#include "math.glsl"

// A point of a patch and the partial derivatives there, in the patch's own
// parameters (s, t for quads; the weights of corners 0 and 1 for triangles).
struct PatchFrame {
  vec3 p;
  vec3 du;
  vec3 dv;
};

// Whether a patch of this kind (PatchHeader::kind) is a bicubic quad. The
// K_HAS_*_PATCHES are constants (specialization constants in GLSL), so a scene
// of one kind of patch compiles the other kind's code away: llvmpipe would run
// it under an empty mask.
bool is_quad_patch(uint kind) {
  return K_HAS_QUAD_PATCHES && (!K_HAS_TRI_PATCHES || kind == kPatchQuad);
}

// The cubic Bernstein weights at x.
vec4 bernstein3(float x) {
  precise float y = 1.0f - x;
  precise float yy = y * y;
  precise float xx = x * x;
  return vec4(yy * y, 3.0f * (x * yy), 3.0f * (xx * y), xx * x);
}

// The cubic Bernstein weights at x and their derivatives.
void bernstein3_weights(float x, OUT(vec4) b, OUT(vec4) d) {
  b = bernstein3(x);
  precise float y = 1.0f - x;
  precise float yy = y * y;
  precise float xx = x * x;
  precise float xy = x * y;
  precise float d1 = 3.0f * (yy - 2.0f * xy);
  precise float d2 = 3.0f * (2.0f * xy - xx);
  d = vec4(-3.0f * yy, d1, d2, 3.0f * xx);
}

// a * w.x + b * w.y + c * w.z + d * w.w, in that order, lane by lane: on
// the points' vec4s (the fourth lane is carried along and never read), so
// the C++ kernel blends with SSE (K_*4) what it did one coordinate at a time.
vec4 blend4(IN(vec4) a, IN(vec4) b, IN(vec4) c, IN(vec4) d, IN(vec4) w) {
  return K_ADD_SCALED4(K_ADD_SCALED4(K_ADD_SCALED4(K_SCALE4(a, w.x), b, w.y), c, w.z), d, w.w);
}

// A bicubic net's four columns (control points 4i to 4i + 3) blended along t.
struct NetColumns {
  vec4 c0;
  vec4 c1;
  vec4 c2;
  vec4 c3;
};

NetColumns blend_columns(IN(PatchPoints) q, IN(vec4) w) {
  NetColumns n;
  n.c0 = blend4(q.p[0], q.p[1], q.p[2], q.p[3], w);
  n.c1 = blend4(q.p[4], q.p[5], q.p[6], q.p[7], w);
  n.c2 = blend4(q.p[8], q.p[9], q.p[10], q.p[11], w);
  n.c3 = blend4(q.p[12], q.p[13], q.p[14], q.p[15], w);
  return n;
}

vec3 blend_along_s(IN(NetColumns) n, IN(vec4) w) { return vec3(blend4(n.c0, n.c1, n.c2, n.c3, w)); }

// Bicubic Bezier patch: four columns along t first (and their t
// derivatives), then along s.
PatchFrame eval_quad_patch(IN(PatchPoints) q, float s, float t) {
  vec4 bs;
  vec4 ds;
  vec4 bt;
  vec4 dt;
  bernstein3_weights(s, bs, ds);
  bernstein3_weights(t, bt, dt);
  NetColumns cols = blend_columns(q, bt);
  NetColumns dcols = blend_columns(q, dt);
  PatchFrame f;
  f.p = blend_along_s(cols, bs);
  f.du = blend_along_s(cols, ds);
  f.dv = blend_along_s(dcols, bs);
  return f;
}

// The point alone (the start's corners need no derivatives): the same
// operations as eval_quad_patch's p, so the same bits.
vec3 quad_patch_point(IN(PatchPoints) q, float s, float t) {
  return blend_along_s(blend_columns(q, bernstein3(t)), bernstein3(s));
}

// (a0 - b0) w.x + (a1 - b1) w.y + (a2 - b2) w.z + (a3 - b3) w.w + (a4 - b4) v.x
// + (a5 - b5) v.y, term by term on vec4 lanes: a PN partial derivative.
vec4 weighted_differences(IN(vec4) a0, IN(vec4) b0, IN(vec4) a1, IN(vec4) b1, IN(vec4) a2,
                          IN(vec4) b2, IN(vec4) a3, IN(vec4) b3, IN(vec4) a4, IN(vec4) b4,
                          IN(vec4) a5, IN(vec4) b5, IN(vec4) w, IN(vec2) v) {
  vec4 r = K_SCALE4(K_SUB4(a0, b0), w.x);
  r = K_ADD_SCALED4(r, K_SUB4(a1, b1), w.y);
  r = K_ADD_SCALED4(r, K_SUB4(a2, b2), w.z);
  r = K_ADD_SCALED4(r, K_SUB4(a3, b3), w.w);
  r = K_ADD_SCALED4(r, K_SUB4(a4, b4), v.x);
  return K_ADD_SCALED4(r, K_SUB4(a5, b5), v.y);
}

// Cubic triangular Bezier (the Curved PN triangle) at weights a0, a1 of
// corners 0 and 1 (a2 = 1 - a0 - a1), with the derivatives in a0 and a1
// (a2 moving against them): 3 times the quadratic forms of the differences
// toward corner 0 (or 1) and away from corner 2.
PatchFrame eval_tri_patch(IN(PatchPoints) q, float a0, float a1) {
  vec4 b300 = q.p[0];
  vec4 b030 = q.p[1];
  vec4 b003 = q.p[2];
  vec4 b210 = q.p[3];
  vec4 b120 = q.p[4];
  vec4 b021 = q.p[5];
  vec4 b012 = q.p[6];
  vec4 b102 = q.p[7];
  vec4 b201 = q.p[8];
  vec4 b111 = q.p[9];
  precise float a2 = 1.0f - a0 - a1;
  precise float w00 = a0 * a0;
  precise float w11 = a1 * a1;
  precise float w22 = a2 * a2;
  precise float w01 = 2.0f * (a0 * a1);
  precise float w12 = 2.0f * (a1 * a2);
  precise float w02 = 2.0f * (a0 * a2);
  // Each sum term by term, left to right, on vec4 lanes (as blend4).
  vec4 p = K_SCALE4(b300, w00 * a0);
  p = K_ADD_SCALED4(p, b030, w11 * a1);
  p = K_ADD_SCALED4(p, b003, w22 * a2);
  p = K_ADD_SCALED4(p, b210, 3.0f * (w00 * a1));
  p = K_ADD_SCALED4(p, b120, 3.0f * (w11 * a0));
  p = K_ADD_SCALED4(p, b021, 3.0f * (w11 * a2));
  p = K_ADD_SCALED4(p, b012, 3.0f * (w22 * a1));
  p = K_ADD_SCALED4(p, b102, 3.0f * (w22 * a0));
  p = K_ADD_SCALED4(p, b201, 3.0f * (w00 * a2));
  p = K_ADD_SCALED4(p, b111, 3.0f * (w01 * a2));
  vec4 w4 = vec4(w00, w11, w22, w01);
  vec2 w2 = vec2(w12, w02);
  vec4 du = weighted_differences(b300, b201, b120, b021, b102, b003, b210, b111, b111, b012, b201,
                                 b102, w4, w2);
  vec4 dv = weighted_differences(b210, b201, b030, b021, b012, b003, b120, b111, b021, b012, b111,
                                 b102, w4, w2);
  PatchFrame f;
  f.p = vec3(p);
  f.du = vec3(K_SCALE4(du, 3.0f));
  f.dv = vec3(K_SCALE4(dv, 3.0f));
  return f;
}

PatchFrame eval_patch(uint kind, IN(PatchPoints) q, float u, float v) {
  if (is_quad_patch(kind)) {
    return eval_quad_patch(q, u, v);
  }
  return eval_tri_patch(q, u, v);
}

// eval_patch(kind, q, u, v).p, bit for bit.
vec3 eval_patch_point(uint kind, IN(PatchPoints) q, float u, float v) {
  if (is_quad_patch(kind)) {
    return quad_patch_point(q, u, v);
  }
  return eval_tri_patch(q, u, v).p;
}

// The shading normal the tessellated surface interpolates (unnormalised):
// the bilinear blend of the corner normals for quads (the paper, 3.1), the
// quadratic normal of Vlachos et al. for PN triangles.
vec3 blended_patch_normal(uint kind, IN(PatchNormals) n, float u, float v) {
  if (is_quad_patch(kind)) {
    precise float s1 = 1.0f - u;
    precise float t1 = 1.0f - v;
    precise vec3 r = vec3(n.n[0]) * (s1 * t1) + vec3(n.n[1]) * (u * t1) + vec3(n.n[2]) * (u * v) +
                     vec3(n.n[3]) * (s1 * v);
    return r;
  }
  precise float a2 = 1.0f - u - v;
  precise vec3 r = vec3(n.n[0]) * (u * u) + vec3(n.n[1]) * (v * v) + vec3(n.n[2]) * (a2 * a2) +
                   vec3(n.n[3]) * (u * v) + vec3(n.n[4]) * (v * a2) + vec3(n.n[5]) * (u * a2);
  return r;
}

#endif
