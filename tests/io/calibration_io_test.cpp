// Calibration files: each supported format parsed from fixtures written
// here, and malformed variants rejected as kInput with "file:line:".
#include "uno/tools/calibration_io.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "fixture_writers.hpp"
#include "support/test_data.hpp"

namespace uno {
namespace {

using test::ScratchDir;

// Values are copied verbatim from the files, so equality is exact up to
// decimal parsing (correctly rounded by from_chars / strtod).
constexpr double kParseTolerance = 1e-12;

Result<Camera> load_text(const ScratchDir& dir, const std::string& name, const std::string& text,
                         std::optional<ImageSize> hint = std::nullopt) {
  test::write_text_file(dir / name, text);
  return load_calibration((dir / name).string(), hint);
}

// The message must start with "PATH:LINE:" (or "PATH:" when line is 0) and
// say `what`.
void expect_error_at(const Result<Camera>& result, const std::filesystem::path& path, int line,
                     const std::string& what) {
  ASSERT_FALSE(result.ok()) << "expected an error from " << path;
  EXPECT_EQ(result.error().code, ErrorCode::kInput);
  std::string prefix = path.string() + ":";
  if (line > 0) prefix += std::to_string(line) + ":";
  EXPECT_EQ(result.error().message.rfind(prefix, 0), 0u) << "'" << result.error().message << "' should start with '"
                                                         << prefix << "'";
  EXPECT_NE(result.error().message.find(what), std::string::npos)
      << "'" << result.error().message << "' should say '" << what << "'";
}

// ---- calib.txt --------------------------------------------------------------------

TEST(CalibTxt, PinholeWithCommentsAndZeroDistortion) {
  ScratchDir dir("io");
  auto camera = load_text(dir, "calib.txt", "# fx fy cx cy k1 k2 p1 p2\n718.856 718.856 607.1928 185.2157 0 0 0 0\n"
                                            "# width height\n1241 376\n# trailing comment\n");
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  const CameraIntrinsics& k = camera->intrinsics();
  EXPECT_EQ(k.type, CameraModelType::kPinhole);
  EXPECT_NEAR(k.fx, 718.856, kParseTolerance);
  EXPECT_NEAR(k.cx, 607.1928, kParseTolerance);
  EXPECT_NEAR(k.cy, 185.2157, kParseTolerance);
  EXPECT_EQ(k.width, 1241);
  EXPECT_EQ(k.height, 376);
}

TEST(CalibTxt, RadTanWithAndWithoutK3AndCrlf) {
  ScratchDir dir("io");
  auto four = load_text(dir, "a.txt", "458.654 457.296 367.215 248.375 -0.28340811 0.07395907 0.00019359 1.76187114e-05\r\n752 480\r\n");
  ASSERT_TRUE(four.ok()) << four.error().message;
  EXPECT_EQ(four->type(), CameraModelType::kRadTan);
  EXPECT_NEAR(four->intrinsics().fy, 457.296, kParseTolerance);
  EXPECT_NEAR(four->intrinsics().dist[0], -0.28340811, kParseTolerance);
  EXPECT_NEAR(four->intrinsics().dist[3], 1.76187114e-05, kParseTolerance);
  EXPECT_EQ(four->intrinsics().dist[4], 0.0);
  auto five = load_text(dir, "b.txt", "500 500 320 240 0.1 -0.05 0 0 0.01\n640 480\n");
  ASSERT_TRUE(five.ok()) << five.error().message;
  EXPECT_EQ(five->type(), CameraModelType::kRadTan);
  EXPECT_NEAR(five->intrinsics().dist[4], 0.01, kParseTolerance);
  auto bare = load_text(dir, "c.txt", "500 500 320 240\n640 480\n");
  ASSERT_TRUE(bare.ok()) << bare.error().message;
  EXPECT_EQ(bare->type(), CameraModelType::kPinhole);
}

TEST(CalibTxt, MatchingSizeHintIsAccepted) {
  ScratchDir dir("io");
  EXPECT_TRUE(load_text(dir, "calib.txt", "500 500 320 240\n640 480\n", ImageSize{640, 480}).ok());
}

TEST(CalibTxt, MalformedFilesNameFileAndLine) {
  ScratchDir dir("io");
  expect_error_at(load_text(dir, "nonnum.txt", "# c\n500 abc 320 240\n640 480\n"), dir / "nonnum.txt", 2, "'abc'");
  expect_error_at(load_text(dir, "count.txt", "500 500 320 240 0.1 0.2\n640 480\n"), dir / "count.txt", 1,
                  "4, 8 or 9 numbers");
  expect_error_at(load_text(dir, "nosize.txt", "# c\n500 500 320 240\n# only comments\n"), dir / "nosize.txt", 2,
                  "'width height'");
  expect_error_at(load_text(dir, "badsize.txt", "500 500 320 240\n\nabc\n"), dir / "badsize.txt", 3,
                  "expected 'width height' (two integers), got 'abc'");
  expect_error_at(load_text(dir, "three.txt", "500 500 320 240\n640 480 1\n"), dir / "three.txt", 2, "'width height'");
  expect_error_at(load_text(dir, "zero.txt", "500 500 320 240\n0 480\n"), dir / "zero.txt", 2, "positive");
  expect_error_at(load_text(dir, "extra.txt", "500 500 320 240\n640 480\n1 2 3\n"), dir / "extra.txt", 3,
                  "unexpected data");
  expect_error_at(load_text(dir, "empty.txt", "# nothing\n\n"), dir / "empty.txt", 0, "no data lines");
  expect_error_at(load_text(dir, "inf.txt", "inf 500 320 240\n640 480\n"), dir / "inf.txt", 1, "finite");
}

TEST(CalibTxt, SizeHintMismatchNamesBothSizes) {
  ScratchDir dir("io");
  expect_error_at(load_text(dir, "calib.txt", "500 500 320 240\n# size\n640 480\n", ImageSize{752, 480}),
                  dir / "calib.txt", 3, "640x480 images, but the images are 752x480");
}

TEST(CalibTxt, InvalidCameraPointsAtTheIntrinsicsLine) {
  ScratchDir dir("io");
  expect_error_at(load_text(dir, "neg.txt", "# c\n-500 500 320 240\n640 480\n"), dir / "neg.txt", 2, "fx");
  expect_error_at(load_text(dir, "pp.txt", "500 500 900 240\n640 480\n"), dir / "pp.txt", 1, "cx");
}

TEST(CalibTxt, MissingFile) {
  ScratchDir dir("io");
  expect_error_at(load_calibration((dir / "none.txt").string()), dir / "none.txt", 0, "no such file");
}

// ---- KITTI ------------------------------------------------------------------------

constexpr const char* kKittiCalib =
    "P0: 7.188560000000e+02 0.000000000000e+00 6.071928000000e+02 0.000000000000e+00 0.000000000000e+00 "
    "7.188560000000e+02 1.852157000000e+02 0.000000000000e+00 0.000000000000e+00 0.000000000000e+00 "
    "1.000000000000e+00 0.000000000000e+00\n"
    "P1: 7.188560000000e+02 0.000000000000e+00 6.071928000000e+02 -3.861448000000e+02 0.000000000000e+00 "
    "7.188560000000e+02 1.852157000000e+02 0.000000000000e+00 0.000000000000e+00 0.000000000000e+00 "
    "1.000000000000e+00 0.000000000000e+00\n"
    "Tr: 4.276802385584e-04 -9.999672484946e-01 -8.084491683471e-03 -1.198459927713e-02 -7.210626507497e-03 "
    "8.081198471645e-03 -9.999413164504e-01 -5.403984729748e-02 9.999738645903e-01 4.859485810390e-04 "
    "-7.206933692422e-03 -2.921968648686e-01\n";

TEST(Kitti, P0WithSizeHint) {
  ScratchDir dir("io");
  auto camera = load_text(dir, "calib.txt", kKittiCalib, ImageSize{1241, 376});
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  const CameraIntrinsics& k = camera->intrinsics();
  EXPECT_EQ(k.type, CameraModelType::kPinhole);
  EXPECT_NEAR(k.fx, 718.856, kParseTolerance);
  EXPECT_NEAR(k.fy, 718.856, kParseTolerance);
  EXPECT_NEAR(k.cx, 607.1928, kParseTolerance);
  EXPECT_NEAR(k.cy, 185.2157, kParseTolerance);
  EXPECT_EQ(k.width, 1241);
  EXPECT_EQ(k.height, 376);
}

TEST(Kitti, MalformedFilesNameFileAndLine) {
  ScratchDir dir("io");
  expect_error_at(load_text(dir, "nohint.txt", kKittiCalib), dir / "nohint.txt", 1, "no image size");
  expect_error_at(load_text(dir, "short.txt", "P0: 1 0 2 0 0 1 2 0 0 0 1\n", ImageSize{10, 10}), dir / "short.txt", 1,
                  "12 numbers, got 11");
  expect_error_at(load_text(dir, "nan.txt", "P0: 700 0 600 0 0 700 x 0 0 0 1 0\n", ImageSize{10, 10}),
                  dir / "nan.txt", 1, "'x'");
  expect_error_at(load_text(dir, "skew.txt", "P0: 700 5 600 0 0 700 180 0 0 0 1 0\n", ImageSize{1241, 376}),
                  dir / "skew.txt", 1, "rectified");
  expect_error_at(load_text(dir, "noname.txt", std::string(kKittiCalib) + "1 2 3\n", ImageSize{1241, 376}),
                  dir / "noname.txt", 4, "NAME: 12 numbers");
  expect_error_at(load_text(dir, "nop0.txt", "P0x: 1\n"), dir / "nop0.txt", 0, "");
}

// ---- Kalibr camchain ----------------------------------------------------------------

// As Kalibr writes it (PyYAML): no header, sequences level with their key.
constexpr const char* kKalibrRadTan = R"(cam0:
  T_cam_imu:
  - [0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975]
  - [0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768]
  - [-0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949]
  - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: [1]
  camera_model: pinhole
  distortion_coeffs: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]
  distortion_model: radtan
  intrinsics: [458.654, 457.296, 367.215, 248.375]
  resolution: [752, 480]
  rostopic: /cam0/image_raw
cam1:
  camera_model: omni
  intrinsics: [1, 2, 3, 4, 5]
)";

