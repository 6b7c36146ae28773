// Ray / smooth patch intersection without tessellation (issue 13,
// `--geometry patches`). The BVH's primitives are nearly flat pieces of the
// patches (gpu::SubPatch, host/patch/patch_pieces.cpp); a piece is
// intersected in three steps:
//  1. a start: where the ray crosses the plane of the surface at three of
//     the piece's domain corners (the watertight test's edge functions in
//     the ray's sheared frame, without its inside test), clamped to the domain;
//  2. Newton's method on the ray written as two planes (Martin et al. 2000;
//     Geimer & Abert 2005): the sheared frame's x and y are the two plane
//     distances, so the residual of (s, t) is the piece's point in that
//     frame, and the 2x2 Jacobian its sheared partial derivatives;
//  3. acceptance: the residual within the patch's tolerance (scaled to the
//     patch's extent and to the distance along the ray, as Embree's curve
//     intersectors bound theirs), then the Newton step from there taken on
//     the tangent plane (the point, its parameters and its depth), (s, t)
//     inside the domain with a small margin, and t in (0, nearest hit).
// Every loop is bounded (kNewtonSteps) and every operation is + - *, a
// comparison or an integer bit operation (no division: k_reciprocal_approx),
// so the C++ and GLSL kernels take the same steps bit for bit. A piece test
// reads its SubPatch and the patch's points, whose w lanes carry the
// tolerance and the kind (gpu::kPoints*Lane): no PatchHeader.
#ifndef SMOOTHRT_KERNEL_PATCH_INTERSECT_GLSL
#define SMOOTHRT_KERNEL_PATCH_INTERSECT_GLSL

#include "patch_eval.glsl"
#include "tri_intersect.glsl"

// Evaluations of the patch per piece tested, at most. From the corner start
// the iteration converges in 1-3 on the pieces the host's flatness bound
// makes; the rest are rays that graze a piece and miss.
const uint kNewtonSteps = 12u;
// How far beyond its domain a piece takes a hit, in its own parameters:
// neighbouring pieces and patches evaluate their shared edge with different
// roundings, and the overlap leaves no gap between them for a ray to pass.
const float kDomainMargin = 2.44140625e-4f;  // 2^-12
// The residual allowed per unit of distance along the ray (32 float ulps):
// the sheared coordinates of a point round in proportion to how far it is
// from the ray's origin.
const float kResidualPerDistance = 32.0f * 5.96046448e-8f;
// The box the iterate is kept in, in the piece's parameters: a quarter of
// the piece beyond each edge, where a grazing ray's overshoot may come back.
const float kIterateLo = -0.25f;
const float kIterateHi = 1.25f;
// At how many steps in a row that try to leave the box the iterate is kept
// in the piece is given up: by then the ray crosses the surface's
// continuation outside the piece, and the iteration would slide along the
// box's edge to kNewtonSteps without converging (on the quad bunny, 62 % of
// all evaluations were spent so, on rays that meet a piece's box and miss
// the piece). One such step is often a grazing ray's overshoot and is kept.
const uint kOutwardStepsToGiveUp = 2u;
// How far beyond the side of the domain the start was clamped to (s < 0,
// s > 1, t < 0 or t > 1; a PN piece's third side, s + t > 1, is not asked)
// the first Newton step may land before the piece is given up at once: the plane
// through the corners and the tangent plane at the domain's edge then both
// put the crossing beside the piece, on the same side, and from there the
// iteration converges onto a neighbour's part of the surface, which the
// domain test refuses (on the quad bunny, a fifth of the pieces tested ended
// so, at three or four evaluations each). Far wider than kDomainMargin, so a
// ray near a shared edge is still followed to its root; 1/8 lost the nearer
// crossing of a fold on the hybrid bunny's watertightness test.
const float kBesideStart = 0.25f;
// The longest step, in the piece's parameters, taken on the tangent plane
// from a converged point (a step within the tolerance is a few ulps of the
// patch; one this long only comes of a nearly singular Jacobian).
const float kLongestLastStep = 0.0625f;

