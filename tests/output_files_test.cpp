// Where outputs go (issue 18, items 5-7): devices, FIFOs and symlinks are
// written through rather than replaced; an output that is an input, or
// another output, is refused; the file name decides the image format.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "image/image_io.h"
#include "render/output_format.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/file_overlap.h"

namespace smoothrt {
namespace {

namespace fs = std::filesystem;

using test::contains;

ino_t inode_of(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

bool is_png(const std::string& bytes) { return bytes.rfind("\x89PNG", 0) == 0; }

const std::string kSmall = " --backend cpu --width 16 --height 12";

std::string cube_path() { return test::mesh_path("catmark_cube.obj"); }

// ---------------------------------------------------------------------------
// Item 5: special files

TEST(OutputFiles, ARegularFileIsReplacedAtomicallyByANewFile) {
  test::TempDir dir("out_regular");
  const std::string path = dir.write("a.txt", "old contents");
  const ino_t before = inode_of(path);
  write_file_atomically(path, "new");
  EXPECT_EQ(test::read_file(path), "new");
  EXPECT_NE(inode_of(path), before) << "written in place, not renamed over";
  EXPECT_EQ(dir.count(), 1u) << "a temporary file was left behind";
}

TEST(OutputFiles, ASymlinkStaysAndItsTargetReceivesTheBytes) {
  test::TempDir dir("out_symlink");
  dir.write("real.txt", "old");
  fs::create_directory(dir.file("sub"));
  fs::create_symlink("real.txt", dir.file("link.txt"));
  fs::create_symlink("sub/new.txt", dir.file("dangling.txt"));
  fs::create_symlink("link.txt", dir.file("chain.txt"));
  write_file_atomically(dir.file("link.txt"), "through the link");
  EXPECT_TRUE(fs::is_symlink(dir.file("link.txt")));
  EXPECT_EQ(test::read_file(dir.file("real.txt")), "through the link");
  write_file_atomically(dir.file("chain.txt"), "through two links");
  EXPECT_TRUE(fs::is_symlink(dir.file("chain.txt")));
  EXPECT_EQ(test::read_file(dir.file("real.txt")), "through two links");
  // A dangling link creates the file it names.
  write_file_atomically(dir.file("dangling.txt"), "created");
  EXPECT_TRUE(fs::is_symlink(dir.file("dangling.txt")));
  EXPECT_EQ(test::read_file(dir.file("sub/new.txt")), "created");
  EXPECT_EQ(dir.count(), 5u);  // real, sub, three links: no temporary left
}

TEST(OutputFiles, DevNullIsWrittenAndStaysACharacterDevice) {
  // Renaming over /dev/null (as root) would delete the device node.
  write_file_atomically("/dev/null", "nothing");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  auto r = test::run_smoothrt("render " + cube_path() + " -o /dev/null --stats /dev/null" + kSmall);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  test::TempDir dir("out_devnull");
  auto t = test::run_smoothrt("tessellate " + cube_path() + " -o /dev/null --level 2");
  EXPECT_EQ(t.exit_code, 0) << t.output;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// Runs `smoothrt ARGS` with `cat FIFO > CAPTURE` reading the FIFO meanwhile;
// both under `timeout`, so an output that never opens the FIFO fails the test
// instead of hanging it.
std::string capture_through_fifo(const test::TempDir& dir, const std::string& args,
                                 int* exit_code) {
  const std::string fifo = dir.file("pipe"), capture = dir.file("capture");
  fs::remove(fifo);
  EXPECT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string command = "timeout 20 cat " + fifo + " > " + capture + " & timeout 60 " +
                              SMOOTHRT_BINARY + " " + args + " > " + dir.file("log") +
                              " 2>&1; status=$?; wait; exit $status";
  const int status = std::system(command.c_str());
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  EXPECT_TRUE(fs::is_fifo(fifo)) << args << ": the FIFO was replaced by a file";
  return test::read_file(capture);
}

TEST(OutputFiles, AFifoIsWrittenThroughByEveryCommandAndStaysAFifo) {
  test::TempDir dir("out_fifo");
  const std::string fifo = dir.file("pipe");
  int code = 0;
  const std::string png = capture_through_fifo(dir, "render " + cube_path() + " -o " + fifo + kSmall,
                                               &code);
  EXPECT_EQ(code, 0) << test::read_file(dir.file("log"));
  EXPECT_TRUE(is_png(png));
  const std::string pfm = capture_through_fifo(
      dir, "render " + cube_path() + " --aov depth -o " + fifo + kSmall, &code);
  EXPECT_EQ(code, 0) << test::read_file(dir.file("log"));
  EXPECT_EQ(decode_pfm(pfm).channels, 1);
  const std::string stats = capture_through_fifo(
      dir, "render " + cube_path() + " -o " + dir.file("o.png") + " --stats " + fifo + kSmall, &code);
  EXPECT_EQ(code, 0) << test::read_file(dir.file("log"));
  EXPECT_TRUE(contains(stats, "\"trace_ms\"")) << stats;
  const std::string obj =
      capture_through_fifo(dir, "tessellate " + cube_path() + " -o " + fifo + " --level 2", &code);
  EXPECT_EQ(code, 0) << test::read_file(dir.file("log"));
  EXPECT_TRUE(contains(obj, "\nvn ")) << obj.substr(0, 200);
  const std::string bench = capture_through_fifo(
      dir, "bench " + cube_path() + " --backend cpu --width 8 --height 8 --repeat 1 --json " + fifo,
      &code);
  EXPECT_EQ(code, 0) << test::read_file(dir.file("log"));
  EXPECT_TRUE(contains(bench, "\"runs\"")) << bench;
}

TEST(OutputFiles, DevStdoutIntoAPipeGetsTheImage) {
  // /dev/stdout -> /proc/self/fd/1 -> "pipe:[N]": not a path, but writable.
  test::TempDir dir("out_stdout");
  const bool was_link = fs::is_symlink("/dev/stdout");
  const std::string command = std::string("timeout 60 ") + SMOOTHRT_BINARY + " render " + cube_path() +
                              " -o /dev/stdout --quiet" + kSmall + " | cat > " +
                              dir.file("capture");
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_TRUE(is_png(test::read_file(dir.file("capture"))));
  EXPECT_EQ(fs::is_symlink("/dev/stdout"), was_link);
}

TEST(OutputFiles, RenderWritesThroughASymlinkAndKeepsIt) {
  test::TempDir dir("out_render_link");
  dir.write("real.png", "old");
  fs::create_symlink("real.png", dir.file("link.png"));
  auto r = test::run_smoothrt("render " + cube_path() + " -o " + dir.file("link.png") + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir.file("link.png")));
  EXPECT_TRUE(is_png(test::read_file(dir.file("real.png"))));
}

// ---------------------------------------------------------------------------
// Item 6: outputs overwriting inputs or each other

TEST(OutputFiles, AnOutputThatIsTheInputMeshIsRefusedNamingBoth) {
  test::TempDir dir("out_same_mesh");
  const std::string mesh = dir.write("ow.obj", test::read_file(cube_path()));
  const std::string folder = fs::path(mesh).parent_path().filename().string();
  const std::string other_spelling = dir.file("./../" + folder + "/ow.obj");
  for (const std::string& command :
       {"render " + mesh + " -o " + mesh + kSmall,
        "render " + mesh + " -o " + dir.file("o.png") + " --stats " + mesh + kSmall,
        "tessellate " + mesh + " -o " + mesh,
        "tessellate " + mesh + " -o " + other_spelling,
        "bench " + mesh + " --backend cpu --json " + mesh}) {
    auto r = test::run_smoothrt(command);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "is the same file as the input")) << r.output;
    EXPECT_EQ(test::read_file(mesh), test::read_file(cube_path())) << command;
  }
  EXPECT_EQ(dir.count(), 1u);
}

TEST(OutputFiles, AnOutputThatIsTheSceneOrAMeshItUsesIsRefused) {
  test::TempDir dir("out_same_scene");
  const std::string mesh = dir.write("m.obj", test::read_file(cube_path()));
  const std::string scene = dir.write("scene.json", R"({"objects": [{"mesh": "m.obj"}]})");
  fs::create_symlink("m.obj", dir.file("alias.obj"));
  const std::string scene_text = test::read_file(scene);
  struct Case {
    std::string args, names;
  };
  for (const Case& c : {Case{"--stats " + scene, scene},
                        Case{"--stats " + mesh, "the mesh of /objects/0 '" + mesh + "'"},
                        Case{"--stats " + dir.file("alias.obj"), mesh}}) {
    auto r = test::run_smoothrt("render " + scene + " -o " + dir.file("o.png") + " " + c.args +
                                kSmall);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.names)) << r.output;
  }
  auto bench = test::run_smoothrt("bench " + scene + " --backend cpu --json " + mesh);
  EXPECT_EQ(bench.exit_code, 2) << bench.output;
  EXPECT_TRUE(contains(bench.output, "the mesh of /objects/0")) << bench.output;
  EXPECT_EQ(test::read_file(scene), scene_text);
  EXPECT_EQ(test::read_file(mesh), test::read_file(cube_path()));
  EXPECT_FALSE(fs::exists(dir.file("o.png")));
}

