// The CLI contract: exit codes and messages for bad input, and the shape
// of `uno run` / `uno eval` output. Runs the built binary as users do.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "support/test_data.hpp"
#include "uno/image.hpp"
#include "uno/se3.hpp"
#include "uno/tools/image_io.hpp"
#include "uno/tools/synthetic.hpp"

namespace {

using uno::test::cli_path;
using uno::test::last_line;
using uno::test::line_count;
using uno::test::read_file;
using uno::test::run_shell;
using uno::test::run_uno;
using uno::test::write_file;

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run_uno("--version").exit_code, 0);
  const auto help = run_uno("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("run [SOURCE]"), std::string::npos);
  EXPECT_NE(help.output.find("record [SOURCE] OUT.unolog"), std::string::npos);
  for (const char* command : {"run --help", "record -h", "cameras --help", "eval --help", "run synthetic:car --help"}) {
    const auto sub = run_uno(command);
    EXPECT_EQ(sub.exit_code, 0) << command;
    EXPECT_NE(sub.output.find("run [SOURCE]"), std::string::npos) << command;
  }
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_uno("").exit_code, 2);
  EXPECT_EQ(run_uno("frobnicate").exit_code, 2);
  const auto unknown = run_uno("run --no-such-option");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("--no-such-option"), std::string::npos);
  const auto bad_count = run_uno("run --max-frames many");
  EXPECT_EQ(bad_count.exit_code, 2);
  EXPECT_NE(bad_count.output.find("--max-frames"), std::string::npos);
  EXPECT_EQ(run_uno("run --format xml").exit_code, 2);
  EXPECT_EQ(run_uno("run synthetic:submarine").exit_code, 2);
  EXPECT_EQ(run_uno("eval only_one_file.txt").exit_code, 2);
}