// Where the ray (the sheared frame's z axis) crosses the plane of the sheared
// points a, b, c, as the weights of b and c, inside the triangle or not;
// false when the triangle is seen edge-on (its determinant 0, NaN or out of
// k_reciprocal_approx's range).
bool plane_weights(IN(vec3) a, IN(vec3) b, IN(vec3) c, OUT(vec2) weights) {
  float w0 = edge_function(b, c);
  float w1 = edge_function(c, a);
  float w2 = edge_function(a, b);
  precise float det = w0 + w1 + w2;
  weights = vec2(0.0f);
  if (!k_reciprocable(det)) {
    return false;
  }
  float inv_det = k_reciprocal_approx(det);
  precise float wb = w1 * inv_det;
  precise float wc = w2 * inv_det;
  weights = vec2(wb, wc);
  return true;
}

float k_clamp01(float x) { return k_min(k_max(x, 0.0f), 1.0f); }

// Step 1: the start. The surface at three corners of the piece's domain
// ((0, 0), (1, 0), (0, 1)), and where the ray crosses their plane, read as
// (s, t) of the parallelogram (quads) or triangle (PN) they span, clamped to
// the domain: near the crossing the ray makes, so where a piece is crossed
// twice the iteration tends to the nearer one. `crossing` gets (s, t)
// before the clamp.
vec2 sub_patch_start(IN(Ray) r, IN(SubPatch) piece, uint kind, IN(PatchPoints) points,
                     OUT(vec2) crossing) {
  precise float u1 = piece.u0 + piece.size;
  precise float v1 = piece.v0 + piece.size;
  vec3 a;
  vec3 b;
  if (is_quad_patch(kind)) {
    // The first two corners share v0, so the net's columns are blended
    // along t once for both (the same operations as quad_patch_point).
    NetColumns cols = blend_columns(points, bernstein3(piece.v0));
    a = sheared_vertex(r, blend_along_s(cols, bernstein3(piece.u0)));
    b = sheared_vertex(r, blend_along_s(cols, bernstein3(u1)));
  } else {
    a = sheared_vertex(r, eval_patch_point(kind, points, piece.u0, piece.v0));
    b = sheared_vertex(r, eval_patch_point(kind, points, u1, piece.v0));
  }
  vec3 c = sheared_vertex(r, eval_patch_point(kind, points, piece.u0, v1));
  vec2 w;
  if (!plane_weights(a, b, c, w)) {
    w = is_quad_patch(kind) ? vec2(0.5f) : vec2(0.33333334f);
  }
  crossing = w;
  float s = k_clamp01(w.x);
  float t = k_clamp01(w.y);
  return is_quad_patch(kind) ? vec2(s, t) : vec2(s, k_min(t, 1.0f - s));
}

// Whether (s, t) is in the piece's domain, give or take `margin`.
bool in_sub_patch_domain(float s, float t, bool quad, float margin) {
  float lo = -margin;
  float hi = 1.0f + margin;
  if (quad) {
    return s >= lo && s <= hi && t >= lo && t <= hi;
  }
  precise float sum = s + t;
  return s >= lo && t >= lo && sum <= hi;
}

// Whether the first Newton step (s, t) lands more than kBesideStart beyond a
// side of the domain the start's plane crossing was already beyond.
bool beside_start(IN(vec2) crossing, float s, float t) {
  return (crossing.x < 0.0f && s < -kBesideStart) || (crossing.x > 1.0f && s > 1.0f + kBesideStart) ||
         (crossing.y < 0.0f && t < -kBesideStart) || (crossing.y > 1.0f && t > 1.0f + kBesideStart);
}

