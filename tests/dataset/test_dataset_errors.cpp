// Broken folders: every error is a value with the right code, naming the
// file and line or the frame that is wrong.
#include <string>

#include <gtest/gtest.h>

#include "dataset_fixtures.hpp"
#include "support/test_data.hpp"
#include "uno/tools/dataset.hpp"

namespace uno::test {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 8;
constexpr int kHeight = 6;

void write_shared(const fs::path& dir, int frames) {
  for (int i = 0; i < frames; ++i) {
    write_frame_png(dir / "images" / ("00000" + std::to_string(i) + ".png"), i, kWidth, kHeight);
  }
  std::string times;
  for (int i = 0; i < frames; ++i) times += std::to_string(i) + ".5\n";
  write_text(dir / "times.txt", times);
  write_text(dir / "calib.txt", "100 100 3.5 2.5\n8 6\n");
}

// The error of opening dir, which must fail.
Error open_error(const fs::path& dir, const DatasetOptions& options = {}) {
  auto dataset = open_dataset(dir.string(), options);
  EXPECT_FALSE(dataset.ok()) << dir << " opened";
  return dataset.ok() ? Error{} : dataset.error();
}

bool mentions(const Error& error, const std::string& text) { return error.message.find(text) != std::string::npos; }

// Reads frames up to `bad_frame`, which must fail, returning its error.
Error frame_error(FrameSource& source, std::uint64_t bad_frame) {
  for (std::uint64_t i = 0; i < bad_frame; ++i) {
    auto frame = source.next();
    EXPECT_TRUE(frame.ok() && frame->has_value()) << "frame " << i << " before the bad one failed";
  }
  auto frame = source.next();
  EXPECT_FALSE(frame.ok()) << "frame " << bad_frame << " decoded";
  return frame.ok() ? Error{} : frame.error();
}

TEST(DatasetErrors, MissingTimesTxtNamesIt) {
  ScratchDir dir("dataset");
  write_shared(dir.path(), 3);
  fs::remove(dir / "times.txt");
  const Error error = open_error(dir.path());
  EXPECT_EQ(error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(error, (dir / "times.txt").string())) << error.message;
}

TEST(DatasetErrors, MissingCalibrationNamesIt) {
  ScratchDir dir("dataset");
  write_shared(dir.path(), 3);
  fs::remove(dir / "calib.txt");
  const Error error = open_error(dir.path());
  EXPECT_EQ(error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(error, (dir / "calib.txt").string())) << error.message;

  write_shared(dir.path(), 3);
  DatasetOptions options;
  options.calib_path = (dir / "no_such_calib.yaml").string();
  const Error missing_override = open_error(dir.path(), options);
  EXPECT_EQ(missing_override.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(missing_override, "no_such_calib.yaml")) << missing_override.message;
}

TEST(DatasetErrors, CountMismatchNamesBothCounts) {
  ScratchDir dir("dataset");
  write_shared(dir.path(), 4);
  write_text(dir / "times.txt", "0\n0.1\n0.2\n");
  const Error error = open_error(dir.path());
  EXPECT_EQ(error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(error, "has 3 times")) << error.message;
  EXPECT_TRUE(mentions(error, "holds 4 images")) << error.message;
}

TEST(DatasetErrors, NonIncreasingTimesNameTheLine) {
  ScratchDir dir("dataset");
  write_shared(dir.path(), 4);
  // Line 3 is a comment; line 5 repeats line 4's time.
  write_text(dir / "times.txt", "0.1\n0.2\n# pause\n0.3\n0.3\n");
  const Error repeated = open_error(dir.path());
  EXPECT_EQ(repeated.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(repeated, (dir / "times.txt").string() + ":5")) << repeated.message;

  write_text(dir / "times.txt", "0.1\n0.2\n0.15\n0.3\n");
  EXPECT_TRUE(mentions(open_error(dir.path()), "times.txt:3"));

  write_text(dir / "times.txt", "0.1\n0.2\nzero\n0.3\n");
  const Error malformed = open_error(dir.path());
  EXPECT_TRUE(mentions(malformed, "times.txt:3")) << malformed.message;
  EXPECT_TRUE(mentions(malformed, "'zero'")) << malformed.message;
}

TEST(DatasetErrors, NonIncreasingTimesInTumAndEurocListsNameTheLine) {
  ScratchDir base("dataset");
  const fs::path tum = base / "fr3_test";
  write_text(tum / "rgb.txt", "# timestamp filename\n2.0 rgb/a.png\n1.0 rgb/b.png\n");
  const Error tum_error = open_error(tum);
  EXPECT_EQ(tum_error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(tum_error, "rgb.txt:3")) << tum_error.message;

  const fs::path cam0 = base / "euroc" / "mav0" / "cam0";
  write_text(cam0 / "data.csv", "#timestamp [ns],filename\n200,200.png\n200,201.png\n");
  const Error euroc_error = open_error(base / "euroc");
  EXPECT_EQ(euroc_error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(euroc_error, "data.csv:3")) << euroc_error.message;
}

TEST(DatasetErrors, WrongSizedImageFailsOnItsFrame) {
  ScratchDir dir("dataset");
  write_shared(dir.path(), 4);
  write_frame_png(dir / "images" / "000002.png", 2, kWidth + 1, kHeight);
  Dataset dataset = std::move(open_dataset(dir.path().string()).value());
  const Error error = frame_error(*dataset.source, 2);
  EXPECT_EQ(error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(error, "frame 2")) << error.message;
  EXPECT_TRUE(mentions(error, "000002.png")) << error.message;
  EXPECT_TRUE(mentions(error, "9x6")) << error.message;
  // The bad frame is consumed; the stream goes on with the next one.
  auto after = dataset.source->next();
  ASSERT_TRUE(after.ok()) << after.error().message;
  ASSERT_TRUE(after->has_value());
  EXPECT_EQ((*after)->index, 3u);
  EXPECT_EQ(pattern_mismatches(**after, 3), 0);
}

TEST(DatasetErrors, UnreadableImageFailsOnItsFrame) {
  ScratchDir dir("dataset");
  write_shared(dir.path(), 3);
  write_text(dir / "images" / "000001.png", "this is not a PNG file");
  Dataset dataset = std::move(open_dataset(dir.path().string()).value());
  const Error error = frame_error(*dataset.source, 1);
  EXPECT_EQ(error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(error, "frame 1")) << error.message;
  EXPECT_TRUE(mentions(error, "000001.png")) << error.message;
}

TEST(DatasetErrors, ImageListedButMissingFailsOnItsFrame) {
  ScratchDir base("dataset");
  const fs::path dir = base / "rgbd_dataset_freiburg3_walk";
  write_frame_png(dir / "rgb" / "1.png", 0, 640, 480);
  write_text(dir / "rgb.txt", "1.0 rgb/1.png\n2.0 rgb/2.png\n");
  Dataset dataset = std::move(open_dataset(dir.string()).value());
  const Error error = frame_error(*dataset.source, 1);
  EXPECT_TRUE(mentions(error, "frame 1")) << error.message;
  EXPECT_TRUE(mentions(error, (dir / "rgb" / "2.png").string())) << error.message;
}

TEST(DatasetErrors, UnknownLayoutListsWhatWasLookedFor) {
  ScratchDir dir("dataset");
  write_text(dir / "readme.txt", "nothing here\n");
  EXPECT_FALSE(looks_like_dataset(dir.path().string()));
  const Error error = open_error(dir.path());
  EXPECT_EQ(error.code, ErrorCode::kInput);
  for (const char* marker : {"images/", "rgb.txt", "mav0/cam0/", "image_0/"}) {
    EXPECT_TRUE(mentions(error, marker)) << error.message;
  }

  EXPECT_FALSE(looks_like_dataset((dir / "no_such_folder").string()));
  EXPECT_FALSE(looks_like_dataset((dir / "readme.txt").string()));
  const Error absent = open_error(dir / "no_such_folder");
  EXPECT_EQ(absent.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(absent, "no_such_folder")) << absent.message;
}

TEST(DatasetErrors, EmptyImageFolderIsAnError) {
  ScratchDir dir("dataset");
  fs::create_directories(dir / "images");
  write_text(dir / "times.txt", "");
  write_text(dir / "calib.txt", "100 100 3.5 2.5\n8 6\n");
  const Error error = open_error(dir.path());
  EXPECT_EQ(error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(error, "no images")) << error.message;
}

TEST(DatasetErrors, KittiPosesMustMatchTheFrames) {
  ScratchDir dir("dataset");
  for (int i = 0; i < 2; ++i) write_frame_png(dir / "image_0" / ("00000" + std::to_string(i) + ".png"), i, 8, 6);
  write_text(dir / "times.txt", "0.0\n0.1\n");
  write_text(dir / "calib.txt", "P0: 7 0 3.5 0 0 7 2.5 0 0 0 1 0\n");
  write_text(dir / "poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n");
  const Error error = open_error(dir.path());
  EXPECT_EQ(error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(error, "has 1 poses")) << error.message;
  EXPECT_TRUE(mentions(error, "2 frames")) << error.message;

  fs::remove(dir / "poses.txt");
  DatasetOptions options;
  options.kitti_poses = (dir / "missing_poses.txt").string();
  const Error missing = open_error(dir.path(), options);
  EXPECT_EQ(missing.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(missing, "missing_poses.txt")) << missing.message;
}

TEST(DatasetErrors, EurocWithoutCalibrationNamesSensorYaml) {
  ScratchDir root("dataset");
  const fs::path cam0 = root / "mav0" / "cam0";
  write_frame_png(cam0 / "data" / "100.png", 0, 8, 6);
  write_text(cam0 / "data.csv", "#timestamp [ns],filename\n100,100.png\n");
  const Error error = open_error(root.path());
  EXPECT_EQ(error.code, ErrorCode::kInput);
  EXPECT_TRUE(mentions(error, (cam0 / "sensor.yaml").string())) << error.message;
}

}  // namespace
}  // namespace uno::test
