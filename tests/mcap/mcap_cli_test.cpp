// `uno run --out RUN.mcap` read back by the npm package @mcap/core
// (tests/node/check_mcap.mjs): indexed and streamed, CRCs validated, every
// pose against the TUM file of the same replay (a replay is the same bits
// run to run), the path, every image channel decoded (the image's size and
// encoding, its features, the stage names, the calibration's K against the
// camera's), and the file cut at many points as by a power loss, where
// every chunk complete before the cut must still be read. Skips, saying so,
// where node or the package is not installed (.ci/setup installs both).
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_runner.hpp"
#include "support/test_data.hpp"

namespace uno::test {
namespace {

// "camera: pinhole 640x480 fx=500 fy=500 cx=319.5 cy=239.5" and "mcap: N
// images, M frame copies deferred" of a run's output, as the checker's
// arguments "W H FX FY CX CY M"; empty if either is missing.
std::string checker_camera_args(const std::string& output) {
  const std::size_t camera = output.find("camera: pinhole ");
  const std::size_t mcap = output.find("mcap: ");
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  unsigned long long images = 0, deferred = 0;
  if (camera == std::string::npos || mcap == std::string::npos ||
      std::sscanf(output.c_str() + camera, "camera: pinhole %dx%d fx=%lf fy=%lf cx=%lf cy=%lf", &width, &height, &fx,
                  &fy, &cx, &cy) != 6 ||
      std::sscanf(output.c_str() + mcap, "mcap: %llu images, %llu frame copies deferred", &images, &deferred) != 2) {
    return "";
  }
  char args[160];
  std::snprintf(args, sizeof args, "%d %d %.17g %.17g %.17g %.17g %llu", width, height, fx, fy, cx, cy, deferred);
  return args;
}

TEST(McapCli, FileReadsBackWithMcapCoreAndSurvivesACut) {
  const std::filesystem::path clients(UNO_NODE_CLIENTS_DIR);
  if (!std::filesystem::exists(clients / "node_modules/@mcap/core/package.json")) {
    GTEST_SKIP() << "@mcap/core is not installed in tests/node (.ci/setup runs npm ci there)";
  }
  if (run_shell("node --version").exit_code != 0) GTEST_SKIP() << "node is not installed (.ci/setup installs it)";
  ScratchDir dir("mcap");
  const std::string args = "run synthetic:car --max-frames 60 --threads 3 --out ";
  // Not --quiet: the camera line gives the calibration /uno/camera_info must scale.
  const CommandResult mcap = run_uno(args + (dir / "run.mcap").string());
  ASSERT_EQ(mcap.exit_code, 0) << mcap.output;
  const std::string camera = checker_camera_args(mcap.output);
  ASSERT_FALSE(camera.empty()) << mcap.output;
  const CommandResult tum = run_uno(args + (dir / "run.txt").string() + " --quiet");
  ASSERT_EQ(tum.exit_code, 0) << tum.output;
  const CommandResult check = run_shell("node " + (clients / "check_mcap.mjs").string() + " " +
                                        (dir / "run.mcap").string() + " " + (dir / "run.txt").string() + " 60 " +
                                        camera);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  std::printf("%s", check.output.c_str());
}

TEST(McapCli, UnwritablePathFailsUpFront) {
  const CommandResult run = run_uno("run synthetic:car --max-frames 3 --out /nonexistent/dir/run.mcap");
  EXPECT_EQ(run.exit_code, 4) << run.output;
}

}  // namespace
}  // namespace uno::test