constexpr const char* kKalibrEquidistant = R"(cam0:
  camera_model: pinhole
  intrinsics: [190.97847715128717, 190.9733070521226, 254.93170605935475, 256.8974428996504]
  distortion_model: equidistant
  distortion_coeffs: [0.0034823894022493434, 0.0007150348452162257, -0.0020532361418706202, 0.00020293673591811182]
  resolution: [512, 512]
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(Kalibr, RadTanCamchain) {
  ScratchDir dir("io");
  auto camera = load_text(dir, "camchain.yaml", kKalibrRadTan, ImageSize{752, 480});
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  const CameraIntrinsics& k = camera->intrinsics();
  EXPECT_EQ(k.type, CameraModelType::kRadTan);
  EXPECT_NEAR(k.fx, 458.654, kParseTolerance);
  EXPECT_NEAR(k.fy, 457.296, kParseTolerance);
  EXPECT_NEAR(k.cx, 367.215, kParseTolerance);
  EXPECT_NEAR(k.cy, 248.375, kParseTolerance);
  EXPECT_NEAR(k.dist[0], -0.28340811, kParseTolerance);
  EXPECT_NEAR(k.dist[1], 0.07395907, kParseTolerance);
  EXPECT_NEAR(k.dist[2], 0.00019359, kParseTolerance);
  EXPECT_NEAR(k.dist[3], 1.76187114e-05, kParseTolerance);
  EXPECT_EQ(k.width, 752);
  EXPECT_EQ(k.height, 480);
}

