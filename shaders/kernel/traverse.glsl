// Stackless traversal of the depth-first BVH array with the Kay-Kajiya slab
// test, and the watertight ray/triangle test.
#ifndef SMOOTHRT_KERNEL_TRAVERSE_GLSL
#define SMOOTHRT_KERNEL_TRAVERSE_GLSL

#include "ray.glsl"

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

// A vertex in the ray's sheared frame: the ray runs along +z from (0, 0, 0).
// It depends on the vertex and the ray only, so every triangle sharing the
// vertex sees the same three floats.
vec3 sheared_vertex(IN(Ray) r, IN(vec3) p) {
  precise vec3 a = p - r.origin;
  return vec3(k_dot(a, r.shear_x), k_dot(a, r.shear_y), k_dot(a, r.shear_z));
}

// Twice the signed area of (0, 0), a, b in the sheared xy plane: which side
// of the edge a-b the ray passes. Swapping a and b negates it exactly (the
// products commute and a - b = -(b - a) in floating point), so the two
// triangles of a shared edge always disagree in sign, or both see zero.
float edge_function(IN(vec3) a, IN(vec3) b) {
  precise float e = a.x * b.y - a.y * b.x;
  return e;
}

// The watertight test of Woop, Benthin & Wald (JCGT 2013). Moller-Trumbore's
// barycentric numerators are the same three edge functions, but computed
// from v0-relative edges, so the two triangles of a shared edge round them
// differently and a ray can slip between them: slivers in a fan of 30,000
// triangles showed holes. Here a ray on an edge is accepted by both
// triangles, never by neither. Updates `hit` when this triangle is nearer;
// returns whether it was hit at all before t_max.
bool intersect_triangle(IN(Ray) r, IN(TriGeom) g, uint tri, INOUT(Hit) hit) {
  vec3 a = sheared_vertex(r, g.v0);
  vec3 b = sheared_vertex(r, g.v1);
  vec3 c = sheared_vertex(r, g.v2);
  float w0 = edge_function(b, c);  // weight of v0
  float w1 = edge_function(c, a);  // weight of v1
  float w2 = edge_function(a, b);  // weight of v2
  bool any_negative = w0 < 0.0f || w1 < 0.0f || w2 < 0.0f;
  bool any_positive = w0 > 0.0f || w1 > 0.0f || w2 > 0.0f;
  if (any_negative && any_positive) {
    return false;
  }
  precise float det = w0 + w1 + w2;
  if (det == 0.0f) {
    return false;
  }
  // t * det, compared before dividing: only a nearer hit pays the division.
  precise float t_scaled = w0 * a.z + w1 * b.z + w2 * c.z;
  bool in_front = det > 0.0f ? (t_scaled > 0.0f && t_scaled < hit.t * det)
                             : (t_scaled < 0.0f && t_scaled > hit.t * det);
  if (!in_front) {
    return false;
  }
  float t = k_div(t_scaled, det);
  if (t <= 0.0f || t >= hit.t) {
    return false;
  }
  hit.t = t;
  hit.tri = tri;
  hit.u = k_div(w1, det);
  hit.v = k_div(w2, det);
  return true;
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

// A walk of w.dir from w.origin over (0, t_max), ready to start.
WalkState begin_walk(IN(vec3) origin, IN(vec3) dir, float t_max) {
  WalkState w;
  w.origin = origin;
  w.t_max = t_max;
  w.dir = dir;
  w.next_node = 0u;
  w.hit_t = t_max;
  w.hit_prim = kNoPrim;
  w.hit_u = 0.0f;
  w.hit_v = 0.0f;
  return w;
}

Hit walk_hit(IN(WalkState) w) {
  Hit h;
  h.t = w.hit_t;
  h.tri = w.hit_prim;
  h.u = w.hit_u;
  h.v = w.hit_v;
  return h;
}

// Goes on with the stackless walk: a missed box jumps to its skip index; a
// hit box (leaf or not) continues with the next node in the array. The box
// test uses the nearest hit so far, so far subtrees drop out; with any_hit
// the first intersection ends the walk. Each node visited and each triangle
// tested costs one unit of `budget`; the walk stops when it is spent (a leaf
// is finished first, so by at most kMaxLeafSize more) and w holds what the
// next call needs. The walk is over when w.next_node reaches node_count.
//
// Written as two loops (Aila & Laine 2009, "while-while"): the inner one
// walks boxes until the next hit leaf, the outer one tests that leaf's
// triangles. In SIMD execution (llvmpipe runs 8 rays a vector) the rays'
// triangle tests then run together instead of each box step paying for a
// neighbour's leaf.
void walk_bvh(KCTX_DECL INOUT(WalkState) w, bool any_hit, INOUT(int) budget) {
  Ray r = make_ray(w.origin, w.dir);
  Hit hit = walk_hit(w);
  uint node_count = FRAME.node_count;
  uint base = bvh_base(KCTX r.dir);
  uint i = w.next_node;
  while (i < node_count && budget > 0) {
    uint leaf = 0u;  // prim_first_and_count of the next hit leaf; 0: none
    while (i < node_count && budget > 0) {
      budget = budget - 1;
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
    budget = budget - int(count);
    for (uint k = 0u; k < count; ++k) {
      if (intersect_triangle(r, TRI_GEOM(first + k), first + k, hit) && any_hit) {
        i = node_count;
        break;
      }
    }
  }
  w.next_node = i;
  w.hit_t = hit.t;
  w.hit_prim = hit.tri;
  w.hit_u = hit.u;
  w.hit_v = hit.v;
}

bool walk_over(KCTX_DECL IN(WalkState) w) { return w.next_node >= FRAME.node_count; }

// A whole walk at once, for tests and tools that trace single rays.
Hit trace_ray(KCTX_DECL IN(Ray) r, float t_max, bool any_hit) {
  WalkState w = begin_walk(r.origin, r.dir, t_max);
  int budget = 2147483647;
  walk_bvh(KCTX w, any_hit, budget);
  return walk_hit(w);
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
