// The verdict of `smoothrt conform` on hand-made pairs of traces.
#include <gtest/gtest.h>

#include "render/conformance.h"

namespace smoothrt {
namespace {

TraceResult flat_trace(std::uint32_t w, std::uint32_t h) {
  TraceResult r;
  r.width = w;
  r.height = h;
  gpu::PixelOut p{};
  p.color = glm::vec3(0.5f);
  p.primid = 7;
  p.normal = glm::vec3(0, 0, 1);
  p.depth = 2.0f;
  r.pixels.assign(std::size_t(w) * h, p);
  return r;
}

TEST(Conformance, IdenticalTracesConform) {
  const TraceResult a = flat_trace(100, 100);
  const ConformanceReport r = compare_traces(a, a);
  EXPECT_EQ(r.bit_different, 0u);
  EXPECT_TRUE(conforms(r));
}

TEST(Conformance, OnePrimidMismatchFailsUnlessPrimidIsNotAskedFor) {
  const TraceResult a = flat_trace(100, 100);
  TraceResult b = a;
  b.pixels[42].primid = 8;
  const ConformanceReport r = compare_traces(a, b);
  EXPECT_EQ(r.primid_mismatches, 1u);
  EXPECT_FALSE(conforms(r));
  EXPECT_TRUE(conforms(r, ConformanceCriteria{true, true, true, false}));
}

TEST(Conformance, OneObjidMismatchFailsUnlessObjidIsNotAskedFor) {
  const TraceResult a = flat_trace(10, 10);
  TraceResult b = a;
  b.pixels[5].objid = 3;
  const ConformanceReport r = compare_traces(a, b);
  EXPECT_EQ(r.objid_mismatches, 1u);
  EXPECT_FALSE(conforms(r));
  EXPECT_TRUE(conforms(r, ConformanceCriteria{true, true, true, true, false}));
}

// A backend that stops work early (lavapipe once cut heavy pixels short)
// traces fewer rays, even where the pixels happen to agree.
TEST(Conformance, DifferentRayCountsFailWhateverTheAovs) {
  TraceResult a = flat_trace(10, 10);
  TraceResult b = a;
  a.rays = 1000;
  b.rays = 999;
  const ConformanceReport r = compare_traces(a, b);
  EXPECT_EQ(r.rays_a, 1000u);
  EXPECT_EQ(r.rays_b, 999u);
  EXPECT_FALSE(conforms(r));
  EXPECT_FALSE(conforms(r, ConformanceCriteria{false, false, false, false, false}));
}

TEST(Conformance, ColourMayDifferOnOnePixelInTenThousandButNotTwo) {
  const TraceResult a = flat_trace(100, 100);
  TraceResult b = a;
  b.pixels[3].color.x = 0.6f;  // several sRGB levels apart
  EXPECT_TRUE(conforms(compare_traces(a, b)));
  b.pixels[4].color.y = 0.6f;
  const ConformanceReport r = compare_traces(a, b);
  EXPECT_EQ(r.over_tolerance, 2u);
  EXPECT_GT(r.max_color_diff, 0);
  EXPECT_FALSE(conforms(r));
  EXPECT_TRUE(conforms(r, ConformanceCriteria{false, true, true, true}));
}

TEST(Conformance, AnyDepthOrNormalDifferenceFails) {
  const TraceResult a = flat_trace(10, 10);
  TraceResult b = a;
  b.pixels[0].depth = std::nextafter(2.0f, 3.0f);
  EXPECT_FALSE(conforms(compare_traces(a, b)));
  b = a;
  b.pixels[0].normal.z = std::nextafter(1.0f, 0.0f);
  EXPECT_FALSE(conforms(compare_traces(a, b)));
}

}  // namespace
}  // namespace smoothrt
