// Each layout on a tiny folder written here: detection, frames (times and
// pixels), calibration and ground truth.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dataset_fixtures.hpp"
#include "support/test_data.hpp"
#include "uno/tools/dataset.hpp"

namespace uno::test {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 8;
constexpr int kHeight = 6;
constexpr double kPoseTolerance = 1e-12;

Dataset open_ok(const fs::path& dir, const DatasetOptions& options = {}) {
  auto dataset = open_dataset(dir.string(), options);
  EXPECT_TRUE(dataset.ok()) << dataset.error().message;
  if (!dataset.ok()) return {};
  return std::move(*dataset);
}

// Reads the whole stream, checking every frame's index, time and pixels
// (frame i of the fixture shows frame_pattern(i)).
void expect_frames(FrameSource& source, const std::vector<TimeNs>& times_ns) {
  ASSERT_EQ(source.frame_count(), times_ns.size());
  for (std::size_t i = 0; i < times_ns.size(); ++i) {
    auto frame = source.next();
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    ASSERT_TRUE(frame->has_value()) << "stream ended at frame " << i;
    const Frame& f = **frame;
    EXPECT_EQ(f.index, i);
    EXPECT_EQ(f.t_ns, times_ns[i]) << "frame " << i;
    EXPECT_EQ(f.image.width, source.camera().width());
    EXPECT_EQ(f.image.height, source.camera().height());
    EXPECT_EQ(pattern_mismatches(f, static_cast<int>(i)), 0) << "frame " << i;
  }
  auto end = source.next();
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(end->has_value());
}

void expect_pose(const SE3& actual, const Mat3& R, const Vec3& t) {
  EXPECT_LT((actual.rotation() - R).norm(), kPoseTolerance) << actual.rotation();
  EXPECT_LT((actual.translation() - t).norm(), kPoseTolerance) << actual.translation().transpose();
}

void write_shared(const fs::path& dir) {
  for (int i = 0; i < 4; ++i) {
    write_frame_png(dir / "images" / ("00000" + std::to_string(i) + ".png"), i, kWidth, kHeight);
  }
  write_text(dir / "images" / "notes.txt", "not an image: ignored\n");
  write_text(dir / "times.txt", "0.000000\n0.033333\n0.066667\n0.100000\n");
  write_text(dir / "calib.txt", "# fx fy cx cy\n100 101 3.5 2.5\n# width height\n8 6\n");
  write_text(dir / "groundtruth.txt",
             "# timestamp tx ty tz qx qy qz qw\n"
             "0.000000 1 2 3 0 0 0 1\n"
             "0.033333 1.5 2 3 0 0 0.7071067811865476 0.7071067811865476\n");
}

TEST(SharedLayout, ReadsFramesCalibrationAndGroundtruth) {
  ScratchDir dir("dataset");
  write_shared(dir.path());
  EXPECT_TRUE(looks_like_dataset(dir.path().string()));
  Dataset dataset = open_ok(dir.path());
  ASSERT_NE(dataset.source, nullptr);
  EXPECT_EQ(dataset.layout, DatasetLayout::kShared);
  EXPECT_EQ(dataset.source->mode(), SourceMode::kReplay);
  EXPECT_EQ(dataset.source->describe(), "shared layout: " + dir.path().string());

  const CameraIntrinsics& k = dataset.source->camera().intrinsics();
  EXPECT_EQ(k.fx, 100.0);
  EXPECT_EQ(k.fy, 101.0);
  EXPECT_EQ(k.cx, 3.5);
  EXPECT_EQ(k.cy, 2.5);
  EXPECT_EQ(k.width, kWidth);
  EXPECT_EQ(k.height, kHeight);

  expect_frames(*dataset.source, {0, 33333000, 66667000, 100000000});

  ASSERT_TRUE(dataset.groundtruth.has_value());
  EXPECT_EQ(dataset.groundtruth_path, (dir / "groundtruth.txt").string());
  ASSERT_EQ(dataset.groundtruth->size(), 2u);
  EXPECT_EQ((*dataset.groundtruth)[1].t_ns, 33333000);
  Mat3 R_z90;
  R_z90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  expect_pose((*dataset.groundtruth)[0].T_world_cam, Mat3::Identity(), Vec3(1, 2, 3));
  EXPECT_LT(((*dataset.groundtruth)[1].T_world_cam.rotation() - R_z90).norm(), 1e-9);
}

TEST(SharedLayout, ReusesOneImageBufferForEveryFrame) {
  ScratchDir dir("dataset");
  write_shared(dir.path());
  Dataset dataset = open_ok(dir.path());
  ASSERT_NE(dataset.source, nullptr);
  const std::uint8_t* first_pixels = nullptr;
  while (true) {
    auto frame = dataset.source->next();
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    if (!frame->has_value()) break;
    if (first_pixels == nullptr) first_pixels = (*frame)->image.data;
    EXPECT_EQ((*frame)->image.data, first_pixels) << "frame " << (*frame)->index << " got a new buffer";
  }
}

TEST(SharedLayout, SortsImagesByFileNameAndNeedsNoGroundtruth) {
  ScratchDir dir("dataset");
  // Written out of order; frame i shows pattern i in name order a, b, c.
  write_frame_png(dir / "images" / "c.png", 2, kWidth, kHeight);
  write_frame_png(dir / "images" / "a.png", 0, kWidth, kHeight);
  write_frame_png(dir / "images" / "b.png", 1, kWidth, kHeight);
  write_text(dir / "times.txt", "10\n10.5\n11\n");
  write_text(dir / "calib.txt", "100 100 3.5 2.5\n8 6\n");
  Dataset dataset = open_ok(dir.path());
  ASSERT_NE(dataset.source, nullptr);
  EXPECT_FALSE(dataset.groundtruth.has_value());
  EXPECT_TRUE(dataset.groundtruth_path.empty());
  expect_frames(*dataset.source, {10000000000, 10500000000, 11000000000});
}

TEST(SharedLayout, CalibPathOverridesTheFoldersCalibration) {
  ScratchDir dir("dataset");
  write_shared(dir.path());
  write_text(dir / "other_calib.txt", "200 202 4 3\n8 6\n");
  DatasetOptions options;
  options.calib_path = (dir / "other_calib.txt").string();
  Dataset dataset = open_ok(dir.path(), options);
  ASSERT_NE(dataset.source, nullptr);
  EXPECT_EQ(dataset.source->camera().intrinsics().fx, 200.0);
  EXPECT_EQ(dataset.source->camera().intrinsics().fy, 202.0);
}

// ---- TUM RGB-D ---------------------------------------------------------------

constexpr int kTumWidth = 640;
constexpr int kTumHeight = 480;

void write_tum(const fs::path& dir) {
  const char* stamps[] = {"1305031102.175304", "1305031102.211214", "1305031102.243211"};
  std::string list = "# color images\n# file: 'rgbd_dataset_freiburg1_xyz.bag'\n# timestamp filename\n";
  for (int i = 0; i < 3; ++i) {
    const std::string name = std::string("rgb/") + stamps[i] + ".png";
    write_frame_png(dir / name, i, kTumWidth, kTumHeight);
    list += std::string(stamps[i]) + " " + name + "\n";
  }
  write_text(dir / "rgb.txt", list);
  write_text(dir / "groundtruth.txt",
             "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n"
             "1305031102.1758 1.3405 0.6266 1.6575 0 0 0 1\n"
             "1305031102.2158 1.3303 0.6256 1.6464 0 0 0 1\n");
}

const std::vector<TimeNs> kTumTimes = {1305031102175304000, 1305031102211214000, 1305031102243211000};

TEST(TumLayout, ReadsFreiburg1WithItsPublishedIntrinsics) {
  ScratchDir base("dataset");
  const fs::path dir = base / "rgbd_dataset_freiburg1_xyz";
  write_tum(dir);
  EXPECT_TRUE(looks_like_dataset(dir.string()));
  Dataset dataset = open_ok(dir.string() + "/");  // a trailing separator does not hide the name
  ASSERT_NE(dataset.source, nullptr);
  EXPECT_EQ(dataset.layout, DatasetLayout::kTum);
  EXPECT_EQ(dataset.source->describe(), "tum layout: " + dir.string());
  const CameraIntrinsics& k = dataset.source->camera().intrinsics();
  EXPECT_EQ(k.type, CameraModelType::kRadTan);
  EXPECT_EQ(k.fx, 517.3);
  EXPECT_EQ(k.fy, 516.5);
  EXPECT_EQ(k.cx, 318.6);
  EXPECT_EQ(k.cy, 255.3);
  EXPECT_EQ(k.dist, (std::array<double, kMaxDistortionCoeffs>{0.2624, -0.9531, -0.0054, 0.0026, 1.1633}));
  EXPECT_EQ(k.width, kTumWidth);
  EXPECT_EQ(k.height, kTumHeight);
  expect_frames(*dataset.source, kTumTimes);

  ASSERT_TRUE(dataset.groundtruth.has_value());
  ASSERT_EQ(dataset.groundtruth->size(), 2u);
  EXPECT_EQ((*dataset.groundtruth)[0].t_ns, 1305031102175800000);
  expect_pose((*dataset.groundtruth)[1].T_world_cam, Mat3::Identity(), Vec3(1.3303, 0.6256, 1.6464));
}

TEST(TumLayout, KnowsFreiburg2And3ByShortOrLongName) {
  ScratchDir base("dataset");
  write_tum(base / "fr2_desk");
  write_tum(base / "rgbd_dataset_Freiburg3_long_office_household");
  Dataset fr2 = open_ok(base / "fr2_desk");
  ASSERT_NE(fr2.source, nullptr);
  EXPECT_EQ(fr2.source->camera().intrinsics().fx, 520.9);
  EXPECT_EQ(fr2.source->camera().intrinsics().dist[4], 0.9172);
  Dataset fr3 = open_ok(base / "rgbd_dataset_Freiburg3_long_office_household");
  ASSERT_NE(fr3.source, nullptr);
  EXPECT_EQ(fr3.source->camera().type(), CameraModelType::kPinhole);
  EXPECT_EQ(fr3.source->camera().intrinsics().fy, 539.2);
  EXPECT_FALSE(fr3.source->camera().has_distortion());
}

TEST(TumLayout, UnknownCameraNeedsCalib) {
  ScratchDir base("dataset");
  const fs::path dir = base / "my_tum_recording";
  write_tum(dir);
  auto dataset = open_dataset(dir.string());
  ASSERT_FALSE(dataset.ok());
  EXPECT_EQ(dataset.error().code, ErrorCode::kUsage);
  EXPECT_NE(dataset.error().message.find("--calib"), std::string::npos) << dataset.error().message;

  write_text(base / "calib.txt", "500 500 320 240\n640 480\n");
  DatasetOptions options;
  options.calib_path = (base / "calib.txt").string();
  Dataset calibrated = open_ok(dir, options);
  ASSERT_NE(calibrated.source, nullptr);
  EXPECT_EQ(calibrated.source->camera().intrinsics().fx, 500.0);
  expect_frames(*calibrated.source, kTumTimes);
}

// ---- EuRoC ASL -------------------------------------------------------------

// T_BS: the camera rotated 90 degrees about the body's z axis, offset by
// (0.1, 0.2, 0.3) m.
constexpr const char* kEurocSensorYaml =
    "# General sensor definitions.\n"
    "sensor_type: camera\n"
    "comment: VI-Sensor cam0 (MT9M034)\n"
    "\n"
    "# Sensor extrinsics wrt. the body-frame.\n"
    "T_BS:\n"
    "  cols: 4\n"
    "  rows: 4\n"
    "  data: [0.0, -1.0, 0.0, 0.1,\n"
    "         1.0, 0.0, 0.0, 0.2,\n"
    "         0.0, 0.0, 1.0, 0.3,\n"
    "         0.0, 0.0, 0.0, 1.0]\n"
    "\n"
    "# Camera specific definitions.\n"
    "rate_hz: 20\n"
    "resolution: [8, 6]\n"
    "camera_model: pinhole\n"
    "intrinsics: [4.5, 4.6, 3.6, 2.4] #fu, fv, cu, cv\n"
    "distortion_model: radial-tangential\n"
    "distortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n";

void write_euroc(const fs::path& root) {
  const fs::path cam0 = root / "mav0" / "cam0";
  const char* stamps[] = {"1403715273262142976", "1403715273312143104", "1403715273362142976"};
  std::string list = "#timestamp [ns],filename\n";
  for (int i = 0; i < 3; ++i) {
    write_frame_png(cam0 / "data" / (std::string(stamps[i]) + ".png"), i, kWidth, kHeight);
    list += std::string(stamps[i]) + "," + stamps[i] + ".png\r\n";  // EuRoC's files end lines with CRLF
  }
  write_text(cam0 / "data.csv", list);
  write_text(cam0 / "sensor.yaml", kEurocSensorYaml);
  // Body at (1, 2, 3) unrotated, then at the origin rotated 90 degrees about x.
  write_text(root / "mav0" / "state_groundtruth_estimate0" / "data.csv",
             "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], q_RS_z [], "
             "v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad s^-1], "
             "b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], "
             "b_a_RS_S_z [m s^-2]\n"
             "1403715273262142976,1.0,2.0,3.0,1.0,0.0,0.0,0.0,0.1,0.2,0.3,0,0,0,0,0,0\n"
             "1403715273267142912,0.0,0.0,0.0,0.7071067811865476,0.7071067811865476,0.0,0.0,0,0,0,0,0,0,0,0,0\n");
}

const std::vector<TimeNs> kEurocTimes = {1403715273262142976, 1403715273312143104, 1403715273362142976};

void expect_euroc(const Dataset& dataset) {
  ASSERT_NE(dataset.source, nullptr);
  EXPECT_EQ(dataset.layout, DatasetLayout::kEuroc);
  const CameraIntrinsics& k = dataset.source->camera().intrinsics();
  EXPECT_EQ(k.type, CameraModelType::kRadTan);
  EXPECT_EQ(k.fx, 4.5);
  EXPECT_EQ(k.cy, 2.4);
  EXPECT_EQ(k.dist[0], -0.28340811);
  EXPECT_EQ(k.width, kWidth);
  ASSERT_TRUE(dataset.groundtruth.has_value());
  ASSERT_EQ(dataset.groundtruth->size(), 2u);
  EXPECT_EQ((*dataset.groundtruth)[0].t_ns, 1403715273262142976);
  EXPECT_EQ((*dataset.groundtruth)[1].t_ns, 1403715273267142912);
  // By hand: T_world_cam = T_world_body * T_body_cam.
  // Pose 0: R = R_z90, t = (1, 2, 3) + (0.1, 0.2, 0.3).
  Mat3 R_z90;
  R_z90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  expect_pose((*dataset.groundtruth)[0].T_world_cam, R_z90, Vec3(1.1, 2.2, 3.3));
  // Pose 1: R = R_x90 * R_z90, t = R_x90 * (0.1, 0.2, 0.3) = (0.1, -0.3, 0.2).
  Mat3 R_x90_z90;
  R_x90_z90 << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  const SE3& pose1 = (*dataset.groundtruth)[1].T_world_cam;
  EXPECT_LT((pose1.rotation() - R_x90_z90).norm(), 1e-12) << pose1.rotation();
  EXPECT_LT((pose1.translation() - Vec3(0.1, -0.3, 0.2)).norm(), 1e-12) << pose1.translation().transpose();
}

TEST(EurocLayout, ReadsFramesAndTurnsBodyGroundtruthIntoCameraPoses) {
  ScratchDir root("dataset");
  write_euroc(root.path());
  EXPECT_TRUE(looks_like_dataset(root.path().string()));
  Dataset dataset = open_ok(root.path());
  expect_euroc(dataset);
  EXPECT_EQ(dataset.groundtruth_path, (root / "mav0" / "state_groundtruth_estimate0" / "data.csv").string());
  EXPECT_EQ(dataset.source->describe(), "euroc layout: " + root.path().string());
  expect_frames(*dataset.source, kEurocTimes);
}

TEST(EurocLayout, AcceptsTheMav0FolderItself) {
  ScratchDir root("dataset");
  write_euroc(root.path());
  EXPECT_TRUE(looks_like_dataset((root / "mav0").string()));
  Dataset dataset = open_ok(root / "mav0");
  expect_euroc(dataset);
  expect_frames(*dataset.source, kEurocTimes);
}

TEST(EurocLayout, GroundtruthIsOptional) {
  ScratchDir root("dataset");
  write_euroc(root.path());
  fs::remove_all(root / "mav0" / "state_groundtruth_estimate0");
  Dataset dataset = open_ok(root.path());
  ASSERT_NE(dataset.source, nullptr);
  EXPECT_FALSE(dataset.groundtruth.has_value());
  expect_frames(*dataset.source, kEurocTimes);
}

// ---- KITTI odometry --------------------------------------------------------

constexpr const char* kKittiCalib =
    "P0: 7.0e+00 0.000000000000e+00 3.5e+00 0.000000000000e+00 0.000000000000e+00 7.1e+00 2.5e+00 "
    "0.000000000000e+00 0.000000000000e+00 0.000000000000e+00 1.000000000000e+00 0.000000000000e+00\n"
    "P1: 7.0e+00 0.000000000000e+00 3.5e+00 -3.8e+00 0.000000000000e+00 7.1e+00 2.5e+00 "
    "0.000000000000e+00 0.000000000000e+00 0.000000000000e+00 1.000000000000e+00 0.000000000000e+00\n";

constexpr const char* kKittiPoses =
    "1.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00 "
    "0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00\n"
    "1.000000e+00 0.000000e+00 0.000000e+00 1.000000e-01 0.000000e+00 1.000000e+00 0.000000e+00 "
    "0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 9.000000e-01\n"
    "0.000000e+00 -1.000000e+00 0.000000e+00 2.000000e-01 1.000000e+00 0.000000e+00 0.000000e+00 "
    "0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 1.800000e+00\n";

const std::vector<TimeNs> kKittiTimes = {0, 103698600, 207397200};

void write_kitti_sequence(const fs::path& seq) {
  for (int i = 0; i < 3; ++i) {
    write_frame_png(seq / "image_0" / ("00000" + std::to_string(i) + ".png"), i, kWidth, kHeight);
  }
  write_text(seq / "times.txt", "0.000000e+00\n1.036986e-01\n2.073972e-01\n");
  write_text(seq / "calib.txt", kKittiCalib);
}

void expect_kitti_groundtruth(const Dataset& dataset) {
  ASSERT_TRUE(dataset.groundtruth.has_value());
  ASSERT_EQ(dataset.groundtruth->size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ((*dataset.groundtruth)[i].t_ns, kKittiTimes[i]);
  Mat3 R_z90;
  R_z90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  expect_pose((*dataset.groundtruth)[1].T_world_cam, Mat3::Identity(), Vec3(0.1, 0, 0.9));
  expect_pose((*dataset.groundtruth)[2].T_world_cam, R_z90, Vec3(0.2, 0, 1.8));
}

TEST(KittiLayout, ReadsTheDevkitTreeWithPosesBesideSequences) {
  ScratchDir root("dataset");
  const fs::path seq = root / "sequences" / "07";
  write_kitti_sequence(seq);
  write_text(root / "poses" / "07.txt", kKittiPoses);
  EXPECT_TRUE(looks_like_dataset(seq.string()));
  Dataset dataset = open_ok(seq);
  ASSERT_NE(dataset.source, nullptr);
  EXPECT_EQ(dataset.layout, DatasetLayout::kKitti);
  EXPECT_EQ(dataset.source->describe(), "kitti layout: " + seq.string());
  const CameraIntrinsics& k = dataset.source->camera().intrinsics();
  EXPECT_EQ(k.fx, 7.0);
  EXPECT_EQ(k.fy, 7.1);
  EXPECT_EQ(k.cx, 3.5);
  EXPECT_EQ(k.cy, 2.5);
  EXPECT_EQ(k.width, kWidth);  // from the first image: P0 carries no size
  EXPECT_EQ(k.height, kHeight);
  EXPECT_EQ(dataset.groundtruth_path, (root / "poses" / "07.txt").string());
  expect_kitti_groundtruth(dataset);
  expect_frames(*dataset.source, kKittiTimes);
}

TEST(KittiLayout, FindsPosesTxtInTheFolderOrWhereOptionsSay) {
  ScratchDir root("dataset");
  write_kitti_sequence(root.path());
  Dataset without = open_ok(root.path());
  ASSERT_NE(without.source, nullptr);
  EXPECT_FALSE(without.groundtruth.has_value());

  write_text(root / "poses.txt", kKittiPoses);
  Dataset beside = open_ok(root.path());
  EXPECT_EQ(beside.groundtruth_path, (root / "poses.txt").string());
  expect_kitti_groundtruth(beside);

  write_text(root / "elsewhere" / "gt.txt", kKittiPoses);
  DatasetOptions options;
  options.kitti_poses = (root / "elsewhere" / "gt.txt").string();
  Dataset chosen = open_ok(root.path(), options);
  EXPECT_EQ(chosen.groundtruth_path, options.kitti_poses);
  expect_kitti_groundtruth(chosen);
}

TEST(DatasetLayoutNames, AreStable) {
  EXPECT_STREQ(to_string(DatasetLayout::kShared), "shared");
  EXPECT_STREQ(to_string(DatasetLayout::kTum), "tum");
  EXPECT_STREQ(to_string(DatasetLayout::kEuroc), "euroc");
  EXPECT_STREQ(to_string(DatasetLayout::kKitti), "kitti");
}

}  // namespace
}  // namespace uno::test