// Tests piece `index` and updates `hit` (prim: patch_hit of its patch, u and
// v: the patch's own parameters) when it is met nearer than hit.t.
bool intersect_sub_patch(KCTX_DECL IN(Ray) r, uint index, INOUT(Hit) hit) {
  SubPatch piece = SUB_PATCH(index);
  BUFFER_REF(PatchPoints) points = PATCH_POINTS(piece.patch_index);
  uint kind = uint(points.p[kPointsKindLane].w);
  float patch_tolerance = points.p[kPointsToleranceLane].w;
  bool quad = is_quad_patch(kind);
  vec2 crossing;
  vec2 start = sub_patch_start(r, piece, kind, points, crossing);
  float s = start.x;
  float t = start.y;
  // Once the residual is within tolerance, the Newton step from there is
  // taken on the tangent plane instead of evaluating the patch once more:
  // Newton converges quadratically there, so the step's own error is of the
  // order of the residual squared, far below the rounding of an evaluation.
  bool converged = false;
  float hit_s = 0.0f;
  float hit_t = 0.0f;
  float hit_z = 0.0f;
  float hit_extent = 0.0f;
  uint outward_steps = 0u;
  for (uint k = 0u; k < kNewtonSteps; ++k) {
    precise float u = piece.u0 + piece.size * s;
    precise float v = piece.v0 + piece.size * t;
    PatchFrame f = eval_patch(kind, points, u, v);
    vec3 q = sheared_vertex(r, f.p);
    precise float residual = k_max(k_abs(q.x), k_abs(q.y));
    precise float tolerance = patch_tolerance + kResidualPerDistance * k_abs(q.z);
    converged = residual <= tolerance;
    // Solve J (ds, dt) = -(q.x, q.y), J = size * [ju jv] (sheared partials).
    vec3 ju = shear(r, f.du);
    vec3 jv = shear(r, f.dv);
    precise float det = (ju.x * jv.y - ju.y * jv.x) * piece.size;
    // No step (a converged point is taken as it is) where det is 0, NaN or
    // out of k_reciprocal_approx's range. The step needs the same bits on
    // both backends, not a correctly rounded quotient: no division.
    bool singular = !k_reciprocable(det);
    float inv_det = singular ? 0.0f : k_reciprocal_approx(det);
    precise float ds = (q.y * jv.x - q.x * jv.y) * inv_det;
    precise float dt = (q.x * ju.y - q.y * ju.x) * inv_det;
    precise float s_next = s + ds;
    precise float t_next = t + dt;
    if (converged) {
      // A long step (a nearly singular Jacobian) is not the short correction
      // Newton makes near its root: the converged point itself is the hit
      // then, as when there is no step.
      bool short_step = !singular && k_abs(ds) <= kLongestLastStep && k_abs(dt) <= kLongestLastStep;
      precise float dz = short_step ? (ju.z * ds + jv.z * dt) * piece.size : 0.0f;
      hit_s = short_step ? s_next : s;
      hit_t = short_step ? t_next : t;
      hit_z = q.z + dz;
      // How far the piece reaches from here along its parameters (L1 of the
      // partials times its size), for the domain margin below.
      precise float extent =
          (k_dot(k_abs3(f.du), vec3(1.0f)) + k_dot(k_abs3(f.dv), vec3(1.0f))) * k_abs(piece.size);
      hit_extent = extent;
      break;
    }
    if (singular) {
      break;
    }
    // A step very far out (more than 4 from the piece's centre) or NaN ends
    // the search, and so does a first step beside the start (kBesideStart).
    // One out of the box [-1/4, 5/4]^2 around the piece (often a grazing
    // ray's, where the Jacobian is nearly singular) is cut back to the box's
    // edge, as the root may still be inside; the second such step in a row
    // gives the piece up (kOutwardStepsToGiveUp).
    if (!(k_abs(s_next - 0.5f) <= 4.0f && k_abs(t_next - 0.5f) <= 4.0f)) {
      break;
    }
    if (k == 0u && beside_start(crossing, s_next, t_next)) {
      break;
    }
    bool outward = s_next < kIterateLo || s_next > kIterateHi || t_next < kIterateLo ||
                   t_next > kIterateHi;
    outward_steps = outward ? outward_steps + 1u : 0u;
    if (outward_steps == kOutwardStepsToGiveUp) {
      break;
    }
    s = k_min(k_max(s_next, kIterateLo), kIterateHi);
    t = k_min(k_max(t_next, kIterateLo), kIterateHi);
  }
  if (!converged || !(hit_z > 0.0f) || !(hit_z < hit.t)) {
    return false;
  }
  // The margin also covers how far the ray may miss what it was aimed at (its
  // own rounding, the residual tolerance) in the piece's parameters: near a
  // shared edge the ray's root can sit that far outside both neighbours.
  precise float miss = patch_tolerance + kResidualPerDistance * hit_z;
  precise float spread = k_reciprocable(hit_extent) ? 4.0f * miss * k_reciprocal_approx(hit_extent) : 0.0f;
  precise float margin = kDomainMargin + spread;
  if (!in_sub_patch_domain(hit_s, hit_t, quad, margin)) {
    return false;
  }
  precise float hit_u = piece.u0 + piece.size * hit_s;
  precise float hit_v = piece.v0 + piece.size * hit_t;
  hit.t = hit_z;
  hit.prim = patch_hit(piece.patch_index);
  hit.u = hit_u;
  hit.v = hit_v;
  return true;
}

#endif
