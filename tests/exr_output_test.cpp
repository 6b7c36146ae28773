// OpenEXR output (issue 15, SPEC section 8): colour as linear half RGB, the
// AOVs as float channels, --aov all as one file; read back with the OpenEXR
// library and, where installed, exrheader and ImageMagick.
#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>

#include "image/exr_io.h"
#include "image/image_io.h"
#include "test_support.h"

namespace smoothrt {
namespace {

namespace fs = std::filesystem;

using test::contains;

std::uint32_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// The channels of an EXR as OpenEXR itself lists them: name -> HALF or FLOAT.
std::map<std::string, Imf::PixelType> channel_types(const std::string& path) {
  Imf::InputFile file(path.c_str());
  std::map<std::string, Imf::PixelType> out;
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
    out[it.name()] = it.channel().type;
  return out;
}

const ExrChannel& channel(const ExrImage& image, const std::string& name) {
  for (const ExrChannel& c : image.channels)
    if (c.name == name) return c;
  throw std::runtime_error("no channel " + name);
}

bool have_tool(const std::string& test_command) {
  return std::system((test_command + " > /dev/null 2>&1").c_str()) == 0;
}

// Runs a shell command, returning its exit code and what it printed.
test::CommandResult run_shell(const std::string& command, const test::TempDir& dir) {
  const std::string capture = dir.file("shell_output.txt");
  const int status = std::system((command + " > " + capture + " 2>&1").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(capture)};
}

constexpr const char* kRender = " --backend cpu --width 40 --height 30 --spp 2 --level 2";

TEST(ExrOutput, ChannelsRoundTripFloatBitsAndHalfRounding) {
  const std::vector<float> f = {
      0.0f, -1.0f, 1e-8f, 3.25f, std::numeric_limits<float>::infinity(), 65504.0f};
  const std::string bytes = encode_exr(3, 2, {{"Z", false, f}, {"R", true, f}});
  const ExrImage image = decode_exr(bytes);
  EXPECT_EQ(image.width, 3u);
  EXPECT_EQ(image.height, 2u);
  ASSERT_EQ(image.channels.size(), 2u);
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(bits(channel(image, "Z").values[i]), bits(f[i])) << i;
    EXPECT_EQ(bits(channel(image, "R").values[i]), bits(float(Imath::half(f[i])))) << i;
  }
  EXPECT_TRUE(channel(image, "R").half);
  EXPECT_FALSE(channel(image, "Z").half);
  EXPECT_THROW(decode_exr("not an exr"), InputError);
}

TEST(ExrOutput, AovAllHoldsEveryChannelWithThePfmAovsBitForBit) {
  test::TempDir dir("exr_all");
  const std::string mesh = test::mesh_path("bunny_1k_quad.obj");
  const std::string exr = dir.file("all.exr");
  auto r = test::run_smoothrt("render " + mesh + " --aov all -o " + exr + kRender);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const std::map<std::string, Imf::PixelType> want_types = {
      {"R", Imf::HALF},    {"G", Imf::HALF},       {"B", Imf::HALF},
      {"Z", Imf::FLOAT},   {"N.X", Imf::FLOAT},    {"N.Y", Imf::FLOAT},
      {"N.Z", Imf::FLOAT}, {"primid", Imf::FLOAT}, {"objid", Imf::FLOAT}};
  EXPECT_EQ(channel_types(exr), want_types);

  const ExrImage image = decode_exr(test::read_file(exr));
  ASSERT_EQ(image.width, 40u);
  ASSERT_EQ(image.height, 30u);
  // Each AOV again as PFM (decode_pfm gives rows top to bottom, as EXR's).
  struct Single {
    const char* aov;
    std::vector<const char*> channels;
  };
  const Single singles[] = {{"depth", {"Z"}},
                            {"normal", {"N.X", "N.Y", "N.Z"}},
                            {"primid", {"primid"}},
                            {"objid", {"objid"}},
                            {"color", {"R", "G", "B"}}};
  std::size_t hits = 0;
  for (const Single& s : singles) {
    const std::string pfm = dir.file(std::string(s.aov) + ".pfm");
    auto p = test::run_smoothrt("render " + mesh + " --aov " + s.aov + " -o " + pfm + kRender);
    ASSERT_EQ(p.exit_code, 0) << p.output;
    const PfmImage want = decode_pfm(test::read_file(pfm));
    ASSERT_EQ(std::size_t(want.channels), s.channels.size()) << s.aov;
    for (std::size_t c = 0; c < s.channels.size(); ++c) {
      const std::vector<float>& got = channel(image, s.channels[c]).values;
      std::size_t differ = 0;
      for (std::size_t i = 0; i < got.size(); ++i) {
        const float w = want.values[i * s.channels.size() + c];
        // Colour is half in the EXR: the PFM's float rounded to half.
        const float expect = std::string(s.aov) == "color" ? float(Imath::half(w)) : w;
        differ += bits(got[i]) != bits(expect);
      }
      EXPECT_EQ(differ, 0u) << s.aov << " channel " << s.channels[c];
    }
    if (std::string(s.aov) == "primid")
      for (float v : want.values) hits += v >= 0.0f;
  }
  EXPECT_GT(hits, 100u);   // the bunny is in the picture
  EXPECT_LT(hits, 1200u);  // and so is the background
}

TEST(ExrOutput, ColourAloneIsHalfRgbAndOneAovIsItsOwnChannels) {
  test::TempDir dir("exr_single");
  const std::string mesh = test::mesh_path("catmark_cube.obj");
  auto c = test::run_smoothrt("render " + mesh + " -o " + dir.file("c.exr") + kRender);
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const std::map<std::string, Imf::PixelType> rgb = {
      {"R", Imf::HALF}, {"G", Imf::HALF}, {"B", Imf::HALF}};
  EXPECT_EQ(channel_types(dir.file("c.exr")), rgb);
  auto d = test::run_smoothrt("render " + mesh + " --aov depth -o " + dir.file("d.EXR") + kRender);
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const std::map<std::string, Imf::PixelType> z = {{"Z", Imf::FLOAT}};
  EXPECT_EQ(channel_types(dir.file("d.EXR")), z);
  const ExrImage depth = decode_exr(test::read_file(dir.file("d.EXR")));
  EXPECT_TRUE(std::isinf(depth.channels[0].values[0]));  // the corner misses: +inf
}

TEST(ExrOutput, AovAllNamedPfmOrPngIsRefusedBeforeAnyWork) {
  test::TempDir dir("exr_refused");
  const std::string mesh = test::mesh_path("catmark_cube.obj");
  for (const char* name : {"all.pfm", "all.png"}) {
    const std::string out = dir.file(name);
    auto r = test::run_smoothrt("render " + mesh + " --aov all -o " + out + kRender);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, out)) << r.output;
    EXPECT_TRUE(contains(r.output, "name the output .exr")) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  // Without -o, --aov all writes out.exr.
  auto r =
      test::run_smoothrt("render " + mesh + " --aov all" + kRender, "cd " + dir.file("") + " &&");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("out.exr")));
}

