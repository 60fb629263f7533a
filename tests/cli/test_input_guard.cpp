// Issue 28: an output named on the command line never replaces an input
// (src/io/input_guard.hpp). `uno run SEQ --out SEQ/groundtruth.txt` and
// `uno eval EST GT --plot GT` overwrote the ground truth; both are usage
// errors (exit 2) that leave every input byte for byte as it was.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "support/test_data.hpp"
#include "uno/tools/synthetic.hpp"

namespace {

namespace fs = std::filesystem;
using uno::test::read_file;
using uno::test::run_uno;
using uno::test::ScratchDir;

fs::path write_sequence(const ScratchDir& dir) {
  uno::SyntheticConfig config;
  config.frames = 6;
  config.width = 160;
  config.height = 120;
  const fs::path seq = dir / "seq";
  EXPECT_TRUE(uno::write_synthetic_dataset(config, seq.string()).ok());
  return seq;
}

void expect_refused(const std::string& args, const std::string& why) {
  const auto r = run_uno(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(why), std::string::npos) << args << "\n" << r.output;
}

TEST(InputGuard, RunRefusesAnOutputOntoAFileOfItsDataset) {
  ScratchDir dir("guard");
  const fs::path seq = write_sequence(dir);
  const std::string gt = read_file(seq / "groundtruth.txt");
  const std::string times = read_file(seq / "times.txt");
  for (const char* name : {"groundtruth.txt", "times.txt", "calib.txt"}) {
    expect_refused("run " + seq.string() + " --quiet --out " + (seq / name).string(), "is a file of the input");
  }
  // By identity, not by name: another spelling and a symbolic link.
  expect_refused("run " + seq.string() + " --quiet --out " + (seq / "images" / ".." / "times.txt").string(),
                 "is a file of the input");
  fs::create_symlink(seq / "groundtruth.txt", dir / "link.txt");
  expect_refused("run " + seq.string() + " --quiet --out " + (dir / "link.txt").string(), "is a file of the input");
  // The dataset folder itself, or a folder holding it (a folder output is
  // replaced whole).
  expect_refused("run " + seq.string() + " --quiet --out " + seq.string(), "is the input");
  expect_refused("run " + seq.string() + " --quiet --out " + dir.path().string(), "is a folder holding the input");
  // The calibration given with --calib, and --expert-plot likewise.
  expect_refused("run " + seq.string() + " --quiet --calib " + (seq / "calib.txt").string() + " --expert-plot " +
                     (seq / "calib.txt").string(),
                 "--expert-plot");
  EXPECT_EQ(read_file(seq / "groundtruth.txt"), gt);
  EXPECT_EQ(read_file(seq / "times.txt"), times);
  // A new file next to the dataset's is no input.
  const auto ok = run_uno("run " + seq.string() + " --quiet --out " + (seq / "estimate.txt").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(InputGuard, RecordRefusesItsSourceAndTheSameCheckNamesIt) {
  ScratchDir dir("guard");
  const fs::path log = dir / "car.unolog";
  ASSERT_EQ(run_uno("record synthetic:car " + log.string() + " --max-frames 2 --quiet").exit_code, 0);
  const std::string bytes = read_file(log);
  fs::create_hard_link(log, dir / "alias.unolog");
  expect_refused("record " + log.string() + " " + (dir / "alias.unolog").string(), "is the input");
  EXPECT_EQ(read_file(log), bytes);
}

TEST(InputGuard, EvalRefusesAPlotOntoEstimateOrGroundTruth) {
  ScratchDir dir("guard");
  const fs::path seq = write_sequence(dir);
  const fs::path gt = seq / "groundtruth.txt";
  const fs::path est = dir / "est.txt";  // a perfect estimate: eval itself succeeds
  fs::copy_file(gt, est);
  const std::string gt_bytes = read_file(gt);
  const std::string est_bytes = read_file(est);
  expect_refused("eval " + est.string() + " " + gt.string() + " --plot " + gt.string(), "--plot");
  expect_refused("eval " + est.string() + " " + gt.string() + " --plot " + est.string(), "--plot");
  fs::create_hard_link(gt, dir / "gt_alias.txt");
  expect_refused("eval " + est.string() + " " + gt.string() + " --plot " + (dir / "gt_alias.txt").string(),
                 "is the input");
  EXPECT_EQ(read_file(gt), gt_bytes);
  EXPECT_EQ(read_file(est), est_bytes);
  const auto ok = run_uno("eval " + est.string() + " " + gt.string() + " --plot " + (dir / "plot.svg").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

}  // namespace