TEST(Kalibr, EquidistantCamchainWithHeader) {
  ScratchDir dir("io");
  auto camera = load_text(dir, "tumvi.yaml", std::string("%YAML 1.2\n---\n") + kKalibrEquidistant);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  const CameraIntrinsics& k = camera->intrinsics();
  EXPECT_EQ(k.type, CameraModelType::kKannalaBrandt);
  EXPECT_NEAR(k.fx, 190.97847715128717, kParseTolerance);
  EXPECT_NEAR(k.dist[0], 0.0034823894022493434, kParseTolerance);
  EXPECT_NEAR(k.dist[3], 0.00020293673591811182, kParseTolerance);
  EXPECT_EQ(k.width, 512);
}

TEST(Kalibr, MalformedFilesNameFileAndLine) {
  ScratchDir dir("io");
  expect_error_at(load_text(dir, "omni.yaml", replace(kKalibrRadTan, "camera_model: pinhole", "camera_model: omni")),
                  dir / "omni.yaml", 8, "'omni' is not supported");
  expect_error_at(load_text(dir, "fov.yaml", replace(kKalibrRadTan, "distortion_model: radtan", "distortion_model: fov")),
                  dir / "fov.yaml", 10, "'fov' is not supported");
  expect_error_at(load_text(dir, "count.yaml",
                            replace(kKalibrRadTan, "intrinsics: [458.654, 457.296, 367.215, 248.375]",
                                    "intrinsics: [458.654, 457.296, 367.215]")),
                  dir / "count.yaml", 11, "expected 4 numbers");
  expect_error_at(load_text(dir, "text.yaml", replace(kKalibrRadTan, "[458.654,", "[abc,")), dir / "text.yaml", 11,
                  "cam0.intrinsics: element 0 is not a finite number");
  expect_error_at(load_text(dir, "missing.yaml", replace(kKalibrRadTan, "  resolution: [752, 480]\n", "")),
                  dir / "missing.yaml", 1, "cam0.resolution: missing");
  expect_error_at(load_text(dir, "equi3.yaml", replace(kKalibrEquidistant, ", 0.00020293673591811182", "")),
                  dir / "equi3.yaml", 5, "needs k1 k2 k3 k4, got 3 values");
  expect_error_at(load_text(dir, "size.yaml", kKalibrRadTan, ImageSize{640, 480}), dir / "size.yaml", 12,
                  "752x480 images, but the images are 640x480");
  expect_error_at(load_text(dir, "syntax.yaml", replace(kKalibrRadTan, "[752, 480]", "[752, 480")), dir / "syntax.yaml",
                  0, "YAML");
}

