// One pixel: every sample's camera ray shaded, the mean colour, and the first
// sample's AOVs. The only entry point both backends call.
#ifndef SMOOTHRT_KERNEL_RENDER_PIXEL_GLSL
#define SMOOTHRT_KERNEL_RENDER_PIXEL_GLSL

#include "shade.glsl"

PixelOut render_pixel(KCTX_DECL uint px, uint py, OUT(uint) rays) {
  PixelOut out_pixel;
  out_pixel.color = vec3(0.0f);
  out_pixel.primid = kNoPrim;
  out_pixel.normal = vec3(0.0f);
  out_pixel.depth = uintBitsToFloat(0x7F800000u);  // +inf: a miss
  rays = 0u;
  uint samples = FRAME_MODE == kModePrimary ? 1u : FRAME.spp;
  vec3 sum = vec3(0.0f);
  for (uint s = 0u; s < samples; ++s) {
    vec2 offset = SAMPLE(s);
    Ray r = camera_ray(FRAME, float(px) + offset.x, float(py) + offset.y);
    rays = rays + 1u;
    Hit h = trace_closest(KCTX r, kFar);
    if (s == 0u && h.tri != kNoPrim) {
      SurfacePoint sp = surface_point(KCTX r, h);
      out_pixel.primid = sp.prim_id;
      out_pixel.normal = sp.shading_normal;
      out_pixel.depth = h.t;
    }
    if (FRAME_MODE == kModeColor) {
      sum = sum + shade_path(KCTX r, h, rays);
    }
  }
  float inv = 1.0f / float(samples);
  out_pixel.color = FRAME_MODE == kModeColor ? sum * inv : vec3(0.0f);
  return out_pixel;
}

#endif
