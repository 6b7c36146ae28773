// From a hit to the surface point shading needs, and where rays leave it.
#ifndef SMOOTHRT_KERNEL_SURFACE_GLSL
#define SMOOTHRT_KERNEL_SURFACE_GLSL

#include "patch_eval.glsl"
#include "traverse.glsl"

// Relative rounding bound of a hit point and of the walk's t for the ray
// that leaves it, in units of the triangle's coordinates: 8 float ulps
// (2^-24 each). A point computed from barycentrics is within ~3 ulps of the
// triangle's plane; the rest covers the distance a later walk computes.
const float kSpawnUlps = 8.0f * 5.96046448e-8f;

// Hanika, "Hacking the Shadow Terminator" (Ray Tracing Gems II, 2021): move
// the point onto the curved surface the vertex normals describe, so shadow
// rays from a coarse flat triangle are not blocked by its own neighbours where
// the smooth shading says the surface is lit. The normals must face the side
// the ray came from, as the shading normal does.
vec3 terminator_lift(IN(vec3) p, IN(TriGeom) g, IN(vec3) n0, IN(vec3) n1, IN(vec3) n2,
                     float b0, float b1, float b2) {
  precise vec3 d0 = p - g.v0;
  precise vec3 d1 = p - g.v1;
  precise vec3 d2 = p - g.v2;
  float s0 = k_min(0.0f, k_dot(d0, n0));
  float s1 = k_min(0.0f, k_dot(d1, n1));
  float s2 = k_min(0.0f, k_dot(d2, n2));
  precise vec3 offset = n0 * (s0 * b0) + n1 * (s1 * b1) + n2 * (s2 * b2);
  return offset;
}

// A ray origin just off the surface at p, on the side n points to: p moved
// along n by the rounding bound `error` (per coordinate) projected on n, then
// one float further in each coordinate, as pbrt-v4's OffsetRayOrigin does.
// The offset follows the magnitude of the coordinates, so it is a few ulps at
// any distance from the origin, never a fixed fraction of the scene.
vec3 spawn_point(IN(vec3) p, IN(vec3) n, IN(vec3) error) {
  float d = k_dot(k_abs3(n), error);
  precise vec3 moved = p + n * d;
  return vec3(n.x == 0.0f ? moved.x : k_next_float(moved.x, n.x > 0.0f),
              n.y == 0.0f ? moved.y : k_next_float(moved.y, n.y > 0.0f),
              n.z == 0.0f ? moved.z : k_next_float(moved.z, n.z > 0.0f));
}

// The rounding bound of a point on triangle g (a mirror ray's origin).
vec3 triangle_error(IN(TriGeom) g) {
  precise vec3 extent = k_abs3(g.v0) + k_abs3(g.v1 - g.v0) + k_abs3(g.v2 - g.v0);
  precise vec3 e = extent * kSpawnUlps;
  return e;
}

SurfacePoint triangle_surface_point(KCTX_DECL IN(vec3) dir, IN(Hit) h) {
  TriGeom g = TRI_GEOM(h.prim);
  TriShade s = TRI_SHADE(h.prim);
  precise float b0 = 1.0f - h.u - h.v;
  precise vec3 e1 = g.v1 - g.v0;
  precise vec3 e2 = g.v2 - g.v0;
  SurfacePoint sp;
  // From the barycentrics, not origin + t * dir: the point is then on the
  // triangle's plane to within a few ulps of its own coordinates.
  precise vec3 p = g.v0 + e1 * h.u + e2 * h.v;
  sp.position = p;
  precise vec3 interpolated = s.n0 * b0 + s.n1 * h.u + s.n2 * h.v;
  vec3 ns = k_normalize(interpolated);
  // Each normal faces the ray on its own: the winding (geometric side) of a
  // face can disagree with its vertex normals (faces wound against their
  // neighbours, a mirroring transform), and the terminator lift must follow
  // the normals, or it pushes the point into the surface.
  float shading_side = k_dot(ns, dir) > 0.0f ? -1.0f : 1.0f;
  sp.shading_normal = ns * shading_side;
  sp.geometric_normal = vec3(0.0f);
  sp.shadow_origin = p;
  // The geometric normal and where rays leave the surface matter only to
  // shading: a primary-ray (AOV) render skips them, a root and three
  // divisions a hit (a specialization constant folds this away in GLSL).
  if (FRAME_MODE == kModeColor) {
    vec3 ng = k_normalize(k_cross(e1, e2));
    float side = k_dot(ng, dir) > 0.0f ? -1.0f : 1.0f;
    ng = ng * side;
    sp.geometric_normal = ng;
    vec3 lift = terminator_lift(p, g, s.n0 * shading_side, s.n1 * shading_side,
                                s.n2 * shading_side, b0, h.u, h.v);
    precise vec3 lifted = p - lift;
    precise vec3 error = triangle_error(g) + k_abs3(lift) * kSpawnUlps;
    sp.shadow_origin = spawn_point(lifted, ng, error);
  }
  sp.material = g.material;
  sp.prim_id = g.prim_id;
  sp.object = g.object;
  sp.prim = h.prim;
  return sp;
}