// ---- EuRoC sensor.yaml --------------------------------------------------------------

constexpr const char* kEurocSensor = R"(%YAML:1.0
---
# General sensor definitions.
sensor_type: camera
comment: VI-Sensor cam0 (MT9M034)

# Sensor extrinsics wrt. the body-frame.
T_BS:
  cols: 4
  rows: 4
  data: [0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,
         0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768,
        -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,
         0.0, 0.0, 0.0, 1.0]

# Camera specific definitions.
rate_hz: 20
resolution: [752, 480]
camera_model: pinhole
intrinsics: [458.654, 457.296, 367.215, 248.375] #fu, fv, cu, cv
distortion_model: radial-tangential
distortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]
)";

TEST(Euroc, SensorYamlCameraAndExtrinsics) {
  ScratchDir dir("io");
  auto camera = load_text(dir, "sensor.yaml", kEurocSensor, ImageSize{752, 480});
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  EXPECT_EQ(camera->type(), CameraModelType::kRadTan);
  EXPECT_NEAR(camera->intrinsics().cy, 248.375, kParseTolerance);
  EXPECT_NEAR(camera->intrinsics().dist[1], 0.07395907, kParseTolerance);

  auto T_body_cam = load_euroc_T_body_cam((dir / "sensor.yaml").string());
  ASSERT_TRUE(T_body_cam.ok()) << T_body_cam.error().message;
  EXPECT_NEAR(T_body_cam->translation().x(), -0.0216401454975, kParseTolerance);
  EXPECT_NEAR(T_body_cam->translation().y(), -0.064676986768, kParseTolerance);
  EXPECT_NEAR(T_body_cam->translation().z(), 0.00981073058949, kParseTolerance);
  // Re-orthonormalisation moves the printed rotation by rounding only.
  EXPECT_NEAR(T_body_cam->rotation()(0, 1), -0.999880929698, 1e-9);
  EXPECT_NEAR(T_body_cam->rotation()(2, 2), 0.999660727178, 1e-9);
  EXPECT_NEAR((T_body_cam->rotation().transpose() * T_body_cam->rotation() - Mat3::Identity()).norm(), 0.0, 1e-14);
}