TEST(OutputFiles, TwoOutputsNamingOneFileAreRefusedBeforeAnyWork) {
  test::TempDir dir("out_same_outputs");
  fs::create_directory(dir.file("real"));
  fs::create_directory_symlink("real", dir.file("alias"));
  for (const std::string& stats :
       {dir.file("same.png"), dir.file("./same.png"), dir.file("real/../same.png")}) {
    auto r = test::run_smoothrt("render " + cube_path() + " -o " + dir.file("same.png") + " --stats " +
                                stats + kSmall);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "--stats is the same file as -o")) << r.output;
  }
  // Through a symlinked folder, neither file existing yet.
  auto r = test::run_smoothrt("render " + cube_path() + " -o " + dir.file("alias/x.png") +
                              " --stats " + dir.file("real/x.png") + kSmall);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(dir.count(), 2u);
  EXPECT_TRUE(fs::is_empty(dir.file("real")));
}

TEST(OutputFiles, TheOverlapCheckComparesFilesNotSpellings) {
  test::TempDir dir("out_overlap_unit");
  const std::string a = dir.write("a.obj", "x");
  fs::create_hard_link(a, dir.file("hard.obj"));
  EXPECT_THROW(check_outputs_distinct({{"the input", a}}, {{"-o", dir.file("hard.obj")}}),
               InputError);
  EXPECT_NO_THROW(check_outputs_distinct({{"the input", a}}, {{"-o", dir.file("b.obj")}}));
  EXPECT_NO_THROW(
      check_outputs_distinct({}, {{"-o", "/dev/null"}, {"--stats", "/dev/null"}}));
  EXPECT_NO_THROW(check_outputs_distinct({{"the input", a}}, {{"-o", ""}, {"--stats", ""}}));
}

