// The watertight ray/triangle test, and the ray's sheared frame it works in
// (patch_intersect.glsl measures its Newton residuals in that frame too).
#ifndef SMOOTHRT_KERNEL_TRI_INTERSECT_GLSL
#define SMOOTHRT_KERNEL_TRI_INTERSECT_GLSL

#include "ray.glsl"

// A vertex in the ray's sheared frame: the ray runs along +z from (0, 0, 0).
// It depends on the vertex and the ray only, so every triangle sharing the
// vertex sees the same three floats.
vec3 sheared_vertex(IN(Ray) r, IN(vec3) p) {
  precise vec3 a = p - r.origin;
  return shear(r, a);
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
  // One division for t, u and v.
  float inv_det = k_div(1.0f, det);
  precise float t = t_scaled * inv_det;
  if (t <= 0.0f || t >= hit.t) {
    return false;
  }
  precise float u = w1 * inv_det;
  precise float v = w2 * inv_det;
  hit.t = t;
  hit.prim = tri;
  hit.u = u;
  hit.v = v;
  return true;
}

#endif