// Issue 28: `--threads 4294967298` wrapped to 2 and ran. Every integer
// option is read as 64 bits and checked against its own range.
TEST(Cli, IntegerOptionsOutOfRangeAreRefusedNamingTheOption) {
  const std::pair<const char*, const char*> cases[] = {
      {"run --threads 4294967298", "'--threads' must be an integer in 0..2147483647"},
      {"run --threads 65", "'threads' = 65 is outside [1, 64]"},
      {"run --max-frames 99999999999999999999", "'--max-frames' must be an integer >= 0"},
      {"run --max-frames -1", "'--max-frames' must be an integer >= 0"},
      {"run --graph-samples 4294967298", "'--graph-samples' must be an integer in 0..2147483647"},
      {"run --learned-experts 4294967297", "'--learned-experts' must be an integer in 1..8"},
      {"run --mavlink udp:127.0.0.1:14550 --mavlink-system 4294967297",
       "'--mavlink-system' must be an integer in 1..255"},
      {"record synthetic:car x.unolog --max-frames 18446744073709551617", "'--max-frames' must be an integer >= 0"},
      {"perturb synthetic:car x --every 4294967297", "'--every' must be an integer in 1..1000"},
      {"perturb synthetic:car x --black 4294967296:1", "'--black' must be an integer in 0..2147483647"},
  };
  for (const auto& [args, why] : cases) {
    const auto r = run_uno(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << args << "\n" << r.output;
  }
}

// Issue 28: `--config DIR` ran with defaults, and `--calib` on a directory,
// /dev/null or a FIFO said "missing calibration file" (or blocked on the
// FIFO). Each is refused at start saying what the path is.
TEST(Cli, ConfigAndCalibMustBeRegularFiles) {
  uno::test::ScratchDir dir("cli");
  std::filesystem::create_directories(dir / "folder");
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  const std::string folder = (dir / "folder").string();
  const std::string fifo = (dir / "fifo").string();
  const std::pair<std::string, std::string> cases[] = {
      {"run --config " + folder, "option '--config': " + folder + ": is a directory"},
      {"run --calib " + folder, "option '--calib': " + folder + ": is a directory"},
      {"run --calib /dev/null", "/dev/null: is a character device, not a regular file"},
      {"run --calib " + fifo, fifo + ": is a FIFO, not a regular file"},
      {"record --calib " + fifo + " " + (dir / "x.unolog").string(), "is a FIFO, not a regular file"},
  };
  for (const auto& [args, why] : cases) {
    // timeout: a FIFO opened for reading would block the run forever.
    const auto r = run_shell(std::string("timeout 20 ") + UNO_CLI_LAUNCHER + cli_path() + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << args << "\n" << r.output;
  }
  // A dataset's own calib.txt as a folder: an input error naming it.
  uno::SyntheticConfig config;
  config.frames = 2;
  config.width = 160;
  config.height = 120;
  ASSERT_TRUE(uno::write_synthetic_dataset(config, (dir / "seq").string()).ok());
  std::filesystem::remove(dir / "seq" / "calib.txt");
  std::filesystem::create_directories(dir / "seq" / "calib.txt");
  const auto r = run_uno("run " + (dir / "seq").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("calib.txt: is a directory"), std::string::npos) << r.output;
}

// Issue 28: a portrait 1080x1920 video failed with "ImagePyramid: image
// size ... outside ...". Images over the limit are refused at start naming
// it and what to do (rotate when that fits, else scale down).
TEST(Cli, ImagesOutsideTheSizeLimitsAreRefusedSayingWhatToDo) {
  uno::test::ScratchDir dir("cli");
  const std::pair<std::pair<int, int>, const char*> cases[] = {
      {{8, 1600}, "rotate them to landscape (1600x8 fits"},
      {{3000, 8}, "larger than uno supports, 2048x1536 (its buffers are sized at compile time"},
      {{1, 1}, "images of 1x1 are smaller than uno supports: at least 57x57 with 4 pyramid levels\n"},
      {{40, 300}, "images of 40x300 are smaller than uno supports: at least 57x57 with 4 pyramid levels (fewer"},
  };
  for (const auto& [size, why] : cases) {
    const auto [width, height] = size;
    const auto seq = dir / ("seq" + std::to_string(width));
    std::filesystem::create_directories(seq / "images");
    uno::Image image(width, height);
    std::fill(image.data(), image.data() + static_cast<std::size_t>(width) * height, std::uint8_t{90});
    ASSERT_TRUE(uno::write_gray_png((seq / "images" / "0.png").string(), image.view()).ok());
    write_file(seq / "times.txt", "0\n");
    write_file(seq / "calib.txt", "500 500 " + std::to_string(width / 2) + " " + std::to_string(height / 2) + "\n" +
                                      std::to_string(width) + " " + std::to_string(height) + "\n");
    const auto r = run_uno("run " + seq.string() + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("ImagePyramid"), std::string::npos) << r.output;
  }
  EXPECT_NE(run_uno("run --help").output.find("Images up to 2048x1536 px"), std::string::npos);
}

// --graph and --graph-samples take the configuration's values; gumbel
// needs a graph scorer, which a run without a model has not.
TEST(Cli, GraphOptionsAreCheckedAtStart) {
  const auto bogus = run_uno("run --graph star --max-frames 1");
  EXPECT_EQ(bogus.exit_code, 2);
  EXPECT_NE(bogus.output.find("'--graph' must be chain, dense or gumbel, got 'star'"), std::string::npos)
      << bogus.output;
  const auto zero = run_uno("run --graph-samples 0 --max-frames 1");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.output.find("'graph_samples' = 0 is outside [1, 1001]"), std::string::npos) << zero.output;
  const auto gumbel = run_uno("run --graph gumbel --max-frames 1");
  EXPECT_EQ(gumbel.exit_code, 2);
  EXPECT_NE(gumbel.output.find("needs a graph scorer"), std::string::npos) << gumbel.output;
  uno::test::ScratchDir dir("cli");
  write_file(dir / "graph.yaml", "graph: tree\n");
  const auto file = run_uno("run --config " + (dir / "graph.yaml").string());
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_NE(file.output.find("'graph' must be chain, dense or gumbel"), std::string::npos) << file.output;
  EXPECT_EQ(run_uno("run --graph dense --max-frames 3 --quiet").exit_code, 0);
}

// A run that cannot start (here the odometry refuses `--graph gumbel`
// without a model, after the source opened) leaves an existing output file
// as it was: the file is opened last.
TEST(Cli, ARunThatCannotStartKeepsAnExistingOutput) {
  uno::test::ScratchDir dir("cli-keep");
  for (const char* name : {"old.txt", "old.mcap"}) {
    write_file(dir / name, "the last good trajectory\n");
    const auto r = run_uno("run synthetic:car --max-frames 2 --graph gumbel --out " + (dir / name).string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    std::ifstream in(dir / name);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "the last good trajectory") << name;
  }
}

TEST(Cli, MissingSourceExitsThree) {
  const auto r = run_uno("run /no/such/folder");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("/no/such/folder"), std::string::npos);
}

