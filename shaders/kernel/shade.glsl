// Whitted-style shading terms: Blinn-Phong from a light with a hard shadow,
// ambient, and the mirror direction. render_pixel.glsl strings them together.
#ifndef SMOOTHRT_KERNEL_SHADE_GLSL
#define SMOOTHRT_KERNEL_SHADE_GLSL

#include "surface.glsl"

const float kFar = 3.0e38f;

// The checkerboard of a material with checker_scale > 0: 3D cells of that size.
vec3 albedo_at(IN(Material) m, IN(vec3) p) {
  if (m.checker_scale > 0.0f) {
    vec3 cell = k_div3(p, m.checker_scale);
    float cells = floor(cell.x) + floor(cell.y) + floor(cell.z);
    float parity = cells - 2.0f * floor(cells * 0.5f);
    return parity > 0.5f ? m.checker_color : m.diffuse;
  }
  return m.diffuse;
}

// `c` (non-negative or +inf) with every channel at most kFar. Sums of light
// are kept so as they grow: an infinite one times a zero factor (a perfect
// mirror's 1 - m, a path's throughput) would be NaN; kFar times it is 0.
vec3 k_finite3(IN(vec3) c) {
  return vec3(k_min(c.x, kFar), k_min(c.y, kFar), k_min(c.z, kFar));
}
vec3 k_add_finite3(IN(vec3) a, IN(vec3) b) {
  precise vec3 sum = a + b;
  return k_finite3(sum);
}

// What one light does at a surface point, if nothing is in the way.
struct LightSample {
  vec3 to_light;   // unit, from the hit point
  float distance;  // to the light from the hit point; kFar for a directional light
  vec3 radiance;   // arriving at the hit point
  float n_dot_l;   // with the shading normal; <= 0: the light is behind (or on the point)
};

// Direction, distance and falloff are measured from the hit point itself;
// only the shadow ray starts from the lifted, offset origin (measuring from
// there made a point light 0.25 above a quad 26 % too bright once a far
// object had grown the offset).
LightSample sample_light(IN(Light) light, IN(SurfacePoint) sp) {
  LightSample ls;
  ls.radiance = light.radiance;
  if (light.type == kLightDirectional) {
    ls.to_light = k_normalize(vec3(-light.position.x, -light.position.y, -light.position.z));
    ls.distance = kFar;
  } else {
    precise vec3 d = light.position - sp.position;
    float d2 = k_dot(d, d);
    if (!(d2 >= kMinNormal)) {
      // The light on the point itself, or so near that d2 is subnormal
      // (which a device may flush to zero, so it decides nothing): no
      // direction to it. It lights nothing here; the NaN
      // direction of 0 / 0 made a shadow ray the device walked for ever.
      ls.to_light = sp.shading_normal;
      ls.distance = 0.0f;
      ls.radiance = vec3(0.0f);
      ls.n_dot_l = 0.0f;
      return ls;
    }
    float dist = k_sqrt(d2);
    ls.distance = dist;
    ls.to_light = k_div3(d, dist);
    // Near enough, 1 / d2 overflows: the brightest finite radiance instead
    // of infinity, which a zero channel of the BRDF would turn into NaN.
    ls.radiance = k_finite3(k_div3(light.radiance, d2));
  }
  ls.n_dot_l = k_dot(sp.shading_normal, ls.to_light);
  return ls;
}

// Blinn-Phong: the light's radiance times the BRDF times the cosine.
vec3 light_contribution(IN(LightSample) ls, IN(SurfacePoint) sp, IN(vec3) view_dir,
                        IN(Material) m, IN(vec3) albedo) {
  vec3 half_vector = k_normalize(ls.to_light - view_dir);
  float n_dot_h = k_max(0.0f, k_dot(sp.shading_normal, half_vector));
  float spec = k_pow_int(n_dot_h, m.specular_exponent);
  precise vec3 brdf = albedo * ls.n_dot_l + m.specular * spec;
  precise vec3 contribution = ls.radiance * brdf;
  return k_finite3(contribution);
}

// The mirror direction of `dir` about the shading normal.
vec3 reflect_dir(IN(vec3) dir, IN(SurfacePoint) sp) {
  float d_dot_n = k_dot(dir, sp.shading_normal);
  precise vec3 reflected = dir - sp.shading_normal * (2.0f * d_dot_n);
  return k_normalize(reflected);
}

#endif
