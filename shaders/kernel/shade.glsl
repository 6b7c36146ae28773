// Whitted-style shading as a loop (no recursion in GLSL): Blinn-Phong from
// every light with hard shadows, ambient, and perfect mirror bounces.
#ifndef SMOOTHRT_KERNEL_SHADE_GLSL
#define SMOOTHRT_KERNEL_SHADE_GLSL

#include "traverse.glsl"

const float kFar = 3.0e38f;

struct SurfacePoint {
  vec3 position;
  vec3 geometric_normal;  // unit, facing the incoming ray
  vec3 shading_normal;    // unit, interpolated vertex normals, facing the incoming ray
  vec3 shadow_origin;     // where shadow rays start (see terminator_safe_point)
  uint material;
  uint prim_id;
};

// Hanika, "Hacking the Shadow Terminator" (Ray Tracing Gems II, 2021): move
// the point onto the curved surface the vertex normals describe, so shadow
// rays from a coarse flat triangle are not blocked by its own neighbours where
// the smooth shading says the surface is lit.
vec3 terminator_safe_point(IN(vec3) p, IN(TriGeom) g, IN(vec3) n0, IN(vec3) n1, IN(vec3) n2,
                           float b0, float b1, float b2) {
  precise vec3 d0 = p - g.v0;
  precise vec3 d1 = p - (g.v0 + g.e1);
  precise vec3 d2 = p - (g.v0 + g.e2);
  float s0 = k_min(0.0f, k_dot(d0, n0));
  float s1 = k_min(0.0f, k_dot(d1, n1));
  float s2 = k_min(0.0f, k_dot(d2, n2));
  precise vec3 offset = n0 * (s0 * b0) + n1 * (s1 * b1) + n2 * (s2 * b2);
  precise vec3 r = p - offset;
  return r;
}

SurfacePoint surface_point(KCTX_DECL IN(Ray) r, IN(Hit) h) {
  TriGeom g = TRI_GEOM(h.tri);
  TriShade s = TRI_SHADE(h.tri);
  precise float b0 = 1.0f - h.u - h.v;
  SurfacePoint sp;
  precise vec3 p = g.v0 + g.e1 * h.u + g.e2 * h.v;
  sp.position = p;
  vec3 ng = k_normalize(k_cross(g.e1, g.e2));
  precise vec3 interpolated = s.n0 * b0 + s.n1 * h.u + s.n2 * h.v;
  vec3 ns = k_normalize(interpolated);
  // Face both normals toward the ray; flip the vertex normals with them so
  // the terminator offset works on back faces too.
  float side = k_dot(ng, r.dir) > 0.0f ? -1.0f : 1.0f;
  ng = ng * side;
  float shading_side = k_dot(ns, r.dir) > 0.0f ? -1.0f : 1.0f;
  sp.geometric_normal = ng;
  sp.shading_normal = ns * shading_side;
  vec3 lifted = terminator_safe_point(p, g, s.n0 * side, s.n1 * side, s.n2 * side, b0, h.u, h.v);
  sp.shadow_origin = k_madd(lifted, ng, FRAME.ray_epsilon);
  sp.material = g.material;
  sp.prim_id = g.prim_id;
  return sp;
}

// The checkerboard of a material with checker_scale > 0: 3D cells of that size.
vec3 albedo_at(IN(Material) m, IN(vec3) p) {
  if (m.checker_scale > 0.0f) {
    float cells = floor(p.x / m.checker_scale) + floor(p.y / m.checker_scale) +
                  floor(p.z / m.checker_scale);
    float parity = cells - 2.0f * floor(cells * 0.5f);
    return parity > 0.5f ? m.checker_color : m.diffuse;
  }
  return m.diffuse;
}

// Direct light at a surface point: each light's Blinn-Phong term times its
// visibility along a shadow ray.
vec3 direct_light(KCTX_DECL IN(SurfacePoint) sp, IN(vec3) view_dir, IN(Material) m,
                  IN(vec3) albedo, INOUT(uint) rays) {
  vec3 sum = vec3(0.0f);
  for (uint li = 0u; li < FRAME.light_count; ++li) {
    Light light = LIGHT(li);
    vec3 to_light;
    float dist;
    vec3 radiance = light.radiance;
    if (light.type == kLightDirectional) {
      to_light = k_normalize(vec3(-light.position.x, -light.position.y, -light.position.z));
      dist = kFar;
    } else {
      precise vec3 d = light.position - sp.shadow_origin;
      float d2 = k_dot(d, d);
      dist = sqrt(d2);
      to_light = vec3(d.x / dist, d.y / dist, d.z / dist);
      radiance = vec3(radiance.x / d2, radiance.y / d2, radiance.z / d2);
    }
    float n_dot_l = k_dot(sp.shading_normal, to_light);
    if (n_dot_l <= 0.0f) {
      continue;
    }
    rays = rays + 1u;
    if (trace_any(KCTX make_ray(sp.shadow_origin, to_light), dist)) {
      continue;
    }
    vec3 half_vector = k_normalize(to_light - view_dir);
    float n_dot_h = k_max(0.0f, k_dot(sp.shading_normal, half_vector));
    float spec = k_pow_int(n_dot_h, m.specular_exponent);
    precise vec3 brdf = albedo * n_dot_l + m.specular * spec;
    precise vec3 contribution = radiance * brdf;
    sum = sum + contribution;
  }
  return sum;
}

// Radiance along one camera ray, following mirror bounces up to max_bounces.
vec3 shade_path(KCTX_DECL IN(Ray) primary, IN(Hit) first_hit, INOUT(uint) rays) {
  vec3 radiance = vec3(0.0f);
  vec3 throughput = vec3(1.0f);
  Ray r = primary;
  Hit h = first_hit;
  for (uint bounce = 0u; bounce <= FRAME.max_bounces; ++bounce) {
    if (bounce > 0u) {
      rays = rays + 1u;
      h = trace_closest(KCTX r, kFar);
    }
    if (h.tri == kNoPrim) {
      precise vec3 sky = throughput * FRAME.background;
      radiance = radiance + sky;
      break;
    }
    SurfacePoint sp = surface_point(KCTX r, h);
    Material m = MATERIAL(sp.material);
    vec3 albedo = albedo_at(m, sp.position);
    precise vec3 local = albedo * FRAME.ambient + direct_light(KCTX sp, r.dir, m, albedo, rays);
    precise vec3 weighted = throughput * local;
    radiance = radiance + weighted;
    if (m.mirror <= 0.0f) {
      break;
    }
    throughput = throughput * m.mirror;
    float d_dot_n = k_dot(r.dir, sp.shading_normal);
    precise vec3 reflected = r.dir - sp.shading_normal * (2.0f * d_dot_n);
    r = make_ray(k_madd(sp.position, sp.geometric_normal, FRAME.ray_epsilon),
                 k_normalize(reflected));
  }
  return radiance;
}

#endif