TEST(Cli, BadConfigExitsTwoAndNamesTheKey) {
  uno::test::ScratchDir dir("cli");
  write_file(dir / "bad.yaml", "max_featurez: 100\n");
  const auto r = run_uno("run --config " + (dir / "bad.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("max_featurez"), std::string::npos);
  write_file(dir / "range.yaml", "max_features: 100000\n");
  EXPECT_EQ(run_uno("run --config " + (dir / "range.yaml").string()).exit_code, 2);
}

TEST(Cli, MalformedDatasetExitsThreeNamingTheFile) {
  uno::test::ScratchDir dir("cli");
  std::filesystem::create_directories(dir / "seq" / "images");
  write_file(dir / "seq" / "times.txt", "0.0\n");
  write_file(dir / "seq" / "calib.txt", "500 500 319.5\n640 480\n");
  write_file(dir / "seq" / "images" / "000000.png", "not a png");
  const auto r = run_uno("run " + (dir / "seq").string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("calib.txt"), std::string::npos) << r.output;
}

// Raw float32 maps of the synthetic sequences' 640x480, all at 5 (units free).
void write_raw_depth_maps(const std::filesystem::path& dir, int count) {
  std::filesystem::create_directories(dir);
  const std::vector<float> depth(640 * 480, 5.0f);
  for (int i = 0; i < count; ++i) {
    std::ofstream out(dir / (std::to_string(i) + ".f32"), std::ios::binary);
    out.write(reinterpret_cast<const char*>(depth.data()), static_cast<std::streamsize>(depth.size() * sizeof(float)));
  }
}

// Issue 28: each of these ran with exit 0 to all-zero translations.
TEST(Cli, ImplausibleCalibrationsExitThreeSayingWhy) {
  uno::test::ScratchDir dir("cli");
  uno::SyntheticConfig config;
  config.frames = 4;
  config.width = 160;
  config.height = 120;
  ASSERT_TRUE(uno::write_synthetic_dataset(config, (dir / "seq").string()).ok());
  const std::pair<const char*, const char*> cases[] = {
      {"1e300 1e300 79.5 59.5", "fx = 1e+300 px is too long"},
      {"1e-300 1e-300 79.5 59.5", "fx = 1e-300 px is too short"},
      {"1000 100 79.5 59.5", "fx / fy = 10"},
      {"100 100 79.5 59.5 1e10 1e10 0 0", "the distortion changes the angle of the ray"},
  };
  for (const auto& [line, why] : cases) {
    write_file(dir / "calib.txt", std::string(line) + "\n160 120\n");
    const auto r = run_uno("run " + (dir / "seq").string() + " --quiet --calib " + (dir / "calib.txt").string());
    EXPECT_EQ(r.exit_code, 3) << line << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << line << "\n" << r.output;
  }
}

// Issue 28: a run that never initialises wrote "with pose N" and nothing
// else; its poses are rotation-only placeholders at the origin: say so,
// and count none of them as an estimate (the file still has one line per
// frame: consumers align lines with frames).
TEST(Cli, ARunThatNeverInitialisesSaysItsPosesAreRotationOnly) {
  uno::test::ScratchDir dir("cli");
  write_file(dir / "few.yaml", "max_features: 16\n");
  const auto few = run_uno("run synthetic:car --max-frames 20 --quiet --config " + (dir / "few.yaml").string() +
                           " --out " + (dir / "few.txt").string());
  EXPECT_EQ(few.exit_code, 0) << few.output;
  EXPECT_NE(few.output.find("frames 20  with pose 20 (estimated 0, placeholders 20: 20 before initialisation, 0 "
                            "predicted only)  without pose 0  keyframes 0 "),
            std::string::npos)
      << few.output;
  EXPECT_EQ(line_count(read_file(dir / "few.txt")), 20u);
  EXPECT_NE(few.output.find("warning: VO never initialised (no keyframe): the 20 poses are rotation-only"),
            std::string::npos)
      << few.output;
  const auto normal = run_uno("run synthetic:car --max-frames 20 --quiet");
  EXPECT_EQ(normal.exit_code, 0) << normal.output;
  EXPECT_NE(normal.output.find(
                "with pose 20 (estimated 20, placeholders 0: 0 before initialisation, 0 predicted only)"),
            std::string::npos)
      << normal.output;
  EXPECT_EQ(normal.output.find("never initialised"), std::string::npos) << normal.output;
}

// The counts of the last progress line ("\r  frame N/T  estimated E
// placeholders P  without pose W  keyframes K") on a terminal, or nullopt.
std::optional<std::string> last_progress_counts(const std::string& output) {
  const auto at = output.rfind("\r  frame ");
  if (at == std::string::npos) return std::nullopt;
  const auto from = output.find("estimated ", at);
  const auto to = output.find_first_of("\r\n", at + 1);
  if (from == std::string::npos || to == std::string::npos || from > to) return std::nullopt;
  std::string counts = output.substr(from, to - from);
  while (!counts.empty() && counts.back() == ' ') counts.pop_back();
  return counts;
}

// Issue 28: the terminal's progress line ended at 50/48 where the summary
// said 51/49 (kitti06: the frames finish() emits). The last progress line
// now has the summary's counts, in the same words.
TEST(Cli, TheLastProgressLineHasTheSummarysCounts) {
  if (run_shell("script -qec true /dev/null").exit_code != 0) GTEST_SKIP() << "no script(1) to give uno a terminal";
  uno::test::ScratchDir dir("cli");
  write_file(dir / "few.yaml", "max_features: 16\n");
  for (const std::string& options : {std::string(), " --config " + (dir / "few.yaml").string()}) {
    const auto r = run_shell("script -qec '" + std::string(UNO_CLI_LAUNCHER) + cli_path() +
                             " run synthetic:car --max-frames 20" + options + "' /dev/null");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::optional<std::string> progress = last_progress_counts(r.output);
    ASSERT_TRUE(progress) << r.output;
    // "estimated E  placeholders P  without pose W  keyframes K" against
    // "with pose M (estimated E, placeholders P: ...)  without pose W  keyframes K".
    unsigned long long e = 0, p = 0, w = 0, k = 0;
    ASSERT_EQ(std::sscanf(progress->c_str(), "estimated %llu placeholders %llu without pose %llu keyframes %llu", &e,
                          &p, &w, &k),
              4)
        << *progress;
    char summary[160];
    std::snprintf(summary, sizeof summary, "(estimated %llu, placeholders %llu: ", e, p);
    EXPECT_NE(r.output.find(summary), std::string::npos) << options << "\n" << r.output;
    std::snprintf(summary, sizeof summary, "  without pose %llu  keyframes %llu  re-initialisations", w, k);
    EXPECT_NE(r.output.find(summary), std::string::npos) << options << "\n" << r.output;
    EXPECT_EQ(e + p + w, 20u) << *progress;
  }
}

TEST(Cli, DepthPriorFolderIsCheckedAtStartAndNamedInTheSummary) {
  uno::test::ScratchDir dir("cli");
  const auto missing = run_uno("run synthetic:car --max-frames 3 --depth-prior " + (dir / "none").string() +
                               " --out " + (dir / "t.txt").string());
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.output.find("missing folder " + (dir / "none").string()), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "t.txt")) << "no trajectory file for a run that never started";

  write_raw_depth_maps(dir / "depth", 2);
  const auto few = run_uno("run synthetic:car --max-frames 3 --depth-prior " + (dir / "depth").string());
  EXPECT_EQ(few.exit_code, 3);
  EXPECT_NE(few.output.find("has 2 depth map(s), the source has 3 frames"), std::string::npos) << few.output;

  write_raw_depth_maps(dir / "depth", 3);
  const auto with = run_uno("run synthetic:car --max-frames 3 --depth-prior " + (dir / "depth").string());
  ASSERT_EQ(with.exit_code, 0) << with.output;
  EXPECT_NE(with.output.find("depth prior: depth folder " + (dir / "depth").string() + " (3 maps, float32)"),
            std::string::npos)
      << with.output;
  const auto without = run_uno("run synthetic:car --max-frames 3");
  ASSERT_EQ(without.exit_code, 0) << without.output;
  EXPECT_NE(without.output.find("depth prior: none (pure triangulation)"), std::string::npos) << without.output;
}

