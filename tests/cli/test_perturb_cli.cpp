// `uno perturb`: what it writes (every N-th frame, the perturbations the
// options ask for, calibration and ground truth, a log of what each frame
// got), the same bytes on every run, and its usage errors.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "support/test_data.hpp"
#include "uno/tools/image_io.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace {

namespace fs = std::filesystem;
using uno::test::run_uno;

constexpr int kFrames = 7;

// The first `frames` frames of dev_drone in a scratch folder.
fs::path small_copy(const fs::path& sequence, const std::string& name, int frames = kFrames) {
  const fs::path dir = fs::temp_directory_path() / ("uno_perturb_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  fs::copy_file(sequence / "calib.txt", dir / "calib.txt");
  fs::copy_file(sequence / "groundtruth.txt", dir / "groundtruth.txt");
  std::vector<fs::path> images;
  for (const auto& e : fs::directory_iterator(sequence / "images")) images.push_back(e.path());
  std::sort(images.begin(), images.end());
  std::ifstream times(sequence / "times.txt");
  std::ofstream times_out(dir / "times.txt");
  std::string line;
  for (int k = 0; k < frames && std::getline(times, line); ++k) {
    times_out << line << "\n";
    fs::copy_file(images[static_cast<std::size_t>(k)], dir / "images" / images[static_cast<std::size_t>(k)].filename());
  }
  return dir;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int max_pixel(const fs::path& png) {
  uno::Image image;
  EXPECT_TRUE(uno::read_gray_image(png.string(), &image).ok()) << png;
  int m = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) m = std::max<int>(m, image.at(x, y));
  return m;
}

TEST(PerturbCli, WritesTheKeptFramesWithWhatEachGot) {
  UNO_REQUIRE_SEQUENCE(sequence, "dev_drone");
  const fs::path in = small_copy(sequence, "in");
  const fs::path out = in.string() + "_out";
  fs::remove_all(out);
  auto r = run_uno("perturb " + in.string() + " " + out.string() + " --every 2 --black 1:1 --blur 1.5:2 --noise 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(out / "calib.txt"), slurp(in / "calib.txt"));
  EXPECT_EQ(slurp(out / "groundtruth.txt"), slurp(in / "groundtruth.txt"));
  EXPECT_EQ(slurp(out / "perturbations.txt"), "0 0 noise\n1 2 blur+black+noise\n2 4 noise\n3 6 blur+noise\n");
  std::ifstream times(out / "times.txt");
  int lines = 0;
  for (std::string line; std::getline(times, line);) ++lines;
  EXPECT_EQ(lines, 4);
  EXPECT_LE(max_pixel(out / "images" / "000001.png"), 30);  // black plus 4-sigma noise at most, clamped
  EXPECT_GT(max_pixel(out / "images" / "000002.png"), 100);
  // The same bytes again, and OUT is not overwritten without --force.
  auto again = run_uno("perturb " + in.string() + " " + out.string() + " --every 2 --black 1:1 --blur 1.5:2 --noise 4");
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("exists"), std::string::npos) << again.output;
  const std::string first = slurp(out / "images" / "000003.png");
  again = run_uno("perturb " + in.string() + " " + out.string() +
                  " --every 2 --black 1:1 --blur 1.5:2 --noise 4 --force");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(slurp(out / "images" / "000003.png"), first);
  fs::remove_all(in);
  fs::remove_all(out);
}

TEST(PerturbCli, UsageErrorsExitTwoAndNameTheOption) {
  for (const char* args :
       {"perturb", "perturb a", "perturb a b c", "perturb a b --every 0", "perturb a b --blur 2",
        "perturb a b --gain 0.5:3", "perturb a b --black x:2", "perturb a b --noise -1", "perturb a b --bogus"}) {
    auto r = run_uno(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find("uno perturb: "), std::string::npos) << args << ": " << r.output;
  }
  auto missing = run_uno("perturb /nonexistent/folder " + (fs::temp_directory_path() / "uno_perturb_never").string());
  EXPECT_EQ(missing.exit_code, 3) << missing.output;
  EXPECT_NE(missing.output.find("calib.txt"), std::string::npos) << missing.output;
  EXPECT_EQ(run_uno("perturb --help").exit_code, 0);
}

// More than kPredictedShareWarning of the frames predicted only: `uno run`
// says so on stderr (even with --quiet) and in the summary; fewer: it does not.
TEST(PerturbCli, RunWarnsWhenManyFramesArePredictedOnly) {
  UNO_REQUIRE_SEQUENCE(sequence, "dev_drone");
  const fs::path in = small_copy(sequence, "warn", 40);
  const fs::path out = in.string() + "_out";
  const std::string run = "run " + out.string() + " --out " + out.string() + ".txt";
  auto r = run_uno("perturb " + in.string() + " " + out.string() + " --black 20:6 --force");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_uno(run + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("uno run: warning: 6 of 40 frames (15 %, more than 10 %) have only a motion-model pose"),
            std::string::npos)
      << r.output;
  r = run_uno(run);
  EXPECT_NE(r.output.find("6 frame(s) predicted only (frames 20-25) (warning: more than 10 % of the frames)"),
            std::string::npos)
      << r.output;
  r = run_uno("perturb " + in.string() + " " + out.string() + " --black 20:2 --force");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_uno(run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 frame(s) predicted only"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  fs::remove_all(in);
  fs::remove_all(out);
  fs::remove(out.string() + ".txt");
}

double max_step_m(const uno::Trajectory& trajectory) {
  double max_m = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    max_m = std::max(max_m,
                     (trajectory[i].T_world_cam.translation() - trajectory[i - 1].T_world_cam.translation()).norm());
  }
  return max_m;
}

bool all_finite(const uno::Trajectory& trajectory) {
  return std::all_of(trajectory.begin(), trajectory.end(), [](const uno::StampedPose& p) {
    return p.T_world_cam.translation().allFinite() && p.T_world_cam.rotation().allFinite();
  });
}

// Three frames of pure noise (--static) in synthetic:car: the run goes on
// with a finite pose for every frame and no jump (no step longer than the
// clean run's longest). The noise once dragged the frame-quality
// reference up, so that every real frame after it looked blurred and the
// odometry never initialised again.
TEST(PerturbCli, FramesOfPureNoiseAreBridgedLikeBlackOnes) {
  uno::test::ScratchDir dir("perturb");
  const fs::path noisy = dir / "noisy";
  auto r = run_uno("perturb synthetic:car " + noisy.string() + " --static 20:3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log = slurp(noisy / "perturbations.txt");
  EXPECT_NE(log.find("19 19 none\n20 20 static\n21 21 static\n22 22 static\n23 23 none\n"), std::string::npos) << log;
  EXPECT_EQ(max_pixel(noisy / "images" / "000021.png"), 255);

  constexpr int kRunFrames = 40;
  const std::string frames = " --max-frames " + std::to_string(kRunFrames) + " --quiet --out ";
  r = run_uno("run " + noisy.string() + frames + (dir / "noisy.txt").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames 40  with pose 40 "), std::string::npos) << r.output;
  // Like black frames, the noise is bridged: no re-initialisation, and
  // only the three noise frames lack an estimate.
  EXPECT_NE(r.output.find("(estimated 37, placeholders 3: 0 before initialisation, 3 predicted only)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("re-initialisations 0 "), std::string::npos) << r.output;
  r = run_uno("run synthetic:car" + frames + (dir / "clean.txt").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto noisy_poses = uno::read_trajectory((dir / "noisy.txt").string(), uno::TrajectoryFormat::kTum);
  const auto clean_poses = uno::read_trajectory((dir / "clean.txt").string(), uno::TrajectoryFormat::kTum);
  ASSERT_TRUE(noisy_poses.ok() && clean_poses.ok());
  ASSERT_EQ(noisy_poses->size(), static_cast<std::size_t>(kRunFrames));
  EXPECT_TRUE(all_finite(*noisy_poses));
  EXPECT_LE(max_step_m(*noisy_poses), 1.05 * max_step_m(*clean_poses));
  // Up to the noise, the same frames give the same poses.
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ((*noisy_poses)[i].T_world_cam.translation(), (*clean_poses)[i].T_world_cam.translation()) << i;
  }
}

}  // namespace