TEST(Euroc, MalformedExtrinsicsAndCamera) {
  ScratchDir dir("io");
  test::write_text_file(dir / "short.yaml", replace(kEurocSensor, "0.0, 0.0, 0.0, 1.0]", "0.0, 0.0, 1.0]"));
  auto short_T = load_euroc_T_body_cam((dir / "short.yaml").string());
  ASSERT_FALSE(short_T.ok());
  EXPECT_EQ(short_T.error().code, ErrorCode::kInput);
  EXPECT_EQ(short_T.error().message.rfind((dir / "short.yaml").string() + ":8:", 0), 0u) << short_T.error().message;

  test::write_text_file(dir / "rot.yaml", replace(kEurocSensor, "0.999557249008,", "0.5,"));
  auto bad_R = load_euroc_T_body_cam((dir / "rot.yaml").string());
  ASSERT_FALSE(bad_R.ok());
  EXPECT_NE(bad_R.error().message.find("not a proper rotation"), std::string::npos) << bad_R.error().message;

  test::write_text_file(dir / "none.yaml", "%YAML:1.0\nrate_hz: 20\n");
  auto missing = load_euroc_T_body_cam((dir / "none.yaml").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("T_BS: missing"), std::string::npos) << missing.error().message;

  expect_error_at(load_text(dir, "model.yaml", replace(kEurocSensor, "radial-tangential", "division")),
                  dir / "model.yaml", 21, "'division' is not supported");
}

// ---- OpenCV YAML --------------------------------------------------------------------

constexpr const char* kOpenCvYaml = R"(%YAML:1.0
---
calibration_time: "Mon 01 Jan 2024"
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.2e+02, 0., 3.2e+02, 0., 5.1e+02, 2.4e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0.1, -0.2, 0.001, -0.002, 0.05 ]
avg_reprojection_error: 0.3
)";

TEST(OpenCvYaml, CameraMatrixAndFiveCoefficients) {
  ScratchDir dir("io");
  auto camera = load_text(dir, "cam.yml", kOpenCvYaml);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  const CameraIntrinsics& k = camera->intrinsics();
  EXPECT_EQ(k.type, CameraModelType::kRadTan);
  EXPECT_NEAR(k.fx, 520.0, kParseTolerance);
  EXPECT_NEAR(k.fy, 510.0, kParseTolerance);
  EXPECT_NEAR(k.cx, 320.0, kParseTolerance);
  EXPECT_NEAR(k.cy, 240.0, kParseTolerance);
  EXPECT_NEAR(k.dist[2], 0.001, kParseTolerance);
  EXPECT_NEAR(k.dist[4], 0.05, kParseTolerance);
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
}

TEST(OpenCvYaml, FourAndEightCoefficientsAndFisheye) {
  ScratchDir dir("io");
  auto four = load_text(dir, "four.yml", replace(replace(kOpenCvYaml, "cols: 5", "cols: 4"), ", 0.05 ]", " ]"));
  ASSERT_TRUE(four.ok()) << four.error().message;
  EXPECT_EQ(four->intrinsics().dist[4], 0.0);
  auto eight = load_text(dir, "eight.yml", replace(replace(kOpenCvYaml, "cols: 5", "cols: 8"), "0.05 ]", "0.05, 0, 0, 0 ]"));
  ASSERT_TRUE(eight.ok()) << eight.error().message;
  EXPECT_NEAR(eight->intrinsics().dist[4], 0.05, kParseTolerance);
  auto fisheye = load_text(
      dir, "fish.yml",
      replace(replace(replace(kOpenCvYaml, "cols: 5", "cols: 4"), ", 0.05 ]", " ]"), "avg_reprojection_error: 0.3",
              "distortion_model: fisheye"));
  ASSERT_TRUE(fisheye.ok()) << fisheye.error().message;
  EXPECT_EQ(fisheye->type(), CameraModelType::kKannalaBrandt);
  EXPECT_NEAR(fisheye->intrinsics().dist[3], -0.002, kParseTolerance);
}

