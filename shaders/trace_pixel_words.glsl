// PixelOut and PixelState (gpu_layout.h) stored and loaded as the 16-byte
// words they are in memory, field by field in their C++ order, so the host
// reads the same structs. Included by trace.comp after pixel_words and
// state_words are declared.
#ifndef SMOOTHRT_TRACE_PIXEL_WORDS_GLSL
#define SMOOTHRT_TRACE_PIXEL_WORDS_GLSL

uvec4 word3(vec3 v, uint w) { return uvec4(floatBitsToUint(v), w); }

void pixel_out_words(PixelOut p, out uvec4 w0, out uvec4 w1, out uvec4 w2) {
  w0 = word3(p.color, p.primid);
  w1 = word3(p.normal, floatBitsToUint(p.depth));
  w2 = uvec4(p.objid, p.rays, p.pad0, p.pad1);
}

PixelOut pixel_out_of(uvec4 w0, uvec4 w1, uvec4 w2) {
  return PixelOut(uintBitsToFloat(w0.xyz), w0.w, uintBitsToFloat(w1.xyz), uintBitsToFloat(w1.w),
                  w2.x, w2.y, w2.z, w2.w);
}

void store_pixel(uint slot, PixelOut p) {
  uint at = slot * kPixelOutWords;
  uvec4 w0;
  uvec4 w1;
  uvec4 w2;
  pixel_out_words(p, w0, w1, w2);
  pixel_words[at] = w0;
  pixel_words[at + 1u] = w1;
  pixel_words[at + 2u] = w2;
}

uint stored_phase(uint slot) { return state_words[slot * kPixelStateWords + kStatePhaseWord].w; }

void store_phase(uint slot, uint phase) {
  state_words[slot * kPixelStateWords + kStatePhaseWord].w = phase;
}

void store_state(uint slot, PixelState st) {
  uint at = slot * kPixelStateWords;
  state_words[at] = word3(st.walk.origin, st.walk.done_above);
  state_words[at + 1u] = word3(st.walk.dir, st.walk.next_node);
  state_words[at + 2u] = uvec4(floatBitsToUint(st.walk.hit_t), st.walk.hit_prim,
                               floatBitsToUint(st.walk.hit_u), floatBitsToUint(st.walk.hit_v));
  state_words[at + 3u] = word3(st.surface.position, st.surface.material);
  state_words[at + 4u] = word3(st.surface.geometric_normal, st.surface.prim_id);
  state_words[at + 5u] = word3(st.surface.shading_normal, st.surface.object);
  state_words[at + 6u] = word3(st.surface.shadow_origin, st.surface.prim);
  state_words[at + kStatePhaseWord] = word3(st.path_dir, st.phase);
  state_words[at + 8u] = word3(st.throughput, st.sample_index);
  state_words[at + 9u] = word3(st.radiance, st.bounce);
  state_words[at + 10u] = word3(st.light_sum, st.light);
  state_words[at + 11u] = word3(st.sample_sum, st.px);
  state_words[at + 12u] = word3(st.light_radiance, st.py);
  uvec4 w13;
  uvec4 w14;
  uvec4 w15;
  pixel_out_words(st.result, w13, w14, w15);
  state_words[at + 13u] = w13;
  state_words[at + 14u] = w14;
  state_words[at + 15u] = w15;
}

PixelState load_state(uint slot) {
  uint at = slot * kPixelStateWords;
  // Each word read once, without a loop (llvmpipe counts loop iterations
  // against the budget of render_pixel.glsl).
  uvec4 w0 = state_words[at];
  uvec4 w1 = state_words[at + 1u];
  uvec4 w2 = state_words[at + 2u];
  uvec4 w3 = state_words[at + 3u];
  uvec4 w4 = state_words[at + 4u];
  uvec4 w5 = state_words[at + 5u];
  uvec4 w6 = state_words[at + 6u];
  uvec4 w7 = state_words[at + 7u];
  uvec4 w8 = state_words[at + 8u];
  uvec4 w9 = state_words[at + 9u];
  uvec4 w10 = state_words[at + 10u];
  uvec4 w11 = state_words[at + 11u];
  uvec4 w12 = state_words[at + 12u];
  PixelState st;
  st.walk = WalkState(uintBitsToFloat(w0.xyz), w0.w, uintBitsToFloat(w1.xyz), w1.w,
                      uintBitsToFloat(w2.x), w2.y, uintBitsToFloat(w2.z), uintBitsToFloat(w2.w));
  st.surface = SurfacePoint(uintBitsToFloat(w3.xyz), w3.w, uintBitsToFloat(w4.xyz), w4.w,
                            uintBitsToFloat(w5.xyz), w5.w, uintBitsToFloat(w6.xyz), w6.w);
  st.path_dir = uintBitsToFloat(w7.xyz);
  st.phase = w7.w;
  st.throughput = uintBitsToFloat(w8.xyz);
  st.sample_index = w8.w;
  st.radiance = uintBitsToFloat(w9.xyz);
  st.bounce = w9.w;
  st.light_sum = uintBitsToFloat(w10.xyz);
  st.light = w10.w;
  st.sample_sum = uintBitsToFloat(w11.xyz);
  st.px = w11.w;
  st.light_radiance = uintBitsToFloat(w12.xyz);
  st.py = w12.w;
  st.result = pixel_out_of(state_words[at + 13u], state_words[at + 14u], state_words[at + 15u]);
  return st;
}

#endif
