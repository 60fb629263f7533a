// Shared helpers of the eval tests: synthetic trajectories and file text.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "support/random_draws.hpp"
#include "uno/tools/eval.hpp"
#include "uno/trajectory.hpp"

namespace uno::test {

// A wandering 6-DoF trajectory (not planar, not collinear), t0 + i * dt.
inline Trajectory random_walk(std::uint64_t seed, int n, TimeNs t0_ns, TimeNs dt_ns) {
  Prng prng(seed);
  Trajectory trajectory;
  const Vec3 phi = uniform_vec3(prng, -1, 1);
  SE3 T = SE3(so3_exp(phi), uniform_vec3(prng, -5, 5));
  for (int i = 0; i < n; ++i) {
    trajectory.push_back({t0_ns + i * dt_ns, T});
    Vec6 xi;
    xi << uniform_vec3(prng, -0.3, 0.3) + Vec3(0, 0, 0.5), uniform_vec3(prng, -0.1, 0.1);
    T = T * SE3::exp(xi);
  }
  return trajectory;
}

inline PosePairs pairs_of(const Trajectory& est, const Trajectory& gt) { return associate_by_index(est, gt); }

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Everything written to a tmpfile() so far.
inline std::string captured(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, file)) > 0) text.append(buf, n);
  return text;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) lines.push_back(line);
  return lines;
}

inline double position_diff_m(const SE3& a, const SE3& b) {
  return (a.translation() - b.translation()).cwiseAbs().maxCoeff();
}

// Via the quaternion, not acos of the trace: acos cannot resolve angles
// below ~2e-8 rad.
inline double rotation_diff_rad(const SE3& a, const SE3& b) {
  return so3_log(a.rotation().transpose() * b.rotation()).norm();
}

// What survives a text round trip with 9 decimals: positions to 5e-10 m;
// each quaternion component to 5e-10, i.e. a rotation within 2e-9 rad.
inline void expect_pose_near_9_decimals(const SE3& read, const SE3& written) {
  EXPECT_LE(position_diff_m(read, written), 1e-9);
  EXPECT_LE(rotation_diff_rad(read, written), 2e-9);
}

}  // namespace uno::test