TEST(OpenCvYaml, RosCameraInfoWithoutHeader) {
  ScratchDir dir("io");
  auto camera = load_text(dir, "ros.yaml", R"(image_width: 752
image_height: 480
camera_name: cam0
camera_matrix:
  rows: 3
  cols: 3
  data: [458.654, 0, 367.215, 0, 457.296, 248.375, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05, 0]
)");
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  EXPECT_EQ(camera->type(), CameraModelType::kRadTan);
  EXPECT_NEAR(camera->intrinsics().fy, 457.296, kParseTolerance);
  EXPECT_NEAR(camera->intrinsics().dist[0], -0.28340811, kParseTolerance);
}

TEST(OpenCvYaml, MalformedFilesNameFileAndLine) {
  ScratchDir dir("io");
  expect_error_at(load_text(dir, "extra.yml", replace(replace(kOpenCvYaml, "cols: 5", "cols: 8"), "0.05 ]", "0.05, 0.3, 0, 0 ]")),
                  dir / "extra.yml", 11, "past k3");
  expect_error_at(load_text(dir, "six.yml", replace(replace(kOpenCvYaml, "cols: 5", "cols: 6"), "0.05 ]", "0.05, 0 ]")),
                  dir / "six.yml", 11, "got 6 values");
  expect_error_at(load_text(dir, "skew.yml", replace(kOpenCvYaml, "[ 5.2e+02, 0.,", "[ 5.2e+02, 3.,")), dir / "skew.yml",
                  6, "no skew");
  expect_error_at(load_text(dir, "shape.yml", replace(kOpenCvYaml, "   rows: 3\n", "   rows: 2\n")), dir / "shape.yml",
                  6, "does not match 9 data values");
  expect_error_at(load_text(dir, "nowidth.yml", replace(kOpenCvYaml, "image_width: 640\n", "")), dir / "nowidth.yml",
                  0, "image_width: missing");
  expect_error_at(load_text(dir, "strwidth.yml", replace(kOpenCvYaml, "image_width: 640", "image_width: wide")),
                  dir / "strwidth.yml", 4, "expected an integer");
  expect_error_at(load_text(dir, "size.yml", kOpenCvYaml, ImageSize{1280, 720}), dir / "size.yml", 4,
                  "640x480 images, but the images are 1280x720");
  expect_error_at(load_text(dir, "tabs.yml", replace(kOpenCvYaml, "   rows: 1", "\trows: 1")), dir / "tabs.yml", 12,
                  "YAML syntax error");
  expect_error_at(load_text(dir, "other.yml", "%YAML:1.0\nfoo: 1\n"), dir / "other.yml", 0, "without cam0");
}

// ---- robustness ----------------------------------------------------------------------

// Prefixes of every valid fixture (cut every few bytes) either load or are a
// kInput naming the file: never a crash, an exception or another error code.
TEST(CalibrationRobustness, EveryTruncationIsHandled) {
  constexpr std::size_t kTruncationStep = 5;
  ScratchDir dir("io");
  const std::string kitti_first_line = std::string(kKittiCalib).substr(0, std::string(kKittiCalib).find('\n') + 1);
  for (const std::string& text : {std::string("# c\n500 500 320 240 0.1 0 0 0\n640 480\n"), kitti_first_line,
                                  std::string(kKalibrRadTan), std::string(kEurocSensor), std::string(kOpenCvYaml)}) {
    for (std::size_t keep = 0; keep <= text.size(); keep += kTruncationStep) {
      auto camera = load_text(dir, "cut.yaml", text.substr(0, keep), ImageSize{752, 480});
      if (!camera.ok()) {
        EXPECT_EQ(camera.error().code, ErrorCode::kInput) << camera.error().message;
        EXPECT_NE(camera.error().message.find("cut.yaml"), std::string::npos) << camera.error().message;
      }
    }
  }
}

}  // namespace
}  // namespace uno
