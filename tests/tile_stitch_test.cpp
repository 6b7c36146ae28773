// render --tile K/N, --frame K and stitch (SPEC section 8, issue 16) on the
// CPU reference: the bands, the placement records, the joined bytes, and
// every kind of part stitch must refuse.
#include <gtest/gtest.h>

#include <tuple>

#include <nlohmann/json.hpp>

#include "image/part_record.h"
#include "render/tiling.h"
#include "tile_stitch_support.h"

namespace smoothrt {
namespace {

using test::kTileArgs;
using test::render_tiles;
using test::render_whole;
using test::stitch;

TEST(TileRows, BandsCoverEveryRowOnceTopFirstAndDifferByAtMostOneRow) {
  for (std::uint32_t height : {1u, 2u, 7u, 12u, 36u, 1080u})
    for (std::uint32_t n = 1; n <= std::min(height, 40u); ++n) {
      std::uint32_t next = 0, smallest = height, largest = 0;
      for (std::uint32_t k = 0; k < n; ++k) {
        const RowBand band = tile_rows({k, n}, height);
        ASSERT_EQ(band.y0, next) << k << "/" << n << " of " << height;
        smallest = std::min(smallest, band.rows());
        largest = std::max(largest, band.rows());
        next = band.y1;
      }
      EXPECT_EQ(next, height) << n << " bands of " << height;
      EXPECT_GE(smallest, 1u) << n << " bands of " << height;
      EXPECT_LE(largest - smallest, 1u) << n << " bands of " << height;
    }
  EXPECT_EQ(tile_rows({0, 3}, 10), (RowBand{0, 3}));  // top band first
  EXPECT_EQ(tile_rows({2, 3}, 10), (RowBand{6, 10}));
  EXPECT_EQ(tile_rows({5, 8}, 1080), (RowBand{675, 810}));
}

TEST(TileRows, MoreBandsThanRowsIsRefused) {
  EXPECT_THROW(tile_rows({0, 13}, 12), InputError);
  EXPECT_NO_THROW(tile_rows({11, 12}, 12));
}

TEST(TileRows, ParseTileAcceptsKOverNOnly) {
  const TileIndex t = parse_tile("3/8");
  EXPECT_EQ(t.index, 3u);
  EXPECT_EQ(t.count, 8u);
  for (const char* bad : {"8/8", "1/0", "3", "-1/4", "1/4x", "a/b", "/4", "1/", " 1/4", "1//4"})
    EXPECT_THROW(parse_tile(bad), InputError) << bad;
}

TEST(PartRecord, RoundTripsAndRefusesWhatIsNotOne) {
  PartRecord r;
  r.version = "0.1.0";
  r.binary = "b";
  r.render_hash = "h";
  r.tile = {2, 3};
  r.rows = {8, 12};
  r.width = 40;
  r.height = 12;
  r.frame = 4;
  r.aov = "depth";
  r.format = "pfm";
  r.backend = "vulkan";
  r.device = "gpu";
  r.gpu_math = "exact";
  r.caveats = {"why"};
  const PartRecord back = decode_part_record(encode_part_record(r), "x.json");
  EXPECT_EQ(encode_part_record(back), encode_part_record(r));
  EXPECT_EQ(part_record_path("a/tile_3.png"), "a/tile_3.png.json");
  auto message = [](const std::string& text) {
    try {
      decode_part_record(text, "p.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("{").find("p.json"), std::string::npos);
  EXPECT_NE(message("{\"kind\": \"other\"}").find("p.json"), std::string::npos);
  nlohmann::json j = nlohmann::json::parse(encode_part_record(r));
  j.erase("rows");
  EXPECT_NE(message(j.dump()).find("p.json: incomplete"), std::string::npos);
  j = nlohmann::json::parse(encode_part_record(r));
  j["rows"] = {8, 13};  // past the height
  EXPECT_NE(message(j.dump()).find("out of range"), std::string::npos);
  j["rows"] = {7, 12};  // within it, but not band 2 of 3
  EXPECT_NE(message(j.dump()).find("are not band 2 of 3 of 12 rows"), std::string::npos);
  j["rows"] = {8, 12};
  j["tile"] = {2, 4000000000u};  // more bands than rows
  EXPECT_NE(message(j.dump()).find("out of range"), std::string::npos);
  // nlohmann's get<uint32_t> took 2.5 for 2 and -20 for 4294967276.
  j["tile"] = {2, 2.5};
  EXPECT_NE(message(j.dump()).find("p.json: broken placement record: \"tile\" must be a whole number"),
            std::string::npos)
      << message(j.dump());
  j["tile"] = {2, 3};
  j["width"] = -20;
  EXPECT_NE(message(j.dump()).find("\"width\" must be a whole number from 0 to 4294967295, got -20"),
            std::string::npos)
      << message(j.dump());
  j["width"] = 40;
  j["rows"] = {8};
  EXPECT_NE(message(j.dump()).find("\"rows\" must be two whole numbers"), std::string::npos);
}

// Byte identity for several N, N > height/2 and N = height included; the
// bands alternate between 1 and 3 threads and the whole frame uses 2.
TEST(Stitch, CpuBandsJoinToTheOneMachineBytesForEveryBandCount) {
  test::TempDir dir("stitch_counts");
  const std::string whole = render_whole(dir, "whole.png", kTileArgs + " --threads 2");
  for (std::uint32_t n : {1u, 3u, 7u, 12u}) {
    const std::string prefix = "n" + std::to_string(n) + "_";
    std::vector<std::string> parts = render_tiles(dir, prefix, "png", n, kTileArgs);
    std::reverse(parts.begin(), parts.end());  // any order
    const test::CommandResult r = stitch(parts, dir.file(prefix + "joined.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(test::read_file(dir.file(prefix + "joined.png")) == whole) << n << " bands";
  }
}

// Every AOV and every format: linear float colour (PFM), depth (PFM), and
// `--aov all` (EXR: half colour, float depth, normal, primid, objid).
TEST(Stitch, FloatAndExrBandsJoinToTheOneMachineBytes) {
  test::TempDir dir("stitch_formats");
  for (const auto& [aov, ext] : std::vector<std::pair<std::string, std::string>>{
           {"color", "pfm"}, {"depth", "pfm"}, {"normal", "exr"}, {"all", "exr"}}) {
    const std::string args = kTileArgs + " --aov " + aov;
    const std::string whole = render_whole(dir, aov + "_whole." + ext, args);
    const std::vector<std::string> parts = render_tiles(dir, aov + "_", ext, 5, args);
    const std::string out = dir.file(aov + "_joined." + ext);
    const test::CommandResult r = stitch(parts, out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(test::read_file(out) == whole) << aov << " ." << ext;
  }
}

TEST(Stitch, OverlayBandsJoinToTheOneMachineBytes) {
  test::TempDir dir("stitch_overlay");
  const std::string args = kTileArgs + " --overlay edges";
  const std::string whole = render_whole(dir, "whole.png", args);
  const std::vector<std::string> parts = render_tiles(dir, "t", "png", 4, args);
  ASSERT_EQ(stitch(parts, dir.file("joined.png")).exit_code, 0);
  EXPECT_TRUE(test::read_file(dir.file("joined.png")) == whole);
}

TEST(Stitch, BandStatsSayTheirRowsAndTheirRaysSumToTheWholeFrames) {
  test::TempDir dir("stitch_stats");
  const std::string args = kTileArgs + " --backend cpu --spp 2";
  ASSERT_EQ(test::run_smoothrt("render" + args + " -o " + dir.file("w.png") + " --stats " +
                               dir.file("w.json"))
                .exit_code,
            0);
  const auto whole = nlohmann::json::parse(test::read_file(dir.file("w.json")));
  std::uint64_t rays = 0, primary = 0;
  for (int k = 0; k < 3; ++k) {
    const std::string stats = dir.file("t" + std::to_string(k) + ".json");
    ASSERT_EQ(test::run_smoothrt("render" + args + " --tile " + std::to_string(k) + "/3 -o " +
                                 dir.file("t" + std::to_string(k) + ".png") + " --stats " + stats)
                  .exit_code,
              0);
    const auto j = nlohmann::json::parse(test::read_file(stats));
    EXPECT_EQ(j["tile"], nlohmann::json({k, 3}));
    EXPECT_EQ(j["rows"], nlohmann::json({4 * k, 4 * k + 4}));
    EXPECT_EQ(j["height"], 12);  // the frame's
    rays += j["rays"].get<std::uint64_t>();
    primary += j["primary_rays"].get<std::uint64_t>();
  }
  EXPECT_EQ(rays, whole["rays"].get<std::uint64_t>());
  EXPECT_EQ(primary, whole["primary_rays"].get<std::uint64_t>());
}

TEST(Frames, FrameKIsFrameKOfTheWholeTurntable) {
  test::TempDir dir("frame_k");
  const std::string args = kTileArgs + " --backend cpu --frames 3";
  ASSERT_EQ(test::run_smoothrt("render" + args + " -o " + dir.file("all%d.png")).exit_code, 0);
  const test::CommandResult r =
      test::run_smoothrt("render" + args + " --frame 1 -o " + dir.file("one%d.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(test::read_file(dir.file("one1.png")) == test::read_file(dir.file("all1.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("one0.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("one2.png")));
  EXPECT_TRUE(test::read_file(dir.file("all0.png")) != test::read_file(dir.file("all1.png")));

  // Bands of frame 2 join to frame 2; a band of another frame is refused.
  std::vector<std::string> bands;
  for (int k = 0; k < 3; ++k) {
    const std::string name = dir.file("b" + std::to_string(k) + "_%d.png");
    ASSERT_EQ(test::run_smoothrt("render" + args + " --frame 2 --tile " + std::to_string(k) +
                                 "/3 -o " + name)
                  .exit_code,
              0);
    bands.push_back(dir.file("b" + std::to_string(k) + "_2.png"));
  }
  ASSERT_EQ(stitch(bands, dir.file("f2.png")).exit_code, 0);
  EXPECT_TRUE(test::read_file(dir.file("f2.png")) == test::read_file(dir.file("all2.png")));
  ASSERT_EQ(test::run_smoothrt("render" + args + " --frame 0 --tile 1/3 -o " +
                               dir.file("b1_%d.png"))
                .exit_code,
            0);
  bands[1] = dir.file("b1_0.png");
  const test::CommandResult mixed = stitch(bands, dir.file("mixed.png"));
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.output.find("frame 0 here, frame 2 there"), std::string::npos) << mixed.output;
}

TEST(Frames, FrameWithoutFramesOrPastTheLastIsRefused) {
  test::TempDir dir("frame_bad");
  for (const char* flags : {" --frame 0", " --frames 3 --frame 3"}) {
    const test::CommandResult r =
        test::run_smoothrt("render" + kTileArgs + " --backend cpu" + flags + " -o " + dir.file("f%d.png"));
    EXPECT_EQ(r.exit_code, 2) << flags;
    EXPECT_NE(r.output.find("--frame"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(dir.empty());
}

// Each bad set of parts: exit 2, a message naming the file, no output.
class StitchRefuses : public ::testing::Test {
 protected:
  StitchRefuses() : dir_("stitch_refuse") { parts_ = render_tiles(dir_, "t", "png", 4, kTileArgs); }
  void expect_refused(const std::vector<std::string>& parts, const std::string& needle,
                      const std::string& out_name = "out.png") {
    const test::CommandResult r = stitch(parts, dir_.file(out_name));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir_.file(out_name)));
  }
  std::string record(int k) const { return test::read_file(parts_[k] + ".json"); }
  test::TempDir dir_;
  std::vector<std::string> parts_;
};

TEST_F(StitchRefuses, AMissingBand) {
  expect_refused({parts_[0], parts_[1], parts_[3]}, "tiles are missing: 2");
}

TEST_F(StitchRefuses, ABandGivenTwice) {
  const std::string copy = dir_.file("copy.png");
  std::filesystem::copy_file(parts_[2], copy);
  std::filesystem::copy_file(parts_[2] + ".json", copy + ".json");
  expect_refused({parts_[0], parts_[1], parts_[2], copy, parts_[3]},
                 copy + ": tile 2/4 is given twice: here and in " + parts_[2]);
}

TEST_F(StitchRefuses, ABandOfOtherSettingsOrAnotherBandCount) {
  const std::string other = dir_.file("spp.png");
  ASSERT_EQ(test::run_smoothrt("render" + kTileArgs + " --backend cpu --spp 2 --tile 1/4 -o " + other).exit_code,
            0);
  expect_refused({parts_[0], other, parts_[2], parts_[3]},
                 other + ": not a part of the same render as " + parts_[0] +
                     ": the scene files or render options differ");
  const std::string five = dir_.file("five.png");
  ASSERT_EQ(test::run_smoothrt("render" + kTileArgs + " --backend cpu --tile 1/5 -o " + five).exit_code, 0);
  expect_refused({parts_[0], five, parts_[2], parts_[3]}, five + ": not a part of the same render");
}

TEST_F(StitchRefuses, TheSameOptionsInAnotherOrderAreOneRender) {
  const std::string reordered = dir_.file("reordered.png");
  ASSERT_EQ(test::run_smoothrt("render --backend cpu --quiet --level 2 --height 12 --width 40 --tile 1/4 -o " +
                               reordered)
                .exit_code,
            0);
  EXPECT_EQ(stitch({parts_[0], reordered, parts_[2], parts_[3]}, dir_.file("ok.png")).exit_code, 0);
}

TEST_F(StitchRefuses, ABandWithoutOrWithABrokenRecord) {
  std::filesystem::remove(parts_[1] + ".json");
  expect_refused(parts_, parts_[1] + ": no placement record");
  test::TempDir other("stitch_refuse_broken");
  std::filesystem::copy_file(parts_[2], other.file("b.png"));
  other.write("b.png.json", record(2).substr(0, 40));
  expect_refused({parts_[0], other.file("b.png"), parts_[3]}, other.file("b.png.json") + ": ");
}

TEST_F(StitchRefuses, AnImageThatIsNotTheBandItsRecordNames) {
  // Band 0 is 3 rows, band 1 is 3 rows, band 3 is 3 rows... of 12: all 3.
  // An image of another size under a good record.
  const std::string wide = dir_.file("wide.png");
  ASSERT_EQ(test::run_smoothrt("render --backend cpu --quiet --level 2 --width 41 --height 12 -o " + wide).exit_code,
            0);
  std::filesystem::copy_file(wide, parts_[1], std::filesystem::copy_options::overwrite_existing);
  expect_refused(parts_, parts_[1] + ": the image is 41x12 but its placement record says 40x3");
  test::TempDir other("stitch_refuse_bytes");
  other.write("t.png", "not a png");
  std::filesystem::copy_file(parts_[1] + ".json", other.file("t.png.json"));
  expect_refused({parts_[0], other.file("t.png"), parts_[2], parts_[3]},
                 other.file("t.png") + ": not a readable PNG");
}

// The record's AOV is what the joined image is called; its bands must
// hold that AOV's channels (a depth PFM relabelled "normal" was stitched and
// announced as a normal image).
TEST(StitchRefusesAnAov, ThatItsImagesDoNotHold) {
  test::TempDir dir("stitch_aov");
  for (const auto& [format, aov, other] :
       {std::tuple{"pfm", "depth", "normal"}, std::tuple{"pfm", "color", "primid"},
        std::tuple{"exr", "all", "color"}, std::tuple{"exr", "depth", "objid"}}) {
    const std::vector<std::string> parts =
        render_tiles(dir, std::string(aov) + "_" + format, format, 2, kTileArgs + " --aov " + aov);
    for (const std::string& part : parts) {
      nlohmann::json j = nlohmann::json::parse(test::read_file(part + ".json"));
      j["aov"] = other;
      dir.write(std::filesystem::path(part).filename().string() + ".json", j.dump());
    }
    const std::string out = dir.file(std::string("out_") + aov + "." + format);
    const test::CommandResult r = stitch(parts, out);
    EXPECT_EQ(r.exit_code, 2) << aov << " as " << other << ": " << r.output;
    EXPECT_NE(r.output.find(parts[0] + ": holds "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(std::string("of the AOV '") + other + "'"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST_F(StitchRefuses, AnotherBinary) {
  nlohmann::json j = nlohmann::json::parse(record(3));
  j["binary"] = "0123456789abcdef";
  dir_.write("t3.png.json", j.dump());
  expect_refused(parts_, parts_[3] + ": not a part of the same render as " + parts_[0] +
                             ": rendered by smoothrt");
}

TEST_F(StitchRefuses, AnOutputOfAnotherFormat) {
  expect_refused(parts_, "name the output .png", "out.pfm");
}

// Parts of other engines join where each promises the CPU's bits (a record
// written as such a device would write it), and are refused with the reason
// where one does not.
TEST_F(StitchRefuses, MixedEnginesOnlyWhereEachConformsExactly) {
  nlohmann::json j = nlohmann::json::parse(record(1));
  j["backend"] = "vulkan";
  j["device"] = "an exact device";
  j["gpu_math"] = "exact";
  dir_.write("t1.png.json", j.dump());
  const std::string whole = render_whole(dir_, "whole.png", kTileArgs);
  ASSERT_EQ(stitch(parts_, dir_.file("mixed.png")).exit_code, 0);
  EXPECT_TRUE(test::read_file(dir_.file("mixed.png")) == whole);
  j["caveats"] = {"the device may flush denormals to zero"};
  dir_.write("t1.png.json", j.dump());
  expect_refused(parts_, parts_[1] + ": the parts were traced by different engines");
  expect_refused(parts_, "flush denormals to zero");
}

}  // namespace
}  // namespace smoothrt
