// Stackless traversal of the depth-first BVH array with the Kay-Kajiya slab
// test, and Möller-Trumbore ray/triangle intersection.
#ifndef SMOOTHRT_KERNEL_TRAVERSE_GLSL
#define SMOOTHRT_KERNEL_TRAVERSE_GLSL

#include "ray.glsl"

// Barycentric tolerance: a ray through a shared edge hits at least one of the
// two triangles despite rounding, so closed meshes do not leak.
const float kBaryEpsilon = 1.0e-7f;

// Does the ray meet the box within [0, t_max]?
bool slab_hit(IN(Ray) r, IN(vec3) bmin, IN(vec3) bmax, float t_max) {
  precise vec3 t0 = bmin * r.inv_dir - r.origin_term;
  precise vec3 t1 = bmax * r.inv_dir - r.origin_term;
  float t_near = k_max(k_max(k_min(t0.x, t1.x), k_min(t0.y, t1.y)),
                       k_max(k_min(t0.z, t1.z), 0.0f));
  float t_far = k_min(k_min(k_max(t0.x, t1.x), k_max(t0.y, t1.y)),
                      k_min(k_max(t0.z, t1.z), t_max));
  return t_near <= t_far;
}

// Möller & Trumbore 1997 against v0 and the two edges. Updates `hit` when
// this triangle is nearer; returns whether it was hit at all before t_max.
bool intersect_triangle(IN(Ray) r, IN(TriGeom) g, uint tri, INOUT(Hit) hit) {
  vec3 pvec = k_cross(r.dir, g.e2);
  float det = k_dot(g.e1, pvec);
  if (det == 0.0f) {
    return false;
  }
  float inv_det = 1.0f / det;
  precise vec3 tvec = r.origin - g.v0;
  precise float u = k_dot(tvec, pvec) * inv_det;
  if (u < -kBaryEpsilon || u > 1.0f + kBaryEpsilon) {
    return false;
  }
  vec3 qvec = k_cross(tvec, g.e1);
  precise float v = k_dot(r.dir, qvec) * inv_det;
  precise float uv = u + v;
  if (v < -kBaryEpsilon || uv > 1.0f + kBaryEpsilon) {
    return false;
  }
  precise float t = k_dot(g.e2, qvec) * inv_det;
  if (t > 0.0f && t < hit.t) {
    hit.t = t;
    hit.tri = tri;
    hit.u = u;
    hit.v = v;
    return true;
  }
  return false;
}

// First node of the BVH copy this ray walks: with six ordered copies
// (bvh_ordered.h), the one for its dominant axis and sign, whose children
// come near-first for it.
uint bvh_base(KCTX_DECL IN(vec3) d) {
  if (FRAME.bvh_orders <= 1u) {
    return 0u;
  }
  float ax = k_abs(d.x);
  float ay = k_abs(d.y);
  float az = k_abs(d.z);
  uint axis = (ax >= ay && ax >= az) ? 0u : ((ay >= az) ? 1u : 2u);
  float component = axis == 0u ? d.x : (axis == 1u ? d.y : d.z);
  uint order = 2u * axis + (component < 0.0f ? 1u : 0u);
  return order * FRAME.node_count;
}

// The stackless walk both queries share: a missed box jumps to its skip
// index; a hit box (leaf or not) continues with the next node in the array.
// The box test uses the nearest hit so far, so far subtrees drop out; with
// any_hit the first intersection ends the walk.
//
// Written as two loops (Aila & Laine 2009, "while-while"): the inner one
// walks boxes until the next hit leaf, the outer one tests that leaf's
// triangles. Each ray visits the same nodes in the same order either way;
// in SIMD execution (llvmpipe runs 8 rays a vector) the rays' triangle tests
// then run together instead of each box step paying for a neighbour's leaf.
Hit trace_ray(KCTX_DECL IN(Ray) r, float t_max, bool any_hit) {
  Hit hit = no_hit(t_max);
  uint node_count = FRAME.node_count;
  uint base = bvh_base(KCTX r.dir);
  uint i = 0u;
  while (i < node_count) {
    uint leaf = 0u;  // prim_first_and_count of the next hit leaf; 0: none
    while (i < node_count) {
      BvhNode node = NODE(base + i);
      // A missed box jumps to `skip`, often far off in the array: start
      // loading it during the box test (C++ only; GLSL has no prefetch).
      PREFETCH_NODE(base + node.skip);
      bool entered = slab_hit(r, node.bmin, node.bmax, hit.t);
      i = entered ? i + 1u : node.skip;
      if (entered && node.prim_first_and_count != 0u) {
        leaf = node.prim_first_and_count;
        break;
      }
    }
    uint count = leaf & kLeafCountMask;
    uint first = leaf >> kLeafCountBits;
    for (uint k = 0u; k < count; ++k) {
      if (intersect_triangle(r, TRI_GEOM(first + k), first + k, hit) && any_hit) {
        return hit;
      }
    }
  }
  return hit;
}

// Closest hit in (0, t_max).
Hit trace_closest(KCTX_DECL IN(Ray) r, float t_max) {
  return trace_ray(KCTX r, t_max, false);
}

// Any hit in (0, t_max): shadow rays stop at the first blocker.
bool trace_any(KCTX_DECL IN(Ray) r, float t_max) {
  return trace_ray(KCTX r, t_max, true).tri != kNoPrim;
}

#endif
