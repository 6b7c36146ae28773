// Progress on a terminal (issue 18, item 18): a stage line for each stage
// before the trace, the trace's bar, and the summary on a line of its own;
// nothing but the summary when stderr is not a terminal.
#include <gtest/gtest.h>

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include "test_support.h"

namespace smoothrt {
namespace {

using test::contains;

// Runs `smoothrt ARGS` with stdout and stderr on a pseudo-terminal and returns
// everything it printed; `timeout` bounds it.
test::CommandResult run_on_terminal(const std::string& args) {
  const std::string command =
      std::string("exec timeout --foreground 120 ") + SMOOTHRT_BINARY + " " + args;
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) return {-1, "forkpty failed"};
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string output;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n > 0) {
      output.append(buffer, std::size_t(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO: the terminal's other side closed
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(master);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), output};
}

// Where a line starts on the terminal: after a newline, or after the
// return-and-erase that clears a progress line.
bool starts_a_line(const std::string& output, const std::string& text) {
  const std::size_t at = output.find(text);
  if (at == std::string::npos) return false;
  return at == 0 || output[at - 1] == '\n' ||
         (at >= 4 && output.compare(at - 4, 4, "\r\033[K") == 0);
}

TEST(CliProgress, OnATerminalEachStageIsShownAndTheSummaryHasItsOwnLine) {
  test::TempDir dir("progress_tty");
  const std::string mesh = test::mesh_path("bunny_1k_quad.obj"), out = dir.file("o.png");
  auto r = run_on_terminal("render " + mesh + " -o " + out +
                           " --backend cpu --width 64 --height 48 --level 8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string& stage :
       {mesh + ": loading", mesh + ": smoothing", mesh + ": tessellating at level 8",
        std::string("building the BVH over 128256 triangles")})
    EXPECT_TRUE(contains(r.output, "\r\033[Ksmoothrt: " + stage)) << stage << "\n" << r.output;
  EXPECT_FALSE(contains(r.output, "100%smoothrt")) << r.output;
  EXPECT_TRUE(starts_a_line(r.output, "smoothrt: " + out + ": 64x48")) << r.output;

  auto t = run_on_terminal("tessellate " + mesh + " -o " + dir.file("o.obj") + " --level 4");
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_TRUE(contains(t.output, "smoothrt: " + mesh + ": tessellating at level 4")) << t.output;
  EXPECT_TRUE(starts_a_line(t.output, mesh + ": 1002 faces")) << t.output;
}

// Issue 15: a turntable shows one bar across its frames, never starting over.
TEST(CliProgress, ATurntableShowsOneBarAcrossItsFrames) {
  test::TempDir dir("progress_frames");
  const std::string mesh = test::mesh_path("catmark_cube.obj");
  auto r = run_on_terminal("render " + mesh + " --frames 4 -o " + dir.file("f%d.png") +
                           " --backend cpu --width 32 --height 24");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int last = -1;
  for (std::size_t at = r.output.find("render ["); at != std::string::npos;
       at = r.output.find("render [", at + 1)) {
    const int percent = std::atoi(r.output.c_str() + r.output.find(']', at) + 1);
    EXPECT_GE(percent, last) << r.output;
    last = percent;
  }
  for (const char* quarter : {"]  25%", "]  50%", "]  75%", "] 100%"})
    EXPECT_TRUE(contains(r.output, quarter)) << quarter << "\n" << r.output;
  EXPECT_TRUE(starts_a_line(r.output, "smoothrt: " + dir.file("f%d.png") + ": 4 frames of 32x24"))
      << r.output;
}

TEST(CliProgress, WithoutATerminalOnlyTheSummaryLineIsPrinted) {
  test::TempDir dir("progress_pipe");
  const std::string mesh = test::mesh_path("catmark_cube.obj"), out = dir.file("o.png");
  auto r = test::run_smoothrt("render " + mesh + " -o " + out +
                              " --backend cpu --width 16 --height 12");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(contains(r.output, "\r")) << r.output;
  EXPECT_FALSE(contains(r.output, "loading")) << r.output;
  EXPECT_EQ(r.output.rfind("smoothrt: " + out + ": 16x12", 0), 0u) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "more than one line:\n" << r.output;
}

}  // namespace
}  // namespace smoothrt
