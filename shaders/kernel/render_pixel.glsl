// One pixel as a resumable state machine: every sample's camera ray, its
// shadow rays and mirror bounces, the mean colour and the first sample's
// AOVs. The only entry points both backends call.
//
// Why resumable: llvmpipe (lavapipe) ends every loop of a shader invocation
// once the invocation's loops have run 65535 iterations in all
// (LP_MAX_TGSI_LOOP_ITERATIONS, "shared between every loop", in Mesa's
// gallivm/lp_bld_limits.h; the counter is set once per function in
// lp_bld_ir_common.c and decremented at every loop's end), and carries on
// with whatever the variables hold. A pixel with 1024 samples or 200 lights
// needs more, and came out dark with no error. So a dispatch gives each pixel
// a budget of loop iterations; the pixel stops after a BVH step when it is
// spent and the host dispatches again until every pixel is done. The state
// saved in between (PixelState) is all floats and integers copied as they
// are, so the image is the same bits for any budget.
#ifndef SMOOTHRT_KERNEL_RENDER_PIXEL_GLSL
#define SMOOTHRT_KERNEL_RENDER_PIXEL_GLSL

#include "shade.glsl"

// Budget units one state-machine step costs besides its BVH walk: more than
// the loop iterations a step can run outside the walk (k_pow_int's 32, and
// one for each loop a SIMD vector enters with every lane masked off).
const int kStepCost = 40;

SurfacePoint no_surface() {
  SurfacePoint sp;
  sp.position = vec3(0.0f);
  sp.material = 0u;
  sp.geometric_normal = vec3(0.0f);
  sp.prim_id = kNoPrim;
  sp.shading_normal = vec3(0.0f);
  sp.object = kNoPrim;
  sp.shadow_origin = vec3(0.0f);
  sp.prim = kNoPrim;
  return sp;
}

// Sets what the state machine reads before writing it: the phase, the
// sample count and sum, the pixel and its result. Everything else (the walk,
// the surface, the path's throughput, radiance and bounce, the lights' sums)
// is written by the step that needs it before any step reads it, so a state
// left by another pixel starts this one exactly as a fresh one would: the
// CPU backend keeps one state for a block of pixels, where writing all 256
// bytes of a fresh one for every pixel was a quarter of the time of a colour
// render's missed pixel (the AOV renders' compiled loops drop most of those
// stores themselves).
void restart_pixel(INOUT(PixelState) st, uint px, uint py) {
  st.phase = kPhaseCamera;
  st.sample_index = 0u;
  st.sample_sum = vec3(0.0f);
  st.px = px;
  st.py = py;
  st.result.color = vec3(0.0f);
  st.result.primid = kNoPrim;
  st.result.normal = vec3(0.0f);
  st.result.depth = uintBitsToFloat(0x7F800000u);  // +inf: a miss
  st.result.objid = kNoPrim;
  st.result.rays = 0u;
  st.result.pad0 = 0u;
  st.result.pad1 = 0u;
}

// A pixel before its first sample, every field written (a GLSL invocation
// saves the whole state between dispatches).
PixelState begin_pixel(uint px, uint py) {
  PixelState st;
  reset_walk(st.walk, vec3(0.0f), vec3(0.0f), 0.0f);
  st.surface = no_surface();
  st.path_dir = vec3(0.0f);
  st.throughput = vec3(1.0f);
  st.radiance = vec3(0.0f);
  st.bounce = 0u;
  st.light_sum = vec3(0.0f);
  st.light = 0u;
  st.light_radiance = vec3(0.0f);
  restart_pixel(st, px, py);
  return st;
}

void start_walk(INOUT(PixelState) st, IN(vec3) origin, IN(vec3) dir, float t_max, uint phase) {
  reset_walk(st.walk, origin, dir, t_max);
  st.result.rays = st.result.rays + 1u;
  st.phase = phase;
}

// Only a colour render sums and divides: an AOV render's colour stays the
// zero restart_pixel wrote (the division was a tenth of the set-up the CPU pays
// per depth pixel).
void finish_sample(KCTX_DECL INOUT(PixelState) st) {
  if (FRAME_MODE == kModeColor) {
    st.sample_sum = k_add_finite3(st.sample_sum, st.radiance);
  }
  st.sample_index = st.sample_index + 1u;
  uint samples = samples_per_pixel(FRAME_MODE, FRAME.spp);
  if (st.sample_index < samples) {
    st.phase = kPhaseCamera;
    return;
  }
  if (FRAME_MODE == kModeColor) {
    st.result.color = st.sample_sum * k_div(1.0f, float(samples));
  }
  st.phase = kPhaseDone;
}

void start_sample(KCTX_DECL INOUT(PixelState) st) {
  vec2 offset = SAMPLE(st.sample_index);
  // The walk makes the Ray (reciprocals, shear) itself.
  vec3 dir = camera_dir(FRAME, float(st.px) + offset.x, float(st.py) + offset.y);
  st.throughput = vec3(1.0f);
  st.radiance = vec3(0.0f);
  st.bounce = 0u;
  start_walk(st, FRAME.cam_eye, dir, kFar, kPhaseClosest);
}