// ---------------------------------------------------------------------------
// Item 7: the name decides the format

TEST(OutputFiles, AnExtensionThatCannotHoldTheImageIsRefusedAndNothingWritten) {
  test::TempDir dir("out_format");
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"--aov depth -o " + dir.file("d.png"), "cannot hold the depth AOV"},
                        Case{"--aov normal -o " + dir.file("n.PNG"), "name the output .pfm"},
                        Case{"--aov primid -o " + dir.file("p.png"), "primid"},
                        Case{"-o " + dir.file("out.jpg"), "unsupported output format '.jpg'"},
                        Case{"-o " + dir.file("noext"), "no extension"}}) {
    auto r = test::run_smoothrt("render " + cube_path() + " " + c.args + kSmall);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << r.output;
  }
  EXPECT_TRUE(dir.empty());
}

TEST(OutputFiles, ColourGoesToPngOrPfmInAnyCaseAndAnAovWithoutONameIsAPfm) {
  test::TempDir dir("out_format_ok");
  auto png = test::run_smoothrt("render " + cube_path() + " -o " + dir.file("A.PNG") + kSmall);
  ASSERT_EQ(png.exit_code, 0) << png.output;
  EXPECT_TRUE(is_png(test::read_file(dir.file("A.PNG"))));
  auto pfm = test::run_smoothrt("render " + cube_path() + " -o " + dir.file("c.Pfm") + kSmall);
  ASSERT_EQ(pfm.exit_code, 0) << pfm.output;
  EXPECT_EQ(decode_pfm(test::read_file(dir.file("c.Pfm"))).channels, 3);
  auto aov = test::run_smoothrt("render " + cube_path() + " --aov depth" + kSmall,
                                "cd " + dir.file("") + " &&");
  ASSERT_EQ(aov.exit_code, 0) << aov.output;
  EXPECT_EQ(decode_pfm(test::read_file(dir.file("out.pfm"))).channels, 1);
  EXPECT_FALSE(fs::exists(dir.file("out.png")));
}

TEST(OutputFiles, TheFormatTableKnowsPngPfmAndExr) {
  EXPECT_EQ(output_format("a.png", Aov::Color), ImageFormat::Png);
  EXPECT_EQ(output_format("a.PfM", Aov::Color), ImageFormat::Pfm);
  EXPECT_EQ(output_format("dir.png/a.pfm", Aov::Primid), ImageFormat::Pfm);
  EXPECT_EQ(output_format("/dev/null", Aov::Color), ImageFormat::Png);
  EXPECT_EQ(output_format("/dev/null", Aov::Depth), ImageFormat::Pfm);
  EXPECT_THROW(output_format("a.png", Aov::Normal), InputError);
  EXPECT_EQ(output_format("a.EXR", Aov::Color), ImageFormat::Exr);
  EXPECT_EQ(output_format("a.exr", Aov::Normal), ImageFormat::Exr);
  EXPECT_EQ(output_format("a.exr", Aov::All), ImageFormat::Exr);
  EXPECT_EQ(output_format("/dev/null", Aov::All), ImageFormat::Exr);
  EXPECT_THROW(output_format("a.pfm", Aov::All), InputError);
  EXPECT_THROW(output_format("a.png", Aov::All), InputError);
  EXPECT_THROW(output_format("a.png.tmp", Aov::Color), InputError);
}

}  // namespace
}  // namespace smoothrt
