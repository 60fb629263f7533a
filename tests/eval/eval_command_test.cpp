#include "eval/eval_command.hpp"

#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "eval_test_util.hpp"
#include "support/test_data.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno {
namespace {

using test::ScratchDir;

struct CommandResult {
  int code = -1;
  std::string out;
  std::string err;
  std::string last_line() const {
    const std::vector<std::string> lines = test::lines_of(out);
    return lines.empty() ? std::string() : lines.back();
  }
};

CommandResult run_eval(std::vector<std::string> args) {
  args.insert(args.begin(), "eval");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  CommandResult result;
  result.code = eval_command(static_cast<int>(argv.size()), argv.data(), out, err);
  result.out = test::captured(out);
  result.err = test::captured(err);
  std::fclose(out);
  std::fclose(err);
  return result;
}

// Estimate = ground truth seen through a known Sim(3), stamps 3 ms late.
Trajectory monocular_estimate(const Trajectory& gt) {
  const Mat3 R = so3_exp(Vec3(0.1, 0.5, -0.2));
  Trajectory est = gt;
  for (StampedPose& p : est) {
    p.t_ns += 3'000'000;
    p.T_world_cam = SE3(R * p.T_world_cam.rotation(), 0.4 * (R * p.T_world_cam.translation()) + Vec3(1, 0, -2));
  }
  return est;
}

class EvalCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    gt_ = test::random_walk(51, 60, 1403715273262142976, 50'000'000);
    ASSERT_TRUE(write_trajectory(gt_path_, gt_, TrajectoryFormat::kTum).ok());
    ASSERT_TRUE(write_trajectory(est_path_, monocular_estimate(gt_), TrajectoryFormat::kTum).ok());
  }
  ScratchDir dir_{"eval"};
  Trajectory gt_;
  std::string gt_path_ = dir_ / "gt.txt";
  std::string est_path_ = dir_ / "est.txt";
};

TEST_F(EvalCommand, TumRunPrintsStatsAndEndsWithTheAteSummaryLine) {
  const CommandResult r = run_eval({est_path_, gt_path_});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("matched: 60 poses (by time"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RPE (delta 1 frames"), std::string::npos) << r.out;

  // The last line is exactly what the library computes for these files.
  const Trajectory est = *read_trajectory(est_path_, TrajectoryFormat::kTum);
  const Trajectory gt = *read_trajectory(gt_path_, TrajectoryFormat::kTum);
  const Result<AteStats> ate = compute_ate(associate_by_time(est, gt, 20'000'000), true);
  ASSERT_TRUE(ate.ok());
  EXPECT_LT(ate->rmse_m, 1e-6);
  EXPECT_NEAR(ate->alignment.scale, 2.5, 1e-6);
  EXPECT_EQ(r.last_line(), ate_summary_line(*ate, true));
  EXPECT_EQ(r.last_line().rfind("ATE ", 0), 0u);
}

TEST_F(EvalCommand, NoScaleUsesSe3) {
  const CommandResult r = run_eval({est_path_, gt_path_, "--no-scale", "--rpe-delta", "5"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.last_line().find("(SE3, scale 1.0000, 60 poses)"), std::string::npos) << r.last_line();
  EXPECT_NE(r.out.find("RPE (delta 5 frames, 55 pairs)"), std::string::npos) << r.out;
}

TEST_F(EvalCommand, TightMaxDtLeavesTooFewMatches) {
  const CommandResult r = run_eval({est_path_, gt_path_, "--max-dt", "0.001"});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("only 0 matched poses"), std::string::npos) << r.err;
}

TEST_F(EvalCommand, PlotIsWritten) {
  const std::string plot = dir_ / "plot.svg";
  const CommandResult r = run_eval({est_path_, gt_path_, "--plot", plot});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(test::read_text(plot).find("<polyline"), std::string::npos);
  EXPECT_EQ(r.last_line().rfind("ATE ", 0), 0u);
}

TEST_F(EvalCommand, UsageErrorsExitWithTwoAndSayWhat) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "missing arguments"},
      {{est_path_}, "missing argument GT"},
      {{est_path_, gt_path_, "--frobnicate"}, "unknown option '--frobnicate'"},
      {{est_path_, gt_path_, "--format", "euroc"}, "euroc"},
      {{est_path_, gt_path_, "--format"}, "--format needs a value"},
      {{est_path_, gt_path_, "--rpe-delta", "0"}, "--rpe-delta"},
      {{est_path_, gt_path_, "--max-dt", "soon"}, "--max-dt"},
      {{est_path_, gt_path_, "third"}, "unexpected argument 'third'"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = run_eval(args);
    EXPECT_EQ(r.code, 2) << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("usage: uno eval"), std::string::npos);
  }
  EXPECT_EQ(run_eval({"--help"}).code, 0);
}