TEST(ExrOutput, ExrheaderListsTheChannels) {
  if (!have_tool("command -v exrheader"))
    GTEST_SKIP() << "exrheader (Debian openexr) is not installed";
  test::TempDir dir("exrheader");
  const std::string exr = dir.file("all.exr");
  ASSERT_EQ(test::run_smoothrt("render " + test::mesh_path("catmark_cube.obj") + " --aov all -o " +
                               exr + kRender)
                .exit_code,
            0);
  auto r = run_shell("exrheader " + exr, dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line :
       {"R, 16-bit floating-point", "G, 16-bit floating-point", "B, 16-bit floating-point",
        "Z, 32-bit floating-point", "N.X, 32-bit floating-point", "N.Y, 32-bit floating-point",
        "N.Z, 32-bit floating-point", "primid, 32-bit floating-point",
        "objid, 32-bit floating-point", "increasing y", "(0 0) - (39 29)"})
    EXPECT_TRUE(contains(r.output, line)) << line << "\n" << r.output;
}

TEST(ExrOutput, ImageMagickOpensTheColourImage) {
  if (!have_tool("convert -list format | grep -q ' EXR '"))
    GTEST_SKIP() << "ImageMagick with its EXR coder (libmagickcore-6.q16-6-extra) is not installed";
  test::TempDir dir("exr_magick");
  const std::string exr = dir.file("c.exr");
  ASSERT_EQ(
      test::run_smoothrt("render " + test::mesh_path("catmark_cube.obj") + " -o " + exr + kRender)
          .exit_code,
      0);
  auto r = run_shell("identify " + exr, dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "EXR 40x30")) << r.output;
}

}  // namespace
}  // namespace smoothrt