// The surface point of a patch hit, at the patch parameters the Newton
// iteration found: the point and the true normal from the patch itself, the
// shading normal as the tessellated path interpolates it (so the images meet
// as the level grows), or the true normal with --normals geometric.
SurfacePoint patch_surface_point(KCTX_DECL IN(vec3) dir, IN(Hit) h) {
  uint index = hit_patch(h.prim);
  PatchHeader header = PATCH_HEADER(index);
  PatchFrame f = eval_patch(header.kind, PATCH_POINTS(index), h.u, h.v);
  vec3 cross_uv = k_cross(f.du, f.dv);
  // Where the partials are parallel (a degenerate corner) there is no true
  // normal: the blended one stands in.
  bool has_normal = k_dot(cross_uv, cross_uv) > 0.0f;
  vec3 blended = blended_patch_normal(header.kind, PATCH_NORMALS(index), h.u, h.v);
  bool geometric = header.normals == kPatchNormalsGeometric && has_normal;
  vec3 ns = k_normalize(geometric ? cross_uv : blended);
  float shading_side = k_dot(ns, dir) > 0.0f ? -1.0f : 1.0f;
  SurfacePoint sp;
  sp.position = f.p;
  sp.shading_normal = ns * shading_side;
  sp.geometric_normal = vec3(0.0f);
  sp.shadow_origin = f.p;
  if (FRAME_MODE == kModeColor) {
    vec3 ng = has_normal ? k_normalize(cross_uv) : ns;
    float side = k_dot(ng, dir) > 0.0f ? -1.0f : 1.0f;
    ng = ng * side;
    sp.geometric_normal = ng;
    sp.shadow_origin = spawn_point(f.p, ng, vec3(header.spawn_error));
  }
  sp.material = header.material;
  sp.prim_id = header.prim_id;
  sp.object = header.object;
  sp.prim = h.prim;
  return sp;
}

// Whether hit primitive `prim` (Hit::prim) is on a patch. K_HAS_TRIANGLES and
// K_HAS_SUB_PATCHES are the scene's leaf kinds, constants (a specialization
// constant in GLSL), so a scene of one kind compiles the other's branch away.
bool hit_on_patch(uint prim) {
  return K_HAS_SUB_PATCHES && (!K_HAS_TRIANGLES || is_patch_hit(prim));
}

// The hit's prim_id and object (SurfacePoint's), without the rest.
uvec2 hit_ids(KCTX_DECL IN(Hit) h) {
  if (hit_on_patch(h.prim)) {
    PatchHeader header = PATCH_HEADER(hit_patch(h.prim));
    return uvec2(header.prim_id, header.object);
  }
  BUFFER_REF(TriGeom) g = TRI_GEOM(h.prim);
  return uvec2(g.prim_id, g.object);
}

SurfacePoint surface_point(KCTX_DECL IN(vec3) dir, IN(Hit) h) {
  if (hit_on_patch(h.prim)) {
    return patch_surface_point(KCTX dir, h);
  }
  return triangle_surface_point(KCTX dir, h);
}

// The rounding bound of the surface point of primitive `prim` (Hit::prim),
// for rays leaving it.
vec3 spawn_error_at(KCTX_DECL uint prim) {
  if (hit_on_patch(prim)) {
    return vec3(PATCH_HEADER(hit_patch(prim)).spawn_error);
  }
  return triangle_error(TRI_GEOM(prim));
}

// How far a shadow ray from surface point `sp` ignores occluders (issue 14).
// A triangle's is fixed; a patch's is its scale times how far the shading
// normal leans from the true one right here (the sine), so it varies as
// smoothly as the normals do and neighbouring patches agree at their edge.
float shadow_skip_at(KCTX_DECL IN(SurfacePoint) sp) {
  if (hit_on_patch(sp.prim)) {
    float lean = k_length(k_cross(sp.shading_normal, sp.geometric_normal));
    return PATCH_HEADER(hit_patch(sp.prim)).shadow_skip * lean;
  }
  return TRI_SHADE(sp.prim).shadow_skip;
}

#endif