TEST_F(EvalCommand, PlotThatCannotBeWrittenIsOneErrorLine) {
  const std::string plot = "/nonexistent/x.svg";
  const CommandResult r = run_eval({est_path_, gt_path_, "--plot", plot});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(test::lines_of(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("cannot write '" + plot + "'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("usage:"), std::string::npos) << r.err;
}

// A trajectory that does not move has no ATE: the last line says which,
// the plot is still drawn, the exit code is 3 (the input cannot be evaluated).
TEST_F(EvalCommand, StillTrajectorySaysWhyThereIsNoAteAndStillPlots) {
  Trajectory still = gt_;
  for (StampedPose& p : still) p.T_world_cam = SE3(Mat3::Identity(), Vec3(1, 2, 3));
  const std::string still_path = dir_ / "still.txt";
  ASSERT_TRUE(write_trajectory(still_path, still, TrajectoryFormat::kTum).ok());
  struct Case {
    std::string est, gt, still_path, what;
  };
  for (const Case& c : {Case{est_path_, still_path, still_path, "the ground truth does not move"},
                        Case{still_path, gt_path_, still_path, "the estimate does not move"},
                        Case{still_path, still_path, still_path, "the ground truth does not move"}}) {
    SCOPED_TRACE(c.est + " vs " + c.gt);
    const std::string plot = dir_ / "still.svg";
    std::filesystem::remove(plot);
    const CommandResult r = run_eval({c.est, c.gt, "--plot", plot});
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_EQ(r.last_line(), "ATE undefined (" + c.what + ")") << r.out;
    EXPECT_NE(r.out.find("ATE: undefined: " + c.what + " (60 matched poses at one position)"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("plot: " + plot), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "uno eval: " + c.still_path + ": " + c.what + ": the ATE is undefined\n");
    const std::string svg = test::read_text(plot);
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    EXPECT_NE(svg.find("estimate, not aligned: " + c.what), std::string::npos);
    EXPECT_EQ(svg.find("nan"), std::string::npos);
  }
}

TEST_F(EvalCommand, InputErrorsExitWithThreeAndNameFileAndLine) {
  const CommandResult missing = run_eval({dir_ / "nope.txt", gt_path_});
  EXPECT_EQ(missing.code, 3);
  EXPECT_NE(missing.err.find("nope.txt"), std::string::npos);

  const std::string bad = dir_ / "bad.txt";
  test::write_text(bad, "0 1 2 3 0 0 0 1\n0.1 1 2 3 0 0 0 1\n0.2 1 2 3 0 0 0\n");
  const CommandResult malformed = run_eval({bad, gt_path_, "--format", "tum"});
  EXPECT_EQ(malformed.code, 3);
  EXPECT_NE(malformed.err.find("bad.txt:3: "), std::string::npos) << malformed.err;
}

TEST(EvalCommandKitti, MatchesByIndexAndReportsSegments) {
  ScratchDir dir("eval");
  Trajectory gt, est;
  for (int i = 0; i < 301; ++i) {
    const Vec3 p(0.2 * std::sin(0.05 * i), 0.0, 1.000001 * i);
    gt.push_back({i * kNsPerSecond, SE3(Mat3::Identity(), p)});
    est.push_back({i * kNsPerSecond, SE3(Mat3::Identity(), 1.01 * p)});
  }
  ASSERT_TRUE(write_trajectory(dir / "gt.txt", gt, TrajectoryFormat::kKitti).ok());
  ASSERT_TRUE(write_trajectory(dir / "est.txt", est, TrajectoryFormat::kKitti).ok());

  // SE(3) keeps the 1 % scale error: t_err ~ 1 %.
  const CommandResult se3 = run_eval({dir / "est.txt", dir / "gt.txt", "--no-scale"});
  ASSERT_EQ(se3.code, 0) << se3.err;
  EXPECT_NE(se3.out.find("matched: 301 poses (by index)"), std::string::npos) << se3.out;
  EXPECT_NE(se3.out.find("t_err 1.00"), std::string::npos) << se3.out;
  // Sim(3) removes it.
  const CommandResult sim3 = run_eval({dir / "est.txt", dir / "gt.txt"});
  ASSERT_EQ(sim3.code, 0) << sim3.err;
  EXPECT_NE(sim3.out.find("t_err 0.0000 %"), std::string::npos) << sim3.out;
  EXPECT_EQ(sim3.last_line().rfind("ATE ", 0), 0u);

  // A 60 m KITTI file has no segment: say so.
  gt.resize(61);
  est.resize(61);
  ASSERT_TRUE(write_trajectory(dir / "gt60.txt", gt, TrajectoryFormat::kKitti).ok());
  ASSERT_TRUE(write_trajectory(dir / "est60.txt", est, TrajectoryFormat::kKitti).ok());
  const CommandResult short_run = run_eval({dir / "est60.txt", dir / "gt60.txt"});
  ASSERT_EQ(short_run.code, 0) << short_run.err;
  EXPECT_NE(short_run.out.find("KITTI: n/a: path 60.0 m < 100 m"), std::string::npos) << short_run.out;
}

TEST(EvalCommandSharedData, GroundTruthAgainstItselfIsExact) {
  UNO_REQUIRE_SEQUENCE(seq, "kitti06_0000_0050");
  const std::string gt = seq / "groundtruth.txt";
  const CommandResult r = run_eval({gt, gt});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("matched: 51 poses"), std::string::npos) << r.out;
  EXPECT_EQ(r.last_line().rfind("ATE 0.000000 m rmse (Sim3, scale 1.0000, 51 poses)", 0), 0u) << r.last_line();
}

}  // namespace
}  // namespace uno