TEST(Cli, EvalOfSim3TransformedGroundTruthIsZero) {
  uno::test::ScratchDir dir("cli");
  std::ofstream gt(dir / "gt.txt");
  std::ofstream est(dir / "est.txt");
  // A curved ground-truth path; the estimate is it under a known Sim(3).
  const uno::Mat3 R = Eigen::AngleAxisd(0.7, uno::Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const uno::Vec3 t(4.0, -2.0, 1.5);
  const double s = 0.37;
  for (int i = 0; i < 40; ++i) {
    const uno::Vec3 p(std::cos(0.1 * i) * 5, 0.05 * i, std::sin(0.1 * i) * 5);
    const uno::Vec3 q = s * (R * p) + t;
    char line[256];
    std::snprintf(line, sizeof line, "%d.0 %.12f %.12f %.12f 0 0 0 1\n", i, p.x(), p.y(), p.z());
    gt << line;
    const uno::Quat qr(R);
    std::snprintf(line, sizeof line, "%d.0 %.12f %.12f %.12f %.12f %.12f %.12f %.12f\n", i, q.x(), q.y(), q.z(), qr.x(),
                  qr.y(), qr.z(), qr.w());
    est << line;
  }
  gt.close();
  est.close();
  const auto r = run_uno("eval " + (dir / "est.txt").string() + " " + (dir / "gt.txt").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string line = last_line(r.output);
  ASSERT_EQ(line.rfind("ATE ", 0), 0u) << line;
  EXPECT_LT(std::stod(line.substr(4)), 1e-6) << line;
}

TEST(Cli, RunsEveryFrameOfKitti06) {
  UNO_REQUIRE_SEQUENCE(seq, "kitti06_0000_0050");
  uno::test::ScratchDir dir("cli");
  const auto out = dir / "traj.txt";
  const auto r = run_uno("run " + seq.string() + " --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames 51"), std::string::npos) << r.output;
  EXPECT_EQ(last_line(r.output).rfind("ATE ", 0), 0u) << r.output;
}

TEST(Cli, MaxFramesLimitsTheRun) {
  UNO_REQUIRE_SEQUENCE(seq, "kitti06_0000_0050");
  const auto r = run_uno("run " + seq.string() + " --quiet --max-frames 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames 5 "), std::string::npos) << r.output;
}

}  // namespace