// A camera or mirror ray's walk is over: record the AOVs of the first one,
// add the sky on a miss, or start shading the hit.
void end_closest_walk(KCTX_DECL INOUT(PixelState) st) {
  Hit h = walk_hit(st.walk);
  if (h.prim == kNoPrim) {
    precise vec3 sky = st.throughput * FRAME.background;
    st.radiance = k_add_finite3(st.radiance, sky);
    finish_sample(KCTX st);
    return;
  }
  if (FRAME_MODE == kModeDepthIds) {
    // Primary rays, one sample: the first walk is the only one.
    uvec2 ids = hit_ids(KCTX h);
    st.result.primid = ids.x;
    st.result.depth = h.t;
    st.result.objid = ids.y;
    finish_sample(KCTX st);
    return;
  }
  SurfacePoint sp = surface_point(KCTX st.walk.dir, h);
  if (st.sample_index == 0u && st.bounce == 0u) {
    st.result.primid = sp.prim_id;
    st.result.normal = sp.shading_normal;
    st.result.depth = h.t;
    st.result.objid = sp.object;
  }
  if (FRAME_MODE != kModeColor) {
    finish_sample(KCTX st);
    return;
  }
  st.surface = sp;
  st.path_dir = st.walk.dir;
  st.light = 0u;
  st.light_sum = vec3(0.0f);
  st.phase = kPhaseLight;
}

// The shadow ray of light `light` is over: add the light if nothing blocked
// it. The ray is the light's direction and distance; its radiance was kept.
void end_shadow_walk(KCTX_DECL INOUT(PixelState) st) {
  if (st.walk.hit_prim == kNoPrim) {
    LightSample ls;
    ls.to_light = st.walk.dir;
    ls.distance = st.walk.hit_t;  // a walk that hit nothing keeps its t_max
    ls.radiance = st.light_radiance;
    ls.n_dot_l = k_dot(st.surface.shading_normal, ls.to_light);
    Material m = MATERIAL(st.surface.material);
    vec3 albedo = albedo_at(m, st.surface.position);
    vec3 lit = light_contribution(ls, st.surface, st.path_dir, m, albedo);
    st.light_sum = k_add_finite3(st.light_sum, lit);
  }
  st.light = st.light + 1u;
  st.phase = kPhaseLight;
}

// Every light is done: the local shading, then the mirror bounce if any.
// A mirror of reflectance m shows (1 - m) of its own shading and m of what
// it reflects, so a perfect mirror shows exactly its reflection.
void end_shading(KCTX_DECL INOUT(PixelState) st) {
  Material m = MATERIAL(st.surface.material);
  vec3 albedo = albedo_at(m, st.surface.position);
  precise vec3 ambient = albedo * FRAME.ambient;
  vec3 local = k_add_finite3(ambient, st.light_sum);
  precise vec3 weighted = st.throughput * (local * (1.0f - m.mirror));
  st.radiance = k_add_finite3(st.radiance, weighted);
  if (m.mirror <= 0.0f || st.bounce >= FRAME.max_bounces) {
    finish_sample(KCTX st);
    return;
  }
  st.throughput = st.throughput * m.mirror;
  vec3 dir = reflect_dir(st.path_dir, st.surface);
  vec3 origin = spawn_point(st.surface.position, st.surface.geometric_normal,
                            spawn_error_at(KCTX st.surface.prim));
  st.bounce = st.bounce + 1u;
  start_walk(st, origin, dir, kFar, kPhaseClosest);
}

// The next light's shadow ray, or the end of shading.
void next_light(KCTX_DECL INOUT(PixelState) st) {
  if (st.light >= FRAME.light_count) {
    end_shading(KCTX st);
    return;
  }
  LightSample ls = sample_light(LIGHT(st.light), st.surface);
  if (!(ls.n_dot_l > 0.0f)) {  // behind the surface, on it, or NaN: no shadow ray
    st.light = st.light + 1u;
    return;
  }
  st.light_radiance = ls.radiance;
  // The shadow ray starts `shadow_skip` along the light: occluders nearer
  // than that are the surface's own wrinkles (issue 14; the host's bound in
  // scene_builder.cpp), not the shadows the smooth shading should show.
  float skip = shadow_skip_at(KCTX st.surface);
  precise vec3 origin = st.surface.shadow_origin + ls.to_light * skip;
  float t_max = ls.distance >= kFar ? kFar : k_max(0.0f, ls.distance - skip);
  start_walk(st, origin, ls.to_light, t_max, kPhaseShadow);
}

// Runs the pixel on until it is done or `budget` is spent (overrunning by
// less than kStepCost + kMaxLeafSize * kSubPatchCost). Sets kPhaseCut if a loop stopped
// without the kernel's say: a device limit broke the invocation.
void advance_pixel(KCTX_DECL INOUT(PixelState) st, int budget_in) {
  int budget = budget_in;
  // Every step starts with budget left, so a walk visits at least one node
  // and any budget makes progress. The loop tests at its end (see walk_bvh:
  // llvmpipe would run a whole step more, every branch under an empty mask).
  if (st.phase < kPhaseDone && budget > 0) do {
    if (st.phase == kPhaseCamera) {
      start_sample(KCTX st);
    }
    if (st.phase == kPhaseClosest || st.phase == kPhaseShadow) {
      walk_bvh(KCTX st.walk, st.phase == kPhaseShadow, budget);
      if (!walk_over(st.walk)) {
        if (budget > 0) {
          st.phase = kPhaseCut;
        }
        break;
      }
      // The shading phases behind FRAME_MODE (a specialization constant in
      // GLSL): a primary-ray pipeline compiles them away instead of running
      // them under an empty mask (llvmpipe runs every branch), which made
      // primary rays a third slower.
      if (st.phase == kPhaseClosest) {
        end_closest_walk(KCTX st);
      } else if (FRAME_MODE == kModeColor) {
        end_shadow_walk(KCTX st);
      }
    } else if (FRAME_MODE == kModeColor && st.phase == kPhaseLight) {
      next_light(KCTX st);
    }
    budget = budget - kStepCost;
  } while (st.phase < kPhaseDone && budget > 0);
  if (st.phase < kPhaseDone && budget > 0) {
    st.phase = kPhaseCut;
  }
}

#endif
