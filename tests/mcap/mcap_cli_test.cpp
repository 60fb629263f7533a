// `uno run --out RUN.mcap` read back by the npm package @mcap/core
// (tests/node/check_mcap.mjs): indexed and streamed, CRCs validated, every
// pose against the TUM file of the same replay (a replay is the same bits
// run to run), and the file cut at many points as by a power loss, where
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

TEST(McapCli, FileReadsBackWithMcapCoreAndSurvivesACut) {
  const std::filesystem::path clients(UNO_NODE_CLIENTS_DIR);
  if (!std::filesystem::exists(clients / "node_modules/@mcap/core/package.json")) {
    GTEST_SKIP() << "@mcap/core is not installed in tests/node (.ci/setup runs npm ci there)";
  }
  if (run_shell("node --version").exit_code != 0) GTEST_SKIP() << "node is not installed (.ci/setup installs it)";
  ScratchDir dir("mcap");
  const std::string args = "run synthetic:car --max-frames 60 --threads 3 --quiet --out ";
  const CommandResult mcap = run_uno(args + (dir / "run.mcap").string());
  ASSERT_EQ(mcap.exit_code, 0) << mcap.output;
  const CommandResult tum = run_uno(args + (dir / "run.txt").string());
  ASSERT_EQ(tum.exit_code, 0) << tum.output;
  const CommandResult check = run_shell("node " + (clients / "check_mcap.mjs").string() + " " +
                                        (dir / "run.mcap").string() + " " + (dir / "run.txt").string() + " 60");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  std::printf("%s", check.output.c_str());
}

TEST(McapCli, UnwritablePathFailsUpFront) {
  const CommandResult run = run_uno("run synthetic:car --max-frames 3 --out /nonexistent/dir/run.mcap");
  EXPECT_EQ(run.exit_code, 4) << run.output;
}

}  // namespace
}  // namespace uno::test
